#include "fracopt/field/softening_clock.hpp"

#include <sstream>

#include "fracopt/design/errors.hpp"
#include "fracopt/field/similarity.hpp"

namespace fracopt::field {
namespace {

std::string sig(double v, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

constexpr const char* kTimeScaleKey = "/proppant/coating/softening/time_scale";
constexpr const char* kAgeKey = "/proppant/coating/softening/age_at_inlet_min";

}  // namespace

std::string SofteningClock::describe() const {
  return "softening clock " + sig(time_scale_min_per_s, 4) + " min per model s (" +
         time_scale_source + "); age at the slot inlet " + sig(age_at_inlet_min, 4) + " min (" +
         age_source + ")";
}

SofteningClock softening_clock(const design::Design& d) {
  const auto& law = d.proppant.coating.softening;
  SofteningClock c;
  if (!law.time_scale.rule) {
    c.time_scale_min_per_s = law.time_scale.value;
    c.time_scale_source = "given";
  } else if (*law.time_scale.rule == design::TimeScaleRule::kAuto && !d.stage) {
    c.time_scale_min_per_s = kPaperCalibrationMinPerS;
    c.time_scale_source = "auto: no /stage, the paper's calibration";
  } else {
    if (!d.stage) {
      throw InputError(d.source_name + ": " + kTimeScaleKey +
                       ": \"similarity\" needs a /stage (the field half-length)");
    }
    const Similarity sim = Similarity::from_design(d);
    c.time_scale_min_per_s = sim.time_scale_factor() / 60.0;
    c.time_scale_source =
        std::string(*law.time_scale.rule == design::TimeScaleRule::kAuto ? "auto: " : "") +
        "similarity, field/model time " + sig(sim.time_scale_factor(), 4) + " by " +
        std::string(design::to_string(sim.time_scaling()));
  }

  if (!law.age_at_inlet_min.rule) {
    c.age_at_inlet_min = law.age_at_inlet_min.value;
    c.age_source = "given";
    return c;
  }
  if (!d.stage) {
    throw InputError(d.source_name + ": " + kAgeKey +
                     ": \"wellbore_transit\" needs a /stage (depth, casing, clusters)");
  }
  const auto& st = *d.stage;
  const auto id = standard_casing_id_m(st.casing_od_m);
  if (!id) {
    throw InputError(d.source_name + ": " + kAgeKey + ": \"wellbore_transit\" needs the casing's " +
                     "inner diameter, but /stage/casing_od_mm " + sig(st.casing_od_m * 1e3, 5) +
                     " is not in the casing table (docs/field-mapping.md); give the age in "
                     "minutes");
  }
  const double q = Similarity::from_design(d).pump_rate_m3_s(d.injection.velocity_m_s);
  if (!(q > 0.0)) {
    throw InputError(d.source_name + ": " + kAgeKey +
                     ": \"wellbore_transit\" needs a pump rate, but /injection/velocity_m_s is 0");
  }
  c.age_at_inlet_min = wellbore_transit_s(st.measured_depth_m, *id, q) / 60.0;
  c.age_source = "wellbore_transit: " + sig(wellbore_volume_m3(st.measured_depth_m, *id), 4) +
                 " m3 of casing at " + sig(q * 60.0, 4) + " m3/min";
  return c;
}

}  // namespace fracopt::field
