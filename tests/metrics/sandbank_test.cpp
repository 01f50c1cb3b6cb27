#include "fracopt/metrics/sandbank.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace fracopt::metrics {
namespace {

struct Particles {
  std::vector<double> x, y, z, r;
  std::vector<std::uint8_t> settled;
  void add(double xi, double yi, double zi, double ri, bool s = true) {
    x.push_back(xi);
    y.push_back(yi);
    z.push_back(zi);
    r.push_back(ri);
    settled.push_back(s ? 1 : 0);
  }
  ParticleView view() const { return {x, y, z, r}; }
};

double sphere(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// A block of spheres on a cubic lattice of spacing a, 8 sites per 3 mm column and 5 across the
// slot (w = 5a), `layers` high, filling columns [c0, c0 + ncol). `hole` removes the sites with
// i in [i0, i1) and k in [k0, k1) through the whole width.
struct Hole {
  int i0 = 0, i1 = 0, k0 = 0, k1 = 0;
};
Particles lattice_block(double a, double r, int c0, int ncol, int layers, Hole hole = {}) {
  Particles p;
  for (int i = 0; i < 8 * ncol; ++i)
    for (int k = 0; k < layers; ++k)
      for (int m = 0; m < 5; ++m) {
        if (i >= hole.i0 && i < hole.i1 && k >= hole.k0 && k < hole.k1) continue;
        p.add((8 * c0 + i + 0.5) * a, (k + 0.5) * a, (m + 0.5) * a, r);
      }
  return p;
}

ColumnGrid grid_for(double a) {
  return {0.0, 8 * a, 20, 0.0, 5 * a};
}

TEST(Sandbank, SimpleCubicBlockAtItsOwnPackingGivesZero) {
  // Touching spheres on a cubic lattice have solid fraction π/6, and the top sphere's crown is
  // exactly the top of the lattice cells: C must vanish to round-off.
  const double a = 0.375e-3, r = a / 2;
  const Particles p = lattice_block(a, r, 2, 4, 16);
  const Sandbank b = compute_sandbank(p.view(), p.settled, grid_for(a), {std::numbers::pi / 6, 0});
  ASSERT_TRUE(b.has_bank);
  EXPECT_EQ(b.left_column, 2);
  EXPECT_EQ(b.right_column, 5);
  EXPECT_NEAR(b.max_height_m, 16 * a, 1e-15);
  EXPECT_NEAR(b.pore_volume_ratio, 0.0, 1e-12);
  EXPECT_EQ(b.bank_particle_count, 8u * 4 * 16 * 5);
}

TEST(Sandbank, BlockWithKnownVoidGivesItsVoidShare) {
  // Remove 8 × 8 × 5 of the 32 × 16 × 5 sites inside the block (top layer intact): C = 1/8.
  const double a = 0.375e-3, r = a / 2;
  const Particles p = lattice_block(a, r, 2, 4, 16, {8, 16, 4, 12});
  const Sandbank b = compute_sandbank(p.view(), p.settled, grid_for(a), {std::numbers::pi / 6, 0});
  EXPECT_NEAR(b.pore_volume_ratio, 0.125, 1e-12);
}

TEST(Sandbank, BlockAtDesignPackingGivesZeroWithinTheTopSurfaceOffset) {
  // Exact-volume construction at φ_pack = 0.6: spheres of radius r on a lattice with
  // (4/3)πr³ = 0.6 a³ (they overlap slightly, r > a/2). V_p / (V_t φ) = N a / H with
  // H = N a + (r − a/2), the crown of the top sphere above its lattice cell, so
  // C = (r − a/2) / H: the discretisation error of measuring H at a particle top, here 1.45e-3.
  const double r = 0.2e-3;
  const double a = r * std::cbrt(4.0 * std::numbers::pi / (3.0 * 0.6));
  const int layers = 16;
  const Particles p = lattice_block(a, r, 3, 5, layers);
  const Sandbank b = compute_sandbank(p.view(), p.settled, grid_for(a));
  const double h = layers * a + (r - a / 2);
  EXPECT_NEAR(b.max_height_m, h, 1e-15);
  const double expected = (r - a / 2) / h;
  EXPECT_NEAR(b.pore_volume_ratio, expected, 1e-12);
  EXPECT_LT(std::abs(b.pore_volume_ratio), 2e-3);
  EXPECT_TRUE(b.diagnostics.empty());
}

TEST(Sandbank, EdgesHeightsAndVolumesOnHandBuiltColumns) {
  const double r = 0.2e-3, d = 0.4e-3, dx = 3e-3, w = 2e-3;
  const ColumnGrid g{0.0, dx, 10, 0.0, w};
  Particles p;
  auto stack = [&](int column, int count, double y0 = 0.0, bool settled = true) {
    for (int k = 0; k < count; ++k) p.add((column + 0.5) * dx, y0 + r + k * d, 1e-3, r, settled);
  };
  stack(1, 1);              // H = d: not above one diameter, left of the bank
  stack(2, 3);              // H = 3d
  stack(4, 2);              // H = 2d; column 3 between them is an empty channel
  stack(6, 5, 0.0, false);  // moving particles do not count
  stack(7, 1, r);           // resting on something unsettled: H = 1.5 d
  stack(9, 1);              // H = d, right of the bank
  // Hand-built stacks of a few grains: the envelope alone, without the minimum bank or the floor
  // link (column 7's grain rests on an unsettled one). Each column's own height as the outline
  // (eq (15) read literally; the envelope is tested below).
  const Sandbank b =
      compute_sandbank(p.view(), p.settled, g, {0.6, d, 0.0, false, BankOutline::kColumns});
  ASSERT_TRUE(b.has_bank);
  const std::vector<double> h = {0, d, 3 * d, 0, 2 * d, 0, 0, 1.5 * d, 0, d};
  for (std::size_t j = 0; j < h.size(); ++j) EXPECT_NEAR(b.height_m[j], h[j], 1e-18) << j;
  EXPECT_NEAR(b.columns_x_m[4], 4.5 * dx, 1e-18);
  EXPECT_EQ(b.left_column, 2);
  EXPECT_EQ(b.right_column, 7);
  EXPECT_NEAR(b.left_m, 2 * dx, 1e-18);
  EXPECT_NEAR(b.right_m, 8 * dx, 1e-18);
  EXPECT_NEAR(b.length_m, 6 * dx, 1e-18);
  EXPECT_NEAR(b.max_height_m, 3 * d, 1e-18);
  EXPECT_NEAR(b.equilibrium_height_m, 2 * d, 1e-18);  // median of 3d, 2d, 1.5d
  const double vt = dx * w * (3 + 2 + 1.5) * d;
  EXPECT_NEAR(b.volume_m3, vt, 1e-20);
  EXPECT_NEAR(b.particle_volume_m3, 6 * sphere(r), 1e-22);
  EXPECT_NEAR(b.settled_volume_m3, 8 * sphere(r), 1e-22);
  EXPECT_EQ(b.settled_count, 8u);
  EXPECT_EQ(b.bank_particle_count, 6u);
  EXPECT_NEAR(b.pore_volume_ratio, 1.0 - 6 * sphere(r) / (vt * 0.6), 1e-12);
  EXPECT_NEAR(b.column_volume_m3, vt, 1e-20);
  EXPECT_NEAR(b.pore_score, b.pore_volume_ratio, 1e-15);  // V_ref = 0

  // The envelope over the same columns: the empty channel 3 fills to the lower pillar (2d),
  // columns 5 and 6 to column 7's 1.5 d; H_j itself is unchanged.
  const Sandbank e = compute_sandbank(p.view(), p.settled, g, {0.6, d, 0.0, false});
  const std::vector<double> env = {0, 0, 3 * d, 2 * d, 2 * d, 1.5 * d, 1.5 * d, 1.5 * d, 0, 0};
  for (std::size_t j = 0; j < env.size(); ++j) {
    EXPECT_NEAR(e.outline_m[j], env[j], 1e-18) << j;
    EXPECT_NEAR(e.height_m[j], h[j], 1e-18) << j;
  }
  const double ve = dx * w * (3 + 2 + 2 + 1.5 + 1.5 + 1.5) * d;
  EXPECT_NEAR(e.volume_m3, ve, 1e-20);
  EXPECT_NEAR(e.column_volume_m3, vt, 1e-20);
  EXPECT_NEAR(e.pore_volume_m3, ve - 6 * sphere(r) / 0.6, 1e-20);
  EXPECT_NEAR(e.pore_volume_ratio, 1.0 - 6 * sphere(r) / (ve * 0.6), 1e-12);
}

// Two packed pillars with an empty channel between them: under the envelope the channel's whole
// volume is pore (V_t grows by it, V_p does not); under the column outline it adds nothing.
TEST(Sandbank, EnvelopeCountsTheChannelBetweenTwoPillarsAsPore) {
  const double a = 0.375e-3, r = a / 2, phi = std::numbers::pi / 6;
  const ColumnGrid g = grid_for(a);
  Particles p = lattice_block(a, r, 2, 2, 16);            // pillar in columns 2–3, 16 a high
  const Particles right = lattice_block(a, r, 7, 2, 12);  // columns 7–8, 12 a high
  for (std::size_t i = 0; i < right.x.size(); ++i)
    p.add(right.x[i], right.y[i], right.z[i], right.r[i]);
  const Sandbank env = compute_sandbank(p.view(), p.settled, g, {phi, 0});
  const Sandbank col =
      compute_sandbank(p.view(), p.settled, g, {phi, 0, 1.0, true, BankOutline::kColumns});
  const double cell = g.dx_m * g.width_m;
  const double channel = 3 * cell * 12 * a;  // columns 4–6, filled to the lower pillar's top
  for (int j = 4; j <= 6; ++j) {
    EXPECT_EQ(env.height_m[j], 0.0);
    EXPECT_NEAR(env.outline_m[j], 12 * a, 1e-15) << j;
    EXPECT_EQ(col.outline_m[j], 0.0);
  }
  EXPECT_NEAR(env.volume_m3 - col.volume_m3, channel, 1e-18);
  EXPECT_EQ(env.particle_volume_m3, col.particle_volume_m3);
  // The packed pillars have no void of their own: all pore is the channel.
  EXPECT_NEAR(col.pore_volume_ratio, 0.0, 1e-12);
  EXPECT_NEAR(env.pore_volume_m3, channel, 1e-18);
  EXPECT_NEAR(env.pore_volume_ratio, channel / env.volume_m3, 1e-12);
}

// V_ref of a slot 300 mm long, the grid's width and 0.5 mm high (the simulation's default).
double slot_reference(const ColumnGrid& g) {
  return 0.3 * g.width_m * 0.5e-3;
}

// A developed bank (the whole 300 mm, 15 mm high, void ≈ 0.1): S = C V_t/(V_t + V_ref), within
// C V_ref/V_t = 0.033 C of C.
TEST(PoreScore, EqualsTheRatioForADevelopedBankWithinTheReferenceShare) {
  const double a = 0.375e-3, r = a / 2;
  ColumnGrid g = grid_for(a);
  g.nx = 100;
  const Particles p = lattice_block(a, r, 0, 100, 40, {8, 792, 8, 12});
  SandbankOptions o{std::numbers::pi / 6, 0};
  o.reference_volume_m3 = slot_reference(g);
  const Sandbank b = compute_sandbank(p.view(), p.settled, g, o);
  ASSERT_TRUE(b.has_bank);
  const double tol = std::abs(b.pore_volume_ratio) * o.reference_volume_m3 / b.volume_m3;
  EXPECT_GT(b.pore_volume_ratio, 0.09);
  EXPECT_LT(tol, 0.04 * b.pore_volume_ratio);
  EXPECT_NEAR(b.pore_score, b.pore_volume_ratio, tol);
  EXPECT_NEAR(b.pore_score,
              b.pore_volume_ratio * b.volume_m3 / (b.volume_m3 + o.reference_volume_m3), 1e-12);
}

// The same bank with its channel widened column by column: S grows strictly with the channel.
TEST(PoreScore, GrowsWithTheChannelVolume) {
  const double a = 0.375e-3, r = a / 2;
  ColumnGrid g = grid_for(a);
  g.nx = 40;
  double previous = -1.0;
  for (int width = 0; width <= 6; ++width) {
    Particles p = lattice_block(a, r, 2, 3, 16);
    const Particles right = lattice_block(a, r, 5 + width, 3, 16);
    for (std::size_t i = 0; i < right.x.size(); ++i)
      p.add(right.x[i], right.y[i], right.z[i], right.r[i]);
    SandbankOptions o{std::numbers::pi / 6, 0};
    o.reference_volume_m3 = slot_reference(g);
    const Sandbank b = compute_sandbank(p.view(), p.settled, g, o);
    EXPECT_GT(b.pore_score, previous) << width;
    previous = b.pore_score;
  }
  EXPECT_GT(previous, 0.25);  // C = 0.5, V_t/(V_t + V_ref) = 0.59
}

// A bank with 1/8 void shrinking layer by layer: C stays near 1/8 and then drops to 0 at the
// minimum bank; S falls towards 0 with the bank's volume, and its last step (the minimum bank
// vanishing) is at most V_t/V_ref of that bank: 0.0035 where C's step is 0.0625.
TEST(PoreScore, FallsContinuouslyToZeroAsTheBankVanishes) {
  const double a = 0.375e-3, r = a / 2;
  ColumnGrid g = grid_for(a);
  g.nx = 100;
  SandbankOptions o{std::numbers::pi / 6, 0};
  o.reference_volume_m3 = slot_reference(g);
  double previous = 1.0;
  double last_c = 0.0, last_s = 0.0;
  for (int layers = 16; layers >= 1; --layers) {
    // Every other site of the layers above the first removed in one column of 8: void 1/8 there.
    Particles p = lattice_block(a, r, 2, 4, layers, {0, 4, 1, layers});
    const Sandbank b = compute_sandbank(p.view(), p.settled, g, o);
    if (!b.has_bank) {
      EXPECT_EQ(b.pore_score, 0.0);
      EXPECT_EQ(b.pore_volume_ratio, 0.0);
      EXPECT_GT(last_c, 0.05);  // C's step when the minimum bank vanishes
      EXPECT_LT(last_s, 0.01);  // S's step
      EXPECT_LT(last_s, 0.1 * last_c);
      return;
    }
    EXPECT_LT(b.pore_score, previous) << layers;
    EXPECT_LE(b.pore_score, b.volume_m3 / o.reference_volume_m3) << layers;
    previous = b.pore_score;
    last_c = b.pore_volume_ratio;
    last_s = b.pore_score;
  }
  ADD_FAILURE() << "the one-layer block is still a bank";
}

TEST(Sandbank, DefaultDiameterIsTwiceTheMeanSettledRadius) {
  Particles p;
  p.add(1e-3, 0.2e-3, 1e-3, 0.2e-3);
  p.add(4e-3, 0.4e-3, 1e-3, 0.4e-3);
  const Sandbank b = compute_sandbank(p.view(), p.settled, {0.0, 3e-3, 4, 0.0, 2e-3}, {0.6, 0, 0});
  EXPECT_NEAR(b.diameter_threshold_m, 0.6e-3, 1e-18);
  EXPECT_EQ(b.left_column, 1);  // H = 0.8 mm > 0.6 mm; column 0 has 0.4 mm
}

TEST(Sandbank, NoBankReportsZeroWithADiagnostic) {
  Particles p;
  p.add(1e-3, 0.2e-3, 1e-3, 0.2e-3);
  p.add(5e-3, 3e-3, 1e-3, 0.2e-3, false);
  const Sandbank b =
      compute_sandbank(p.view(), p.settled, {0.0, 3e-3, 4, 0.0, 2e-3}, {0.6, 0.4e-3});
  EXPECT_FALSE(b.has_bank);
  EXPECT_EQ(b.pore_volume_ratio, 0.0);
  EXPECT_EQ(b.left_column, -1);
  ASSERT_FALSE(b.diagnostics.empty());
  EXPECT_NE(b.diagnostics.back().find("no sandbank"), std::string::npos);

  const Particles none;
  EXPECT_FALSE(compute_sandbank(none.view(), none.settled, {0.0, 3e-3, 4, 0.0, 2e-3}).has_bank);
}

// The minimum bank: a column counts only when its settled grains fill one packed layer of its
// footprint, φ_pack l w d. Five grains settled in a run once gave C = 0.999.
TEST(Sandbank, ScatteredGrainsAreNoBankAndOnePackedLayerIs) {
  const double r = 0.2e-3, d = 0.4e-3, dx = 3e-3, w = 2e-3;
  const ColumnGrid g{0.0, dx, 10, 0.0, w};
  Particles scattered;
  for (int j = 2; j < 7; ++j) {  // two grains on each other: higher than d, far from a layer
    scattered.add((j + 0.5) * dx, r, 1e-3, r);
    scattered.add((j + 0.5) * dx, r + d, 1e-3, r);
  }
  const Sandbank none = compute_sandbank(scattered.view(), scattered.settled, g, {0.6, d});
  EXPECT_FALSE(none.has_bank);
  EXPECT_EQ(none.pore_volume_ratio, 0.0);
  EXPECT_NEAR(none.min_column_volume_m3, 0.6 * dx * w * d, 1e-24);
  ASSERT_GE(none.diagnostics.size(), 2u);
  EXPECT_EQ(none.diagnostics[0].rfind("5 columns", 0), 0u) << none.diagnostics[0];
  // Without the rule the same grains are a "bank" that is almost all pore.
  const Sandbank old = compute_sandbank(scattered.view(), scattered.settled, g, {0.6, d, 0.0});
  EXPECT_GT(old.pore_volume_ratio, 0.95);

  // Column 4 gets exactly one layer's grain volume (the count that just reaches φ_pack l w d),
  // stacked two high: it alone is the bank; one grain fewer and it is not.
  const int layer = static_cast<int>(std::ceil(0.6 * dx * w * d / sphere(r)));
  auto column4 = [&](int count) {
    Particles p = scattered;
    for (int k = 0; k < count; ++k) p.add(4.5 * dx, r + (k % 2) * d, 1e-3, r);
    return p;
  };
  const Particles full = column4(layer);
  const Sandbank bank = compute_sandbank(full.view(), full.settled, g, {0.6, d});
  ASSERT_TRUE(bank.has_bank);
  EXPECT_EQ(bank.left_column, 4);
  EXPECT_EQ(bank.right_column, 4);
  const Particles thin = column4(layer - 3);  // column 4 also holds two scattered grains
  EXPECT_FALSE(compute_sandbank(thin.view(), thin.settled, g, {0.6, d}).has_bank);
  EXPECT_THROW(compute_sandbank(full.view(), full.settled, g, {0.6, d, -1.0}),
               std::invalid_argument);
}

// Grains held on the fracture faces with no chain of touching settled grains to the floor are not
// bank: they neither raise H_j nor count in V_p. Without the rule one grain glued near the top of
// a column made it a tall, empty "bank" column. A grain resting on the bank's top counts.
TEST(Sandbank, GrainsHeldOnTheFacesAboveAGapAreNotBank) {
  const double a = 0.375e-3, r = a / 2;
  Particles p = lattice_block(a, r, 2, 4, 16);
  const Sandbank clean =
      compute_sandbank(p.view(), p.settled, grid_for(a), {std::numbers::pi / 6, 0});
  p.add(28.5 * a, 16.5 * a, 2.5 * a, r);  // on top of a lattice site: linked
  p.add(4.5 * 8 * a, 40 * a, 1e-3, r);    // far above: held on a face
  p.add(8.5 * 8 * a, 20 * a, 1e-3, r);    // alone in an empty column
  const Sandbank b = compute_sandbank(p.view(), p.settled, grid_for(a), {std::numbers::pi / 6, 0});
  EXPECT_EQ(b.detached_count, 2u);
  EXPECT_NEAR(b.height_m[3], 17 * a, 1e-15);
  EXPECT_NEAR(b.height_m[4], 16 * a, 1e-15);
  EXPECT_EQ(b.height_m[8], 0.0);
  EXPECT_EQ(b.right_column, 5);
  EXPECT_EQ(b.bank_particle_count, clean.bank_particle_count + 1);
  EXPECT_EQ(b.settled_count, clean.settled_count + 3);
  ASSERT_FALSE(b.diagnostics.empty());
  EXPECT_EQ(b.diagnostics[0].rfind("2 settled particles touch no chain", 0), 0u);

  SandbankOptions old{std::numbers::pi / 6, 0, 0.0, false};
  const Sandbank without = compute_sandbank(p.view(), p.settled, grid_for(a), old);
  EXPECT_NEAR(without.height_m[4], 40 * a + r, 1e-15);
  EXPECT_EQ(without.right_column, 8);
}

TEST(Sandbank, DenserThanPackedReportsNegativeUnclamped) {
  const double a = 0.375e-3;
  const Particles p = lattice_block(a, a / 2, 0, 2, 8);
  const Sandbank b = compute_sandbank(p.view(), p.settled, grid_for(a), {0.3, 0});
  EXPECT_NEAR(b.pore_volume_ratio, 1.0 - (std::numbers::pi / 6) / 0.3, 1e-12);
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_NE(b.diagnostics[0].find("unclamped"), std::string::npos);
}

TEST(Sandbank, OffGridParticlesAreIgnoredAndCounted) {
  Particles p;
  for (int k = 0; k < 3; ++k) p.add(1.5e-3, 0.2e-3 + k * 0.4e-3, 1e-3, 0.2e-3);
  p.add(-1e-3, 5e-3, 1e-3, 0.2e-3);
  p.add(13e-3, 5e-3, 1e-3, 0.2e-3);
  const Sandbank b =
      compute_sandbank(p.view(), p.settled, {0.0, 3e-3, 4, 0.0, 2e-3}, {0.6, 0.4e-3, 0.0});
  EXPECT_EQ(b.settled_count, 3u);
  EXPECT_NEAR(b.max_height_m, 1.2e-3, 1e-18);
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].rfind("2 settled particles", 0), 0u);
}

TEST(Sandbank, FloorOffsetAndBadInput) {
  Particles p;
  p.add(1.5e-3, 1.0 + 0.6e-3, 1e-3, 0.2e-3);
  const Sandbank b =
      compute_sandbank(p.view(), p.settled, {0.0, 3e-3, 2, 1.0, 2e-3}, {0.6, 0.4e-3, 0.0, false});
  EXPECT_NEAR(b.height_m[0], 0.8e-3, 1e-12);
  std::vector<std::uint8_t> short_flags;
  EXPECT_THROW(compute_sandbank(p.view(), short_flags, {}), std::invalid_argument);
  EXPECT_THROW(compute_sandbank(p.view(), p.settled, {0.0, 0.0, 2, 0.0, 2e-3}),
               std::invalid_argument);
  EXPECT_THROW(compute_sandbank(p.view(), p.settled, {}, {1.5, 0}), std::invalid_argument);
  SandbankOptions negative;
  negative.reference_volume_m3 = -1.0;
  EXPECT_THROW(compute_sandbank(p.view(), p.settled, {}, negative), std::invalid_argument);
}

TEST(Sandbank, PlacedFraction) {
  EXPECT_DOUBLE_EQ(placed_fraction(1.0, 4.0), 0.25);
  EXPECT_EQ(placed_fraction(1.0, 0.0), 0.0);
}

}  // namespace
}  // namespace fracopt::metrics
