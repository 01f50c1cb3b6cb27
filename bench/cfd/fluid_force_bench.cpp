// The fluid force on resting bank grains under each `numerics.fluid_force` formulation, relative
// to the submerged weight (docs/cfd.md, "The fluid force on a particle"). The scene is
// calibration-quarter.json's slot and slurry (75 × 15 × 2 mm, 20 mPa·s, 0.27 m/s over the whole
// left face, 0.4 mm grains of 2200 kg/m³, 3 × 2 mm depth-averaged cells) with a bank held fixed
// on the floor: a cubic lattice at solid fraction 0.6, 5 mm high over x ∈ [10, 65] mm. The fluid
// is run to its steady state through and over the bank (two-way, the grains at rest), then each
// formulation's force is evaluated on the same state: the fluid does not depend on it while the
// grains rest. Prints one JSON line per formulation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fracopt/cfd/coupling.hpp"

namespace {

using fracopt::cfd::Coupling;
using fracopt::cfd::ExchangeFields;
using fracopt::cfd::Fluid;
using fracopt::cfd::FluidParams;
using fracopt::cfd::ParticleArrays;
using fracopt::cfd::ParticleTerms;
using fracopt::physics::FluidForce;

constexpr double kMu = 0.02, kRhoP = 2200.0, kD = 4e-4;
constexpr double kBankTop = 0.005, kX0 = 0.010, kX1 = 0.065;

const char* name(FluidForce f) {
  switch (f) {
    case FluidForce::kConsistent:
      return "consistent";
    case FluidForce::kPressureGradient:
      return "pressure_gradient";
    case FluidForce::kPaperEq5:
      return "paper_eq5";
  }
  return "?";
}

}  // namespace

int main() {
  FluidParams fp;
  fp.length = 0.075;
  fp.height = 0.015;
  fp.width = 0.002;
  fp.z_min = 0.0;
  fp.viscosity = kMu;
  fp.inlet_y_min = 0.0;
  fp.inlet_y_max = fp.height;
  fp.inlet_velocity = 0.27;
  const double vp = std::numbers::pi * kD * kD * kD / 6.0;
  const double spacing = std::cbrt(vp / 0.6);
  std::vector<double> x, y, z;
  for (double px = kX0 + 0.5 * spacing; px < kX1; px += spacing) {
    for (double py = 0.5 * kD; py < kBankTop; py += spacing) {
      for (double pz = 0.5 * kD; pz <= fp.width - 0.5 * kD; pz += spacing) {
        x.push_back(px);
        y.push_back(py);
        z.push_back(pz);
      }
    }
  }
  const std::vector<double> v(x.size(), 0.0), r(x.size(), 0.5 * kD);
  const ParticleArrays p{x, y, z, v, v, v, r};

  Fluid fluid(fp);
  {
    const Coupling c(fluid, {fracopt::physics::DragLaw::kGidaspow, 0.35, fp.density, kMu});
    ExchangeFields fields;
    ParticleTerms terms;
    std::vector<double> eps;
    c.void_fraction(p, eps);
    fluid.reset_void_fraction(eps);
    for (int s = 0; s < 100; ++s) {
      c.particle_terms(fluid, p, terms);
      c.exchange_fields(p, terms, fields);
      fluid.step(0.05, fields);
    }
  }
  const double m = kRhoP * vp, ws = (kRhoP - fp.density) * vp * 9.81;
  // The top layer: the grains within one diameter of the bank's surface.
  double top_y = 0.0;
  for (double py : y) top_y = std::max(top_y, py);
  for (FluidForce f :
       {FluidForce::kConsistent, FluidForce::kPressureGradient, FluidForce::kPaperEq5}) {
    const Coupling c(fluid, {fracopt::physics::DragLaw::kGidaspow, 0.35, fp.density, kMu, f});
    ParticleTerms terms;
    c.particle_terms(fluid, p, terms);
    double fx = 0.0, fy = 0.0, top_fx = 0.0, top_fy = 0.0, drag_x = 0.0;
    int n_top = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double dx = terms.k[i] * terms.fluid_velocity[0][i];
      const double gx = dx + terms.fluid_force[0][i];
      const double gy = terms.k[i] * terms.fluid_velocity[1][i] + terms.fluid_force[1][i];
      fx += gx;
      fy += gy;
      drag_x += dx;
      if (y[i] > top_y - kD) {
        top_fx += gx;
        top_fy += gy;
        ++n_top;
      }
    }
    const double n = static_cast<double>(x.size());
    // Net vertical: the fluid's force plus the weight m g (g along −y), in submerged weights.
    std::printf(
        "{\"fluid_force\": \"%s\", \"grains\": %zu, \"top_layer\": %d, "
        "\"bank_fx_over_ws\": %.4f, \"bank_drag_x_over_ws\": %.4f, \"top_fx_over_ws\": %.4f, "
        "\"bank_net_vertical_over_ws\": %.4f, \"top_net_vertical_over_ws\": %.4f}\n",
        name(f), x.size(), n_top, fx / n / ws, drag_x / n / ws, top_fx / n_top / ws,
        (fy / n - m * 9.81) / ws, (top_fy / n_top - m * 9.81) / ws);
  }
  return 0;
}
