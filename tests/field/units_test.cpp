// Oilfield units and concentration measures against hand computations.
#include "fracopt/field/units.hpp"

#include <gtest/gtest.h>

namespace {

using namespace fracopt::field;

TEST(FieldUnits, BarrelsPerMinute) {
  // 1 bbl = 42 gal x 3.785411784 L = 158.987294928 L; 12 / 0.158987294928 = 75.4777 bbl/min.
  EXPECT_NEAR(kBarrel_m3, 0.158987294928, 1e-15);
  EXPECT_NEAR(bbl_per_min(12.0), 75.4777, 1e-4);
  EXPECT_NEAR(m3_per_min(bbl_per_min(5.0)), 5.0, 1e-12);
  EXPECT_NEAR(m3_s_to_m3_min(m3_min_to_m3_s(12.0)), 12.0, 1e-12);
}

TEST(FieldUnits, TonnesAndPounds) {
  // 90 t = 90000 kg / 0.45359237 kg/lbm = 198416.04 lbm.
  EXPECT_NEAR(tonnes_to_lbm(90.0), 198416.04, 0.01);
  EXPECT_NEAR(lbm_to_tonnes(tonnes_to_lbm(3.7)), 3.7, 1e-12);
}

TEST(FieldUnits, ConcentrationOfTheBaseCase) {
  // c = 0.08, rho_p = 2200 kg/m3 (paper section 3.2):
  //   slurry: 0.08 x 2200 = 176 kg/m3
  //   clean fluid: 176 / 0.92 = 191.3043 kg/m3
  //   ppa: 191.3043 / 119.8264 (kg/m3 per lbm/gal) = 1.59651 lbm/gal
  //   sand ratio with bulk 1650 kg/m3: 191.3043 / 1650 = 0.115942 (11.6 %)
  EXPECT_DOUBLE_EQ(kg_per_m3_slurry(0.08, 2200), 176.0);
  EXPECT_NEAR(kg_per_m3_clean(0.08, 2200), 191.3043, 1e-4);
  EXPECT_NEAR(kPpa_kg_m3, 119.8264, 1e-4);
  EXPECT_NEAR(ppa(0.08, 2200), 1.59651, 1e-5);
  EXPECT_NEAR(sand_ratio(0.08, 2200, 1650), 0.115942, 1e-6);
}

TEST(FieldUnits, ConcentrationRoundTrips) {
  for (double c : {0.0, 0.02, 0.04, 0.08, 0.3}) {
    EXPECT_NEAR(fraction_from_kg_per_m3_slurry(kg_per_m3_slurry(c, 2100), 2100), c, 1e-15);
    EXPECT_NEAR(fraction_from_kg_per_m3_clean(kg_per_m3_clean(c, 2100), 2100), c, 1e-15);
    EXPECT_NEAR(fraction_from_kg_per_m3_clean(kg_per_m3_clean_from_ppa(ppa(c, 2100)), 2100), c,
                1e-15);
    EXPECT_NEAR(fraction_from_sand_ratio(sand_ratio(c, 2100, 1650), 2100, 1650), c, 1e-15);
  }
  // 1 ppa is 119.83 kg per m3 of clean fluid, whatever the grain density.
  EXPECT_NEAR(kg_per_m3_clean_from_ppa(1.0), 119.8264, 1e-4);
}

}  // namespace
