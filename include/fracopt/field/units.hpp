#pragma once
/// @file
/// @brief Oilfield units and proppant-concentration measures (DESIGN.md §5). Pure functions.
///
/// Definitions used throughout (docs/field-mapping.md):
/// - c: volume fraction, particle volume / slurry volume (the model's `concentration`);
/// - kg/m³ of slurry: c ρ_p; kg/m³ of clean fluid: c ρ_p / (1 − c);
/// - ppa ("pounds of proppant added"): lbm of proppant per US gallon of clean fluid;
/// - sand ratio: bulk proppant volume / clean fluid volume = (kg/m³ clean) / ρ_bulk.
/// Exact unit definitions: 1 lbm = 0.45359237 kg, 1 US gal = 3.785411784 L, 1 bbl = 42 gal.

namespace fracopt::field {

inline constexpr double kPound_kg = 0.45359237;
inline constexpr double kGallon_m3 = 3.785411784e-3;
inline constexpr double kBarrel_m3 = 42.0 * kGallon_m3;  // 0.158987294928
/// 1 ppa (lbm/gal) in kg/m³: 0.45359237 / 3.785411784e-3 = 119.826427...
inline constexpr double kPpa_kg_m3 = kPound_kg / kGallon_m3;

/// @brief m³/min -> bbl/min.
constexpr double bbl_per_min(double m3_per_min) {
  return m3_per_min / kBarrel_m3;
}
/// @brief bbl/min -> m³/min.
constexpr double m3_per_min(double bbl_per_min) {
  return bbl_per_min * kBarrel_m3;
}
/// @brief m³/s -> m³/min.
constexpr double m3_s_to_m3_min(double m3_s) {
  return m3_s * 60.0;
}
/// @brief m³/min -> m³/s.
constexpr double m3_min_to_m3_s(double m3_min) {
  return m3_min / 60.0;
}
/// @brief Tonnes (1000 kg) -> lbm.
constexpr double tonnes_to_lbm(double t) {
  return t * 1000.0 / kPound_kg;
}
/// @brief lbm -> tonnes.
constexpr double lbm_to_tonnes(double lbm) {
  return lbm * kPound_kg / 1000.0;
}

/// @brief Proppant mass per slurry volume, kg/m³, from the volume fraction c and grain density.
constexpr double kg_per_m3_slurry(double c, double grain_density_kg_m3) {
  return c * grain_density_kg_m3;
}
/// @brief Volume fraction from kg of proppant per m³ of slurry.
constexpr double fraction_from_kg_per_m3_slurry(double kg_m3, double grain_density_kg_m3) {
  return kg_m3 / grain_density_kg_m3;
}
/// @brief Proppant mass per clean-fluid volume, kg/m³: c ρ_p / (1 − c).
constexpr double kg_per_m3_clean(double c, double grain_density_kg_m3) {
  return c * grain_density_kg_m3 / (1.0 - c);
}
/// @brief Volume fraction from kg per m³ of clean fluid: m / (ρ_p + m).
constexpr double fraction_from_kg_per_m3_clean(double kg_m3, double grain_density_kg_m3) {
  return kg_m3 / (grain_density_kg_m3 + kg_m3);
}
/// @brief kg/m³ of clean fluid -> ppa (lbm/gal of clean fluid).
constexpr double ppa_from_kg_per_m3_clean(double kg_m3) {
  return kg_m3 / kPpa_kg_m3;
}
/// @brief ppa -> kg/m³ of clean fluid.
constexpr double kg_per_m3_clean_from_ppa(double ppa) {
  return ppa * kPpa_kg_m3;
}
/// @brief ppa from the volume fraction.
constexpr double ppa(double c, double grain_density_kg_m3) {
  return ppa_from_kg_per_m3_clean(kg_per_m3_clean(c, grain_density_kg_m3));
}
/// @brief Sand ratio (bulk proppant volume / clean fluid volume, a fraction; ×100 for %).
constexpr double sand_ratio(double c, double grain_density_kg_m3, double bulk_density_kg_m3) {
  return kg_per_m3_clean(c, grain_density_kg_m3) / bulk_density_kg_m3;
}
/// @brief Volume fraction from the sand ratio.
constexpr double fraction_from_sand_ratio(double ratio, double grain_density_kg_m3,
                                          double bulk_density_kg_m3) {
  return fraction_from_kg_per_m3_clean(ratio * bulk_density_kg_m3, grain_density_kg_m3);
}

}  // namespace fracopt::field
