// The one contact-law kernel against the composition of the separate laws it is written from
// (hertz_mindlin, hertz_normal_force, tangential_force, cdt_torque, epsd2_torque), for each
// rolling model, pairs and walls, over random contacts that stick, slide, roll and spin.
#include "fracopt/physics/contact_law.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"
#include "fracopt/physics/rolling.hpp"

namespace ph = fracopt::physics;

namespace {

struct Contact {
  std::array<double, 3> e;  // unit normal j → i
  double delta, r_star, m_star, lever_i, lever_j;
  std::array<double, 3> vr, wi, wj;
  double f_adhesion;
  std::array<double, 3> hist, roll;
};

struct Result {
  std::array<double, 3> f, ti, tj, hist, roll;
  bool slid = false, roll_capped = false;  // which branches the composition took
};

void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// The law as the separate functions compose it: the engine's scalar path before the kernel.
Result compose(const ph::ContactLawConstants& c, double beta, ph::RollingModel rolling,
               const Contact& k) {
  Result out{};
  const double* en = k.e.data();
  const ph::HertzContact hc =
      ph::hertz_mindlin(c.e_star, c.g_star, k.r_star, k.m_star, beta, k.delta);
  const double vn = k.vr[0] * en[0] + k.vr[1] * en[1] + k.vr[2] * en[2];
  double wc[3], wce[3];
  for (int a = 0; a < 3; ++a) wc[a] = k.lever_i * k.wi[a] + k.lever_j * k.wj[a];
  cross(wc, en, wce);
  double vt[3];
  for (int a = 0; a < 3; ++a) vt[a] = k.vr[a] - vn * en[a] - wce[a];
  const double fn = ph::hertz_normal_force(hc, k.delta, vn);
  double xs[3];
  for (int a = 0; a < 3; ++a) xs[a] = k.hist[a] + vt[a] * c.dt;
  const double xsn = xs[0] * en[0] + xs[1] * en[1] + xs[2] * en[2];
  for (int a = 0; a < 3; ++a) xs[a] -= xsn * en[a];
  double ft[3];
  out.slid = ph::tangential_force(hc, xs, vt, std::fabs(fn), c.mu, ft);
  for (int a = 0; a < 3; ++a) out.hist[a] = xs[a];
  const double fnt = fn - k.f_adhesion;
  double tq[3];
  cross(en, ft, tq);
  double mr[3] = {0, 0, 0};
  out.roll = k.roll;
  const double wr[3] = {k.wi[0] - k.wj[0], k.wi[1] - k.wj[1], k.wi[2] - k.wj[2]};
  if (rolling == ph::RollingModel::kCdt) {
    ph::cdt_torque(wr, en, hc.kn * k.delta, c.mu_roll, k.r_star, mr);
  } else if (rolling == ph::RollingModel::kEpsd2) {
    const double before = std::hypot(out.roll[0], out.roll[1], out.roll[2]);
    ph::epsd2_torque(out.roll.data(), wr, en, hc.kt, std::fabs(fn), c.mu_roll, k.r_star, c.dt, mr);
    // The spring only grows by kr ω dt per step: a shorter history than the old one was capped.
    const double grow = hc.kt * k.r_star * k.r_star * std::hypot(wr[0], wr[1], wr[2]) * c.dt;
    out.roll_capped = std::hypot(out.roll[0], out.roll[1], out.roll[2]) < before - grow;
  }
  for (int a = 0; a < 3; ++a) {
    out.f[a] = fnt * en[a] + ft[a];
    out.ti[a] = -k.lever_i * tq[a] + mr[a];
    out.tj[a] = -k.lever_j * tq[a] - mr[a];
  }
  return out;
}

template <ph::RollingModel kRolling>
Result kernel(const ph::ContactLawConstants& c, Contact k) {
  const ph::ContactForces f = ph::contact_law<kRolling>(
      c, k.e[0], k.e[1], k.e[2], k.delta, k.r_star, k.m_star, k.lever_i, k.lever_j, k.vr[0],
      k.vr[1], k.vr[2], k.wi[0], k.wi[1], k.wi[2], k.wj[0], k.wj[1], k.wj[2], k.f_adhesion,
      k.hist[0], k.hist[1], k.hist[2], k.roll[0], k.roll[1], k.roll[2]);
  return {{f.f0, f.f1, f.f2}, {f.ti0, f.ti1, f.ti2}, {f.tj0, f.tj1, f.tj2}, k.hist, k.roll};
}

Result kernel(ph::RollingModel m, const ph::ContactLawConstants& c, const Contact& k) {
  return ph::visit_rolling(m, [&](auto model) { return kernel<decltype(model)::value>(c, k); });
}

// A random contact of 0.2 mm grains: overlaps from 1e-4 to 1e-2 R, speeds up to 1 m/s, spins up
// to 2000 rad/s, histories from zero to past the Coulomb and rolling caps. Walls: the partner at
// rest with R* = R_i, m* = m_i, an axis normal, lever_j = 0.
Contact random_contact(std::mt19937_64& rng, bool wall) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  const double R = 2e-4, m = 2200 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  Contact k{};
  if (wall) {
    const int d = static_cast<int>(rng() % 3);
    k.e = {0, 0, 0};
    k.e[d] = rng() % 2 ? 1.0 : -1.0;
  } else {
    double n2 = 0;
    do {
      for (auto& v : k.e) v = u(rng);
      n2 = k.e[0] * k.e[0] + k.e[1] * k.e[1] + k.e[2] * k.e[2];
    } while (n2 < 1e-2 || n2 > 1);
    for (auto& v : k.e) v /= std::sqrt(n2);
  }
  k.delta = R * std::pow(10.0, -4.0 + 2.0 * u01(rng));
  k.r_star = wall ? R : 0.5 * R;
  k.m_star = wall ? m : 0.5 * m;
  k.lever_i = R - (wall ? k.delta : 0.5 * k.delta);
  k.lever_j = wall ? 0.0 : R - 0.5 * k.delta;
  for (auto& v : k.vr) v = u(rng) * std::pow(10.0, -3.0 + 3.0 * u01(rng));
  for (auto& v : k.wi) v = 2000.0 * u(rng) * u01(rng);
  for (auto& v : k.wj) v = wall ? 0.0 : 2000.0 * u(rng) * u01(rng);
  k.f_adhesion = rng() % 2 ? 1e-4 * u01(rng) : 0.0;
  const double scale = rng() % 4 == 0 ? 0.0 : k.delta * std::pow(10.0, -2.0 + 3.0 * u01(rng));
  for (auto& v : k.hist) v = scale * u(rng);
  const double roll_scale = rng() % 4 == 0 ? 0.0 : 1e-9 * std::pow(10.0, 3.0 * u01(rng));
  for (auto& v : k.roll) v = roll_scale * u(rng);
  if (rng() % 8 == 0) k.wi = k.wj;  // no relative spin: the rolling laws' zero branch
  return k;
}

double rel_err(double a, double b, double scale) {
  return std::fabs(a - b) / scale;
}

double norm(const std::array<double, 3>& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

}  // namespace

class ContactLawAgainstComposition : public ::testing::TestWithParam<ph::RollingModel> {};

TEST_P(ContactLawAgainstComposition, AgreesToRoundOffForPairsAndWalls) {
  const ph::RollingModel model = GetParam();
  std::mt19937_64 rng(20261217);
  const double dt = 2e-7;
  for (const bool wall : {false, true}) {
    const double e_star = wall ? ph::effective_youngs(2.5e8, 0.25, 1.7584e10, 0.12)
                               : ph::effective_youngs(2.5e8, 0.25, 2.5e8, 0.25);
    const double g_star = wall ? ph::effective_shear(2.5e8, 0.25, 1.7584e10, 0.12)
                               : ph::effective_shear(2.5e8, 0.25, 2.5e8, 0.25);
    const double e = wall ? 0.24 : 0.3;
    const ph::ContactLawConstants c =
        ph::contact_law_constants(e_star, g_star, e, wall ? 0.194 : 0.5, wall ? 0.005 : 0.1, dt);
    int sliding = 0, capped = 0;
    for (int n = 0; n < 20000; ++n) {
      const Contact k = random_contact(rng, wall);
      const Result a = compose(c, ph::restitution_beta(e), model, k);
      const Result b = kernel(model, c, k);
      const double fs = std::max(norm(a.f), 1e-30);
      const double ts = std::max({norm(a.ti), norm(a.tj), 1e-40});
      const double hs = std::max(norm(a.hist), 1e-40);
      const double rs = std::max(norm(a.roll), 1e-40);
      // Round-off: the two forms differ in operation order and in where the compiler fuses a
      // multiply-add (-march=native), and the friction torque's cross product cancels.
      constexpr double kTol = 1e-10;
      for (int d = 0; d < 3; ++d) {
        ASSERT_LE(rel_err(a.f[d], b.f[d], fs), kTol) << "force, contact " << n;
        ASSERT_LE(rel_err(a.ti[d], b.ti[d], ts), kTol) << "torque i, contact " << n;
        ASSERT_LE(rel_err(a.tj[d], b.tj[d], ts), kTol) << "torque j, contact " << n;
        ASSERT_LE(rel_err(a.hist[d], b.hist[d], hs), kTol) << "history, contact " << n;
        ASSERT_LE(rel_err(a.roll[d], b.roll[d], rs), kTol) << "rolling history, contact " << n;
      }
      sliding += a.slid ? 1 : 0;
      capped += a.roll_capped ? 1 : 0;
    }
    EXPECT_GT(sliding, 1000) << (wall ? "wall" : "pair");
    if (model == ph::RollingModel::kEpsd2) {
      EXPECT_GT(capped, 1000) << (wall ? "wall" : "pair");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryRollingModel, ContactLawAgainstComposition,
                         ::testing::Values(ph::RollingModel::kNone, ph::RollingModel::kCdt,
                                           ph::RollingModel::kEpsd2),
                         [](const auto& info) {
                           switch (info.param) {
                             case ph::RollingModel::kNone:
                               return std::string("none");
                             case ph::RollingModel::kCdt:
                               return std::string("cdt");
                             case ph::RollingModel::kEpsd2:
                               return std::string("epsd2");
                           }
                           return std::string("unknown");
                         });
