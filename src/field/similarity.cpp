#include "fracopt/field/similarity.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "fracopt/design/errors.hpp"

namespace fracopt::field {

std::optional<double> standard_casing_id_m(double od_m) {
  // API 5CT outer diameters with one common wall each (mm). 139.7 mm: 12.7 mm wall (ID 114.3 mm),
  // the heavy-wall 5½" string used in deep, high-pressure Sichuan shale-gas wells such as well X.
  struct Size {
    double od_mm, wall_mm;
  };
  constexpr std::array<Size, 5> kSizes{{{114.3, 7.37},     // 4½" 13.5 lb/ft
                                        {127.0, 9.19},     // 5" 18 lb/ft
                                        {139.7, 12.70},    // 5½" heavy wall
                                        {168.3, 8.94},     // 6⅝" 24 lb/ft
                                        {177.8, 10.36}}};  // 7" 29 lb/ft
  for (const auto& s : kSizes) {
    if (std::abs(od_m * 1e3 - s.od_mm) < 0.05) return (s.od_mm - 2.0 * s.wall_mm) * 1e-3;
  }
  return std::nullopt;
}

double wellbore_volume_m3(double measured_depth_m, double id_m) {
  return std::numbers::pi / 4.0 * id_m * id_m * measured_depth_m;
}

double wellbore_transit_s(double measured_depth_m, double id_m, double pump_rate_m3_s) {
  return wellbore_volume_m3(measured_depth_m, id_m) / pump_rate_m3_s;
}

Similarity::Similarity(int clusters, int wings, double fracture_height_m, double fracture_width_m,
                       double time_scale_factor, design::TimeScaling scaling)
    : clusters_(clusters),
      wings_(wings),
      fracture_height_m_(fracture_height_m),
      fracture_width_m_(fracture_width_m),
      time_scale_factor_(time_scale_factor),
      scaling_(scaling) {}

Similarity Similarity::from_design(const design::Design& d) {
  if (!d.stage) {
    throw InputError(d.source_name +
                     ": /stage: no stage block, so the design cannot be mapped "
                     "to the field");
  }
  const auto& s = *d.stage;
  const double factor = s.time_scaling == design::TimeScaling::kLength
                            ? s.fracture_half_length_m / d.slot.length_m
                            : s.fracture_height_m / d.slot.height_m;
  return Similarity(s.clusters, s.wings, s.fracture_height_m, s.fracture_width_m, factor,
                    s.time_scaling);
}

double Similarity::flow_area_m2() const {
  return clusters_ * wings_ * fracture_height_m_ * fracture_width_m_;
}

double Similarity::pump_rate_m3_s(double v) const {
  return field::pump_rate_m3_s(v, clusters_, wings_, fracture_height_m_, fracture_width_m_);
}

double Similarity::model_velocity_m_s(double q) const {
  return field::slot_velocity_m_s(q, clusters_, wings_, fracture_height_m_, fracture_width_m_);
}

}  // namespace fracopt::field
