// Stability chart of the DEM integrator: restitution error and energy drift of a head-on impact as
// the step grows from 0.02 to 1.2 contact times. Writes CSV to the folder given (default
// reports/stability), one row per dt/t_c.
//   dem_stability [OUT_DIR]
#include <cmath>
#include <cstdio>
#include <string>

#include "fracopt/dem/system.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"

namespace fd = fracopt::dem;
namespace ph = fracopt::physics;

namespace {

constexpr double kR = 2e-4;

struct Outcome {
  double restitution;  // NaN when the integration failed
  double max_overlap;  // δ/R
};

// Pair (wall = false) or wall impact at speed v, elastic or damped, with step dt.
Outcome impact(bool wall, double e, double v, double dt) {
  fd::Params p;
  p.box = {0.01, 0.01, 0.01};
  p.open.fill(true);
  if (wall) p.open[static_cast<int>(fd::Face::kYMin)] = false;
  p.gravity = {0, 0, 0};
  p.rolling = ph::RollingModel::kNone;
  p.pp.restitution = e;
  p.pw.restitution = e;
  p.dt = dt;
  fd::System s(p);
  fd::ParticleInit a;
  a.radius = kR;
  if (wall) {
    a.x = 0.005;
    a.y = kR + 1e-9;
    a.z = 0.005;
    a.vy = -v;
    s.add_particle(a);
  } else {
    a.x = 0.005 - kR - 1e-9;
    a.y = a.z = 0.005;
    a.vx = 0.5 * v;
    fd::ParticleInit b = a;
    b.x = 0.005 + kR + 1e-9;
    b.vx = -0.5 * v;
    s.add_particle(a);
    s.add_particle(b);
  }
  bool touched = false;
  double ov = 0;
  for (int k = 0; k < 100000; ++k) {
    s.step();
    const auto d = s.diagnostics();
    const bool c = wall ? d.wall_contacts > 0 : d.contacts > 0;
    ov = std::max(ov, d.max_overlap_ratio);
    touched |= c;
    if (!d.finite) return {NAN, ov};
    if (touched && !c) break;
  }
  const auto& pa = s.particles();
  if (wall) return {pa.size() == 1 ? pa.vy[0] / v : NAN, ov};
  if (pa.size() != 2) return {NAN, ov};
  const double vrel = pa.x[0] < pa.x[1] ? pa.vx[1] - pa.vx[0] : pa.vx[0] - pa.vx[1];
  // Passing through each other (no rebound) also counts as failure.
  return {vrel > 0 ? vrel / v : NAN, ov};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "reports/stability";
  const std::string path = dir + "/dem_dt_sweep.csv";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return 1;
  }
  const double v = 0.1;
  const double m = 2200 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double es_pp = ph::effective_youngs(2.5e8, 0.25, 2.5e8, 0.25);
  const double es_pw = ph::effective_youngs(2.5e8, 0.25, 1.7584e10, 0.12);
  const double tc_pp = ph::hertz_contact_time(es_pp, kR / 2, m / 2, v);
  const double tc_pw = ph::hertz_contact_time(es_pw, kR, m, v);
  std::fprintf(f,
               "dt_over_tc,dt_pair_s,e_pair,e_pair_rel_error,energy_ratio_pair_elastic,"
               "dt_wall_s,e_wall,e_wall_rel_error,energy_ratio_wall_elastic,max_overlap_ratio\n");
  for (double r = 0.02; r <= 1.2001; r *= 1.12) {
    const Outcome p3 = impact(false, 0.3, v, r * tc_pp);
    const Outcome p1 = impact(false, 1.0, v, r * tc_pp);
    const Outcome w = impact(true, 0.24, v, r * tc_pw);
    const Outcome w1 = impact(true, 1.0, v, r * tc_pw);
    std::fprintf(f, "%.5f,%.5g,%.6f,%.6f,%.6f,%.5g,%.6f,%.6f,%.6f,%.5g\n", r, r * tc_pp,
                 p3.restitution, (p3.restitution - 0.3) / 0.3, p1.restitution * p1.restitution,
                 r * tc_pw, w.restitution, (w.restitution - 0.24) / 0.24,
                 w1.restitution * w1.restitution, std::max(p3.max_overlap, w.max_overlap));
  }
  std::fclose(f);
  std::printf("%s (t_c pair %.4g s, wall %.4g s at %.2g m/s; paper dt 3e-6 s = %.3f t_c pair)\n",
              path.c_str(), tc_pp, tc_pw, v, 3e-6 / tc_pp);
  return 0;
}
