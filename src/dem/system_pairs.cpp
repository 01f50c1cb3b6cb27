// The particle–particle force path for cdt and no rolling resistance, in three passes over a
// thread's block: (A) the contact check over the half list, compacting the touching entries;
// (B) the Hertz–Mindlin + adhesion + cdt law over the touching entries, branch-free so that it
// vectorises (AVX-512 with -march=native), results into per-contact arrays; (C) the scatter of
// those results onto the particles. The law is the one of physics/hertz_mindlin.hpp,
// physics/rolling.hpp and physics/adhesion.hpp written without branches; the scalar loop in
// system_forces.cpp (epsd2) calls those functions directly, and the tests run both.
#include <algorithm>
#include <cmath>
#include <immintrin.h>
#include <numbers>

#include "fracopt/dem/system.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"

namespace fracopt::dem {

namespace ph = fracopt::physics;

void System::pair_forces_fast(int t, std::uint32_t i0, std::uint32_t i1, double* const* G,
                              std::size_t& contacts, double& max_ov) {
  PairScratch& sc = scratch_[t];
  const double* x = pa_.x.data();
  const double* y = pa_.y.data();
  const double* z = pa_.z.data();
  const double* rad = pa_.radius.data();
  const std::uint32_t* nbi = nb_i_.data();
  const std::uint32_t* nbj = nb_j_.data();
  double* h0 = hxi_[0].data();
  double* h1 = hxi_[1].data();
  double* h2 = hxi_[2].data();
  const std::uint32_t k0 = nb_start_[i0], k1 = nb_start_[i1];

  // (A) contact check; history of entries not touching is reset.
  sc.touch.resize(k1 - k0 + 8);
  std::uint32_t* tl = sc.touch.data();
  // The touching entries' separation, kept for the law pass (saves six of its gathers).
  for (auto* c : {&sc.dx, &sc.dy, &sc.dz}) c->resize(k1 - k0 + 8);
  double* __restrict sdx = sc.dx.data();
  double* __restrict sdy = sc.dy.data();
  double* __restrict sdz = sc.dz.data();
  std::uint32_t nt = 0;
  std::uint32_t kc = k0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  // Eight entries at a time: gather both partners, compare, compress the touching entry indices
  // (GCC does not vectorise a compaction by itself). Same test and order as the scalar loop.
  {
    const __m512d zero = _mm512_setzero_pd();
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (; kc + 8 <= k1; kc += 8) {
      const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(nbi + kc));
      const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(nbj + kc));
      const __m512d dx =
          _mm512_sub_pd(_mm512_i32gather_pd(vi, x, 8), _mm512_i32gather_pd(vj, x, 8));
      const __m512d dy =
          _mm512_sub_pd(_mm512_i32gather_pd(vi, y, 8), _mm512_i32gather_pd(vj, y, 8));
      const __m512d dz =
          _mm512_sub_pd(_mm512_i32gather_pd(vi, z, 8), _mm512_i32gather_pd(vj, z, 8));
      const __m512d rs =
          _mm512_add_pd(_mm512_i32gather_pd(vi, rad, 8), _mm512_i32gather_pd(vj, rad, 8));
      const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
      const __mmask8 m = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(rs, rs), _CMP_LT_OQ);
      const __m256i kk = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(kc)), lane);
      // Compress in a register and store all eight lanes (the buffer has eight spare): the
      // compressing store to memory is microcoded on Zen 4/5 and cost half the wall pass.
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(tl + nt), _mm256_maskz_compress_epi32(m, kk));
      _mm512_storeu_pd(sdx + nt, _mm512_maskz_compress_pd(m, dx));
      _mm512_storeu_pd(sdy + nt, _mm512_maskz_compress_pd(m, dy));
      _mm512_storeu_pd(sdz + nt, _mm512_maskz_compress_pd(m, dz));
      nt += static_cast<std::uint32_t>(__builtin_popcount(m));
      const __mmask8 off = static_cast<__mmask8>(~m);
      _mm512_mask_storeu_pd(h0 + kc, off, zero);
      _mm512_mask_storeu_pd(h1 + kc, off, zero);
      _mm512_mask_storeu_pd(h2 + kc, off, zero);
    }
  }
#endif
  for (; kc < k1; ++kc) {
    const std::uint32_t i = nbi[kc], j = nbj[kc];
    const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
    const double rs = rad[i] + rad[j];
    const bool touching = dx * dx + dy * dy + dz * dz < rs * rs;
    tl[nt] = kc;
    sdx[nt] = dx;
    sdy[nt] = dy;
    sdz[nt] = dz;
    nt += touching ? 1u : 0u;
    h0[kc] = touching ? h0[kc] : 0.0;
    h1[kc] = touching ? h1[kc] : 0.0;
    h2[kc] = touching ? h2[kc] : 0.0;
  }
  contacts = nt;

  // (B) the contact law over touching entries.
  for (auto* c : {&sc.f0, &sc.f1, &sc.f2, &sc.ti0, &sc.ti1, &sc.ti2, &sc.tj0, &sc.tj1, &sc.tj2})
    c->resize(nt);
  double* __restrict f0 = sc.f0.data();
  double* __restrict f1 = sc.f1.data();
  double* __restrict f2 = sc.f2.data();
  double* __restrict a0 = sc.ti0.data();
  double* __restrict a1 = sc.ti1.data();
  double* __restrict a2 = sc.ti2.data();
  double* __restrict b0 = sc.tj0.data();
  double* __restrict b1 = sc.tj1.data();
  double* __restrict b2 = sc.tj2.data();
  const double* vx = pa_.vx.data();
  const double* vy = pa_.vy.data();
  const double* vz = pa_.vz.data();
  const double* wx = pa_.wx.data();
  const double* wy = pa_.wy.data();
  const double* wz = pa_.wz.data();
  const double* mass = pa_.mass.data();
  const double* pr = p_ratio_.data();
  const double dt = dt_;
  const double es = e_pp_, gs = g_pp_;
  const double damp = -2.0 * ph::kSqrtFiveOverSix * beta_pp_;
  const double mu = p_.pp.static_friction;
  const double mur = p_.rolling == ph::RollingModel::kCdt ? p_.pp.rolling_friction : 0.0;
  const bool adh = p_.adhesion.enabled && p_.adhesion.k > 0;
  const double K = adh ? p_.adhesion.k : 0.0;
  const bool lens = p_.adhesion.area == ph::AdhesionArea::kSjkrLens;
  const double pi = std::numbers::pi;
  double ov = 0.0;
#pragma omp simd reduction(max : ov)
  for (std::uint32_t q = 0; q < nt; ++q) {
    const std::uint32_t k = tl[q];
    const std::uint32_t i = nbi[k], j = nbj[k];
    const double dx = sdx[q], dy = sdy[q], dz = sdz[q];
    const double ri = rad[i], rj = rad[j];
    const double rs = ri + rj;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv_r = 1.0 / r;
    const double e0 = dx * inv_r, e1 = dy * inv_r, e2 = dz * inv_r;
    const double delta = rs - r;
    const double mi = mass[i], mj = mass[j];
    const double r_star = ri * rj / rs;
    const double m_star = mi * mj / (mi + mj);
    ov = std::max(ov, delta / std::min(ri, rj));
    // Hertz–Mindlin stiffness and damping (physics::hertz_mindlin).
    const double a = std::sqrt(r_star * delta);
    const double sn = 2.0 * es * a, kt = 8.0 * gs * a;
    const double kn = 2.0 / 3.0 * sn;
    const double cn = damp * std::sqrt(sn * m_star), ct = damp * std::sqrt(kt * m_star);
    const double vr0 = vx[i] - vx[j], vr1 = vy[i] - vy[j], vr2 = vz[i] - vz[j];
    const double vn = vr0 * e0 + vr1 * e1 + vr2 * e2;
    const double cri = ri - 0.5 * delta, crj = rj - 0.5 * delta;
    const double wi0 = wx[i], wi1 = wy[i], wi2 = wz[i];
    const double wj0 = wx[j], wj1 = wy[j], wj2 = wz[j];
    const double wc0 = cri * wi0 + crj * wj0, wc1 = cri * wi1 + crj * wj1,
                 wc2 = cri * wi2 + crj * wj2;
    const double vt0 = vr0 - vn * e0 - (wc1 * e2 - wc2 * e1);
    const double vt1 = vr1 - vn * e1 - (wc2 * e0 - wc0 * e2);
    const double vt2 = vr2 - vn * e2 - (wc0 * e1 - wc1 * e0);
    const double fn = kn * delta - cn * vn;
    // Tangential history, projected, Coulomb cap on the Hertz force (physics::tangential_force).
    double s0 = h0[k] + vt0 * dt, s1 = h1[k] + vt1 * dt, s2 = h2[k] + vt2 * dt;
    const double sn_ = s0 * e0 + s1 * e1 + s2 * e2;
    s0 -= sn_ * e0;
    s1 -= sn_ * e1;
    s2 -= sn_ * e2;
    const double fs0 = -kt * s0, fs1 = -kt * s1, fs2 = -kt * s2;
    const double fs_sq = fs0 * fs0 + fs1 * fs1 + fs2 * fs2;
    const double limit = mu * std::fabs(fn);
    const bool slide = fs_sq > limit * limit;
    const double ratio = slide ? limit / std::sqrt(fs_sq) : 1.0;
    const double ft0 = slide ? fs0 * ratio : fs0 - ct * vt0;
    const double ft1 = slide ? fs1 * ratio : fs1 - ct * vt1;
    const double ft2 = slide ? fs2 * ratio : fs2 - ct * vt2;
    const double inv_kt = -1.0 / kt;
    h0[k] = slide ? ft0 * inv_kt : s0;
    h1[k] = slide ? ft1 * inv_kt : s1;
    h2[k] = slide ? ft2 * inv_kt : s2;
    // Adhesion (physics::paper_adhesion_area / sjkr_lens_area).
    const double area_lens =
        -0.25 * pi * (r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj) * inv_r * inv_r;
    const double area_paper = pi * (r_star * delta - 0.25 * delta * delta);
    const double area = std::max(0.0, lens ? area_lens : area_paper);
    const double fa = K * area * 0.5 * (pr[i] + pr[j]);
    const double fnt = fn - fa;
    f0[q] = fnt * e0 + ft0;
    f1[q] = fnt * e1 + ft1;
    f2[q] = fnt * e2 + ft2;
    // Friction torque and cdt rolling torque (physics::cdt_torque).
    const double tq0 = e1 * ft2 - e2 * ft1, tq1 = e2 * ft0 - e0 * ft2, tq2 = e0 * ft1 - e1 * ft0;
    double wr0 = wi0 - wj0, wr1 = wi1 - wj1, wr2 = wi2 - wj2;
    const double wn = wr0 * e0 + wr1 * e1 + wr2 * e2;
    wr0 -= wn * e0;
    wr1 -= wn * e1;
    wr2 -= wn * e2;
    const double wmag = std::sqrt(wr0 * wr0 + wr1 * wr1 + wr2 * wr2);
    const double rs_ = wmag > 0.0 ? -mur * kn * delta * r_star / wmag : 0.0;
    a0[q] = -cri * tq0 + rs_ * wr0;
    a1[q] = -cri * tq1 + rs_ * wr1;
    a2[q] = -cri * tq2 + rs_ * wr2;
    b0[q] = -crj * tq0 - rs_ * wr0;
    b1[q] = -crj * tq1 - rs_ * wr1;
    b2[q] = -crj * tq2 - rs_ * wr2;
  }
  max_ov = ov;

  // (C) scatter, in list order (deterministic).
  double* F[6] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(),
                  pa_.tx.data(), pa_.ty.data(), pa_.tz.data()};
  for (std::uint32_t q = 0; q < nt; ++q) {
    const std::uint32_t k = tl[q];
    const std::uint32_t i = nbi[k], j = nbj[k];
    F[0][i] += f0[q];
    F[1][i] += f1[q];
    F[2][i] += f2[q];
    F[3][i] += a0[q];
    F[4][i] += a1[q];
    F[5][i] += a2[q];
    double* const* dst = j < i1 ? F : G;
    dst[0][j] -= f0[q];
    dst[1][j] -= f1[q];
    dst[2][j] -= f2[q];
    dst[3][j] += b0[q];
    dst[4][j] += b1[q];
    dst[5][j] += b2[q];
  }
}

}  // namespace fracopt::dem

namespace fracopt::dem {

#if defined(__AVX512F__) && defined(__AVX512VL__)
bool System::wall_forces_fast(int t, std::uint32_t i0, std::uint32_t i1, std::size_t& contacts,
                              double& max_ov) {
  if (p_.rolling == ph::RollingModel::kEpsd2) return false;
  PairScratch& sc = scratch_[t];
  const double* P[3] = {pa_.x.data(), pa_.y.data(), pa_.z.data()};
  const double* rad = pa_.radius.data();
  std::uint8_t* wtouch = pa_.wall_touch.data();
  bool solid[6];
  std::uint32_t nw[6] = {0, 0, 0, 0, 0, 0};
  for (int f = 0; f < 6; ++f) {
    solid[f] = !p_.open[f];
    sc.wall[f].resize(i1 - i0 + 8);  // eight spare for the full-width compressed stores
  }
  // (W1) which particles touch which face: compare eight at a time, compress the touching
  // indices per face, reset the history of contacts that just ended.
  const __m512d zero = _mm512_setzero_pd();
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  std::uint32_t i = i0;
  for (; i + 8 <= i1; i += 8) {
    const __m512d r = _mm512_loadu_pd(rad + i);
    const __m512i was =
        _mm512_cvtepu8_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(wtouch + i)));
    __m512i now = _mm512_setzero_si512();
    const __m256i ii = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(i)), lane);
    for (int f = 0; f < 6; ++f) {
      if (!solid[f]) continue;
      const int d = f / 2;
      const __m512d pos = _mm512_loadu_pd(P[d] + i);
      const __m512d dist = (f % 2 == 0) ? pos : _mm512_sub_pd(_mm512_set1_pd(p_.box[d]), pos);
      const __mmask8 m = _mm512_cmp_pd_mask(_mm512_sub_pd(r, dist), zero, _CMP_GT_OQ);
      const __m512i bit = _mm512_set1_epi64(1LL << f);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(sc.wall[f].data() + nw[f]),
                          _mm256_maskz_compress_epi32(m, ii));
      nw[f] += static_cast<std::uint32_t>(__builtin_popcount(m));
      now = _mm512_mask_or_epi64(now, m, now, bit);
      const __mmask8 ended = _mm512_test_epi64_mask(was, bit) & static_cast<__mmask8>(~m);
      if (ended)
        for (int c = 0; c < 3; ++c)
          _mm512_mask_storeu_pd(pa_.wall_xi[f][c].data() + i, ended, zero);
    }
    _mm_storel_epi64(reinterpret_cast<__m128i*>(wtouch + i), _mm512_cvtepi64_epi8(now));
  }
  for (; i < i1; ++i) {
    std::uint8_t now = 0;
    for (int f = 0; f < 6; ++f) {
      if (!solid[f]) continue;
      const int d = f / 2;
      const double dist = (f % 2 == 0) ? P[d][i] : p_.box[d] - P[d][i];
      if (rad[i] - dist > 0.0) {
        sc.wall[f][nw[f]++] = i;
        now |= static_cast<std::uint8_t>(1u << f);
      } else if (wtouch[i] & (1u << f)) {
        for (int c = 0; c < 3; ++c) pa_.wall_xi[f][c][i] = 0.0;
      }
    }
    wtouch[i] = now;
  }

  // (W2) the wall law per face over its touching particles (each once: no write conflicts).
  const double* vel[3] = {pa_.vx.data(), pa_.vy.data(), pa_.vz.data()};
  const double* wx = pa_.wx.data();
  const double* wy = pa_.wy.data();
  const double* wz = pa_.wz.data();
  const double* mass = pa_.mass.data();
  const double* pr = p_ratio_.data();
  double* F[6] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(),
                  pa_.tx.data(), pa_.ty.data(), pa_.tz.data()};
  const double dt = dt_;
  const double es = e_pw_, gs = g_pw_;
  const double damp = -2.0 * ph::kSqrtFiveOverSix * beta_pw_;
  const double mu = p_.pw.static_friction;
  const double mur = p_.rolling == ph::RollingModel::kCdt ? p_.pw.rolling_friction : 0.0;
  const bool adh = p_.adhesion.enabled && p_.adhesion.k > 0 && p_.adhesion.wall;
  const double K = adh ? p_.adhesion.k : 0.0;
  const bool lens = p_.adhesion.area == ph::AdhesionArea::kSjkrLens;
  const double pi = std::numbers::pi;
  double ov = 0.0;
  std::size_t count = 0;
  for (int f = 0; f < 6; ++f) {
    if (!solid[f] || nw[f] == 0) continue;
    count += nw[f];
    const int d = f / 2;
    const bool lower = f % 2 == 0;
    const double sgn = lower ? 1.0 : -1.0;
    const double box = p_.box[d];
    const double e0 = d == 0 ? sgn : 0.0, e1 = d == 1 ? sgn : 0.0, e2 = d == 2 ? sgn : 0.0;
    const double* pd = P[d];
    const double* vd = vel[d];
    const double* vx = vel[0];
    const double* vy = vel[1];
    const double* vz = vel[2];
    double* h0 = pa_.wall_xi[f][0].data();
    double* h1 = pa_.wall_xi[f][1].data();
    double* h2 = pa_.wall_xi[f][2].data();
    const std::uint32_t* list = sc.wall[f].data();
    const std::uint32_t n = nw[f];
#pragma omp simd reduction(max : ov)
    for (std::uint32_t q = 0; q < n; ++q) {
      const std::uint32_t k = list[q];
      const double ri = rad[k], mi = mass[k];
      const double dist = lower ? pd[k] : box - pd[k];
      const double delta = ri - dist;
      ov = std::max(ov, delta / ri);
      const double a = std::sqrt(ri * delta);
      const double sn = 2.0 * es * a, kt = 8.0 * gs * a;
      const double kn = 2.0 / 3.0 * sn;
      const double cn = damp * std::sqrt(sn * mi), ct = damp * std::sqrt(kt * mi);
      const double vn = sgn * vd[k];
      const double wi0 = wx[k], wi1 = wy[k], wi2 = wz[k];
      const double wc0 = dist * wi0, wc1 = dist * wi1, wc2 = dist * wi2;
      const double vt0 = vx[k] - vn * e0 - (wc1 * e2 - wc2 * e1);
      const double vt1 = vy[k] - vn * e1 - (wc2 * e0 - wc0 * e2);
      const double vt2 = vz[k] - vn * e2 - (wc0 * e1 - wc1 * e0);
      const double fn = kn * delta - cn * vn;
      double s0 = h0[k] + vt0 * dt, s1 = h1[k] + vt1 * dt, s2 = h2[k] + vt2 * dt;
      s0 = d == 0 ? 0.0 : s0;
      s1 = d == 1 ? 0.0 : s1;
      s2 = d == 2 ? 0.0 : s2;
      const double fs0 = -kt * s0, fs1 = -kt * s1, fs2 = -kt * s2;
      const double fs_sq = fs0 * fs0 + fs1 * fs1 + fs2 * fs2;
      const double limit = mu * std::fabs(fn);
      const bool slide = fs_sq > limit * limit;
      const double ratio = slide ? limit / std::sqrt(fs_sq) : 1.0;
      const double ft0 = slide ? fs0 * ratio : fs0 - ct * vt0;
      const double ft1 = slide ? fs1 * ratio : fs1 - ct * vt1;
      const double ft2 = slide ? fs2 * ratio : fs2 - ct * vt2;
      const double inv_kt = -1.0 / kt;
      h0[k] = slide ? ft0 * inv_kt : s0;
      h1[k] = slide ? ft1 * inv_kt : s1;
      h2[k] = slide ? ft2 * inv_kt : s2;
      const double area_lens = pi * (2.0 * ri * delta - delta * delta);
      const double area_paper = pi * (ri * delta - 0.25 * delta * delta);
      const double area = std::max(0.0, lens ? area_lens : area_paper);
      const double fnt = fn - K * area * pr[k];
      F[0][k] += fnt * e0 + ft0;
      F[1][k] += fnt * e1 + ft1;
      F[2][k] += fnt * e2 + ft2;
      const double tq0 = e1 * ft2 - e2 * ft1, tq1 = e2 * ft0 - e0 * ft2, tq2 = e0 * ft1 - e1 * ft0;
      double wr0 = wi0, wr1 = wi1, wr2 = wi2;
      const double wn = wr0 * e0 + wr1 * e1 + wr2 * e2;
      wr0 -= wn * e0;
      wr1 -= wn * e1;
      wr2 -= wn * e2;
      const double wmag = std::sqrt(wr0 * wr0 + wr1 * wr1 + wr2 * wr2);
      const double rs_ = wmag > 0.0 ? -mur * kn * delta * ri / wmag : 0.0;
      F[3][k] += -dist * tq0 + rs_ * wr0;
      F[4][k] += -dist * tq1 + rs_ * wr1;
      F[5][k] += -dist * tq2 + rs_ * wr2;
    }
  }
  contacts = count;
  max_ov = ov;
  return true;
}
#else
bool System::wall_forces_fast(int, std::uint32_t, std::uint32_t, std::size_t&, double&) {
  return false;
}
#endif

}  // namespace fracopt::dem
