// File names of the design's enums. The first name of each table is also the order of
// enum_names(), which the key table uses for "must be one of ...".
#include <array>
#include <utility>

#include "fracopt/design/design.hpp"

namespace fracopt::design {
namespace {

template <class E, std::size_t N>
using Names = std::array<std::pair<E, std::string_view>, N>;

constexpr Names<RollingModel, 3> kRolling{
    {{RollingModel::kCdt, "cdt"}, {RollingModel::kEpsd2, "epsd2"}, {RollingModel::kNone, "none"}}};
constexpr Names<ScheduleMode, 2> kSchedule{
    {{ScheduleMode::kContinuous, "continuous"}, {ScheduleMode::kPulsed, "pulsed"}}};
constexpr Names<FidelityPreset, 3> kFidelity{{{FidelityPreset::kScreening, "screening"},
                                              {FidelityPreset::kStandard, "standard"},
                                              {FidelityPreset::kReference, "reference"}}};
constexpr Names<FluidModel, 3> kFluid{{{FluidModel::kDepthAveraged, "depth_averaged"},
                                       {FluidModel::k3d, "3d"},
                                       {FluidModel::kNone, "none"}}};
constexpr Names<DragLaw, 3> kDrag{{{DragLaw::kGidaspow, "gidaspow"},
                                   {DragLaw::kGidaspowBlend, "gidaspow_blend"},
                                   {DragLaw::kDiFelice, "di_felice"}}};
constexpr Names<FluidForce, 3> kFluidForce{{{FluidForce::kConsistent, "consistent"},
                                            {FluidForce::kPressureGradient, "pressure_gradient"},
                                            {FluidForce::kPaperEq5, "paper_eq5"}}};
constexpr Names<ContactDamping, 2> kContactDamping{
    {{ContactDamping::kExplicit, "explicit"}, {ContactDamping::kImplicit, "implicit"}}};
constexpr Names<Objective, 2> kObjective{{{Objective::kMaxPoreVolumeRatio, "max_pore_volume_ratio"},
                                          {Objective::kMaxPoreScore, "max_pore_score"}}};
constexpr Names<BankOutline, 2> kOutline{
    {{BankOutline::kEnvelope, "envelope"}, {BankOutline::kColumns, "columns"}}};
constexpr Names<SettleRule, 2> kSettleRule{
    {{SettleRule::kDisplacement, "displacement"}, {SettleRule::kSpeed, "speed"}}};
constexpr Names<StopRule, 2> kStopRule{
    {{StopRule::kSettleAfter, "settle_after"}, {StopRule::kDuration, "duration"}}};
constexpr Names<TimeScaling, 2> kTimeScaling{
    {{TimeScaling::kLength, "length"}, {TimeScaling::kHeight, "height"}}};
constexpr Names<ReferenceOverlapRule, 1> kOverlapRule{
    {{ReferenceOverlapRule::kResting, "resting"}}};
constexpr Names<TimeScaleRule, 2> kTimeScaleRule{
    {{TimeScaleRule::kAuto, "auto"}, {TimeScaleRule::kSimilarity, "similarity"}}};
constexpr Names<InletAgeRule, 1> kInletAgeRule{
    {{InletAgeRule::kWellboreTransit, "wellbore_transit"}}};
constexpr Names<DesignVariable, 4> kVariable{{{DesignVariable::kVelocity, "velocity_m_s"},
                                              {DesignVariable::kViscosity, "viscosity_mPa_s"},
                                              {DesignVariable::kConcentration, "concentration"},
                                              {DesignVariable::kGap, "gap_s"}}};

template <class E, std::size_t N>
std::string_view name_of(const Names<E, N>& names, E v) {
  for (const auto& [e, n] : names) {
    if (e == v) return n;
  }
  return "?";
}
template <class E, std::size_t N>
std::optional<E> value_of(const Names<E, N>& names, std::string_view s) {
  for (const auto& [e, n] : names) {
    if (n == s) return e;
  }
  return std::nullopt;
}
template <class E, std::size_t N>
std::vector<std::string_view> all_names(const Names<E, N>& names) {
  std::vector<std::string_view> out;
  for (const auto& [e, n] : names) out.push_back(n);
  return out;
}

}  // namespace

#define FRACOPT_ENUM_NAMES(E, table)                    \
  std::string_view to_string(E v) {                     \
    return name_of(table, v);                           \
  }                                                     \
  template <>                                           \
  std::optional<E> from_string<E>(std::string_view s) { \
    return value_of(table, s);                          \
  }                                                     \
  template <>                                           \
  std::vector<std::string_view> enum_names<E>() {       \
    return all_names(table);                            \
  }

FRACOPT_ENUM_NAMES(RollingModel, kRolling)
FRACOPT_ENUM_NAMES(ScheduleMode, kSchedule)
FRACOPT_ENUM_NAMES(FidelityPreset, kFidelity)
FRACOPT_ENUM_NAMES(FluidModel, kFluid)
FRACOPT_ENUM_NAMES(DragLaw, kDrag)
FRACOPT_ENUM_NAMES(FluidForce, kFluidForce)
FRACOPT_ENUM_NAMES(ContactDamping, kContactDamping)
FRACOPT_ENUM_NAMES(Objective, kObjective)
FRACOPT_ENUM_NAMES(TimeScaling, kTimeScaling)
FRACOPT_ENUM_NAMES(DesignVariable, kVariable)
FRACOPT_ENUM_NAMES(ReferenceOverlapRule, kOverlapRule)
FRACOPT_ENUM_NAMES(TimeScaleRule, kTimeScaleRule)
FRACOPT_ENUM_NAMES(InletAgeRule, kInletAgeRule)
FRACOPT_ENUM_NAMES(BankOutline, kOutline)
FRACOPT_ENUM_NAMES(SettleRule, kSettleRule)
FRACOPT_ENUM_NAMES(StopRule, kStopRule)

#undef FRACOPT_ENUM_NAMES

}  // namespace fracopt::design
