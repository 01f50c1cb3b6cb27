// The table of every key of `fracopt.design/1` (design-schema.md), with its unit conversion to SI.
#include "keys.hpp"

#include <algorithm>

namespace fracopt::design::detail {
namespace {

using nlohmann::json;

// A file unit: si = file * mul / div (division keeps 300 mm -> 0.3 m -> 300 mm exact).
struct Unit {
  const char* name;
  double mul;
  double div;
};
constexpr Unit kNone{"", 1, 1};
constexpr Unit kMm{"mm", 1, 1000};
constexpr Unit kUm{"um", 1, 1e6};
constexpr Unit kMPa{"MPa", 1e6, 1};
constexpr Unit kMPaS{"mPa s", 1, 1000};
constexpr Unit kMmPerS{"mm/s", 1, 1000};
constexpr Unit kM3PerMin{"m3/min", 1, 60};
constexpr Unit kTonne{"t", 1000, 1};
constexpr Unit kS{"s", 1, 1};
constexpr Unit kMin{"min", 1, 1};
constexpr Unit kM{"m", 1, 1};
constexpr Unit kMPerS{"m/s", 1, 1};
constexpr Unit kKgM3{"kg/m3", 1, 1};
constexpr Unit kN{"N", 1, 1};
constexpr Unit kM3{"m3", 1, 1};

double to_si(const Unit& u, double v) {
  return v * u.mul / u.div;
}
double from_si(const Unit& u, double v) {
  return v * u.div / u.mul;
}

Range gt(double lo) {
  return Range{lo, std::nullopt, true, false};
}
Range ge(double lo) {
  return Range{lo, std::nullopt, false, false};
}
Range closed(double lo, double hi) {
  return Range{lo, hi, false, false};
}
Range closed_open(double lo, double hi) {
  return Range{lo, hi, false, true};
}
Range open_closed(double lo, double hi) {
  return Range{lo, hi, true, false};
}
constexpr double kIntMax = 2147483647.0;

// Bindings: `acc` is a generic lambda returning a reference into the Design.
template <class Acc>
void bind_number(Key& k, Acc acc, Unit u) {
  k.unit = u.name;
  k.store = [acc, u](Design& d, const json& v) { acc(d) = to_si(u, v.get<double>()); };
  k.load = [acc, u](const Design& d) { return json(from_si(u, acc(d))); };
}
template <class Acc>
void bind_optional_number(Key& k, Acc acc, Unit u) {
  k.unit = u.name;
  k.nullable = true;
  k.store = [acc, u](Design& d, const json& v) {
    if (v.is_null()) {
      acc(d).reset();
    } else {
      acc(d) = to_si(u, v.get<double>());
    }
  };
  k.load = [acc, u](const Design& d) { return acc(d) ? json(from_si(u, *acc(d))) : json(nullptr); };
}
template <class Acc>
void bind_integer(Key& k, Acc acc) {
  k.store = [acc](Design& d, const json& v) {
    acc(d) = static_cast<std::remove_reference_t<decltype(acc(d))>>(v.get<double>());
  };
  k.load = [acc](const Design& d) { return json(acc(d)); };
}
template <class Acc>
void bind_plain(Key& k, Acc acc) {  // bool and string
  k.store = [acc](Design& d, const json& v) { v.get_to(acc(d)); };
  k.load = [acc](const Design& d) { return json(acc(d)); };
}
template <class E, class Acc>
void bind_enum(Key& k, Acc acc) {
  for (auto n : enum_names<E>()) k.allowed.emplace_back(n);
  k.store = [acc](Design& d, const json& v) { acc(d) = *from_string<E>(v.get<std::string>()); };
  k.load = [acc](const Design& d) { return json(std::string(to_string(acc(d)))); };
}
template <class E, class Acc>
void bind_optional_enum(Key& k, Acc acc) {
  for (auto n : enum_names<E>()) k.allowed.emplace_back(n);
  k.nullable = true;
  k.store = [acc](Design& d, const json& v) {
    if (v.is_null()) {
      acc(d).reset();
    } else {
      acc(d) = *from_string<E>(v.get<std::string>());
    }
  };
  k.load = [acc](const Design& d) {
    return acc(d) ? json(std::string(to_string(*acc(d)))) : json(nullptr);
  };
}
// std::array<double, N>, std::vector<double> or std::optional of either.
template <class Acc>
void bind_numbers(Key& k, Acc acc, Unit u) {
  k.unit = u.name;
  k.store = [acc, u](Design& d, const json& v) {
    auto& target = acc(d);
    using T = std::remove_reference_t<decltype(target)>;
    auto fill = [&](auto& c) {
      if constexpr (requires { c.resize(0); }) c.resize(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) c[i] = to_si(u, v[i].get<double>());
    };
    if constexpr (requires { target.emplace(); }) {
      fill(target.emplace());
    } else {
      fill(target);
      (void)sizeof(T);
    }
  };
  k.load = [acc, u](const Design& d) {
    const auto& source = acc(d);
    auto dump = [&](const auto& c) {
      json a = json::array();
      for (double x : c) a.push_back(from_si(u, x));
      return a;
    };
    if constexpr (requires { source.has_value(); }) {
      return source ? dump(*source) : json(nullptr);
    } else {
      return dump(source);
    }
  };
}

struct KeyBuilder {
  std::vector<Key>& table;
  std::string section;

  Key& add(std::string pointer, Kind kind, json def, std::string doc) {
    Key k;
    k.pointer = std::move(pointer);
    k.kind = kind;
    k.default_value = std::move(def);
    k.doc = std::move(doc);
    k.section = section;
    table.push_back(std::move(k));
    return table.back();
  }
  Key& required(std::string pointer, Kind kind, std::string doc) {
    Key& k = add(std::move(pointer), kind, nullptr, std::move(doc));
    k.required = true;
    return k;
  }
};

#define FRACOPT_ACC(member) \
  [](auto& d) -> auto& {    \
    return d.member;        \
  }

std::vector<Key> build_table() {
  std::vector<Key> t;
  KeyBuilder b{t, ""};
  using K = Kind;

  {
    Key& k = b.required("/schema", K::kString, "format version; exactly \"fracopt.design/1\"");
    bind_plain(k, FRACOPT_ACC(schema));
  }
  {
    Key& k = b.required("/name", K::kString, "design name, used in results and reports");
    k.pattern = "[A-Za-z0-9._-]+";
    bind_plain(k, FRACOPT_ACC(name));
  }
  bind_plain(b.add("/description", K::kString, "", "free text"), FRACOPT_ACC(description));

  // The model-scale slot.
  {
    Key& k = b.add("/slot/length_mm", K::kNumber, 300, "slot length along the flow (x)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(slot.length_m), kMm);
  }
  {
    Key& k = b.add("/slot/height_mm", K::kNumber, 60, "slot height (y, against gravity)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(slot.height_m), kMm);
  }
  {
    Key& k = b.add("/slot/width_mm", K::kNumber, 2, "slot width across the fracture (z)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(slot.width_m), kMm);
  }

  // Fluid.
  {
    Key& k = b.required("/fluid/viscosity_mPa_s", K::kNumber, "fracturing-fluid dynamic viscosity");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(fluid.viscosity_Pa_s), kMPaS);
  }
  {
    Key& k = b.add("/fluid/density_kg_m3", K::kNumber, 1000, "fracturing-fluid density");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(fluid.density_kg_m3), kKgM3);
  }

  // Proppant.
  {
    Key& k = b.add("/proppant/diameter_mm", K::kNumber, 0.4,
                   "mean particle diameter; must be below the slot width");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(proppant.diameter_m), kMm);
  }
  {
    Key& k = b.add("/proppant/density_kg_m3", K::kNumber, 2200, "particle (grain) density");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(proppant.density_kg_m3), kKgM3);
  }
  {
    Key& k = b.add("/proppant/shear_modulus_MPa", K::kNumber, 100, "particle shear modulus G");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(proppant.shear_modulus_Pa), kMPa);
  }
  {
    Key& k = b.add("/proppant/poisson_ratio", K::kNumber, 0.25, "particle Poisson ratio");
    k.range = closed_open(0, 0.5);
    bind_number(k, FRACOPT_ACC(proppant.poisson_ratio), kNone);
  }
  {
    Key& k = b.add("/proppant/size_spread", K::kNumber, 0.0,
                   "relative standard deviation of the diameter (0: monodisperse)");
    k.range = closed_open(0, 1);
    bind_number(k, FRACOPT_ACC(proppant.size_spread), kNone);
  }
  bind_plain(b.add("/proppant/coating/enabled", K::kBoolean, true,
                   "coated (adhesive) proppant; false: the conventional-sand control"),
             FRACOPT_ACC(proppant.coating.enabled));
  {
    Key& k = b.add("/proppant/coating/max_adhesion_force_N", K::kNumber, 1.0e-5,
                   "F_vis,max of eq (9): adhesion at the reference overlap and full softening");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(proppant.coating.max_adhesion_force_N), kN);
  }
  {
    Key& k = b.add("/proppant/coating/reference_overlap_um", K::kNumber, 0.05,
                   "delta_n,max of eq (9), the overlap at which K is defined; below the diameter");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(proppant.coating.reference_overlap_m), kUm);
  }
  bind_plain(b.add("/proppant/coating/wall_adhesion", K::kBoolean, false,
                   "coating also sticks to the fracture walls"),
             FRACOPT_ACC(proppant.coating.wall_adhesion));
  {
    Key& k = b.add("/proppant/coating/softening/a", K::kNumber, 7.6118,
                   "slope a of the penetration degree P(t) = a ln(t) + b (t in minutes)");
    bind_number(k, FRACOPT_ACC(proppant.coating.softening.a), kNone);
  }
  {
    Key& k = b.add("/proppant/coating/softening/b", K::kNumber, 22.435,
                   "intercept b of P(t) = a ln(t) + b");
    bind_number(k, FRACOPT_ACC(proppant.coating.softening.b), kNone);
  }
  {
    Key& k = b.add("/proppant/coating/softening/saturation_min", K::kNumber, 10,
                   "softening time after which P stays at P_max = P(saturation_min)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(proppant.coating.softening.saturation_min), kMin);
  }
  {
    Key& k = b.add("/proppant/coating/softening/time_scale", K::kNumber, 2,
                   "softening minutes one model second stands for (calibration value)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(proppant.coating.softening.time_scale), kNone);
    k.unit = "min/s";
  }
  {
    Key& k = b.add("/proppant/coating/softening/age_at_inlet_min", K::kNumber, 0,
                   "softening already done when a particle enters the slot");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(proppant.coating.softening.age_at_inlet_min), kMin);
  }

  // Fracture walls.
  {
    Key& k = b.add("/wall/shear_modulus_MPa", K::kNumber, 7850, "wall shear modulus G");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(wall.shear_modulus_Pa), kMPa);
  }
  {
    Key& k = b.add("/wall/poisson_ratio", K::kNumber, 0.12, "wall Poisson ratio");
    k.range = closed_open(0, 0.5);
    bind_number(k, FRACOPT_ACC(wall.poisson_ratio), kNone);
  }

  // Contact coefficients (Table 1).
  struct PairDefaults {
    const char* name;
    double e, mu_s, mu_r;
  };
  for (auto [which, e, mu_s, mu_r] : {PairDefaults{"particle_particle", 0.3, 0.5, 0.1},
                                      PairDefaults{"particle_wall", 0.24, 0.194, 0.005}}) {
    const std::string base = std::string("/contact/") + which;
    const bool pp = std::string_view(which) == "particle_particle";
    auto pair = [pp](auto& d) -> auto& {
      return pp ? d.contact.particle_particle : d.contact.particle_wall;
    };
    {
      Key& k = b.add(base + "/restitution", K::kNumber, e, "coefficient of restitution");
      k.range = open_closed(0, 1);
      bind_number(
          k, [pair](auto& d) -> auto& { return pair(d).restitution; }, kNone);
    }
    {
      Key& k = b.add(base + "/static_friction", K::kNumber, mu_s, "Coulomb friction coefficient");
      k.range = ge(0);
      bind_number(
          k, [pair](auto& d) -> auto& { return pair(d).static_friction; }, kNone);
    }
    {
      Key& k = b.add(base + "/rolling_friction", K::kNumber, mu_r, "rolling friction coefficient");
      k.range = ge(0);
      bind_number(
          k, [pair](auto& d) -> auto& { return pair(d).rolling_friction; }, kNone);
    }
  }
  bind_enum<RollingModel>(b.add("/contact/rolling_model", K::kEnum, "cdt",
                                "rolling resistance: constant directional torque, elastic-plastic "
                                "spring-dashpot, or none"),
                          FRACOPT_ACC(contact.rolling_model));

  // Injection.
  {
    Key& k = b.required("/injection/velocity_m_s", K::kNumber,
                        "slurry velocity at the inlet (0: still fluid); design variable");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(injection.velocity_m_s), kMPerS);
  }
  {
    Key& k = b.required("/injection/concentration", K::kNumber,
                        "particle volume / slurry volume (0: clean fluid); design variable");
    k.range = closed_open(0, 0.5);
    bind_number(k, FRACOPT_ACC(injection.concentration), kNone);
  }
  {
    Key& k = b.add("/injection/inlet/y_min_mm", K::kNumber, 0, "bottom of the inlet span");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(injection.inlet.y_min_m), kMm);
  }
  {
    Key& k = b.add("/injection/inlet/y_max_mm", K::kNumber, 60,
                   "top of the inlet span; at most the slot height");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(injection.inlet.y_max_m), kMm);
  }
  bind_enum<ScheduleMode>(b.add("/injection/schedule/mode", K::kEnum, "pulsed",
                                "sand-laden pulses separated by clean-fluid gaps, or continuous"),
                          FRACOPT_ACC(injection.schedule.mode));
  {
    Key& k = b.add("/injection/schedule/pulse_s", K::kNumber, 0.5,
                   "length of a sand-laden pulse (pulsed only)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(injection.schedule.pulse_s), kS);
  }
  {
    Key& k = b.add("/injection/schedule/gap_s", K::kNumber, 0.5,
                   "clean-fluid gap between pulses (pulsed only); design variable");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(injection.schedule.gap_s), kS);
  }
  {
    Key& k = b.required("/injection/schedule/duration_s", K::kNumber, "model time simulated");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(injection.schedule.duration_s), kS);
  }

  // Initial particles.
  {
    Key& k = b.add("/initial/fill/count", K::kInteger, 0,
                   "particles placed at t = 0 (random, non-overlapping, at rest, seeded)");
    k.range = closed(0, kIntMax);
    bind_integer(k, FRACOPT_ACC(initial.fill.count));
  }
  {
    Key& k = b.add("/initial/fill/x_mm", K::kNumberArray, json::array({0, 300}),
                   "[lo, hi] x range of the fill, inside the slot");
    k.array_size = 2;
    k.range = ge(0);
    bind_numbers(k, FRACOPT_ACC(initial.fill.x_m), kMm);
  }
  {
    Key& k = b.add("/initial/fill/y_mm", K::kNumberArray, json::array({30, 60}),
                   "[lo, hi] y range of the fill, inside the slot");
    k.array_size = 2;
    k.range = ge(0);
    bind_numbers(k, FRACOPT_ACC(initial.fill.y_m), kMm);
  }
  {
    Key& k = b.add("/initial/age_s", K::kNumber, 0, "wetted age of the initial particles");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(initial.age_s), kS);
  }

  // Output.
  {
    Key& k = b.add("/output/snapshot_interval_s", K::kNumber, 0.5,
                   "model time between particle and fluid snapshots");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(output.snapshot_interval_s), kS);
  }
  {
    Key& k = b.add("/output/series_interval_s", K::kNumber, 0.05,
                   "model time between rows of the time series");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(output.series_interval_s), kS);
  }
  bind_plain(b.add("/output/fluid_snapshots", K::kBoolean, true, "store the fluid in snapshots"),
             FRACOPT_ACC(output.fluid_snapshots));

  // Sandbank.
  {
    Key& k = b.add("/bank/packed_solid_fraction", K::kNumber, 0.6,
                   "phi_pack of eq (15): solid fraction of a packed bed (0.7405: densest spheres)");
    k.range = open_closed(0, 0.7405);
    bind_number(k, FRACOPT_ACC(bank.packed_solid_fraction), kNone);
  }
  {
    Key& k = b.add("/bank/settle_speed_mm_s", K::kNumber, 1.0,
                   "a particle slower than this for settle_dwell_s is settled");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(bank.settle_speed_m_s), kMmPerS);
  }
  {
    Key& k = b.add("/bank/settle_dwell_s", K::kNumber, 0.05, "dwell time below the settle speed");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(bank.settle_dwell_s), kS);
  }

  // Numerics.
  bind_enum<FidelityPreset>(
      b.add("/numerics/fidelity", K::kEnum, "standard", "preset of numerical knobs"),
      FRACOPT_ACC(numerics.fidelity));
  bind_optional_enum<FluidModel>(
      b.add("/numerics/fluid_model", K::kEnum, nullptr,
            "gap-averaged, 3-D or no fluid (a dry granular scene); null: the preset's choice"),
      FRACOPT_ACC(numerics.fluid_model));
  {
    Key& k = b.add("/numerics/cell_mm", K::kNumberArray, json::array({3, 2, 1}),
                   "fluid cell size x, y, z (z ignored when depth-averaged)");
    k.array_size = 3;
    k.range = gt(0);
    bind_numbers(k, FRACOPT_ACC(numerics.cell_m), kMm);
  }
  bind_enum<DragLaw>(b.add("/numerics/drag", K::kEnum, "gidaspow",
                           "drag law: Gidaspow, its smooth Huilin-Gidaspow blend, or Di Felice"),
                     FRACOPT_ACC(numerics.drag));
  {
    Key& k = b.add("/numerics/cfd_dt_s", K::kNumber, nullptr,
                   "fluid time step; null: from stability limits");
    k.range = gt(0);
    bind_optional_number(k, FRACOPT_ACC(numerics.cfd_dt_s), kS);
  }
  {
    Key& k = b.add("/numerics/dem_dt_s", K::kNumber, nullptr,
                   "particle time step; null: from the Rayleigh and Hertz contact times");
    k.range = gt(0);
    bind_optional_number(k, FRACOPT_ACC(numerics.dem_dt_s), kS);
  }
  {
    Key& k = b.add("/numerics/coarse_grain", K::kNumber, nullptr,
                   "parcel size ratio k (>= 1); null: none. Weak in a 2 mm slot, see DESIGN.md");
    k.range = ge(1);
    bind_optional_number(k, FRACOPT_ACC(numerics.coarse_grain), kNone);
  }
  {
    Key& k = b.add("/numerics/seed", K::kInteger, 1, "random seed of injection and fill");
    k.range = closed(0, 9007199254740991.0);
    bind_integer(k, FRACOPT_ACC(numerics.seed));
  }
  {
    Key& k = b.add("/numerics/threads", K::kInteger, 0, "OpenMP threads; 0: all cores");
    k.range = closed(0, 4096);
    bind_integer(k, FRACOPT_ACC(numerics.threads));
  }

  // Design-variable rules, shared by the injection keys, /optimization and /sweep.
  struct VariableRule {
    DesignVariable v;
    Range range;
    const char* unit;
  };
  const VariableRule variable_rules[] = {
      {DesignVariable::kVelocity, ge(0), "m/s"},
      {DesignVariable::kViscosity, gt(0), "mPa s"},
      {DesignVariable::kConcentration, closed_open(0, 0.5), ""},
      {DesignVariable::kGap, gt(0), "s"},
  };

  b.section = "/optimization";
  bind_enum<Objective>(
      b.add("/optimization/objective", K::kEnum, "max_pore_volume_ratio", "what is maximised"),
      FRACOPT_ACC(optimization->objective));
  for (const auto& r : variable_rules) {
    const DesignVariable v = r.v;
    Key& k = b.add("/optimization/variables/" + std::string(to_string(v)), K::kNumberArray, nullptr,
                   "[lo, hi] search bounds of this variable, lo < hi; absent: held fixed");
    k.array_size = 2;
    k.range = r.range;
    bind_numbers(
        k, [v](auto& d) -> auto& { return d.optimization->variables[v]; }, kNone);
    k.unit = r.unit;
  }
  {
    Key& k = b.add("/optimization/constraints/min_placed_fraction", K::kNumber, 0.0,
                   "least settled / injected particle volume an accepted design places");
    k.range = closed(0, 1);
    bind_number(k, FRACOPT_ACC(optimization->min_placed_fraction), kNone);
  }
  {
    Key& k = b.add("/optimization/algorithm", K::kEnum, "auto",
                   "search algorithm: auto, a surrogate (Gaussian process), or an NLopt name");
    k.allowed = {"auto",       "surrogate", "GN_DIRECT",     "GN_DIRECT_L",     "GN_DIRECT_L_RAND",
                 "GN_CRS2_LM", "GN_ISRES",  "GN_ESCH",       "GN_MLSL_LDS",     "LN_BOBYQA",
                 "LN_COBYLA",  "LN_SBPLX",  "LN_NELDERMEAD", "LN_NEWUOA_BOUND", "LN_PRAXIS"};
    bind_plain(k, FRACOPT_ACC(optimization->algorithm));
  }
  {
    Key& k = b.add("/optimization/max_evaluations", K::kInteger, 60,
                   "simulations the search may spend (replicas count once each)");
    k.range = closed(1, kIntMax);
    bind_integer(k, FRACOPT_ACC(optimization->max_evaluations));
  }
  {
    Key& k = b.add("/optimization/replicas", K::kInteger, 1,
                   "seeds per design point (DEM results are noisy)");
    k.range = closed(1, 1000);
    bind_integer(k, FRACOPT_ACC(optimization->replicas));
  }
  {
    Key& k = b.add("/optimization/ladder", K::kEnumArray, json::array({"screening", "standard"}),
                   "fidelity presets: screen with the first, confirm with the last");
    for (auto n : enum_names<FidelityPreset>()) k.allowed.emplace_back(n);
    k.store = [](Design& d, const json& v) {
      d.optimization->ladder.clear();
      for (const auto& e : v) {
        d.optimization->ladder.push_back(*from_string<FidelityPreset>(e.get<std::string>()));
      }
    };
    k.load = [](const Design& d) {
      json a = json::array();
      for (auto f : d.optimization->ladder) a.push_back(std::string(to_string(f)));
      return a;
    };
  }

  b.section = "/sweep";
  for (const auto& r : variable_rules) {
    const DesignVariable v = r.v;
    Key& k = b.add("/sweep/vary/" + std::string(to_string(v)), K::kNumberArray, nullptr,
                   "values of this variable to run; absent: held fixed");
    k.range = r.range;
    bind_numbers(
        k, [v](auto& d) -> auto& { return d.sweep->vary[v]; }, kNone);
    k.unit = r.unit;
  }
  {
    Key& k = b.add("/sweep/seeds", K::kIntegerArray, json::array({1, 2}),
                   "seeds (replicas) run at every point");
    k.range = closed(0, 9007199254740991.0);
    k.store = [](Design& d, const json& v) {
      d.sweep->seeds.clear();
      for (const auto& e : v) d.sweep->seeds.push_back(static_cast<std::uint64_t>(e.get<double>()));
    };
    k.load = [](const Design& d) { return json(d.sweep->seeds); };
  }

  // The field stage. What describes the well has no default: a default would silently put
  // every stage into well X.
  b.section = "/stage";
  bind_plain(b.required("/stage/well", K::kString, "well name"), FRACOPT_ACC(stage->well));
  {
    Key& k = b.add("/stage/stage_number", K::kInteger, 1, "stage number along the lateral");
    k.range = closed(1, 10000);
    bind_integer(k, FRACOPT_ACC(stage->stage_number));
  }
  bind_plain(b.add("/stage/formation", K::kString, "", "formation name"),
             FRACOPT_ACC(stage->formation));
  {
    Key& k = b.required("/stage/measured_depth_m", K::kNumber,
                        "measured depth of the stage (wellbore transit of the coating)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->measured_depth_m), kM);
  }
  {
    Key& k = b.required("/stage/horizontal_length_m", K::kNumber,
                        "length of the horizontal section; at most the measured depth");
    k.range = ge(0);
    bind_number(k, FRACOPT_ACC(stage->horizontal_length_m), kM);
  }
  {
    Key& k = b.required("/stage/casing_od_mm", K::kNumber, "production casing outer diameter");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->casing_od_m), kMm);
  }
  {
    Key& k = b.required("/stage/clusters", K::kInteger, "perforation clusters in the stage");
    k.range = closed(1, 1000);
    bind_integer(k, FRACOPT_ACC(stage->clusters));
  }
  {
    Key& k = b.add("/stage/wings", K::kInteger, 2, "fracture wings per cluster (1 or 2)");
    k.range = closed(1, 2);
    bind_integer(k, FRACOPT_ACC(stage->wings));
  }
  {
    Key& k = b.required("/stage/fracture_height_m", K::kNumber, "field fracture height h_f");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->fracture_height_m), kM);
  }
  {
    Key& k = b.required("/stage/fracture_half_length_m", K::kNumber,
                        "field fracture half-length (one wing)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->fracture_half_length_m), kM);
  }
  {
    Key& k = b.required("/stage/fracture_width_mm", K::kNumber,
                        "field fracture width w_f; equal to the slot width (similarity)");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->fracture_width_m), kMm);
  }
  bind_enum<TimeScaling>(b.add("/stage/time_scaling", K::kEnum, "length",
                               "model-to-field time ratio from the length or the height ratio"),
                         FRACOPT_ACC(stage->time_scaling));
  {
    Key& k = b.add("/stage/pump_rate_limits_m3_min", K::kNumberArray, json::array({3, 14}),
                   "[lo, hi] pump rates the surface equipment can hold");
    k.array_size = 2;
    k.range = gt(0);
    bind_numbers(k, FRACOPT_ACC(stage->pump_rate_limits_m3_s), kM3PerMin);
  }
  {
    Key& k = b.add("/stage/proppant_bulk_density_kg_m3", K::kNumber, 1650,
                   "bulk (loose-packed) proppant density, for the sand ratio");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->proppant_bulk_density_kg_m3), kKgM3);
  }
  {
    Key& k = b.required("/stage/stage_fluid_m3", K::kNumber, "clean fluid planned for the stage");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->stage_fluid_m3), kM3);
  }
  {
    Key& k = b.required("/stage/stage_proppant_t", K::kNumber,
                        "proppant mass of continuous injection, the reference for savings");
    k.range = gt(0);
    bind_number(k, FRACOPT_ACC(stage->stage_proppant_kg), kTonne);
  }
  return t;
}

#undef FRACOPT_ACC

}  // namespace

const std::vector<Key>& keys() {
  static const std::vector<Key> table = build_table();
  return table;
}

const Key* find_key(std::string_view pointer) {
  for (const auto& k : keys()) {
    if (k.pointer == pointer) return &k;
  }
  return nullptr;
}

std::string_view variable_pointer(DesignVariable v) {
  switch (v) {
    case DesignVariable::kVelocity:
      return "/injection/velocity_m_s";
    case DesignVariable::kViscosity:
      return "/fluid/viscosity_mPa_s";
    case DesignVariable::kConcentration:
      return "/injection/concentration";
    case DesignVariable::kGap:
      return "/injection/schedule/gap_s";
  }
  return "";
}

}  // namespace fracopt::design::detail
