#include "fracopt/dem/system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "fracopt/dem/timestep.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"
#include "fracopt/physics/implicit_drag.hpp"

namespace fracopt::dem {

namespace ph = fracopt::physics;

System::System(Params params) : p_(params) {
  if (p_.threads < 1) p_.threads = 1;
  dt_ = choose_time_step(p_, p_.dt_radius, p_.dt_impact_speed).chosen_s;
  skin_ = p_.skin > 0 ? p_.skin : 0.25 * p_.max_radius;
  cell_ = 2.0 * p_.max_radius + skin_;
  for (int d = 0; d < 3; ++d)
    ncell_[d] = std::max(1, static_cast<int>(std::floor(p_.box[d] / cell_)));
  update_pair_constants();
  set_sleep(p_.sleep);
  for (int c = 0; c < 3; ++c) {
    hxi_[c] = Column<double>(40 + c);
    hroll_[c] = Column<double>(43 + c);
  }
  nb_j_ = Column<std::uint32_t>(46);
  old_j_ = Column<std::uint32_t>(100);
  for (int c = 0; c < 3; ++c) {
    old_hxi_[c] = Column<double>(101 + c);
    old_hroll_[c] = Column<double>(104 + c);
  }
  p_ratio_ = Column<double>(47);
  for (int c = 0; c < kAugChannels; ++c) aug_[c] = Column<double>(107 + c);
  size_block_buffers();
}

void System::size_block_buffers() {
  const std::size_t nb = std::max<std::size_t>(1, block_.empty() ? 1 : block_.size() - 1);
  // Scratch is per thread (a call's temporaries), buffers per block (read by later blocks).
  if (scratch_.size() < static_cast<std::size_t>(p_.threads)) scratch_.resize(p_.threads);
  if (wake_foreign_.size() < nb) wake_foreign_.resize(nb);
  for (std::size_t b = foreign_.size(); b < nb; ++b) {
    foreign_.emplace_back();
    for (int c = 0; c < 6; ++c) foreign_[b][c] = Column<double>(48 + 6 * b + c);
  }
  for (std::size_t b = foreign_aug_.size(); b < nb; ++b) {
    foreign_aug_.emplace_back();
    for (int c = 0; c < kAugChannels; ++c)
      foreign_aug_[b][c] = Column<double>(200 + kAugChannels * b + c);
  }
}

void System::update_pair_constants() {
  const auto& a = p_.particle;
  const auto& w = p_.wall;
  law_pp_ = ph::contact_law_constants(
      ph::effective_youngs(a.youngs, a.poisson, a.youngs, a.poisson),
      ph::effective_shear(a.youngs, a.poisson, a.youngs, a.poisson), p_.pp.restitution,
      p_.pp.static_friction, p_.pp.rolling_friction, dt_);
  law_pw_ = ph::contact_law_constants(
      ph::effective_youngs(a.youngs, a.poisson, w.youngs, w.poisson),
      ph::effective_shear(a.youngs, a.poisson, w.youngs, w.poisson), p_.pw.restitution,
      p_.pw.static_friction, p_.pw.rolling_friction, dt_);
}

std::uint64_t System::add_particle(const ParticleInit& p) {
  if (!(p.radius > 0) || p.radius > p_.max_radius * (1 + 1e-12))
    throw std::invalid_argument("dem: particle radius must be in (0, max_radius]");
  const std::uint64_t id = next_id_++;
  pa_.append(p, id, p_.particle_density);
  const double r = p_.adhesion.softening ? ph::penetration_ratio(p_.adhesion.law, p.age_s) : 1.0;
  p_ratio_.push_back(r);
  stale_ = true;
  return id;
}

void System::remove_particles(std::vector<std::uint32_t> indices) {
  if (indices.empty()) return;
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  rebuild(&indices);
}

void System::set_sleep(const Sleep& sleep) {
  // A wake threshold below its sleep threshold would wake a grain on the very motion it was put
  // to sleep with; the force unit divides by the dwell.
  if (sleep.enabled && !(sleep.speed > 0.0 && sleep.dwell_s > 0.0 && sleep.force_change >= 0.0 &&
                         sleep.hysteresis >= 1.0))
    throw std::invalid_argument(
        "dem: sleeping needs speed > 0, dwell_s > 0, force_change >= 0 and hysteresis >= 1");
  p_.sleep = sleep;
  dwell_steps_ = static_cast<std::uint32_t>(std::max(1.0, std::ceil(sleep.dwell_s / dt_ - 1e-9)));
  sleep_rebase_ = true;
  if (sleep.enabled) return;
  for (std::size_t i = 0, n = pa_.size(); i < n; ++i) {
    if (pa_.sleeping[i] == kAsleep) {
      pa_.sleeping[i] = kAwake;
      ++wakes_;
    }
    pa_.quiet_steps[i] = 0;
    pa_.restless[i] = 0;
  }
}

std::size_t System::asleep_count() const {
  std::size_t c = 0;
  for (std::size_t i = 0, n = pa_.size(); i < n; ++i) c += pa_.sleeping[i] == kAsleep ? 1 : 0;
  return c;
}

std::size_t System::leaving_count() const {
  return parked_.size();
}

void System::refresh_softening() {
  const std::size_t n = pa_.size();
  p_ratio_.resize(n);
  if (!p_.adhesion.softening) {
    p_ratio_.fill(1.0);
    return;
  }
  // A pow per particle every softening_update_steps: on the paper's slot worth threading.
  const int nb = std::max(1, std::min(p_.threads, static_cast<int>(n / 4096) + 1));
  double* pr = p_ratio_.data();
  const double* age = pa_.age.data();
#pragma omp parallel for num_threads(nb) schedule(static)
  for (std::size_t i = 0; i < n; ++i) pr[i] = ph::penetration_ratio(p_.adhesion.law, age[i]);
}

void System::step() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const double rebuild_before = times_.rebuild_s;
  if (stale_ || need_rebuild_) rebuild(nullptr);
  if (p_.adhesion.enabled && p_.adhesion.softening && p_.softening_update_steps > 0 &&
      steps_ % static_cast<std::uint64_t>(p_.softening_update_steps) == 0)
    refresh_softening();
  if (!coupling_ && steps_ % 1000 == 0) check_coupling_arrays_zero();
  const auto t1 = Clock::now();
  forces_and_integrate();
  const auto t2 = Clock::now();
  time_ += dt_;
  ++steps_;
  remove_outside();
  if (has_injector_) inject();
  const auto t3 = Clock::now();
  times_.forces_s += std::chrono::duration<double>(t2 - t1).count();
  // rebuild() timed itself; what it took inside this step is not counted twice.
  times_.other_s += std::chrono::duration<double>((t1 - t0) + (t3 - t2)).count() -
                    (times_.rebuild_s - rebuild_before);
}

namespace {

// Implicit damping's update (Params::implicit_damping, docs/dem.md "Implicit contact damping"):
// the velocity and spin changes dv, dω the explicit update would make are replaced by the
// solution of (M + G) [dv'; dω'] = M [dv; dω], M the grain's mass and inertia and G its block
// of its contacts' dashpots (System::aug_): [[S_t I + W, [b×]], [−[b×], S_r I]]. The spin is
// eliminated, dω' = (dω + b × dv' / I) / (1 + S_r / I), leaving a symmetric 3 × 3 for dv' (its
// Schur complement over m), solved by its adjugate. The drag impulse J is divided by the same
// 3 × 3 (the fluid gets the impulse the grain felt). A grain touching nothing has G = 0: dv, dω
// and J come out unchanged to the last bit.
struct BlockStep {
  double c00, c01, c02, c11, c12, c22, inv_det;
  double bm0, bm1, bm2;  // b / m
  double bi0, bi1, bi2;  // b / I
  double inv_c;          // 1 / (1 + S_r / I)
  BlockStep(const double* const* au, std::size_t i, double m, double inertia) {
    const double inv_m = 1.0 / m, inv_i = 1.0 / inertia;
    inv_c = 1.0 / (1.0 + au[10][i] * inv_i);
    const double b0 = au[7][i], b1 = au[8][i], b2 = au[9][i];
    bm0 = b0 * inv_m, bm1 = b1 * inv_m, bm2 = b2 * inv_m;
    bi0 = b0 * inv_i, bi1 = b1 * inv_i, bi2 = b2 * inv_i;
    // (1 + S_t/m) I + W/m + (b bᵀ − |b|² I) / (m I (1 + S_r/I))
    const double qs = inv_c;  // q qᵀ = (b/m)(b/I)ᵀ · inv_c
    const double q00 = bm0 * bi0 * qs, q11 = bm1 * bi1 * qs, q22 = bm2 * bi2 * qs;
    const double d = 1.0 + au[0][i] * inv_m - (q00 + q11 + q22);
    const double m00 = d + au[1][i] * inv_m + q00;
    const double m11 = d + au[2][i] * inv_m + q11;
    const double m22 = d + au[3][i] * inv_m + q22;
    const double xy = au[4][i] * inv_m + bm0 * bi1 * qs;
    const double xz = au[5][i] * inv_m + bm0 * bi2 * qs;
    const double yz = au[6][i] * inv_m + bm1 * bi2 * qs;
    c00 = m11 * m22 - yz * yz;
    c01 = xz * yz - xy * m22;
    c02 = xy * yz - xz * m11;
    c11 = m00 * m22 - xz * xz;
    c12 = xy * xz - m00 * yz;
    c22 = m00 * m11 - xy * xy;
    inv_det = 1.0 / (m00 * c00 + xy * c01 + xz * c02);
  }
  void solve(double& v0, double& v1, double& v2) const {
    const double a = (c00 * v0 + c01 * v1 + c02 * v2) * inv_det;
    const double b = (c01 * v0 + c11 * v1 + c12 * v2) * inv_det;
    const double c = (c02 * v0 + c12 * v1 + c22 * v2) * inv_det;
    v0 = a;
    v1 = b;
    v2 = c;
  }
  // dv, dω: the explicit changes in, the implicit ones out.
  void step(double& v0, double& v1, double& v2, double& w0, double& w1, double& w2) const {
    v0 -= (bm1 * w2 - bm2 * w1) * inv_c;
    v1 -= (bm2 * w0 - bm0 * w2) * inv_c;
    v2 -= (bm0 * w1 - bm1 * w0) * inv_c;
    solve(v0, v1, v2);
    w0 = (w0 + (bi1 * v2 - bi2 * v1)) * inv_c;
    w1 = (w1 + (bi2 * v0 - bi0 * v2)) * inv_c;
    w2 = (w2 + (bi0 * v1 - bi1 * v0)) * inv_c;
  }
};

}  // namespace

bool System::integrate_block(std::uint32_t i0, std::uint32_t i1) {
  return p_.implicit_damping ? integrate_block_as<true>(i0, i1) : integrate_block_as<false>(i0, i1);
}

template <bool kImplicit>
bool System::integrate_block_as(std::uint32_t i0, std::uint32_t i1) {
  const double dt = dt_;
  const double gx = p_.gravity[0], gy = p_.gravity[1], gz = p_.gravity[2];
  const double half_skin2 = 0.25 * skin_ * skin_;
  double* x = pa_.x.data();
  double* y = pa_.y.data();
  double* z = pa_.z.data();
  double* vx = pa_.vx.data();
  double* vy = pa_.vy.data();
  double* vz = pa_.vz.data();
  double* wx = pa_.wx.data();
  double* wy = pa_.wy.data();
  double* wz = pa_.wz.data();
  const double* fx = pa_.fx.data();
  const double* fy = pa_.fy.data();
  const double* fz = pa_.fz.data();
  const double* tx = pa_.tx.data();
  const double* ty = pa_.ty.data();
  const double* tz = pa_.tz.data();
  const double* m = pa_.mass.data();
  const double* rad = pa_.radius.data();
  const double* k = pa_.drag_k.data();
  const double* ux = pa_.ufx.data();
  const double* uy = pa_.ufy.data();
  const double* uz = pa_.ufz.data();
  const double* ex = pa_.fext_x.data();
  const double* ey = pa_.fext_y.data();
  const double* ez = pa_.fext_z.data();
  double* age = pa_.age.data();
  const std::uint8_t* sleep = pa_.sleeping.data();
  const double* xr = pa_.x_ref.data();
  const double* yr = pa_.y_ref.data();
  const double* zr = pa_.z_ref.data();
  double* jx = pa_.jx.data();  // NOLINT
  double* jy = pa_.jy.data();
  double* jz = pa_.jz.data();
  const double* au[kAugChannels] = {};
  if constexpr (kImplicit)
    for (int c = 0; c < kAugChannels; ++c) au[c] = aug_[c].data();
  int moved = 0;
  if (coupling_) {
    // The relaxation factor only changes with drag_k (once per fluid step): one expm1 per
    // particle and fluid step, and the update below has no library call left to vectorise over.
    double* relax = pa_.drag_relax.data();
    double* relax_k = pa_.drag_relax_k.data();
    for (std::uint32_t i = i0; i < i1; ++i) {
      if (k[i] != relax_k[i]) {
        relax_k[i] = k[i];
        relax[i] = ph::drag_relaxation(k[i], m[i], dt).relax;
      }
    }
    // physics::implicit_drag_velocity written out with selects (bit-identical to it): the k → 0
    // limit below a = 1e-12; sleepers are held at rest and give the fluid no impulse.
#pragma omp simd reduction(| : moved)
    for (std::size_t i = i0; i < i1; ++i) {
      age[i] += dt;
      const bool awake = sleep[i] == 0;
      const double mi = m[i], ki = k[i], ri = relax[i];
      const double Fx = fx[i] + mi * gx + ex[i];
      const double Fy = fy[i] + mi * gy + ey[i];
      const double Fz = fz[i] + mi * gz + ez[i];
      const bool free = ki * dt / mi < 1e-12;
      const double v0x = vx[i], v0y = vy[i], v0z = vz[i];
      double fx1 = free ? v0x + Fx * dt / mi : v0x + (ux[i] + Fx / ki - v0x) * ri;
      double fy1 = free ? v0y + Fy * dt / mi : v0y + (uy[i] + Fy / ki - v0y) * ri;
      double fz1 = free ? v0z + Fz * dt / mi : v0z + (uz[i] + Fz / ki - v0z) * ri;
      double dj0 = mi * (fx1 - v0x) - Fx * dt;
      double dj1 = mi * (fy1 - v0y) - Fy * dt;
      double dj2 = mi * (fz1 - v0z) - Fz * dt;
      const double inertia = 0.4 * mi * rad[i] * rad[i];
      const double inv_i = dt / inertia;
      double dw0 = tx[i] * inv_i, dw1 = ty[i] * inv_i, dw2 = tz[i] * inv_i;
      if constexpr (kImplicit) {
        const BlockStep G(au, i, mi, inertia);
        double d0 = fx1 - v0x, d1 = fy1 - v0y, d2 = fz1 - v0z;
        G.step(d0, d1, d2, dw0, dw1, dw2);
        G.solve(dj0, dj1, dj2);
        fx1 = v0x + d0;
        fy1 = v0y + d1;
        fz1 = v0z + d2;
      }
      const double v1x = awake ? fx1 : 0.0;
      const double v1y = awake ? fy1 : 0.0;
      const double v1z = awake ? fz1 : 0.0;
      // A sleeper (kAsleep) at rest feels the drag k u_f, which the bed under it carries: that
      // impulse goes to the fluid as an awake grain at rest would give it. Parked grains give none.
      const double slept = sleep[i] == kAsleep ? ki * dt : 0.0;
      jx[i] += awake ? dj0 : slept * ux[i];
      jy[i] += awake ? dj1 : slept * uy[i];
      jz[i] += awake ? dj2 : slept * uz[i];
      vx[i] = v1x;
      vy[i] = v1y;
      vz[i] = v1z;
      x[i] += awake ? v1x * dt : 0.0;
      y[i] += awake ? v1y * dt : 0.0;
      z[i] += awake ? v1z * dt : 0.0;
      wx[i] = awake ? wx[i] + dw0 : 0.0;
      wy[i] = awake ? wy[i] + dw1 : 0.0;
      wz[i] = awake ? wz[i] + dw2 : 0.0;
      const double dx = x[i] - xr[i], dy = y[i] - yr[i], dz = z[i] - zr[i];
      moved |= (dx * dx + dy * dy + dz * dz > half_skin2) ? 1 : 0;
    }
  } else {
    // Dry: the same update with k = 0, u = 0, f_ext = 0 (implicit_drag_velocity's k → 0 limit).
    // A 64-bit index: with a 32-bit one GCC does not vectorise the byte load of `sleep`.
#pragma omp simd reduction(| : moved)
    for (std::size_t i = i0; i < i1; ++i) {
      age[i] += dt;
      const double mi = m[i];
      const double awake = sleep[i] ? 0.0 : 1.0;
      // implicit_drag_velocity's k = 0 branch written out: the call keeps its expm1 branch
      // (0·dt/m is not folded), which stopped this loop from vectorising.
      double d0 = (fx[i] + mi * gx) * dt / mi;
      double d1 = (fy[i] + mi * gy) * dt / mi;
      double d2 = (fz[i] + mi * gz) * dt / mi;
      const double inertia = 0.4 * mi * rad[i] * rad[i];
      const double inv_i = awake * dt / inertia;
      double dw0 = tx[i] * inv_i, dw1 = ty[i] * inv_i, dw2 = tz[i] * inv_i;
      if constexpr (kImplicit) {
        const BlockStep G(au, i, mi, inertia);
        G.step(d0, d1, d2, dw0, dw1, dw2);
        dw0 *= awake;  // a sleeper's dv feeds no spin
        dw1 *= awake;
        dw2 *= awake;
      }
      const double v1x = awake * (vx[i] + d0);
      const double v1y = awake * (vy[i] + d1);
      const double v1z = awake * (vz[i] + d2);
      vx[i] = v1x;
      vy[i] = v1y;
      vz[i] = v1z;
      x[i] += v1x * dt;
      y[i] += v1y * dt;
      z[i] += v1z * dt;
      wx[i] = awake * wx[i] + dw0;
      wy[i] = awake * wy[i] + dw1;
      wz[i] = awake * wz[i] + dw2;
      const double dx = x[i] - xr[i], dy = y[i] - yr[i], dz = z[i] - zr[i];
      moved |= (dx * dx + dy * dy + dz * dz > half_skin2) ? 1 : 0;
    }
  }
  return moved != 0;
}

void System::sleep_block(std::uint32_t i0, std::uint32_t i1, std::uint64_t& slept,
                         std::uint64_t& woken) {
  const Sleep& sp = p_.sleep;
  const double gx = p_.gravity[0], gy = p_.gravity[1], gz = p_.gravity[2];
  const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
  const double vw = sp.wake_speed();
  const double vs2 = sp.speed * sp.speed, vw2 = vw * vw;
  const double aw2 = sp.wake_accel * g * sp.wake_accel * g;
  std::uint8_t* st = pa_.sleeping.data();
  std::uint8_t* restless = pa_.restless.data();
  std::uint32_t* quiet = pa_.quiet_steps.data();
  double* v[3] = {pa_.vx.data(), pa_.vy.data(), pa_.vz.data()};
  double* pos[3] = {pa_.x.data(), pa_.y.data(), pa_.z.data()};
  double* w[3] = {pa_.wx.data(), pa_.wy.data(), pa_.wz.data()};
  const double* f[3] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data()};
  double* fref[3] = {pa_.fref_x.data(), pa_.fref_y.data(), pa_.fref_z.data()};
  double* flref[3] = {pa_.flref_x.data(), pa_.flref_y.data(), pa_.flref_z.data()};
  const double* uf[3] = {pa_.ufx.data(), pa_.ufy.data(), pa_.ufz.data()};
  const double* ext[3] = {pa_.fext_x.data(), pa_.fext_y.data(), pa_.fext_z.data()};
  const double* k = pa_.drag_k.data();
  const double* m = pa_.mass.data();
  const double* rad = pa_.radius.data();
  const auto norm2 = [](double a, double b, double c) { return a * a + b * b + c * c; };
  for (std::uint32_t i = i0; i < i1; ++i) {
    if (st[i] == kHeld) {
      restless[i] = 0;
      continue;
    }
    const double fs = sp.sleep_force(m[i], g), fw = sp.hysteresis * fs;
    const double fi[3] = {f[0][i], f[1][i], f[2][i]};
    const double df2 = norm2(fi[0] - fref[0][i], fi[1] - fref[1][i], fi[2] - fref[2][i]);
    // The fluid force on the grain at rest, drag_k u_f + f_ext (zero in dry scenes).
    double fl[3] = {0.0, 0.0, 0.0};
    if (coupling_)
      for (int c = 0; c < 3; ++c) fl[c] = k[i] * uf[c][i] + ext[c][i];
    if (st[i] == kAsleep) {
      // Only the pairs with awake partners are evaluated on a sleeper: their force changes only
      // when such a partner moves. After a step in which grains fell asleep or woke, the set of
      // evaluated pairs changed and the reference is taken again.
      bool wake = wake_[i] != 0;
      if (sleep_rebase_) {
        for (int c = 0; c < 3; ++c) fref[c][i] = fi[c];
      } else {
        wake |= df2 > fw * fw;
      }
      if (coupling_) {
        const double mg = m[i] * g;
        const double dl2 = norm2(fl[0] - flref[0][i], fl[1] - flref[1][i], fl[2] - flref[2][i]);
        wake |= dl2 > sp.drag_fraction * mg * sp.drag_fraction * mg;
      }
      restless[i] = 0;
      if (wake) {
        // Integrated from the next step on, with every pair evaluated. This step it was held:
        // it resting in balance with the references, what it missed is the step of the force
        // change since (contacts of awake partners, fluid), symplectic Euler from rest. Without
        // it a grain woken by a neighbour's push answers one step late (docs/dem.md).
        for (int c = 0; c < 3; ++c) {
          const double dF = (fi[c] - fref[c][i]) + (coupling_ ? fl[c] - flref[c][i] : 0.0);
          v[c][i] = dF * dt_ / m[i];
          pos[c][i] += v[c][i] * dt_;
          fref[c][i] = fi[c];
        }
        st[i] = kAwake;
        quiet[i] = 0;
        ++woken;
      }
      continue;
    }
    const double v2 = norm2(v[0][i], v[1][i], v[2][i]);
    const double wr2 = norm2(w[0][i], w[1][i], w[2][i]) * rad[i] * rad[i];
    // Net force: contacts, weight and, coupled, the fluid's drag at the new velocity.
    double a[3] = {fi[0] + m[i] * gx, fi[1] + m[i] * gy, fi[2] + m[i] * gz};
    if (coupling_)
      for (int c = 0; c < 3; ++c) a[c] += fl[c] - k[i] * v[c][i];
    const double a2 = norm2(a[0], a[1], a[2]) / (m[i] * m[i]);
    // Spin is left out: a grain resting on one contact can spin about its normal for ever
    // (nothing resists twisting), and what its spin does to a sleeper it touches goes through
    // the tangential spring, a change of contact force that the sleeper's own test sees.
    // Restless also needs more than the force that wakes a sleeper: a grain just woken by a
    // force change carries about that much imbalance, and with a bar below it every force wake
    // would make the woken grain restless and wake its sleeping neighbours, and theirs — a
    // cascade through an adhesive bed (measured: docs/profile.md "Sleeping"). Under the weight
    // rule and on scenes with a small F_v the bar is wake_accel |g| as before.
    const double aw = std::max(aw2, fw * fw / (m[i] * m[i]));
    restless[i] = (v2 > vw2 || a2 > aw) ? 1 : 0;
    const bool still = v2 < vs2 && wr2 < vs2 && df2 < fs * fs;
    if (!still) {
      quiet[i] = 0;
      for (int c = 0; c < 3; ++c) fref[c][i] = fi[c];
      continue;
    }
    if (++quiet[i] < dwell_steps_) continue;
    st[i] = kAsleep;
    quiet[i] = 0;
    restless[i] = 0;
    for (int c = 0; c < 3; ++c) {
      v[c][i] = 0.0;
      w[c][i] = 0.0;
      flref[c][i] = fl[c];
    }
    ++slept;
  }
}

void System::check_coupling_arrays_zero() const {
  const std::size_t n = pa_.size();
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    acc += std::fabs(pa_.drag_k[i]) + std::fabs(pa_.fext_x[i]) + std::fabs(pa_.fext_y[i]) +
           std::fabs(pa_.fext_z[i]);
  if (acc != 0.0)
    throw std::logic_error(
        "dem::System: coupling arrays are set but set_coupling(true) was not called");
}

void System::watch_outlets() {
  outlet_watch_.clear();
  const double half_skin = 0.5 * skin_;
  const std::size_t n = pa_.size();
  const double* ref[3] = {pa_.x_ref.data(), pa_.y_ref.data(), pa_.z_ref.data()};
  for (std::size_t i = 0; i < n; ++i) {
    for (int f = 0; f < 6; ++f) {
      if (!p_.open[f]) continue;
      const int d = f / 2;
      const double c = ref[d][i];
      if ((f % 2 == 0) ? c <= half_skin : c >= p_.box[d] - half_skin) {
        outlet_watch_.push_back(static_cast<std::uint32_t>(i));
        break;
      }
    }
  }
}

void System::remove_outside() {
  bool any_open = false;
  for (bool o : p_.open) any_open |= o;
  if (!any_open) return;
  parked_flag_.resize(pa_.size(), 0);
  const auto check = [&](std::size_t i) {
    if (parked_flag_[i]) return;
    const double c[3] = {pa_.x[i], pa_.y[i], pa_.z[i]};
    for (int f = 0; f < 6; ++f) {
      if (!p_.open[f]) continue;
      const int d = f / 2;
      const bool out = (f % 2 == 0) ? c[d] < 0.0 : c[d] > p_.box[d];
      if (out) {
        ++flow_.exited[f];
        park(static_cast<std::uint32_t>(i), f);
        return;
      }
    }
  };
  // Until a particle has moved half the skin from where the last build saw it (which sets
  // need_rebuild_), it can only have crossed an open face if the build saw it within half the
  // skin of that face: the watch list. Any other step scans everyone, so the particles that
  // leave are exactly those of a full scan, in the same order.
  if (stale_ || need_rebuild_) {
    if (any_outside()) {
      for (std::size_t i = 0, n = pa_.size(); i < n; ++i) check(i);
    }
  } else {
    for (std::uint32_t i : outlet_watch_) check(i);
  }
}

bool System::any_outside() const {
  // Branch-free over everyone (the full scan's common answer is "nobody"), the parked excepted.
  const std::size_t n = pa_.size();
  const double* c[3] = {pa_.x.data(), pa_.y.data(), pa_.z.data()};
  const std::uint8_t* parked = parked_flag_.data();
  int any = 0;
  for (int f = 0; f < 6; ++f) {
    if (!p_.open[f]) continue;
    const double* pd = c[f / 2];
    const double box = p_.box[f / 2];
    const bool lower = f % 2 == 0;
#pragma omp simd reduction(| : any)
    for (std::size_t i = 0; i < n; ++i) {
      const bool out = lower ? pd[i] < 0.0 : pd[i] > box;
      any |= (out && parked[i] == 0) ? 1 : 0;
    }
  }
  return any != 0;
}

void System::park(std::uint32_t i, int face) {
  // Out of every contact: one metre beyond the face it left by, its own slot along that axis so
  // that two parked grains never touch each other, the box's middle along the other two axes so
  // that it touches no wall. Held at rest (sleeping) and at its build reference (no skin
  // trigger), it costs nothing until the next build drops it.
  parked_.push_back(i);
  parked_flag_[i] = 1;
  const int d = face / 2;
  double pos[3] = {0.5 * p_.box[0], 0.5 * p_.box[1], 0.5 * p_.box[2]};
  const double beyond = 1.0 + 4.0 * p_.max_radius * static_cast<double>(parked_.size());
  pos[d] = face % 2 == 0 ? -beyond : p_.box[d] + beyond;
  pa_.x[i] = pa_.x_ref[i] = pos[0];
  pa_.y[i] = pa_.y_ref[i] = pos[1];
  pa_.z[i] = pa_.z_ref[i] = pos[2];
  pa_.vx[i] = pa_.vy[i] = pa_.vz[i] = 0.0;
  pa_.wx[i] = pa_.wy[i] = pa_.wz[i] = 0.0;
  pa_.sleeping[i] = kHeld;
}

void System::flush_removals() {
  if (parked_.empty()) return;
  rebuild(nullptr);
}

}  // namespace fracopt::dem
