// The force loop: particle–particle contacts over the half neighbour list, then the walls.
#include <algorithm>
#include <cmath>

#include <omp.h>

#include "fracopt/dem/system.hpp"
#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"
#include "fracopt/physics/rolling.hpp"

namespace fracopt::dem {

namespace ph = fracopt::physics;

namespace {

inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

void System::forces_and_integrate() {
  const std::size_t n = pa_.size();
  const int nt = p_.threads;
  const double dt = dt_;
  const double* x = pa_.x.data();
  const double* y = pa_.y.data();
  const double* z = pa_.z.data();
  const double* vx = pa_.vx.data();
  const double* vy = pa_.vy.data();
  const double* vz = pa_.vz.data();
  const double* wx = pa_.wx.data();
  const double* wy = pa_.wy.data();
  const double* wz = pa_.wz.data();
  const double* rad = pa_.radius.data();
  const double* mass = pa_.mass.data();
  const double* pr = p_ratio_.data();
  double* F[6] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(),
                  pa_.tx.data(), pa_.ty.data(), pa_.tz.data()};
  const std::uint32_t* nbs = nb_start_.data();
  const std::uint32_t* nbj = nb_j_.data();
  double* h0 = hxi_[0].data();
  double* h1 = hxi_[1].data();
  double* h2 = hxi_[2].data();
  double* r0 = hroll_[0].data();
  double* r1 = hroll_[1].data();
  double* r2h = hroll_[2].data();
  const bool epsd2 = p_.rolling == ph::RollingModel::kEpsd2;
  const bool cdt = p_.rolling == ph::RollingModel::kCdt;
  const bool adh = p_.adhesion.enabled && p_.adhesion.k > 0;
  const bool adh_wall = adh && p_.adhesion.wall;
  const bool lens = p_.adhesion.area == ph::AdhesionArea::kSjkrLens;
  const double K = p_.adhesion.k;
  const double mu_pp = p_.pp.static_friction, mur_pp = p_.pp.rolling_friction;
  const double mu_pw = p_.pw.static_friction, mur_pw = p_.pw.rolling_friction;
  std::size_t contacts = 0, wall_contacts = 0;
  std::uint8_t* wtouch = pa_.wall_touch.data();
  bool solid[6];
  for (int f = 0; f < 6; ++f) solid[f] = !p_.open[f];
  double max_ov = 0.0;
  // cdt / no rolling: the vectorised pair path; epsd2 (rolling history) keeps the scalar loop.
  const bool fast = !epsd2;

  int moved = 0;
#pragma omp parallel num_threads(nt) reduction(+ : contacts, wall_contacts) reduction(max : max_ov) \
    reduction(| : moved)
  {
    for (int b0 = 0; b0 < nt; b0 += omp_get_num_threads()) {
      // One block per thread; a smaller team than asked walks the blocks in turn.
      const int t = b0 + omp_get_thread_num();
      if (t >= nt) continue;
      const std::uint32_t i0 = block_[t], i1 = block_[t + 1];
      const std::uint32_t reach = block_reach_[t];
      for (int c = 0; c < 6; ++c) std::fill(F[c] + i0, F[c] + i1, 0.0);
      double* G[6];
      for (int c = 0; c < 6; ++c) {
        G[c] = foreign_[t][c].data();
        if (reach > i1) std::fill(G[c] + i1, G[c] + reach, 0.0);
      }
      if (fast) {
        std::size_t c_local = 0;
        double ov_local = 0.0;
        pair_forces_fast(t, i0, i1, G, c_local, ov_local);
        contacts += c_local;
        max_ov = std::max(max_ov, ov_local);
        std::size_t w_local = 0;
        if (wall_forces_fast(t, i0, i1, w_local, ov_local)) {
          wall_contacts += w_local;
          max_ov = std::max(max_ov, ov_local);
          continue;
        }
      }
      for (std::uint32_t i = i0; i < i1; ++i) {
        const double xi = x[i], yi = y[i], zi = z[i], ri = rad[i], mi = mass[i];
        const double wi[3] = {wx[i], wy[i], wz[i]};
        double fi[3] = {0, 0, 0}, ti[3] = {0, 0, 0};
        const std::uint32_t k_end = fast ? nbs[i] : nbs[i + 1];
        for (std::uint32_t k = nbs[i]; k < k_end; ++k) {
          const std::uint32_t j = nbj[k];
          const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
          const double rsq = dx * dx + dy * dy + dz * dz;
          const double rj = rad[j];
          const double rs = ri + rj;
          if (rsq >= rs * rs) {
            h0[k] = h1[k] = h2[k] = 0.0;
            if (epsd2) r0[k] = r1[k] = r2h[k] = 0.0;
            continue;
          }
          ++contacts;
          const double r = std::sqrt(rsq);
          const double inv_r = 1.0 / r;
          const double en[3] = {dx * inv_r, dy * inv_r, dz * inv_r};
          const double delta = rs - r;
          const double mj = mass[j];
          const double r_star = ri * rj / rs;
          const double m_star = mi * mj / (mi + mj);
          max_ov = std::max(max_ov, delta / std::min(ri, rj));
          const ph::HertzContact hc =
              ph::hertz_mindlin(e_pp_, g_pp_, r_star, m_star, beta_pp_, delta);
          const double vr[3] = {vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]};
          const double vn = vr[0] * en[0] + vr[1] * en[1] + vr[2] * en[2];
          const double cri = ri - 0.5 * delta, crj = rj - 0.5 * delta;
          const double wj[3] = {wx[j], wy[j], wz[j]};
          const double wc[3] = {cri * wi[0] + crj * wj[0], cri * wi[1] + crj * wj[1],
                                cri * wi[2] + crj * wj[2]};
          double wce[3];
          cross(wc, en, wce);
          const double vt[3] = {vr[0] - vn * en[0] - wce[0], vr[1] - vn * en[1] - wce[1],
                                vr[2] - vn * en[2] - wce[2]};
          const double fn = ph::hertz_normal_force(hc, delta, vn);
          double xs[3] = {h0[k] + vt[0] * dt, h1[k] + vt[1] * dt, h2[k] + vt[2] * dt};
          const double xsn = xs[0] * en[0] + xs[1] * en[1] + xs[2] * en[2];
          xs[0] -= xsn * en[0];
          xs[1] -= xsn * en[1];
          xs[2] -= xsn * en[2];
          double ft[3];
          ph::tangential_force(hc, xs, vt, std::fabs(fn), mu_pp, ft);
          h0[k] = xs[0];
          h1[k] = xs[1];
          h2[k] = xs[2];
          double fa = 0.0;
          if (adh) {
            const double area =
                lens ? ph::sjkr_lens_area(ri, rj, r) : ph::paper_adhesion_area(r_star, delta);
            fa = K * area * 0.5 * (pr[i] + pr[j]);
          }
          const double fnt = fn - fa;
          const double f[3] = {fnt * en[0] + ft[0], fnt * en[1] + ft[1], fnt * en[2] + ft[2]};
          double tq[3];
          cross(en, ft, tq);
          double ti_c[3] = {-cri * tq[0], -cri * tq[1], -cri * tq[2]};
          double tj_c[3] = {-crj * tq[0], -crj * tq[1], -crj * tq[2]};
          if (cdt || epsd2) {
            const double wr[3] = {wi[0] - wj[0], wi[1] - wj[1], wi[2] - wj[2]};
            double mr[3];
            if (cdt) {
              ph::cdt_torque(wr, en, hc.kn * delta, mur_pp, r_star, mr);
            } else {
              double hr[3] = {r0[k], r1[k], r2h[k]};
              ph::epsd2_torque(hr, wr, en, hc.kt, std::fabs(fn), mur_pp, r_star, dt, mr);
              r0[k] = hr[0];
              r1[k] = hr[1];
              r2h[k] = hr[2];
            }
            for (int c = 0; c < 3; ++c) {
              ti_c[c] += mr[c];
              tj_c[c] -= mr[c];
            }
          }
          for (int c = 0; c < 3; ++c) {
            fi[c] += f[c];
            ti[c] += ti_c[c];
          }
          double** dst = j < i1 ? F : G;
          dst[0][j] -= f[0];
          dst[1][j] -= f[1];
          dst[2][j] -= f[2];
          dst[3][j] += tj_c[0];
          dst[4][j] += tj_c[1];
          dst[5][j] += tj_c[2];
        }
        // Walls: planes of the box, R* = R_i, m* = m_i.
        const double pos[3] = {xi, yi, zi};
        const double vi[3] = {vx[i], vy[i], vz[i]};
        const std::uint8_t was = wtouch[i];
        std::uint8_t now = 0;
        for (int face = 0; face < 6; ++face) {
          if (!solid[face]) continue;
          const int d = face / 2;
          const double sgn = (face % 2 == 0) ? 1.0 : -1.0;
          const double dist = (face % 2 == 0) ? pos[d] : p_.box[d] - pos[d];
          const double delta = ri - dist;
          if (delta <= 0.0) {
            if (was & (1u << face)) {
              for (int c = 0; c < 3; ++c) {
                pa_.wall_xi[face][c][i] = 0.0;
                if (epsd2) pa_.wall_roll[face][c][i] = 0.0;
              }
            }
            continue;
          }
          now |= static_cast<std::uint8_t>(1u << face);
          double* wh[3] = {pa_.wall_xi[face][0].data(), pa_.wall_xi[face][1].data(),
                           pa_.wall_xi[face][2].data()};
          ++wall_contacts;
          max_ov = std::max(max_ov, delta / ri);
          double en[3] = {0, 0, 0};
          en[d] = sgn;
          const ph::HertzContact hc = ph::hertz_mindlin(e_pw_, g_pw_, ri, mi, beta_pw_, delta);
          const double vn = sgn * vi[d];
          const double cri = dist;
          const double wc[3] = {cri * wi[0], cri * wi[1], cri * wi[2]};
          double wce[3];
          cross(wc, en, wce);
          const double vt[3] = {vi[0] - vn * en[0] - wce[0], vi[1] - vn * en[1] - wce[1],
                                vi[2] - vn * en[2] - wce[2]};
          const double fn = ph::hertz_normal_force(hc, delta, vn);
          double xs[3] = {wh[0][i] + vt[0] * dt, wh[1][i] + vt[1] * dt, wh[2][i] + vt[2] * dt};
          xs[d] = 0.0;
          double ft[3];
          ph::tangential_force(hc, xs, vt, std::fabs(fn), mu_pw, ft);
          wh[0][i] = xs[0];
          wh[1][i] = xs[1];
          wh[2][i] = xs[2];
          double fa = 0.0;
          if (adh_wall) {
            const double area =
                lens ? ph::sjkr_wall_area(ri, delta) : ph::paper_adhesion_area(ri, delta);
            fa = K * area * pr[i];
          }
          const double fnt = fn - fa;
          double tq[3];
          cross(en, ft, tq);
          for (int c = 0; c < 3; ++c) {
            fi[c] += fnt * en[c] + ft[c];
            ti[c] -= cri * tq[c];
          }
          if (cdt || epsd2) {
            double mr[3];
            if (cdt) {
              ph::cdt_torque(wi, en, hc.kn * delta, mur_pw, ri, mr);
            } else {
              double hr[3] = {pa_.wall_roll[face][0][i], pa_.wall_roll[face][1][i],
                              pa_.wall_roll[face][2][i]};
              ph::epsd2_torque(hr, wi, en, hc.kt, std::fabs(fn), mur_pw, ri, dt, mr);
              for (int c = 0; c < 3; ++c) pa_.wall_roll[face][c][i] = hr[c];
            }
            for (int c = 0; c < 3; ++c) ti[c] += mr[c];
          }
        }
        wtouch[i] = now;
        F[0][i] += fi[0];
        F[1][i] += fi[1];
        F[2][i] += fi[2];
        F[3][i] += ti[0];
        F[4][i] += ti[1];
        F[5][i] += ti[2];
      }
    }
    // Each block adds the forces lower blocks' threads put on its particles, in thread order
    // (deterministic), then integrates itself.
#pragma omp barrier
    for (int b0 = 0; b0 < nt; b0 += omp_get_num_threads()) {
      const int t = b0 + omp_get_thread_num();
      if (t >= nt) continue;
      const std::uint32_t i0 = block_[t], i1 = block_[t + 1];
      for (int s = 0; s < t; ++s) {
        const std::uint32_t j0 = std::max(i0, block_[s + 1]);
        const std::uint32_t j1 = std::min(i1, block_reach_[s]);
        for (int c = 0; c < 6; ++c) {
          const double* g = foreign_[s][c].data();
          for (std::uint32_t j = j0; j < j1; ++j) F[c][j] += g[j];
        }
      }
      moved |= integrate_block(i0, i1) ? 1 : 0;
    }
  }
  if (moved) need_rebuild_ = true;
  last_contacts_ = contacts;
  last_wall_contacts_ = wall_contacts;
  last_max_overlap_ = max_ov;
  (void)n;
}

}  // namespace fracopt::dem
