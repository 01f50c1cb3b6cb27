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
enum class Objective { kMaxPoreVolumeRatio };
enum class TimeScaling { kLength, kHeight };
/// The four quantities an optimisation or a sweep may vary (DESIGN.md §4).
enum class DesignVariable { kVelocity, kViscosity, kConcentration, kGap };

/// @brief The name used in design files ("cdt", "pulsed", "velocity_m_s", ...).
std::string_view to_string(RollingModel v);
std::string_view to_string(ScheduleMode v);
std::string_view to_string(FidelityPreset v);
std::string_view to_string(FluidModel v);
std::string_view to_string(DragLaw v);
std::string_view to_string(FluidForce v);
std::string_view to_string(Objective v);
std::string_view to_string(TimeScaling v);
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
std::optional<Objective> from_string<Objective>(std::string_view name);
template <>
std::optional<TimeScaling> from_string<TimeScaling>(std::string_view name);
template <>
std::optional<DesignVariable> from_string<DesignVariable>(std::string_view name);

/// @brief Every value of an enum in declaration order, as file names.
template <class E>
std::vector<std::string_view> enum_names();

}  // namespace fracopt::design
