#pragma once
/// @file
/// @brief The typed design of one study, `fracopt.design/1`, in SI units.
///
/// Every value here has been validated (see load.hpp). Units: lengths m, viscosity Pa·s, moduli Pa,
/// densities kg/m³, times s, forces N. Two documented exceptions: the softening clock stays in
/// minutes (the laboratory fit P(t) = a ln t + b is in minutes), and the optimisation and sweep
/// variables keep the file's units (mPa·s for viscosity) because they are what the user reads.
/// Defaults are those of design-schema.md; the one table in src/design/key_table.cpp applies them.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fracopt/design/enums.hpp"

namespace fracopt::design {

/// The schema this build reads.
inline constexpr std::string_view kSchema = "fracopt.design/1";

/// The model-scale fracture slot: x along the length (flow), y up, z across the width.
struct Slot {
  double length_m = 0.300;
  double height_m = 0.060;
  double width_m = 0.002;
};

struct Fluid {
  double viscosity_Pa_s = 0.0;  ///< required in the file
  double density_kg_m3 = 1000.0;
};

/// @brief A value the file gives as a number, or names the rule that derives it
/// (`"reference_overlap_um": "resting"`, `"time_scale": "similarity"`).
template <class Rule>
struct NumberOrRule {
  std::optional<Rule> rule;  ///< set: derived by this rule; nullopt: `value` as the file gives it
  double value = 0.0;        ///< the file's number (in SI, or the key's unit where it stays)
  bool operator==(const NumberOrRule&) const = default;
};

/// Softening of the coating: P(t) = a ln(t) + b, t in softening minutes, clamped to [0, P_max].
struct Softening {
  double a = 7.6118;
  double b = 22.435;
  double saturation_min = 10.0;  ///< P_max = P(saturation_min)
  /// Softening minutes per model second, or the rule deriving it (field::softening_clock).
  NumberOrRule<TimeScaleRule> time_scale{TimeScaleRule::kAuto, 0.0};
  /// Softening minutes done before a particle enters the slot, or the rule deriving it.
  NumberOrRule<InletAgeRule> age_at_inlet_min{std::nullopt, 0.0};
};

struct Coating {
  bool enabled = true;
  double max_adhesion_force_N = 1.0e-5;  ///< F_vis,max of eq (9)
  /// δ_n,max of eq (9) [m], or the rule deriving it from the materials (sim::coating_adhesion).
  NumberOrRule<ReferenceOverlapRule> reference_overlap_m{ReferenceOverlapRule::kResting, 0.0};
  bool wall_adhesion = false;
  Softening softening;
};

struct Proppant {
  double diameter_m = 0.4e-3;
  double density_kg_m3 = 2200.0;
  double shear_modulus_Pa = 100e6;
  double poisson_ratio = 0.25;
  double size_spread = 0.0;  ///< relative standard deviation of the diameter
  Coating coating;

  /// @brief Radius of the largest grain the design injects [m]: mean + 3 standard deviations.
  double largest_radius_m() const { return 0.5 * diameter_m * (1.0 + 3.0 * size_spread); }
};

struct Wall {
  double shear_modulus_Pa = 7850e6;
  double poisson_ratio = 0.12;
};

struct ContactPair {
  double restitution = 0.3;
  double static_friction = 0.5;
  double rolling_friction = 0.1;
};

struct Contact {
  ContactPair particle_particle{0.3, 0.5, 0.1};
  ContactPair particle_wall{0.24, 0.194, 0.005};
  RollingModel rolling_model = RollingModel::kCdt;
};

struct Inlet {
  double y_min_m = 0.0;
  double y_max_m = 0.060;
};

struct Schedule {
  ScheduleMode mode = ScheduleMode::kPulsed;
  double pulse_s = 0.5;     ///< sand-laden pulse length (pulsed only)
  double gap_s = 0.5;       ///< clean-fluid gap between pulses (pulsed only)
  double duration_s = 0.0;  ///< required in the file: model time of the injection schedule
  /// When the run ends: settle_after_s after the end of the last sand-laden pulse within
  /// duration_s, or (kDuration, before issue 16) at duration_s (docs/simulation.md).
  StopRule stop = StopRule::kSettleAfter;
  double settle_after_s = 1.0;  ///< clean-fluid time after the last sand-laden pulse
};

struct Injection {
  double velocity_m_s = 0.0;   ///< required: slurry velocity at the inlet
  double concentration = 0.0;  ///< required: particle volume / slurry volume
  Inlet inlet;
  Schedule schedule;
};

struct Fill {
  int count = 0;
  std::array<double, 2> x_m{0.0, 0.300};
  std::array<double, 2> y_m{0.030, 0.060};
};

struct Initial {
  Fill fill;
  double age_s = 0.0;  ///< wetted age of the initial particles
};

struct Output {
  double snapshot_interval_s = 0.5;
  double series_interval_s = 0.05;
  bool fluid_snapshots = true;
};

struct Bank {
  double packed_solid_fraction = 0.6;  ///< phi_pack of eq (15)
  double settle_speed_m_s = 1.0e-3;
  double settle_dwell_s = 0.05;
  SettleRule settle_rule = SettleRule::kDisplacement;
  double settle_displacement_m = 0.2e-3;  ///< displacement rule: distance over the window
  double settle_window_s = 0.2;           ///< displacement rule: the window
  BankOutline outline = BankOutline::kEnvelope;
  /// h_ref of the pore score's V_ref = slot length × width × h_ref
  double score_reference_height_m = 0.5e-3;
  /// Final window the time averages of C and the pore score span; nullopt: one pulse period
  /// (pulse_s + gap_s) when pulsed, settle_after_s when continuous.
  std::optional<double> average_window_s;
};

struct Numerics {
  FidelityPreset fidelity = FidelityPreset::kStandard;
  std::optional<FluidModel> fluid_model;  ///< nullopt: the preset decides
  std::array<double, 3> cell_m{3e-3, 2e-3, 1e-3};
  DragLaw drag = DragLaw::kGidaspow;
  FluidForce fluid_force = FluidForce::kConsistent;  ///< the fluid force besides drag
  std::optional<double> cfd_dt_s;                    ///< nullopt: from stability limits
  std::optional<double> dem_dt_s;                    ///< nullopt: from the Rayleigh and Hertz times
  std::optional<double> coarse_grain;
  std::optional<ContactDamping> contact_damping;     ///< nullopt: the preset decides
  std::optional<double> adhesive_steps_per_contact;  ///< nullopt: the preset decides
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: all cores
};

/// One variable's bounds or values, in the file's units (velocity m/s, viscosity mPa·s,
/// concentration volume fraction, gap s).
template <class T>
struct PerVariable {
  std::optional<T> velocity_m_s;
  std::optional<T> viscosity_mPa_s;
  std::optional<T> concentration;
  std::optional<T> gap_s;

  /// @brief The entry of one variable.
  std::optional<T>& operator[](DesignVariable v) {
    switch (v) {
      case DesignVariable::kVelocity:
        return velocity_m_s;
      case DesignVariable::kViscosity:
        return viscosity_mPa_s;
      case DesignVariable::kConcentration:
        return concentration;
      case DesignVariable::kGap:
        return gap_s;
    }
    return gap_s;
  }
  const std::optional<T>& operator[](DesignVariable v) const {
    return const_cast<PerVariable&>(*this)[v];
  }
};

inline constexpr std::array<DesignVariable, 4> kAllVariables{
    DesignVariable::kVelocity, DesignVariable::kViscosity, DesignVariable::kConcentration,
    DesignVariable::kGap};

struct Optimization {
  Objective objective = Objective::kMaxPoreVolumeRatio;
  PerVariable<std::array<double, 2>> variables;  ///< [lo, hi] in file units; at least one set
  double min_placed_fraction = 0.0;              ///< settled / injected particle volume
  /// "auto", "surrogate", "multi_fidelity" or an NLopt name ("LN_BOBYQA")
  std::string algorithm = "auto";
  int max_evaluations = 60;
  int replicas = 1;
  std::vector<FidelityPreset> ladder{FidelityPreset::kScreening, FidelityPreset::kStandard};
  /// multi_fidelity: relative cost of one evaluation per ladder level; absent: measured
  std::optional<std::vector<double>> fidelity_costs;
  int initial_high_points = 0;  ///< multi_fidelity: high-tier initial points; 0: auto
  std::optional<double>
      stop_ei_noise;   ///< multi_fidelity: stop when EI < this x the high tier's noise
  int batch_size = 1;  ///< surrogate, multi_fidelity: proposals screened together per round
};

struct Sweep {
  PerVariable<std::vector<double>> vary;  ///< values in file units; at least one set
  std::vector<std::uint64_t> seeds{1, 2};
};

/// The field stage the model is mapped to (DESIGN.md §5).
struct Stage {
  std::string well;
  int stage_number = 1;
  std::string formation;
  double measured_depth_m = 0.0;
  double horizontal_length_m = 0.0;
  double casing_od_m = 0.0;
  int clusters = 0;
  int wings = 2;
  double fracture_height_m = 0.0;
  double fracture_half_length_m = 0.0;
  double fracture_width_m = 0.0;
  TimeScaling time_scaling = TimeScaling::kLength;
  std::array<double, 2> pump_rate_limits_m3_s{3.0 / 60.0, 14.0 / 60.0};
  double proppant_bulk_density_kg_m3 = 1650.0;
  double stage_fluid_m3 = 0.0;     ///< clean fluid planned for the stage
  double stage_proppant_kg = 0.0;  ///< continuous-injection reference mass
  /// Pump rate of the stage's own plan (its reference design) [m³/s]; none: not given, so the
  /// report compares no pumping time with it.
  std::optional<double> reference_pump_rate_m3_s;
};

/// @brief A validated design. `source_json` is the file's text as given, for echoing in results.
struct Design {
  std::string schema{kSchema};
  std::string name;
  std::string description;
  Slot slot;
  Fluid fluid;
  Proppant proppant;
  Wall wall;
  Contact contact;
  Injection injection;
  Initial initial;
  Output output;
  Bank bank;
  Numerics numerics;
  std::optional<Optimization> optimization;
  std::optional<Sweep> sweep;
  std::optional<Stage> stage;

  std::string source_name;  ///< the file name (or the name given to parse_design)
  std::string source_json;  ///< the text as read, byte for byte
};

}  // namespace fracopt::design
