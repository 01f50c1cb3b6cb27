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
/// The four quantities an optimisation or a sweep may vary (DESIGN.md §4).
enum class DesignVariable { kVelocity, kViscosity, kConcentration, kGap };

/// @brief The name used in design files ("cdt", "pulsed", "velocity_m_s", ...).
std::string_view to_string(RollingModel v);
std::string_view to_string(ScheduleMode v);
std::string_view to_string(FidelityPreset v);
std::string_view to_string(FluidModel v);
std::string_view to_string(DragLaw v);
std::string_view to_string(Objective v);
std::string_view to_string(TimeScaling v);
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
std::optional<Objective> from_string<Objective>(std::string_view name);
template <>
std::optional<TimeScaling> from_string<TimeScaling>(std::string_view name);
template <>
std::optional<DesignVariable> from_string<DesignVariable>(std::string_view name);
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
