// Fluid steps per second for both models at the paper's grid and at 2× refinement, and the
// fluid's share of one coupled step with 50 000 particles (coupling work measured, the DEM side
// estimated from its particle-step rate). Prints one JSON line per case.
// Usage: bench_cfd [particles [steps [threads]]]; threads sets the coupling's passes (the fluid
// solve is serial).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fracopt/cfd/coupling.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using fracopt::cfd::Coupling;
using fracopt::cfd::ExchangeFields;
using fracopt::cfd::Fluid;
using fracopt::cfd::FluidModel;
using fracopt::cfd::FluidParams;
using fracopt::cfd::ParticleArrays;
using fracopt::cfd::ParticleTerms;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Cloud {
  std::vector<double> x, y, z, vx, vy, vz, r, jx, jy, jz;
  ParticleArrays arrays() const { return {x, y, z, vx, vy, vz, r}; }
};

// Half the particles packed in a bank on the floor, half in suspension above it.
Cloud synthetic(const FluidParams& fp, int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Cloud c;
  for (int i = 0; i < n; ++i) {
    const bool bank = i % 2 == 0;
    c.x.push_back(u01(rng) * fp.length);
    c.y.push_back(bank ? u01(rng) * 0.01 : 0.01 + u01(rng) * (fp.height - 0.01));
    c.z.push_back(fp.z_min + 2e-4 + u01(rng) * (fp.width - 4e-4));
    c.vx.push_back(bank ? 0.0 : 0.1 * u01(rng));
    c.vy.push_back(bank ? 0.0 : -0.005 * u01(rng));
    c.vz.push_back(0.0);
    c.r.push_back(2e-4);
    c.jx.push_back(1e-9);
    c.jy.push_back(-1e-9);
    c.jz.push_back(0.0);
  }
  return c;
}

void run(FluidModel model, int refine, int particles, int steps, int threads, double dem_rate) {
  FluidParams fp;
  fp.model = model;
  fp.viscosity = 0.02;
  fp.inlet_velocity = 0.27;
  fp.cell = {0.003 / refine, 0.002 / refine, 0.001 / refine};
  Fluid fluid(fp);
  fracopt::cfd::CouplingParams cp;
  cp.threads = threads;
  Coupling coupling(fluid, cp);
  const Cloud c = synthetic(fp, particles);
  const ParticleArrays p = c.arrays();
  std::vector<double> eps;
  ParticleTerms terms;
  ExchangeFields fields;
  const double dt_f = 3e-4;
  double t_couple = 0.0, t_fluid = 0.0;
  // The host is shared: the fastest step is the machine's cost, the mean includes the neighbours.
  double min_couple = 1e30, min_fluid = 1e30;
  int clamped = 0;
  for (int s = 0; s < steps + 1; ++s) {
    const auto t0 = Clock::now();
    clamped = coupling.void_fraction(p, eps).clamped_cells;
    fluid.set_void_fraction(eps);
    coupling.particle_terms(fluid, p, terms);
    coupling.exchange_fields(p, terms, fields);
    coupling.spread_reaction(p, c.jx, c.jy, c.jz, dt_f, fields.force);
    const double tc = seconds_since(t0);
    const auto t1 = Clock::now();
    fluid.step(dt_f, fields);
    const double tf = seconds_since(t1);
    const auto t2 = Clock::now();
    coupling.particle_terms(fluid, p, terms);
    const double tc2 = seconds_since(t2);
    if (s == 0) continue;  // first step: symbolic factorisation, allocation
    t_couple += tc + tc2;
    t_fluid += tf;
    min_couple = std::min(min_couple, tc + tc2);
    min_fluid = std::min(min_fluid, tf);
  }
  t_couple /= steps;
  t_fluid /= steps;
  // One fluid step spans cfd_dt / dem_dt = 100 DEM steps of every particle.
  const double t_dem = 100.0 * particles / dem_rate;
  const double share = (t_fluid + t_couple) / (t_fluid + t_couple + t_dem);
  const double share_min = (min_fluid + min_couple) / (min_fluid + min_couple + t_dem);
  const auto& g = fluid.grid();
  std::printf(
      "{\"model\":\"%s\",\"grid\":[%d,%d,%d],\"particles\":%d,\"threads\":%d,\"fluid_step_s\":%.3e,"
      "\"fluid_steps_per_s\":%.1f,\"coupling_s\":%.3e,\"dem_estimate_s\":%.3e,"
      "\"dem_rate_particle_steps_per_s\":%.3g,\"fluid_share\":%.4f,\"min_fluid_step_s\":%.3e,"
      "\"min_coupling_s\":%.3e,\"fluid_share_min\":%.4f,\"clamped_cells\":%d}\n",
      model == FluidModel::k3d ? "3d" : "depth_averaged", g.nx, g.ny, g.nz, particles, threads,
      t_fluid, 1.0 / t_fluid, t_couple, t_dem, dem_rate, share, min_fluid, min_couple, share_min,
      clamped);
}

}  // namespace

int main(int argc, char** argv) {
  const int particles = argc > 1 ? std::stoi(argv[1]) : 50000;
  const int steps = argc > 2 ? std::stoi(argv[2]) : 20;
  const int threads = argc > 3 ? std::stoi(argv[3]) : 1;
  const double dem_rate = 1e7;  // particle-steps per second on one core (DEM target)
  for (FluidModel m : {FluidModel::kDepthAveraged, FluidModel::k3d}) {
    for (int refine : {1, 2}) run(m, refine, particles, steps, threads, dem_rate);
  }
  return 0;
}
