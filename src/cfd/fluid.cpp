#include "fracopt/cfd/fluid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/state_archive.hpp"

namespace fracopt::cfd {

void ExchangeFields::reset(int n) {
  k.assign(n, 0.0);
  for (int a = 0; a < 3; ++a) {
    kv[a].assign(n, 0.0);
    force[a].assign(n, 0.0);
  }
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// Staggered faces of one velocity component: their shape, which are unknowns, and what touches
// each unknown. Built once; the coefficients are refilled every step.
struct FaceSet {
  int axis = 0;
  std::array<int, 3> shape{};  // faces along x, y, z
  std::vector<double> value;   // velocity on every face (Dirichlet faces hold their value)
  std::vector<int> row;        // face -> unknown row, −1 for a Dirichlet face
  std::vector<int> face;       // unknown row -> face
  std::vector<int> cell_minus, cell_plus;     // per unknown: the cells on each side (−1: none)
  std::vector<double> volume;                 // per unknown: control volume [m³]
  std::vector<double> area;                   // per unknown: face area normal to the axis [m²]
  std::vector<double> eps, diag, k;           // per unknown, this step
  std::array<std::vector<double>, 3> extent;  // per unknown: control-volume size along each axis

  int index(int i, int j, int k) const { return i + shape[0] * (j + shape[1] * k); }
};

}  // namespace

struct Fluid::Impl {
  std::array<FaceSet, 3> faces;
  int components = 2;
  SpMat pressure_matrix;
  Eigen::SimplicialLDLT<SpMat> pressure_solver;
  bool pattern_ready = false;
  std::vector<Triplet> triplets;
  std::array<std::vector<double>, 3> face_viscous;  // ∇·τ per unknown face, update_cell_fields

  void project(const Grid& g, const std::vector<double>& eps, const std::vector<double>& eps_old,
               double dt, std::vector<double>& pressure);
  double residual_divergence(const Grid& g, const std::vector<double>& eps,
                             const std::vector<double>& eps_old, double dt) const;
};

namespace {

void check_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw InputError(std::string("cfd: ") + what + " must be > 0, got " + std::to_string(v));
  }
}

int cells_along(double extent, double cell) {
  return std::max(1, static_cast<int>(std::lround(extent / cell)));
}

}  // namespace

Fluid::Fluid(const FluidParams& params) : params_(params), impl_(std::make_unique<Impl>()) {
  check_positive(params.length, "slot length");
  check_positive(params.height, "slot height");
  check_positive(params.width, "slot width");
  check_positive(params.viscosity, "viscosity");
  check_positive(params.density, "fluid density");
  check_positive(params.cell[0], "cell size x");
  check_positive(params.cell[1], "cell size y");
  if (params.model == FluidModel::kNone) {
    throw InputError("cfd: fluid model none has no fluid to solve");
  }
  if (params.inlet_y_max < params.inlet_y_min) {
    throw InputError("cfd: inlet span y_max must be >= y_min");
  }
  const bool three_d = params.model == FluidModel::k3d;
  if (three_d) check_positive(params.cell[2], "cell size z");
  grid_.nx = cells_along(params.length, params.cell[0]);
  grid_.ny = cells_along(params.height, params.cell[1]);
  grid_.nz = three_d ? std::max(2, cells_along(params.width, params.cell[2])) : 1;
  grid_.spacing = {params.length / grid_.nx, params.height / grid_.ny, params.width / grid_.nz};
  grid_.origin = {0.0, 0.0, params.z_min};
  params_.cell = grid_.spacing;

  const int n = grid_.cells();
  eps_.assign(n, 1.0);
  eps_old_.assign(n, 1.0);
  pressure_.assign(n, params.outlet_pressure);
  for (int a = 0; a < 3; ++a) {
    cell_velocity_[a].assign(n, 0.0);
    cell_gradient_[a].assign(n, 0.0);
    cell_viscous_[a].assign(n, 0.0);
    implicit_exchange_[a].assign(n, 0.0);
  }

  Impl& m = *impl_;
  m.components = three_d ? 3 : 2;
  const std::array<int, 3> nc{grid_.nx, grid_.ny, grid_.nz};
  const auto& h = grid_.spacing;
  for (int a = 0; a < m.components; ++a) {
    FaceSet& fs = m.faces[a];
    fs.axis = a;
    fs.shape = nc;
    fs.shape[a] += 1;
    const int nf = fs.shape[0] * fs.shape[1] * fs.shape[2];
    fs.value.assign(nf, 0.0);
    fs.row.assign(nf, -1);
    for (int k = 0; k < fs.shape[2]; ++k) {
      for (int j = 0; j < fs.shape[1]; ++j) {
        for (int i = 0; i < fs.shape[0]; ++i) {
          const std::array<int, 3> ijk{i, j, k};
          const int along = ijk[a];
          const bool outlet = (a == 0 && along == nc[0]);
          const bool unknown = (along >= 1 && along <= nc[a] - 1) || outlet;
          const int f = fs.index(i, j, k);
          if (!unknown) continue;  // inlet values: set_inlet_velocity
          fs.row[f] = static_cast<int>(fs.face.size());
          fs.face.push_back(f);
          std::array<int, 3> cm = ijk, cp = ijk;
          cm[a] -= 1;
          fs.cell_minus.push_back(grid_.index(cm[0], cm[1], cm[2]));
          fs.cell_plus.push_back(outlet ? -1 : grid_.index(cp[0], cp[1], cp[2]));
          std::array<double, 3> ext = h;
          if (outlet) ext[0] *= 0.5;
          for (int b = 0; b < 3; ++b) fs.extent[b].push_back(ext[b]);
          fs.volume.push_back(ext[0] * ext[1] * ext[2]);
          double area = 1.0;
          for (int b = 0; b < 3; ++b) {
            if (b != a) area *= h[b];
          }
          fs.area.push_back(area);
        }
      }
    }
    const std::size_t nu = fs.face.size();
    fs.eps.assign(nu, 1.0);
    fs.diag.assign(nu, 1.0);
    fs.k.assign(nu, 0.0);
  }
  set_inlet_velocity(params.inlet_velocity);
  update_cell_fields();
}

void Fluid::set_inlet_velocity(double velocity) {
  params_.inlet_velocity = velocity;
  FaceSet& fs = impl_->faces[0];
  const double dy = grid_.spacing[1];
  for (int k = 0; k < grid_.nz; ++k) {
    for (int j = 0; j < grid_.ny; ++j) {
      // Flux-exact inlet: the part of this cell's height inside the span.
      const double y0 = grid_.origin[1] + j * dy;
      const double overlap =
          std::max(0.0, std::min(y0 + dy, params_.inlet_y_max) - std::max(y0, params_.inlet_y_min));
      fs.value[fs.index(0, j, k)] = velocity * overlap / dy;
    }
  }
}

Fluid::~Fluid() = default;
Fluid::Fluid(Fluid&&) noexcept = default;
Fluid& Fluid::operator=(Fluid&&) noexcept = default;

void Fluid::set_void_fraction(std::span<const double> void_fraction) {
  if (static_cast<int>(void_fraction.size()) != grid_.cells()) {
    throw InputError("cfd: void fraction field has the wrong size");
  }
  eps_old_ = eps_;
  eps_.assign(void_fraction.begin(), void_fraction.end());
}

void Fluid::reset_void_fraction(std::span<const double> void_fraction) {
  set_void_fraction(void_fraction);
  eps_old_ = eps_;
}

namespace {

// Cell → unknown-face transfer weight: a cell gives half of its value to each of its two faces
// along the axis, or all of it to the one face that is an unknown, so Σ_faces V_f q_f equals
// Σ_cells V_c q_c exactly (the momentum balance).
double transfer_weight(int cell_face_other_unknown) {
  return cell_face_other_unknown >= 0 ? 0.5 : 1.0;
}

// What one step holds fixed: the fluid's constants and the cell geometry.
struct StepConstants {
  double dt = 0.0;
  double mu = 0.0;
  double rho = 0.0;
  double vol_c = 0.0;     // cell volume
  double friction = 0.0;  // the depth-averaged wall friction 12 μ / w², 0 in 3-D
  bool three_d = false;
  std::array<double, 3> h{};  // cell size
  double outlet_pressure = 0.0;
};

// The particle exchange on the unknown faces of one component, volume-integrated [N].
struct FaceExchange {
  std::vector<double> src;          // Σ w (k v + f): the explicit source
  std::vector<double> fexp;         // Σ w f: its explicit-force part
  std::vector<double> share_minus;  // the minus cell's share of the face's transfer weight
};

// Exchange terms, cell to face, and ε and K on the faces of component a.
FaceExchange exchange_on_faces(FaceSet& fs, int a, const ExchangeFields& ex,
                               const std::vector<double>& eps, double vol_c) {
  const int nu = static_cast<int>(fs.face.size());
  const bool have_k = !ex.k.empty();
  const bool have_kv = !ex.kv[a].empty();
  const bool have_f = !ex.force[a].empty();
  FaceExchange out{std::vector<double>(nu, 0.0), std::vector<double>(nu, 0.0),
                   std::vector<double>(nu, 1.0)};
  for (int r = 0; r < nu; ++r) {
    const int c0 = fs.cell_minus[r], c1 = fs.cell_plus[r];
    fs.eps[r] = c1 >= 0 ? 0.5 * (eps[c0] + eps[c1]) : eps[c0];
    double kf = 0.0, kvf = 0.0, ff = 0.0;
    std::array<double, 2> wside{0.0, 0.0};
    const int f = fs.face[r];
    for (int side = 0; side < 2; ++side) {
      const int c = side == 0 ? c0 : c1;
      if (c < 0) continue;
      // The other face of cell c along this axis.
      const int other_face =
          side == 0 ? f - (a == 0 ? 1 : (a == 1 ? fs.shape[0] : fs.shape[0] * fs.shape[1]))
                    : f + (a == 0 ? 1 : (a == 1 ? fs.shape[0] : fs.shape[0] * fs.shape[1]));
      const double w = transfer_weight(fs.row[other_face]) * vol_c;
      wside[side] = w;
      if (have_k) kf += w * ex.k[c];
      if (have_kv) kvf += w * ex.kv[a][c];
      if (have_f) ff += w * ex.force[a][c];
    }
    const double vf = fs.volume[r];
    fs.k[r] = kf / vf;
    out.src[r] = kvf + ff;  // already volume-integrated [N]
    out.fexp[r] = ff;
    out.share_minus[r] = wside[0] / (wside[0] + wside[1]);
  }
  return out;
}

// The diffusion stencil of unknown face r of component a, shared by the momentum matrix and the
// viscous stress divergence the particles see. `link(fn, rn, area, dist)` for each neighbouring
// face fn one cell away (its unknown row rn, −1 when fixed; the outlet face's neighbours across
// the flow are outlet faces too), `wall(area, dist)` for a tangential no-slip wall (or the inlet,
// v = w = 0) half a cell away. The outlet is zero gradient, and in the depth-averaged model the
// fracture faces' friction replaces z diffusion.
template <class Link, class Wall>
void diffusion_links(const FaceSet& fs, int r, const std::array<double, 3>& h, bool three_d,
                     Link&& link, Wall&& wall) {
  const int a = fs.axis;
  const int f = fs.face[r];
  const std::array<int, 3> ijk{f % fs.shape[0], (f / fs.shape[0]) % fs.shape[1],
                               f / (fs.shape[0] * fs.shape[1])};
  for (int bdir = 0; bdir < 3; ++bdir) {
    if (bdir == 2 && !three_d) continue;
    double area = 1.0;
    for (int e = 0; e < 3; ++e) {
      if (e != bdir) area *= fs.extent[e][r];
    }
    for (int s = -1; s <= 1; s += 2) {
      std::array<int, 3> nb = ijk;
      nb[bdir] += s;
      const bool inside = nb[bdir] >= 0 && nb[bdir] < fs.shape[bdir];
      if (!inside) {
        if (bdir == a) continue;           // the outlet face: zero gradient downstream
        if (bdir == 0 && s > 0) continue;  // the outlet: zero gradient
        wall(area, 0.5 * h[bdir]);
        continue;
      }
      const int fn = fs.index(nb[0], nb[1], nb[2]);
      link(fn, fs.row[fn], area, h[bdir]);
    }
  }
}

// Momentum matrix of one component (fs.axis): unsteady + drag + wall friction + diffusion, all
// implicit, into `triplets`, its right-hand side and the current velocity as the solver's first
// guess.
void assemble_momentum(FaceSet& fs, const FaceExchange& x, const StepConstants& c,
                       const std::vector<double>& pressure, std::vector<Triplet>& triplets,
                       Eigen::VectorXd& rhs, Eigen::VectorXd& guess) {
  const int nu = static_cast<int>(fs.face.size());
  const double dt = c.dt, mu = c.mu, rho = c.rho;
  const auto& h = c.h;
  triplets.clear();
  rhs.resize(nu);
  guess.resize(nu);
  for (int r = 0; r < nu; ++r) {
    const int f = fs.face[r];
    const double vf = fs.volume[r];
    const double ef = fs.eps[r];
    // The local part of the diagonal (no diffusion) is what the pressure correction sees:
    // that is Chorin's incremental projection, stable at any dt; the full SIMPLE diagonal
    // under-predicts the velocity response and lets the pressure overshoot.
    double diag = rho * ef * vf / dt + fs.k[r] * vf + c.friction * ef * vf;
    fs.diag[r] = diag;
    double b = rho * ef * vf / dt * fs.value[f] + x.src[r];
    // Pressure: −ε A (p+ − p−), the outlet's p+ fixed.
    const double p_minus = pressure[fs.cell_minus[r]];
    const double p_plus = fs.cell_plus[r] >= 0 ? pressure[fs.cell_plus[r]] : c.outlet_pressure;
    b -= ef * fs.area[r] * (p_plus - p_minus);

    diffusion_links(
        fs, r, h, c.three_d,
        [&](int fn, int rn, double area, double dist) {
          // An unknown neighbour couples through the matrix, a fixed one moves to b.
          const double en = rn >= 0 ? fs.eps[rn] : ef;
          const double coef = mu * 0.5 * (ef + en) * area / dist;
          diag += coef;
          if (rn >= 0) {
            triplets.emplace_back(r, rn, -coef);
          } else {
            b += coef * fs.value[fn];
          }
        },
        [&](double area, double dist) { diag += mu * ef * area / dist; });
    triplets.emplace_back(r, r, diag);
    rhs[r] = b;
    guess[r] = fs.value[f];
  }
}

// The new face velocities of component a, and the implicit exchange force they imply, into the
// report's impulses and back onto the cells with the transfer weights (so the cell field sums
// to the same force).
void apply_momentum(FaceSet& fs, int a, const FaceExchange& x, const StepConstants& c,
                    const Eigen::VectorXd& sol, FluidStepReport& report,
                    std::vector<double>& implicit_exchange) {
  for (int r = 0; r < static_cast<int>(fs.face.size()); ++r) {
    const int f = fs.face[r];
    fs.value[f] = sol[r];
    const double vf = fs.volume[r];
    const double kvf = x.src[r] - x.fexp[r];
    const double implicit_force = kvf - fs.k[r] * vf * sol[r];
    report.coupling_impulse[a] += (implicit_force + x.fexp[r]) * c.dt;
    report.explicit_impulse[a] += x.fexp[r] * c.dt;
    implicit_exchange[fs.cell_minus[r]] += x.share_minus[r] * implicit_force / c.vol_c;
    if (fs.cell_plus[r] >= 0) {
      implicit_exchange[fs.cell_plus[r]] += (1.0 - x.share_minus[r]) * implicit_force / c.vol_c;
    }
  }
}

// Visits every face of every component, Dirichlet ones included, with its neighbouring cells
// (−1 outside the grid), unknown row (−1 for a fixed face), face ε, area and ε-weighted flux.
template <class Visit>
void for_each_face_flux(const std::array<FaceSet, 3>& faces, int components, const Grid& g,
                        const std::vector<double>& eps, Visit&& visit) {
  const auto& h = g.spacing;
  for (int a = 0; a < components; ++a) {
    const FaceSet& fs = faces[a];
    for (int f = 0; f < static_cast<int>(fs.value.size()); ++f) {
      std::array<int, 3> ijk{f % fs.shape[0], (f / fs.shape[0]) % fs.shape[1],
                             f / (fs.shape[0] * fs.shape[1])};
      const int along = ijk[a];
      const int r = fs.row[f];
      std::array<int, 3> cm = ijk;
      cm[a] -= 1;
      const int c_minus = along >= 1 ? g.index(cm[0], cm[1], cm[2]) : -1;
      const int c_plus = along < g.count(a) ? g.index(ijk[0], ijk[1], ijk[2]) : -1;
      double area = 1.0;
      for (int b = 0; b < 3; ++b) {
        if (b != a) area *= h[b];
      }
      const double ef = r >= 0 ? fs.eps[r] : eps[c_minus >= 0 ? c_minus : c_plus];
      const double flux = ef * area * fs.value[f];
      visit(fs, c_minus, c_plus, r, ef, area, flux);
    }
  }
}

}  // namespace

// Pressure correction: Σ_f (ε A)²/a_P (δp_P − δp_nb) = −∇·(ε u*) − V ∂ε/∂t, then the face
// velocities corrected by δp.
void Fluid::Impl::project(const Grid& g, const std::vector<double>& eps,
                          const std::vector<double>& eps_old, double dt,
                          std::vector<double>& pressure) {
  const int n = g.cells();
  const double vol_c = g.cell_volume();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < n; ++c) rhs[c] = -vol_c * (eps[c] - eps_old[c]) / dt;
  triplets.clear();
  for_each_face_flux(
      faces, components, g, eps,
      [&](const FaceSet& fs, int c_minus, int c_plus, int r, double ef, double area, double flux) {
        if (c_minus >= 0) rhs[c_minus] -= flux;
        if (c_plus >= 0) rhs[c_plus] += flux;
        if (r < 0) return;
        const double coef = (ef * area) * (ef * area) / fs.diag[r];
        triplets.emplace_back(c_minus, c_minus, coef);
        if (c_plus >= 0) {
          triplets.emplace_back(c_plus, c_plus, coef);
          triplets.emplace_back(c_minus, c_plus, -coef);
          triplets.emplace_back(c_plus, c_minus, -coef);
        }
      });
  pressure_matrix.resize(n, n);
  pressure_matrix.setFromTriplets(triplets.begin(), triplets.end());
  if (!pattern_ready) {
    pressure_solver.analyzePattern(pressure_matrix);
    pattern_ready = true;
  }
  pressure_solver.factorize(pressure_matrix);
  const Eigen::VectorXd dp = pressure_solver.solve(rhs);
  for (int c = 0; c < n; ++c) pressure[c] += dp[c];
  for (int a = 0; a < components; ++a) {
    FaceSet& fs = faces[a];
    for (int r = 0; r < static_cast<int>(fs.face.size()); ++r) {
      const double dplus = fs.cell_plus[r] >= 0 ? dp[fs.cell_plus[r]] : 0.0;
      const double dminus = dp[fs.cell_minus[r]];
      fs.value[fs.face[r]] -= fs.eps[r] * fs.area[r] / fs.diag[r] * (dplus - dminus);
    }
  }
}

// The largest |∇·(εu) + ∂ε/∂t| V left after the projection, for the report.
double Fluid::Impl::residual_divergence(const Grid& g, const std::vector<double>& eps,
                                        const std::vector<double>& eps_old, double dt) const {
  const int n = g.cells();
  const double vol_c = g.cell_volume();
  std::vector<double> div(n, 0.0);
  for (int c = 0; c < n; ++c) div[c] = vol_c * (eps[c] - eps_old[c]) / dt;
  for_each_face_flux(
      faces, components, g, eps,
      [&](const FaceSet&, int c_minus, int c_plus, int, double, double, double flux) {
        if (c_minus >= 0) div[c_minus] += flux;
        if (c_plus >= 0) div[c_plus] -= flux;
      });
  double worst = 0.0;
  for (double d : div) worst = std::max(worst, std::abs(d));
  return worst;
}

FluidStepReport Fluid::step(double dt, const ExchangeFields& ex) {
  check_positive(dt, "fluid time step");
  Impl& m = *impl_;
  const Grid& g = grid_;
  StepConstants c;
  c.dt = dt;
  c.mu = params_.viscosity;
  c.rho = params_.density;
  c.vol_c = g.cell_volume();
  c.three_d = params_.model == FluidModel::k3d;
  c.friction = c.three_d ? 0.0 : 12.0 * c.mu / (params_.width * params_.width);
  c.h = g.spacing;
  c.outlet_pressure = params_.outlet_pressure;
  FluidStepReport report;
  for (auto& e : implicit_exchange_) e.assign(g.cells(), 0.0);

  // One implicit momentum solve per component (the predictor u*).
  Eigen::VectorXd rhs, guess;
  for (int a = 0; a < m.components; ++a) {
    FaceSet& fs = m.faces[a];
    const FaceExchange x = exchange_on_faces(fs, a, ex, eps_, c.vol_c);
    assemble_momentum(fs, x, c, pressure_, m.triplets, rhs, guess);
    const int nu = static_cast<int>(fs.face.size());
    SpMat A(nu, nu);
    A.setFromTriplets(m.triplets.begin(), m.triplets.end());
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-12);
    cg.compute(A);
    const Eigen::VectorXd sol = cg.solveWithGuess(rhs, guess);
    report.momentum_iterations += static_cast<int>(cg.iterations());
    apply_momentum(fs, a, x, c, sol, report, implicit_exchange_[a]);
  }

  m.project(g, eps_, eps_old_, dt, pressure_);
  report.max_divergence = m.residual_divergence(g, eps_, eps_old_, dt);
  eps_old_ = eps_;
  update_cell_fields();
  return report;
}

template <class Ar>
void Fluid::checkpoint_fields(Ar& ar) {
  ar.same("cells", static_cast<std::int64_t>(grid_.cells()), "fluid cells:");
  ar("params", params_);  // the inlet velocity may follow a schedule
  ar("eps", eps_);
  ar("eps_old", eps_old_);
  ar("pressure", pressure_);
  ar("cell_velocity", cell_velocity_);
  ar("cell_gradient", cell_gradient_);
  ar("cell_viscous", cell_viscous_);
  ar("implicit_exchange", implicit_exchange_);
  Impl& m = *impl_;
  for (int a = 0; a < m.components; ++a) {
    FaceSet& fs = m.faces[a];
    const std::string face = "faces" + std::to_string(a);
    const std::size_t nf = fs.value.size(), nu = fs.face.size();
    ar(face + ".value", fs.value);  // the face velocities: the fluid's state
    ar(face + ".eps", fs.eps);      // per unknown, as the last step left them
    ar(face + ".diag", fs.diag);
    ar(face + ".k", fs.k);
    if constexpr (Ar::loading()) {
      if (fs.value.size() != nf || fs.eps.size() != nu || fs.diag.size() != nu || fs.k.size() != nu)
        throw InputError("checkpoint: the fluid's face fields have the wrong size");
    }
  }
  // The pressure solver is factorised every step; its pattern analysis gives the same
  // ordering for the same matrix, so it is not stored.
  if constexpr (Ar::loading()) {
    const std::size_t n = static_cast<std::size_t>(grid_.cells());
    bool ok = eps_.size() == n && eps_old_.size() == n && pressure_.size() == n;
    for (int a = 0; a < 3; ++a)
      ok = ok && cell_velocity_[a].size() == n && cell_gradient_[a].size() == n &&
           cell_viscous_[a].size() == n && implicit_exchange_[a].size() == n;
    if (!ok) throw InputError("checkpoint: the fluid's cell fields have the wrong size");
  }
}
template void Fluid::checkpoint_fields(state::StateWriter&);
template void Fluid::checkpoint_fields(state::StateReader&);

void Fluid::update_cell_fields() {
  Impl& m = *impl_;
  const Grid& g = grid_;
  const double rho = params_.density;
  const double mu = params_.viscosity;
  const bool three_d = params_.model == FluidModel::k3d;
  // ∇·τ on each unknown face: the momentum equation's own diffusion stencil and wall friction
  // applied to the solved velocity, without ε (the particles' share of model A, docs/cfd.md).
  // In a steady clear fluid it equals the face's ∇p_d exactly, which is what makes a neutrally
  // buoyant grain feel no force but drag.
  const double friction = three_d ? 0.0 : 12.0 * mu / (params_.width * params_.width);
  for (int a = 0; a < m.components; ++a) {
    const FaceSet& fs = m.faces[a];
    const int nu = static_cast<int>(fs.face.size());
    auto& visc = m.face_viscous[a];
    visc.assign(nu, 0.0);
    for (int r = 0; r < nu; ++r) {
      const double u = fs.value[fs.face[r]];
      double sum = 0.0;
      diffusion_links(
          fs, r, g.spacing, three_d,
          [&](int fn, int, double area, double dist) {
            sum += mu * area / dist * (fs.value[fn] - u);
          },
          [&](double area, double dist) { sum -= mu * area / dist * u; });
      visc[r] = sum / fs.volume[r] - friction * u;
    }
  }
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const int c = g.index(i, j, k);
        const std::array<int, 3> ijk{i, j, k};
        for (int a = 0; a < 3; ++a) {
          cell_velocity_[a][c] = 0.0;
          cell_viscous_[a][c] = 0.0;
          cell_gradient_[a][c] = rho * params_.gravity[a];
          if (a >= m.components) {
            if (a == 2) cell_gradient_[a][c] = 0.0;  // depth-averaged: p is uniform across w
            continue;
          }
          const FaceSet& fs = m.faces[a];
          std::array<int, 3> up = ijk;
          up[a] += 1;
          const int f0 = fs.index(i, j, k), f1 = fs.index(up[0], up[1], up[2]);
          cell_velocity_[a][c] = 0.5 * (fs.value[f0] + fs.value[f1]);
          // Dynamic-pressure gradient and ∇·τ: mean of the two faces' values, one-sided at walls.
          double sum = 0.0, visc = 0.0;
          int count = 0;
          for (int f : {f0, f1}) {
            const int r = fs.row[f];
            if (r < 0) continue;
            visc += m.face_viscous[a][r];
            const double pm = pressure_[fs.cell_minus[r]];
            const double pp =
                fs.cell_plus[r] >= 0 ? pressure_[fs.cell_plus[r]] : params_.outlet_pressure;
            const double dist = fs.cell_plus[r] >= 0 ? g.spacing[a] : 0.5 * g.spacing[a];
            sum += (pp - pm) / dist;
            ++count;
          }
          if (count > 0) {
            cell_gradient_[a][c] += sum / count;
            cell_viscous_[a][c] = visc / count;
          }
        }
      }
    }
  }
}

FluidSample Fluid::sample(double x, double y, double z) const {
  const Stencil st = trilinear_stencil(grid_, x, y, z);
  FluidSample s;
  s.void_fraction = 0.0;
  for (int q = 0; q < st.size; ++q) {
    const int c = st.cell[q];
    const double w = st.weight[q];
    for (int a = 0; a < 3; ++a) {
      s.velocity[a] += w * cell_velocity_[a][c];
      s.pressure_gradient[a] += w * cell_gradient_[a][c];
      s.viscous_divergence[a] += w * cell_viscous_[a][c];
    }
    s.void_fraction += w * eps_[c];
  }
  return s;
}

std::vector<double> Fluid::cell_pressure() const {
  std::vector<double> p(pressure_);
  const Grid& g = grid_;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const double gr = params_.gravity[0] * (g.centre(0, i) - g.origin[0]) +
                          params_.gravity[1] * (g.centre(1, j) - g.origin[1]);
        p[g.index(i, j, k)] += params_.density * gr;
      }
    }
  }
  return p;
}

double Fluid::face_u(int i, int j, int k) const {
  const FaceSet& fs = impl_->faces[0];
  return fs.value[fs.index(i, j, k)];
}

double Fluid::face_flux_x(int i) const {
  const FaceSet& fs = impl_->faces[0];
  const Grid& g = grid_;
  double flux = 0.0;
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      const int c = g.index(std::min(i, g.nx - 1), j, k);
      flux += eps_[c] * fs.value[fs.index(i, j, k)];
    }
  }
  return flux / (g.ny * g.nz);
}

}  // namespace fracopt::cfd
