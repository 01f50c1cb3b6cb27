#pragma once
/// @file
/// @brief The DEM engine: particles in the slot box, Hertz–Mindlin contacts with history, coating
/// adhesion, rolling resistance, plane walls, injection, outlet removal (DESIGN.md §2).
///
/// One step (symplectic Euler with the exact exponential drag update):
///   forces F_c(x_n, v_n) (contacts, adhesion) → v_{n+1} = implicit_drag_velocity(v_n, u_f,
///   F_c + m g + f_ext, drag_k, m, dt) → x_{n+1} = x_n + v_{n+1} dt, ω_{n+1} = ω_n + T dt/I →
///   park particles that crossed an open face (dropped at the next build) → inject.

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "fracopt/dem/column.hpp"
#include "fracopt/dem/params.hpp"
#include "fracopt/dem/particles.hpp"
#include "fracopt/physics/contact_law.hpp"

namespace fracopt::dem {

/// @brief Injection through the inlet span on the left face (x = 0).
struct InjectorSpec {
  bool pulsed = false;          ///< false: continuous
  double pulse_s = 0.5;         ///< sand-laden pulse length [s] (pulsed)
  double gap_s = 0.5;           ///< clean-fluid gap [s] (pulsed)
  double start_s = 0.0;         ///< model time the schedule starts [s]
  double duration_s = 1.0;      ///< schedule length [s]
  double y_min = 0.0;           ///< inlet span bottom [m]
  double y_max = 0.06;          ///< inlet span top [m]
  double velocity = 0.27;       ///< slurry velocity; particles enter at (v, 0, 0) [m/s]
  double concentration = 0.08;  ///< particle volume / slurry volume
  double radius = 2e-4;         ///< mean radius [m]
  double size_spread = 0.0;  ///< relative standard deviation of the radius (clipped to ±3σ, >0.5R)
  double age_s = 0.0;        ///< wetted age at entry [s] (the softening offset lives in the law)
  double interval_s = 0.0;   ///< time between insertion batches; 0: one diameter of slurry travel
  std::uint64_t seed = 1;
};

/// @brief Random non-overlapping particles at rest in an axis-aligned box (centres keep one radius
/// from the box faces).
struct FillSpec {
  std::size_t count = 0;
  std::array<double, 3> lo{0, 0, 0};  ///< [m]
  std::array<double, 3> hi{0, 0, 0};  ///< [m]
  double radius = 2e-4;               ///< mean radius [m]
  double size_spread = 0.0;
  double age_s = 0.0;
  std::uint64_t seed = 1;
  std::size_t max_tries_per_particle = 10000;
};

/// @brief One current particle–particle contact (δ > 0).
struct ContactInfo {
  std::uint32_t i, j;        ///< current indices
  std::uint64_t id_i, id_j;  ///< permanent ids
  double overlap;            ///< δ [m]
};

/// @brief Connected components of the adhesive contact graph.
struct Clusters {
  std::vector<std::uint32_t> label;  ///< per current particle index; clusters numbered from 0
  std::vector<std::uint32_t> sizes;  ///< particles per cluster (singletons included)
};

/// @brief Instability and energy diagnostics of the current state.
struct Diagnostics {
  double max_overlap_ratio = 0;  ///< max δ/R_min over pair and wall contacts of the last step
  double kinetic_energy = 0;     ///< translational [J]
  double rotational_energy = 0;  ///< [J]
  std::size_t contacts = 0;      ///< particle–particle contacts of the last step
  std::size_t wall_contacts = 0;
  bool finite = true;  ///< every position and velocity finite
};

/// @brief Wall seconds spent in the engine since construction, by part of the step (for profiling;
/// docs/profile.md). One steady_clock read pair per step part and per rebuild, none per particle.
struct StepTimes {
  double rebuild_s = 0;  ///< neighbour-list builds with their re-sort (also those of removals) [s]
  double forces_s = 0;   ///< forces_and_integrate: contacts, walls, adhesion, the update [s]
  double other_s = 0;    ///< rest of step(): softening refresh, outlet removal scan, injection [s]
};

/// @brief Counts of particles that entered and left.
struct FlowCounts {
  std::uint64_t injected = 0;
  std::uint64_t deferred = 0;             ///< insertions waiting for free room at the inlet
  std::array<std::uint64_t, 6> exited{};  ///< per Face (open faces only)
};

class System {
 public:
  explicit System(Params params);

  const Params& params() const { return p_; }
  double dt() const { return dt_; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }

  /// @brief The particle arrays. Velocities, ages, sleeping flags and coupling arrays may be
  /// written directly between steps; add and remove only through this System.
  Particles& particles() { return pa_; }
  const Particles& particles() const { return pa_; }

  /// @brief Append a particle; returns its permanent id.
  std::uint64_t add_particle(const ParticleInit& p);
  /// @brief Remove particles by current index (any order, duplicates allowed). Re-indexes the rest;
  /// contact histories follow.
  void remove_particles(std::vector<std::uint32_t> indices);
  /// @brief A grain that crosses an open face is counted in flow() on that step and leaves every
  /// contact at once, but stays in particles() — parked far outside the box, at rest — until the
  /// next neighbour-list build drops it (an exit costs no build of its own). Callers that read
  /// the particle arrays call this first: it drops the parked grains now (one build, or nothing
  /// when none is parked).
  void flush_removals();
  /// @brief Grains parked since the last build (see flush_removals).
  std::size_t leaving_count() const;
  /// @brief Random non-overlapping fill (also against particles already present); returns how many
  /// were placed (fewer than asked only when the box is too full).
  std::size_t fill_random(const FillSpec& spec);

  /// @brief Install (or replace) the injector.
  void set_injector(const InjectorSpec& spec);
  /// @brief Whether the injector's schedule is sand-laden at model time t [s].
  static bool injector_active(const InjectorSpec& spec, double t);
  /// @brief Injection rate c v (y_max − y_min) L_z / V_p [particles/s] of a spec.
  double injection_rate(const InjectorSpec& spec) const;

  /// @brief Read the coupling arrays (drag_k, uf*, fext_*) in the velocity update and accumulate
  /// the drag impulse J = m(v1 − v0) − F dt into particles().jx.. each step. Off by default (dry
  /// scenes skip those arrays); while off, every 1000th step checks that they are all zero and
  /// throws std::logic_error if not, so a coupling that forgot to switch this on fails loudly.
  void set_coupling(bool on) { coupling_ = on; }
  /// @brief Switch sleeping on or off, or change its thresholds (Params::sleep), between steps.
  /// Switching it off wakes every grain the engine put to sleep (kAsleep); kHeld grains stay.
  void set_sleep(const Sleep& sleep);
  /// @brief Grains the engine has put to sleep (Particles::sleeping == kAsleep).
  std::size_t asleep_count() const;
  /// @brief Grains put to sleep and woken since construction.
  std::uint64_t sleeps() const { return sleeps_; }
  std::uint64_t wakes() const { return wakes_; }
  bool coupling() const { return coupling_; }

  /// @brief Advance one DEM step.
  void step();
  /// @brief Advance n steps.
  void run(std::uint64_t n) {
    for (std::uint64_t k = 0; k < n; ++k) step();
  }

  const FlowCounts& flow() const { return flow_; }
  /// @brief Particle–particle contacts (δ > 0) at the current positions.
  std::vector<ContactInfo> contacts() const;
  /// @brief Number of particle–particle contacts in the last force evaluation.
  std::size_t contact_count() const { return last_contacts_; }
  /// @brief Connected components of the graph of adhesive contacts (coating on, δ > 0, pair
  /// P/P_max > 0) at the current positions.
  Clusters clusters() const;
  Diagnostics diagnostics() const;
  /// @brief Tangential history of the contact between two particles (ids), or zeros: for tests.
  std::array<double, 3> contact_history(std::uint64_t id_a, std::uint64_t id_b) const;
  std::size_t list_builds() const { return list_builds_; }
  /// @brief Cumulative wall seconds of step() and rebuild() since construction.
  const StepTimes& step_times() const { return times_; }

  /// @brief Every member that carries state from one step to the next, for checkpoints
  /// (design/state_archive.hpp). **A member added to System that outlives a step gets its line
  /// there** (system_checkpoint.cpp); the construction constants (params, dt, cell grid, law
  /// constants) come from the same design and are checked, not stored.
  template <class Ar>
  void checkpoint_fields(Ar& ar);

 private:
  /// aug_: S_t, the tensor's six entries, the coupling vector b, S_r (implicit damping)
  static constexpr int kAugChannels = 11;
  void rebuild(const std::vector<std::uint32_t>* drop);
  /// One parallel region per step: the threads take the blocks' contact and wall forces in
  /// turn, then (after one barrier) each block adds the boundary buffers of lower blocks in
  /// block order and integrates itself. The blocks do not depend on the thread count, so
  /// neither does the result.
  void forces_and_integrate();
  struct Split;
  /// After a step: moves the threads' range boundaries towards balance (forces_and_integrate).
  void rebalance_split(Split& split, int blocks);
  /// The threads' scratch, and the blocks' boundary buffers and wake flags for the blocks of the
  /// last build.
  void size_block_buffers();
  /// The particle–particle contacts of block b = [i0, i1): forces on partners beyond the block
  /// go to `foreign`, indexed from i1, and with implicit damping their augmentation to
  /// `foreign_aug` (aug_'s channels).
  void pair_forces(int b, std::uint32_t i0, std::uint32_t i1, double* const* foreign,
                   double* const* foreign_aug, std::size_t& contacts, double& max_ov);
  /// Pass (A) of pair_forces with sleeping on: pairs of two sleepers are skipped (history and
  /// live flag kept), a sleeper near a restless awake partner is marked to wake. Returns the
  /// touching entries to evaluate; `frozen` counts the skipped ones that touch.
  std::uint32_t pair_check_sleeping(int b, std::uint32_t i0, std::uint32_t i1, double* const* h,
                                    int nh, std::size_t& frozen);
  /// The particle–wall contacts of block [i0, i1).
  void wall_forces(std::uint32_t i0, std::uint32_t i1, std::size_t& contacts, double& max_ov);
  /// Symplectic Euler for particles [i0, i1); true if one moved more than skin/2 since the build.
  bool integrate_block(std::uint32_t i0, std::uint32_t i1);
  template <bool kImplicit>
  bool integrate_block_as(std::uint32_t i0, std::uint32_t i1);
  /// Sleeping (Params::sleep) after the block's update: counts the quiet steps, puts grains to
  /// sleep, wakes sleepers; flags the grains that move beyond the wake thresholds. Adds the
  /// sleeps and wakes to the counters given.
  void sleep_block(std::uint32_t i0, std::uint32_t i1, std::uint64_t& slept, std::uint64_t& woken);
  void remove_outside();
  void park(std::uint32_t i, int face);
  /// Whether any particle not parked is beyond an open face.
  bool any_outside() const;
  /// After a build: the particles within half the skin of an open face (remove_outside's list).
  void watch_outlets();
  void inject();
  void refresh_softening();
  void check_coupling_arrays_zero() const;
  void update_pair_constants();

  Params p_;
  Particles pa_;
  double dt_ = 0;
  double time_ = 0;
  std::uint64_t steps_ = 0;
  std::uint64_t next_id_ = 0;
  bool coupling_ = false;
  bool stale_ = true;
  bool need_rebuild_ = true;
  // Sleeping: whether grains fell asleep or woke in the last step (the sleepers then take their
  // force reference again: the set of pairs evaluated on them changed); the dwell in steps;
  // per particle, whether a restless partner came near (this step); the same for partners
  // beyond a block, per block (indexed from its end), merged in block order.
  bool sleep_rebase_ = true;
  std::uint32_t dwell_steps_ = 1;
  std::uint64_t sleeps_ = 0, wakes_ = 0;
  std::vector<std::uint8_t> wake_;
  std::vector<std::vector<std::uint8_t>> wake_foreign_;
  std::vector<std::uint32_t> outlet_watch_;
  std::vector<std::uint32_t> parked_;      ///< left through an open face since the last build
  std::vector<std::uint8_t> parked_flag_;  ///< per particle: 1 when in parked_
  double skin_ = 0;
  double cell_ = 0;
  std::array<int, 3> ncell_{1, 1, 1};
  std::size_t list_builds_ = 0;
  std::size_t rebuilds_since_sort_ = 0;
  std::size_t last_contacts_ = 0;
  std::size_t last_wall_contacts_ = 0;
  double last_max_overlap_ = 0;
  StepTimes times_{};

  // Half neighbour list (j > i) in CSR form, with per-entry contact history.
  std::vector<std::uint32_t> nb_start_;
  Column<std::uint32_t> nb_j_;
  Column<double> hxi_[3];       ///< tangential displacement ξ of i relative to j [m]
  Column<double> hroll_[3];     ///< epsd2 rolling torque history [N m]
  Column<std::uint32_t> nb_i_;  ///< owner i of each entry (for the compacted pair passes)
  /// 1: the entry's histories may be non-zero (it touched in the last step or came from the old
  /// list with a history); 0: they are all zero.
  Column<std::uint8_t> nb_live_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_pos_;
  // The list of the previous build, kept until the new one has looked its histories up.
  std::vector<std::uint32_t> old_start_;
  Column<std::uint32_t> old_j_;
  Column<double> old_hxi_[3];
  Column<double> old_hroll_[3];
  // Rebuild scratch, kept between builds so that it is not reallocated every ~10 steps.
  std::vector<std::uint32_t> cell_of_;  ///< per old particle: its cell (or none when dropped)
  std::vector<std::uint32_t> order_;    ///< new index k holds old index order_[k]
  std::vector<std::uint32_t> member_;
  std::vector<std::uint32_t> range_total_;
  struct BuildPart {
    Column<std::uint32_t> j;
    std::vector<double> h[6];
  };
  std::vector<BuildPart> parts_;
  struct PairScratch {
    Column<std::uint32_t> touch;
    Column<std::uint32_t> wall[6];  ///< per face: block particles touching it
    Column<std::uint8_t> now;       ///< per block particle: the faces it touches this step
    // Streams of the law pass, each in its own 4 KiB offset class (see column.hpp).
    Column<double> f0{60}, f1{61}, f2{62}, ti0{63}, ti1{64}, ti2{65}, tj0{66}, tj1{67}, tj2{68};
    Column<double> dx{69}, dy{70}, dz{71};  ///< separation x_i − x_j of the touching entries
    /// Implicit damping: per touching entry, dt c_n, dt c_t, the normal n and both levers, from
    /// which the scatter adds the contact's block to both partners (aug_).
    Column<double> aug[7] = {Column<double>(72), Column<double>(73), Column<double>(74),
                             Column<double>(75), Column<double>(76), Column<double>(77),
                             Column<double>(78)};
  };
  std::vector<PairScratch> scratch_;

  // Force blocks: block b owns particles [block_[b], block_[b+1]); forces on higher-index
  // partners outside it go to its boundary buffer foreign_[b] (index j - block_[b+1], up to
  // block_reach_[b]), summed in block order. How many blocks, and where they split, depends on
  // the particles and their list only (Params::block_particles), never on the thread count.
  std::vector<std::uint32_t> block_;
  std::vector<std::uint32_t> block_reach_;
  std::vector<double> work_;  ///< prefix sum of the per-particle work estimate (rebuild scratch)
  std::vector<std::array<Column<double>, 6>> foreign_;
  // Implicit damping (Params::implicit_damping): per particle, this step's block dt Σ κ J_cᵀ c J_c
  // of its contacts' dashpots over its own velocity and spin (κ = 1 for a pair, ½ for a wall):
  // [0] S_t = Σ dt κ c_t, [1..6] Σ dt κ (c_n − c_t) n nᵀ as xx, yy, zz, xy, xz, yz (the
  // translation's part with S_t I), [7..9] b = Σ dt κ c_t l n (the coupling of translation and
  // spin through the slip, n from the partner to the grain), [10] S_r = Σ dt κ c_t l² (the spin's,
  // isotropic). Zeroed where used each step (not stored); the boundary buffers like foreign_.
  std::array<Column<double>, kAugChannels> aug_;
  std::vector<std::array<Column<double>, kAugChannels>> foreign_aug_;
  // Per pass (forces, update), the threads' contiguous ranges of blocks: boundaries as
  // fractions of the block count (they outlive a rebuild that changes it), this step's first
  // block per thread, and the threads' seconds in the pass over the current window. Timing
  // only: not stored.
  struct Split {
    std::vector<double> at;
    std::vector<int> first;
    std::vector<double> seconds;
    int steps = 0;
  };
  std::array<Split, 2> split_;

  Column<double> p_ratio_;  ///< per particle P/P_max (1 when softening is off)

  // Precomputed material constants.
  physics::ContactLawConstants law_pp_{}, law_pw_{};

  bool has_injector_ = false;
  InjectorSpec inj_{};
  double inj_owed_ = 0;
  double inj_next_batch_ = 0;
  std::mt19937_64 inj_rng_{1};
  FlowCounts flow_{};
};

}  // namespace fracopt::dem
