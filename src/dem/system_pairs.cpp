// The particle–particle force pass over a thread's block, in three passes: (A) the contact check
// over the half list, compacting the touching entries; (B) the contact law
// (physics/contact_law.hpp) over the touching entries, one branch-free kernel for every rolling
// model so that it vectorises, results into per-contact arrays; (C) the scatter of those results
// onto the particles, in list order (deterministic).
#include <algorithm>
#include <cmath>
#include <immintrin.h>

#include <omp.h>

#include "fracopt/dem/system.hpp"
#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/contact_law.hpp"

#include "law_arrays.hpp"

namespace fracopt::dem {

namespace ph = fracopt::physics;

namespace {

// What the law pass reads and writes, as plain pointers (the loop vectorises over them).
struct PairLawArrays {
  const std::uint32_t* touch;
  const std::uint32_t* nbi;
  const std::uint32_t* nbj;
  const double* sep[3];  // the touching entries' x_i − x_j
  LawParticles p;
  double* h[6];    // per list entry: tangential history, then epsd2 rolling history (or null)
  double* out[9];  // per touching entry: force on i, torque on i, torque on j
  double* aug[7];  // per touching entry, implicit damping only: dt c_n, dt c_t, n, l_i, l_j
};

template <ph::RollingModel kRolling, bool kImplicit>
double pair_law(const ph::ContactLawConstants& c, double K, bool lens, const PairLawArrays& A,
                std::uint32_t nt) {
  double ov = 0.0;
#pragma omp simd reduction(max : ov)
  for (std::uint32_t q = 0; q < nt; ++q) {
    const std::uint32_t k = A.touch[q];
    const std::uint32_t i = A.nbi[k], j = A.nbj[k];
    const double dx = A.sep[0][q], dy = A.sep[1][q], dz = A.sep[2][q];
    const double ri = A.p.rad[i], rj = A.p.rad[j];
    const double rs = ri + rj;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv_r = 1.0 / r;
    const double delta = rs - r;
    const double mi = A.p.mass[i], mj = A.p.mass[j];
    const double r_star = ri * rj / rs;
    const double m_star = mi * mj / (mi + mj);
    ov = std::max(ov, delta / std::min(ri, rj));
    const double area =
        lens ? ph::sjkr_lens_area(ri, rj, r) : ph::paper_adhesion_area(r_star, delta);
    const double fa = K * area * 0.5 * (A.p.pr[i] + A.p.pr[j]);
    const auto law = [&](double& q0, double& q1, double& q2) {
      return ph::contact_law<kRolling>(c, dx * inv_r, dy * inv_r, dz * inv_r, delta, r_star, m_star,
                                       ri - 0.5 * delta, rj - 0.5 * delta, A.p.vx[i] - A.p.vx[j],
                                       A.p.vy[i] - A.p.vy[j], A.p.vz[i] - A.p.vz[j], A.p.wx[i],
                                       A.p.wy[i], A.p.wz[i], A.p.wx[j], A.p.wy[j], A.p.wz[j], fa,
                                       A.h[0][k], A.h[1][k], A.h[2][k], q0, q1, q2);
    };
    const ph::ContactForces out = with_rolling_history<kRolling>(A.h, k, law);
    A.out[0][q] = out.f0;
    A.out[1][q] = out.f1;
    A.out[2][q] = out.f2;
    A.out[3][q] = out.ti0;
    A.out[4][q] = out.ti1;
    A.out[5][q] = out.ti2;
    A.out[6][q] = out.tj0;
    A.out[7][q] = out.tj1;
    A.out[8][q] = out.tj2;
    if constexpr (kImplicit) {
      // What each partner's block needs (docs/dem.md "Implicit contact damping").
      A.aug[0][q] = c.dt * out.damp_n;
      A.aug[1][q] = c.dt * out.damp_t;
      A.aug[2][q] = dx * inv_r;
      A.aug[3][q] = dy * inv_r;
      A.aug[4][q] = dz * inv_r;
      A.aug[5][q] = ri - 0.5 * delta;
      A.aug[6][q] = rj - 0.5 * delta;
    }
  }
  return ov;
}

// The law pass's per-contact results, as the scatter reads them.
struct ScatterArrays {
  const std::uint32_t* touch;
  const std::uint32_t* nbi;
  const std::uint32_t* nbj;
  const double* f[9];    // force on i, torque on i, torque on j
  const double* aug[7];  // implicit damping: dt c_n, dt c_t, n, l_i, l_j
};

// Adds each contact's force and torques to its two particles in list order (deterministic), and
// with implicit damping its block (System::aug_) to both. A partner past the
// block's end i1 goes to the block's boundary buffers G and GA, which start at i1.
template <bool kImplicit>
void scatter(const ScatterArrays& A, std::uint32_t nt, std::uint32_t i1, double* const* F,
             double* const* G, double* const* AU, double* const* GA) {
  for (std::uint32_t q = 0; q < nt; ++q) {
    const std::uint32_t k = A.touch[q];
    const std::uint32_t i = A.nbi[k], j = A.nbj[k];
    F[0][i] += A.f[0][q];
    F[1][i] += A.f[1][q];
    F[2][i] += A.f[2][q];
    F[3][i] += A.f[3][q];
    F[4][i] += A.f[4][q];
    F[5][i] += A.f[5][q];
    const bool own = j < i1;
    double* const* dst = own ? F : G;
    const std::uint32_t jd = own ? j : j - i1;
    dst[0][jd] -= A.f[0][q];
    dst[1][jd] -= A.f[1][q];
    dst[2][jd] -= A.f[2][q];
    dst[3][jd] += A.f[6][q];
    dst[4][jd] += A.f[7][q];
    dst[5][jd] += A.f[8][q];
    if constexpr (kImplicit) {
      // The pair's block for each side: dt c_t I + dt (c_n − c_t) n nᵀ, b = dt c_t l n (n from the
      // partner to the side), dt c_t l² (κ = 1: the Jacobi step over a pair, docs/dem.md).
      const double gn = A.aug[0][q], gt = A.aug[1][q];
      const double e0 = A.aug[2][q], e1 = A.aug[3][q], e2 = A.aug[4][q];
      const double li = A.aug[5][q], lj = A.aug[6][q];
      const double w = gn - gt;
      const double t[7] = {gt,          w * e0 * e0, w * e1 * e1, w * e2 * e2,
                           w * e0 * e1, w * e0 * e2, w * e1 * e2};
      double* const* adst = own ? AU : GA;
      for (int c = 0; c < 7; ++c) {
        AU[c][i] += t[c];
        adst[c][jd] += t[c];
      }
      const double bi = gt * li, bj = -gt * lj;
      AU[7][i] += bi * e0;
      AU[8][i] += bi * e1;
      AU[9][i] += bi * e2;
      AU[10][i] += gt * li * li;
      adst[7][jd] += bj * e0;
      adst[8][jd] += bj * e1;
      adst[9][jd] += bj * e2;
      adst[10][jd] += gt * lj * lj;
    }
  }
}

}  // namespace

void System::pair_forces(int b, std::uint32_t i0, std::uint32_t i1, double* const* G,
                         double* const* GA, std::size_t& contacts, double& max_ov) {
  PairScratch& sc = scratch_[omp_get_thread_num()];  // per thread: stays in its cache
  const double* x = pa_.x.data();
  const double* y = pa_.y.data();
  const double* z = pa_.z.data();
  const double* rad = pa_.radius.data();
  const std::uint32_t* nbi = nb_i_.data();
  const std::uint32_t* nbj = nb_j_.data();
  const bool epsd2 = p_.rolling == ph::RollingModel::kEpsd2;
  double* h[6] = {hxi_[0].data(),
                  hxi_[1].data(),
                  hxi_[2].data(),
                  epsd2 ? hroll_[0].data() : nullptr,
                  epsd2 ? hroll_[1].data() : nullptr,
                  epsd2 ? hroll_[2].data() : nullptr};
  const int nh = epsd2 ? 6 : 3;
  const std::uint32_t k0 = nb_start_[i0], k1 = nb_start_[i1];
  std::uint8_t* live = nb_live_.data();

  // (A) contact check; the history of entries not touching is reset.
  // Scratch is written before it is read: no zeroing (a thread's blocks differ in size).
  sc.touch.resize_for_overwrite(k1 - k0 + 8);
  std::uint32_t* tl = sc.touch.data();
  // The touching entries' separation, kept for the law pass (saves six of its gathers).
  for (auto* c : {&sc.dx, &sc.dy, &sc.dz}) c->resize_for_overwrite(k1 - k0 + 8);
  double* __restrict sdx = sc.dx.data();
  double* __restrict sdy = sc.dy.data();
  double* __restrict sdz = sc.dz.data();
  std::uint32_t nt = 0;
  std::uint32_t kc = k0;
  std::size_t frozen = 0;
  if (p_.sleep.enabled) {
    nt = pair_check_sleeping(b, i0, i1, h, nh, frozen);
    kc = k1;
  }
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
      for (int c = 0; c < nh; ++c) _mm512_mask_storeu_pd(h[c] + kc, off, zero);
      for (int l = 0; l < 8; ++l) live[kc + l] = static_cast<std::uint8_t>((m >> l) & 1u);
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
    // Only a contact that just ended has a history to reset: one byte per entry read, not the
    // three or six histories read and written back.
    const unsigned ended = live[kc] & (touching ? 0u : 1u);
    if (ended)
      for (int c = 0; c < nh; ++c) h[c][kc] = 0.0;
    live[kc] = touching ? 1 : 0;
  }
  contacts = nt + frozen;

  // (B) the contact law over the touching entries.
  for (auto* c : {&sc.f0, &sc.f1, &sc.f2, &sc.ti0, &sc.ti1, &sc.ti2, &sc.tj0, &sc.tj1, &sc.tj2})
    c->resize_for_overwrite(nt);
  const bool implicit = p_.implicit_damping;
  if (implicit)
    for (auto& c : sc.aug) c.resize_for_overwrite(nt);
  const PairLawArrays arrays{
      tl,
      nbi,
      nbj,
      {sdx, sdy, sdz},
      law_particles(pa_, p_ratio_.data()),
      {h[0], h[1], h[2], h[3], h[4], h[5]},
      {sc.f0.data(), sc.f1.data(), sc.f2.data(), sc.ti0.data(), sc.ti1.data(), sc.ti2.data(),
       sc.tj0.data(), sc.tj1.data(), sc.tj2.data()},
      {sc.aug[0].data(), sc.aug[1].data(), sc.aug[2].data(), sc.aug[3].data(), sc.aug[4].data(),
       sc.aug[5].data(), sc.aug[6].data()}};
  const bool adh = p_.adhesion.enabled && p_.adhesion.k > 0;
  const double K = adh ? p_.adhesion.k : 0.0;
  const bool lens = p_.adhesion.area == ph::AdhesionArea::kSjkrLens;
  max_ov = ph::visit_rolling(p_.rolling, [&](auto model) {
    return implicit ? pair_law<decltype(model)::value, true>(law_pp_, K, lens, arrays, nt)
                    : pair_law<decltype(model)::value, false>(law_pp_, K, lens, arrays, nt);
  });

  // (C) scatter, in list order (deterministic).
  const ScatterArrays out{tl,
                          nbi,
                          nbj,
                          {sc.f0.data(), sc.f1.data(), sc.f2.data(), sc.ti0.data(), sc.ti1.data(),
                           sc.ti2.data(), sc.tj0.data(), sc.tj1.data(), sc.tj2.data()},
                          {sc.aug[0].data(), sc.aug[1].data(), sc.aug[2].data(), sc.aug[3].data(),
                           sc.aug[4].data(), sc.aug[5].data(), sc.aug[6].data()}};
  double* F[6] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(),
                  pa_.tx.data(), pa_.ty.data(), pa_.tz.data()};
  double* AU[kAugChannels];
  for (int c = 0; c < kAugChannels; ++c) AU[c] = implicit ? aug_[c].data() : nullptr;
  if (implicit)
    scatter<true>(out, nt, i1, F, G, AU, GA);
  else
    scatter<false>(out, nt, i1, F, G, AU, GA);
}

std::uint32_t System::pair_check_sleeping(int b, std::uint32_t i0, std::uint32_t i1,
                                          double* const* h, int nh, std::size_t& frozen) {
  PairScratch& sc = scratch_[omp_get_thread_num()];  // per thread: stays in its cache
  const double* x = pa_.x.data();
  const double* y = pa_.y.data();
  const double* z = pa_.z.data();
  const double* rad = pa_.radius.data();
  const std::uint32_t* nbi = nb_i_.data();
  const std::uint32_t* nbj = nb_j_.data();
  const std::uint8_t* st = pa_.sleeping.data();
  const std::uint8_t* restless = pa_.restless.data();
  std::uint8_t* live = nb_live_.data();
  std::uint8_t* wake = wake_.data();
  std::uint8_t* wake_far = wake_foreign_[b].data();  // block b's, indexed from i1
  std::uint32_t* tl = sc.touch.data();
  double* __restrict sdx = sc.dx.data();
  double* __restrict sdy = sc.dy.data();
  double* __restrict sdz = sc.dz.data();
  const double margin = p_.sleep.wake_margin * skin_;
  const std::uint32_t k0 = nb_start_[i0], k1 = nb_start_[i1];
  std::uint32_t nt = 0;
  std::size_t fr = 0;
  for (std::uint32_t kc = k0; kc < k1; ++kc) {
    const std::uint32_t i = nbi[kc], j = nbj[kc];
    const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
    const double rs = rad[i] + rad[j];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const std::uint8_t si = st[i], sj = st[j];
    // Two sleepers: neither moves, so the pair's force is the one it had when the second fell
    // asleep; it is not evaluated and its history and live flag stay as they are.
    if (si == kAsleep && sj == kAsleep) {
      fr += live[kc];
      continue;
    }
    const bool touching = d2 < rs * rs;
    tl[nt] = kc;
    sdx[nt] = dx;
    sdy[nt] = dy;
    sdz[nt] = dz;
    nt += touching ? 1u : 0u;
    const unsigned ended = live[kc] & (touching ? 0u : 1u);
    if (ended)
      for (int c = 0; c < nh; ++c) h[c][kc] = 0.0;
    live[kc] = touching ? 1 : 0;
    // A sleeper with a restless awake partner at (or about to be at) contact wakes.
    const double near = rs + margin;
    if ((si == kAsleep || sj == kAsleep) && d2 < near * near) {
      if (si == kAsleep && sj == kAwake && restless[j]) wake[i] = 1;
      if (sj == kAsleep && si == kAwake && restless[i]) {
        if (j < i1)
          wake[j] = 1;
        else
          wake_far[j - i1] = 1;
      }
    }
  }
  frozen = fr;
  return nt;
}

}  // namespace fracopt::dem
