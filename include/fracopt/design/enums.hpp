#pragma once
/// @file
/// @brief The named choices of a design (rolling model, drag law, fluid model, ...), one enum per
/// idea: the physics and the solvers take these same types, so a choice never has to be mapped
/// from one spelling to another on its way down. Their file names are in enums.cpp.

#include <optional>
#include <string_view>
#include <vector>

namespace fracopt::design {

enum class RollingModel { kCdt, kEpsd2, kNone };
enum class ScheduleMode { kContinuous, kPulsed };
enum class FidelityPreset { kScreening, kStandard, kReference };
enum class FluidModel { kDepthAveraged, k3d, kNone };
enum class DragLaw { kGidaspow, kGidaspowBlend, kDiFelice };
/// The fluid force on a particle besides drag (physics/fluid_force.hpp, docs/cfd.md).
enum class FluidForce { kConsistent, kPressureGradient, kPaperEq5 };
/// How the contact dashpots enter the DEM step (dem::Params::implicit_damping, docs/dem.md
/// "Implicit contact damping").
enum class ContactDamping {
  kExplicit,  ///< at the step's start velocities (symplectic Euler as is)
  kImplicit,  ///< each grain's own velocity taken at the step's end (linearly implicit, Jacobi)
};
enum class Objective { kMaxPoreVolumeRatio, kMaxPoreScore };
/// The bank's top outline over the columns g_L..g_R (docs/metrics.md, "Bank outline").
enum class BankOutline {
  kEnvelope,  ///< "trapped water": min(max_{k<=j} H_k, max_{k>=j} H_k); channels count as pore
  kColumns,   ///< each column's own H_j (eq (15) read literally; an empty channel adds nothing)
};
/// When a grain counts as settled (docs/metrics.md, "Settled particles").
enum class SettleRule {
  kDisplacement,  ///< moved less than a distance over a window
  kSpeed,         ///< instantaneous speed below a threshold for a dwell time
};
/// When a run ends (docs/simulation.md, "When a run stops").
enum class StopRule {
  kSettleAfter,  ///< a fixed time after the end of the last sand-laden pulse
  kDuration,     ///< at the schedule's duration_s
};
enum class TimeScaling { kLength, kHeight };
/// How δ_n,max of eq (9) is found when the file names a rule instead of a number (docs/dem.md).
enum class ReferenceOverlapRule {
  kResting,  ///< the adhesive equilibrium overlap: F_vis,max is the adhesion at the resting contact
};
/// How the softening clock (softening minutes per model second) is found (docs/field-mapping.md).
enum class TimeScaleRule {
  kAuto,        ///< similarity when the design has a /stage, else the paper's calibration 2 min/s
  kSimilarity,  ///< the stage's model-to-field time ratio / 60; needs a /stage
};
/// How the softening age at the slot inlet is found.
enum class InletAgeRule {
  kWellboreTransit,  ///< the slurry's transit down the stage's casing at the pump rate
};
/// The four quantities an optimisation or a sweep may vary (DESIGN.md §4).
enum class DesignVariable { kVelocity, kViscosity, kConcentration, kGap };

/// @brief The name used in design files ("cdt", "pulsed", "velocity_m_s", ...).
std::string_view to_string(RollingModel v);
std::string_view to_string(ScheduleMode v);
std::string_view to_string(FidelityPreset v);
std::string_view to_string(FluidModel v);
std::string_view to_string(DragLaw v);
std::string_view to_string(FluidForce v);
std::string_view to_string(ContactDamping v);
std::string_view to_string(Objective v);
std::string_view to_string(TimeScaling v);
std::string_view to_string(ReferenceOverlapRule v);
std::string_view to_string(TimeScaleRule v);
std::string_view to_string(InletAgeRule v);
std::string_view to_string(BankOutline v);
std::string_view to_string(SettleRule v);
std::string_view to_string(StopRule v);
std::string_view to_string(DesignVariable v);

/// @brief Parse a file name of an enum; std::nullopt when the name is not one of its values.
template <class E>
std::optional<E> from_string(std::string_view name);
template <>
std::optional<RollingModel> from_string<RollingModel>(std::string_view name);
template <>
std::optional<ScheduleMode> from_string<ScheduleMode>(std::string_view name);
template <>
std::optional<FidelityPreset> from_string<FidelityPreset>(std::string_view name);
template <>
std::optional<FluidModel> from_string<FluidModel>(std::string_view name);
template <>
std::optional<DragLaw> from_string<DragLaw>(std::string_view name);
template <>
std::optional<FluidForce> from_string<FluidForce>(std::string_view name);
template <>
std::optional<ContactDamping> from_string<ContactDamping>(std::string_view name);
template <>
std::optional<Objective> from_string<Objective>(std::string_view name);
template <>
std::optional<TimeScaling> from_string<TimeScaling>(std::string_view name);
template <>
std::optional<DesignVariable> from_string<DesignVariable>(std::string_view name);
template <>
std::optional<ReferenceOverlapRule> from_string<ReferenceOverlapRule>(std::string_view name);
template <>
std::optional<TimeScaleRule> from_string<TimeScaleRule>(std::string_view name);
template <>
std::optional<InletAgeRule> from_string<InletAgeRule>(std::string_view name);
template <>
std::optional<BankOutline> from_string<BankOutline>(std::string_view name);
template <>
std::optional<SettleRule> from_string<SettleRule>(std::string_view name);
template <>
std::optional<StopRule> from_string<StopRule>(std::string_view name);

/// @brief Every value of an enum in declaration order, as file names.
template <class E>
std::vector<std::string_view> enum_names();

}  // namespace fracopt::design
