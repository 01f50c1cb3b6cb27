// The engine's state in a checkpoint (docs/robustness.md "Checkpoints"). Everything that one
// step hands to the next is here, so that a restored System takes the same next step bit for
// bit: the particles in their sorted order with their wall histories and rebuild reference
// positions (x_ref), the half neighbour list with its tangential and rolling histories, the
// force blocks of the last build, the softening ratios, the injector's schedule and random
// engine, the counters. Rebuild and per-step scratch is not: every build and every step writes
// it before reading it.
#include <stdexcept>

#include "fracopt/dem/system.hpp"
#include "fracopt/design/state_archive.hpp"

namespace fracopt::dem {

namespace {
constexpr std::size_t kSystemSize = 8336;
}  // namespace

template <class Ar>
void System::checkpoint_fields(Ar& ar) {
  // What the construction derived from the design: a checkpoint of another engine set-up is
  // refused here, before anything is read into this one.
  ar.same("dt", dt_, "DEM time step");
  // The thread count is kept for the record: the force blocks follow the particles, so a state
  // continues under any count to the same bits (Determinism.TheResultDoesNotDependOnThe...).
  ar.note("threads", p_.threads);
  ar.same("cells", static_cast<std::int64_t>(ncell_[0]) * ncell_[1] * ncell_[2],
          "neighbour cells:");

  ar("particles", pa_);
  ar("time", time_);
  ar("steps", steps_);
  ar("next_id", next_id_);
  ar("coupling", coupling_);
  ar("stale", stale_);
  ar("need_rebuild", need_rebuild_);
  ar("outlet_watch", outlet_watch_);
  ar("parked", parked_);
  ar("parked_flag", parked_flag_);
  ar("list_builds", list_builds_);
  ar("rebuilds_since_sort", rebuilds_since_sort_);
  ar("last_contacts", last_contacts_);
  ar("last_wall_contacts", last_wall_contacts_);
  ar("last_max_overlap", last_max_overlap_);
  ar("times", times_);  // profiling clocks: cumulative over the resumed run too
  ar("nb_start", nb_start_);
  ar("nb_j", nb_j_);
  ar("hxi", hxi_);
  ar("hroll", hroll_);
  ar("nb_i", nb_i_);
  ar("nb_live", nb_live_);
  ar("block", block_);
  ar("block_reach", block_reach_);
  ar("foreign", foreign_);  // sized by the last build; zeroed where used each step
  ar("p_ratio", p_ratio_);
  ar("has_injector", has_injector_);
  ar("injector", inj_);
  ar("inj_owed", inj_owed_);
  ar("inj_next_batch", inj_next_batch_);
  ar("inj_rng", inj_rng_);
  ar("flow", flow_);
  // The sleep thresholds are Params (not stored), but the rule they follow is part of the
  // identity: a bed slept under one rule continued under another is not the run it was. 1 was
  // "on" before the speed-scaled rule, which is the weight rule, so such checkpoints still read.
  const std::uint8_t sleep_rule = !p_.sleep.enabled                                ? 0
                                  : p_.sleep.force_unit == SleepForceUnit::kWeight ? 1
                                                                                   : 2;
  ar.same("sleep", sleep_rule,
          "sleeping off (0), on under the weight rule (1) or under the speed-scaled rule (2):");
  ar("sleep_rebase", sleep_rebase_);
  ar("sleeps", sleeps_);
  ar("wakes", wakes_);

  // Not stored: p_ and the constants derived from it (dt_, skin_, cell_, ncell_, law_pp_,
  // law_pw_: the same design builds them), and the scratch of rebuild() and of a step
  // (dwell_steps_ from p_.sleep; wake_ and wake_foreign_, and implicit damping's aug_ and
  // foreign_aug_, zeroed at the start of every force pass; cell_start_, cell_pos_, old_*, cell_of_,
  // order_, member_, range_total_, parts_, work_, scratch_): each writes it before it reads it. Nor
  // the threads' split of the blocks (split_*): it moves which thread computes a block, not what it
  // computes, and starts even again on a resume.
  static_assert(state::SizeIs<sizeof(System), kSystemSize>::value,
                "a member was added to System: list it above (or say why not) and update "
                "kSystemSize");

  if constexpr (Ar::loading()) {
    // What the next step indexes with these: a damaged checkpoint must not send it out of range.
    const std::size_t n = pa_.size();
    const auto bad = [](const std::string& what) {
      throw InputError("checkpoint: the engine's state is inconsistent: " + what);
    };
    if (p_ratio_.size() != n) bad("softening ratios");
    if (parked_flag_.size() > n) bad("parked flags");
    for (auto i : parked_)
      if (i >= n) bad("a parked particle index");
    for (auto i : outlet_watch_)
      if (i >= n) bad("an outlet particle index");
    if (!nb_start_.empty()) {
      if (nb_start_.back() != nb_j_.size() || nb_i_.size() != nb_j_.size() ||
          nb_live_.size() != nb_j_.size())
        bad("neighbour list lengths");
      // The rolling history is kept only under epsd2 rolling (rebuild() sizes it 0 otherwise).
      const bool epsd2 = p_.rolling == physics::RollingModel::kEpsd2;
      for (int c = 0; c < 3; ++c)
        if (hxi_[c].size() != nb_j_.size() || hroll_[c].size() != (epsd2 ? nb_j_.size() : 0))
          bad("contact history lengths");
    }
    // The force blocks: ranges that tile [0, n) in order, each boundary buffer as long as the
    // block's reach beyond its end (or longer: engines before the count of blocks left the
    // thread count sized them n). There may be more buffers than blocks: they are kept when the
    // count of blocks falls (grains left), and only the first nb are used.
    if (!(block_.empty() && block_reach_.empty())) {
      const std::size_t nb = block_reach_.size();
      // A state saved after a step that injected (stale_) has particles past the last build's
      // blocks; the next step rebuilds before it uses them.
      const bool tiled = stale_ ? block_.back() <= n : block_.back() == n;
      if (nb == 0 || block_.size() != nb + 1 || foreign_.size() < nb || block_.front() != 0 ||
          !tiled)
        bad("force blocks");
      for (std::size_t b = 0; b < nb; ++b) {
        if (block_[b] > block_[b + 1] || block_reach_[b] < block_[b + 1] || block_reach_[b] > n)
          bad("force blocks");
        for (const auto& col : foreign_[b])
          if (col.size() < block_reach_[b] - block_[b + 1]) bad("force block buffers");
      }
    }
    // The blocks came back without their wake buffers (scratch, not stored).
    size_block_buffers();
  }
}

template void System::checkpoint_fields(state::StateWriter&);
template void System::checkpoint_fields(state::StateReader&);

}  // namespace fracopt::dem
