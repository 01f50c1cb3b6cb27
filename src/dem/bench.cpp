#include "fracopt/dem/bench.hpp"

#include <chrono>
#include <numbers>
#include <stdexcept>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

Params bench_params(int threads, double dt) {
  Params p;
  p.box = {0.3, 0.06, 0.002};
  p.gravity = {0.0, -9.81, 0.0};
  p.particle_density = 2200;
  p.particle = {2.5e8, 0.25};
  p.wall = {1.7584e10, 0.12};
  p.pp = {0.3, 0.5, 0.1};
  p.pw = {0.24, 0.194, 0.005};
  p.rolling = physics::RollingModel::kCdt;
  p.adhesion.enabled = true;
  p.adhesion.k = 3e5;
  p.adhesion.area = physics::AdhesionArea::kSjkrLens;
  p.adhesion.wall = false;
  p.adhesion.softening = false;
  p.dt = dt;
  p.max_radius = 2e-4;
  p.threads = threads;
  return p;
}

BenchResult run_bench(const std::string& scenario, std::size_t n, int threads, std::uint64_t seed,
                      double dt) {
  const double r = 2e-4;
  double ylo = 0, yhi = 0;
  std::vector<std::pair<std::string, std::uint64_t>> segs;
  if (scenario == "upper") {
    ylo = 0.03;
    yhi = 0.06;
    segs = {{"fall", 26000}, {"bed", 6000}, {"settle", 8000}};
  } else if (scenario == "dense") {
    ylo = 0.0;
    yhi = static_cast<double>(n) * std::numbers::pi * 0.0004 * 0.0004 * 0.0004 / 6.0 /
          (0.3 * 0.002 * 0.22);
    segs = {{"fall", 1000}, {"bed", 7000}};
  } else {
    throw std::invalid_argument("scenario must be upper or dense, got " + scenario);
  }
  System sys(bench_params(threads, dt));
  FillSpec f;
  f.count = n;
  f.lo = {0.0, ylo, 0.0};
  f.hi = {0.3, yhi, 0.002};
  f.radius = r;
  f.seed = seed;
  sys.fill_random(f);
  BenchResult out;
  out.scenario = scenario;
  out.particles = n;
  out.threads = threads;
  out.dt = sys.dt();
  sys.step();  // untimed, as the deck's insertion step
  for (const auto& [name, steps] : segs) {
    const auto t0 = std::chrono::steady_clock::now();
    sys.run(steps);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    BenchSegment seg;
    seg.name = name;
    seg.steps = steps;
    seg.seconds = s;
    seg.contacts = sys.contact_count();
    seg.particles_at_end = sys.particles().size();
    seg.particle_steps_per_s_per_core =
        static_cast<double>(n) * static_cast<double>(steps) / s / threads;
    out.max_overlap_ratio = std::max(out.max_overlap_ratio, sys.diagnostics().max_overlap_ratio);
    out.segments.push_back(seg);
  }
  return out;
}

}  // namespace fracopt::dem
