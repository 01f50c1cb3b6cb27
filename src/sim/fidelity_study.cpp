#include "fracopt/sim/fidelity_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sys/resource.h>
#include <utility>

#include "fracopt/design/errors.hpp"
#include "fracopt/sim/scene.hpp"
#include "fracopt/sim/simulation.hpp"

namespace fracopt::sim {

std::vector<FidelityVariant> fidelity_variants(const design::Design& design) {
  using design::FidelityPreset;
  const Fidelity ref = make_fidelity(design, FidelityPreset::kReference);
  const Fidelity standard = make_fidelity(design, FidelityPreset::kStandard);
  const Fidelity screening = make_fidelity(design, FidelityPreset::kScreening);
  std::vector<FidelityVariant> v;
  v.push_back({"reference", "the baseline: 0.3 T_R, 20 steps per contact, fine fluid step", ref});
  v.push_back({"standard", "the standard preset", standard});
  v.push_back({"screening", "the screening preset", screening});

  Fidelity f = ref;
  f.rayleigh_fraction = standard.rayleigh_fraction;
  f.steps_per_contact = standard.steps_per_contact;
  // While standard takes reference's fluid step, this is standard itself: not run twice.
  if (standard.cfd_dt_s != ref.cfd_dt_s)
    v.push_back({"reference+standard_dem_step", "DEM step of standard", f});

  // The fluid steps the presets had until 2026-12-23 (standard 3e-4 s, the paper's; screening
  // 5e-4 s), which biased the placed and exited fractions (reports/fidelity-levers/
  // against-reference): on reference alone, and screening as it was.
  for (const auto& [dt, step] : {std::pair{3e-4, "3e-4"}, std::pair{5e-4, "5e-4"}}) {
    if (dt == ref.cfd_dt_s) continue;
    f = ref;
    f.cfd_dt_s = dt;
    v.push_back({std::string("reference+cfd_step_") + step,
                 std::string("reference with a fluid step of ") + step + " s", f});
  }
  if (screening.cfd_dt_s != 5e-4) {
    f = screening;
    f.cfd_dt_s = 5e-4;
    v.push_back({"screening+cfd_step_5e-4", "screening with its former fluid step, 5e-4 s", f});
  }
  f = ref;
  f.stiffness_scale = screening.stiffness_scale;
  v.push_back({"reference+soft_contacts",
               "contact stiffness of screening, adhesion rescaled to keep the pull-off force", f});
  f = ref;
  f.sleeping = true;
  v.push_back({"reference+sleeping", "grains at rest in the bank sleep (docs/dem.md)", f});
  // The levers of issue 15 that change the physics (4a, 4b), each on screening: a reference-based
  // variant would cost a reference run apiece, and screening is where a longer step is wanted.
  // Their |Δ| is still against reference; screening's own row shows how much of it is screening's.
  // Screening's own count was 4 until 2026-12-24, below a resting packing's damped floor.
  f = screening;
  for (const double n : {4.0, 3.0, 2.0}) {
    if (n == screening.adhesive_steps_per_contact) continue;
    f.adhesive_steps_per_contact = n;
    const std::string k = std::to_string(static_cast<int>(n));
    v.push_back({"screening+adhesive_steps_" + k,
                 "screening with " + k + " steps per resting adhesive contact instead of " +
                     std::to_string(static_cast<int>(screening.adhesive_steps_per_contact)),
                 f});
  }
  // Implicit contact damping (docs/dem.md): at screening's own adhesive count, and at the two
  // smaller counts it holds a resting packing at.
  for (const double n : {5.0, 2.5, 1.5}) {
    f = screening;
    f.contact_damping = design::ContactDamping::kImplicit;
    f.adhesive_steps_per_contact = n;
    char k[16];
    std::snprintf(k, sizeof k, "%g", n);
    std::string tag = k;
    std::replace(tag.begin(), tag.end(), '.', '_');
    v.push_back({n == screening.adhesive_steps_per_contact
                     ? std::string("screening+implicit_damping")
                     : "screening+implicit_damping+adhesive_steps_" + tag,
                 std::string("screening with the contact dashpots implicit (docs/dem.md) and ") +
                     k + " steps per resting adhesive contact",
                 f});
  }
  f = screening;
  f.stiffness_scale = 0.05;
  v.push_back({"screening+soft_0_05",
               "screening with the contacts 20 times softer than the design's (s = 0.05, the "
               "adhesion rescaled to keep its equilibrium force)",
               f});
  f.adhesive_steps_per_contact = 2.0;
  v.push_back({"screening+soft_0_05+adhesive_steps_2",
               "s = 0.05 and 2 steps per resting adhesive contact", f});
  // Sleeping (item 3) on the preset the main job runs: where it would pay first.
  f = screening;
  f.sleeping = true;
  v.push_back({"screening+sleeping", "screening with grains at rest in the bank asleep", f});
  // Coarse graining: parcels of 2, 4 and 8 grains, on reference (its own error) and on
  // screening (where the main job would take it).
  for (const auto& [base, base_name] :
       {std::pair{ref, "reference"}, std::pair{screening, "screening"}}) {
    for (const int grains : {2, 4, 8}) {
      f = base;
      f.coarse_grain = std::cbrt(static_cast<double>(grains));
      const std::string n = std::to_string(grains);
      char k[16];
      std::snprintf(k, sizeof k, "%.3g", f.coarse_grain);
      v.push_back({std::string(base_name) + "+parcels_of_" + n,
                   std::string(base_name) + " with parcels of " + n + " grains (k = " + k +
                       ") instead of grains",
                   f});
    }
  }
  if (ref.fluid_model == design::FluidModel::kDepthAveraged) {
    f = ref;
    f.fluid_model = design::FluidModel::k3d;
    v.push_back({"reference+3d_fluid", "the paper's 3-D fluid grid instead of depth-averaged", f});
  }
  return v;
}

std::vector<FidelityVariant> select_variants(const std::vector<FidelityVariant>& variants,
                                             const std::vector<std::string>& only,
                                             const std::string& baseline) {
  const auto known = [&](const std::string& name) {
    return std::any_of(variants.begin(), variants.end(),
                       [&](const auto& v) { return v.name == name; });
  };
  if (!known(baseline))
    throw InputError("fracopt bench fidelity: --baseline: no variant named " + baseline);
  for (const auto& name : only)
    if (!known(name)) throw InputError("fracopt bench fidelity: --only: no variant named " + name);
  std::vector<FidelityVariant> kept;
  for (const auto& v : variants)
    if (v.name == baseline) kept.push_back(v);
  for (const auto& v : variants) {
    if (v.name == baseline) continue;
    if (only.empty() || std::find(only.begin(), only.end(), v.name) != only.end())
      kept.push_back(v);
  }
  return kept;
}

namespace {

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return s(u.ru_utime) + s(u.ru_stime);
}

}  // namespace

FidelityMeasurement measure_variant(const design::Design& design, const FidelityVariant& variant,
                                    std::uint64_t seed, int threads) {
  const Scene sc = make_scene(design, variant.fidelity, seed, threads);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_s();
  const RunResult r = run_simulation(sc, nullptr);
  FidelityMeasurement m;
  m.variant = variant;
  m.seed = seed;
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.cpu_s = process_cpu_s() - cpu0;
  m.bank_height_m = r.bank.equilibrium_height_m;
  m.ok = r.ok;
  m.failure = r.failure;
  m.c = r.bank.pore_volume_ratio;
  m.placed = r.placed_fraction;
  m.injected = r.injected;
  m.settled = r.settled;
  m.exited_fraction = r.injected ? static_cast<double>(r.exited) / r.injected : 0.0;
  m.clusters = r.clusters.count;
  m.largest = r.clusters.largest;
  m.dem_dt_s = r.dem_dt_s;
  return m;
}

std::optional<double> seed_scatter(const std::vector<std::pair<std::uint64_t, double>>& ref_c) {
  std::optional<double> scatter;
  for (const auto& a : ref_c)
    for (const auto& b : ref_c)
      if (a.first < b.first)
        scatter = std::max(scatter.value_or(0.0), std::fabs(a.second - b.second));
  return scatter;
}

}  // namespace fracopt::sim
