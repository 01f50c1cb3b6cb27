#pragma once
/// @file
/// @brief Model ↔ field similarity (DESIGN.md §5) and the wellbore transit of the coating.
///
/// The model keeps the field fracture's width and fluid, so the slot velocity is matched (same
/// Reynolds number): Q = v · n_clusters · n_wings · h_f · w_f. Time scales with length at matched
/// velocity, t_field = t_model · L_field / L_model, where L is the fracture half-length against
/// the slot length (or, when the stage says so, the fracture height against the slot height).

#include <optional>

#include "fracopt/design/design.hpp"

namespace fracopt::field {

/// @brief Field pump rate Q (m³/s) that gives slot velocity v (m/s) in every wing.
constexpr double pump_rate_m3_s(double velocity_m_s, int clusters, int wings,
                                double fracture_height_m, double fracture_width_m) {
  return velocity_m_s * clusters * wings * fracture_height_m * fracture_width_m;
}
/// @brief Slot velocity (m/s) of a field pump rate Q (m³/s); inverse of pump_rate_m3_s.
constexpr double slot_velocity_m_s(double pump_rate_m3_s, int clusters, int wings,
                                   double fracture_height_m, double fracture_width_m) {
  return pump_rate_m3_s / (clusters * wings * fracture_height_m * fracture_width_m);
}

/// @brief Inner diameter (m) assumed for a production casing of outer diameter `od_m`: the
/// common weight of each API size (139.7 mm: 12.7 mm wall, the heavy 5½" casing of deep Sichuan
/// shale-gas wells); std::nullopt for a size not in the table. See docs/field-mapping.md.
std::optional<double> standard_casing_id_m(double od_m);

/// @brief Volume (m³) of a casing of inner diameter `id_m` over measured depth `md_m`.
double wellbore_volume_m3(double measured_depth_m, double id_m);

/// @brief Time (s) slurry takes from surface to the stage: wellbore volume / pump rate
/// (plug flow in the casing, surface lines ignored).
double wellbore_transit_s(double measured_depth_m, double id_m, double pump_rate_m3_s);

/// @brief The model ↔ field mapping of one stage.
class Similarity {
 public:
  Similarity(int clusters, int wings, double fracture_height_m, double fracture_width_m,
             double time_scale_factor, design::TimeScaling scaling);

  /// @brief From the design's slot and stage block. @throws fracopt::InputError without a stage.
  static Similarity from_design(const design::Design& design);

  /// @brief Field pump rate (m³/s) of a model inlet velocity (m/s).
  double pump_rate_m3_s(double model_velocity_m_s) const;
  /// @brief Model inlet velocity (m/s) of a field pump rate (m³/s).
  double model_velocity_m_s(double pump_rate_m3_s) const;
  /// @brief Field time (s) of a model time (s).
  double field_time_s(double model_time_s) const { return model_time_s * time_scale_factor_; }
  /// @brief Model time (s) of a field time (s).
  double model_time_s(double field_time_s) const { return field_time_s / time_scale_factor_; }

  /// t_field / t_model: L_field / L_model or h_f / h_model.
  double time_scale_factor() const { return time_scale_factor_; }
  design::TimeScaling time_scaling() const { return scaling_; }
  /// n_clusters · n_wings · h_f · w_f (m²): the total flow area the pump rate divides into.
  double flow_area_m2() const;

 private:
  int clusters_;
  int wings_;
  double fracture_height_m_;
  double fracture_width_m_;
  double time_scale_factor_;
  design::TimeScaling scaling_;
};

}  // namespace fracopt::field
