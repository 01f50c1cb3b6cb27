// The particle–wall force pass over a thread's block: (W1) which particles touch which solid
// face, compacted per face, histories of contacts that just ended reset; (W2) the contact law
// (physics/contact_law.hpp, the wall as a partner at rest with R* = R_i, m* = m_i) per face over
// its touching particles. Each particle appears once per face, so W2 writes without conflicts.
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

struct WallLawArrays {
  const std::uint32_t* list;  // particles touching the face
  const double* pos;          // the coordinate normal to the face
  LawParticles p;
  double* h[6];     // the face's tangential history, then its epsd2 rolling history (or null)
  double* F[6];     // force and torque accumulators
  double* aug[11];  // implicit damping's block (System::aug_), or null
};

template <ph::RollingModel kRolling, bool kImplicit>
double wall_law(const ph::ContactLawConstants& c, double K, bool lens, int face, double box,
                const WallLawArrays& A, std::uint32_t n) {
  const int d = face / 2;
  const bool lower = face % 2 == 0;
  const double sgn = lower ? 1.0 : -1.0;
  const double e0 = d == 0 ? sgn : 0.0, e1 = d == 1 ? sgn : 0.0, e2 = d == 2 ? sgn : 0.0;
  double ov = 0.0;
#pragma omp simd reduction(max : ov)
  for (std::uint32_t q = 0; q < n; ++q) {
    const std::uint32_t k = A.list[q];
    const double ri = A.p.rad[k];
    const double dist = lower ? A.pos[k] : box - A.pos[k];
    const double delta = ri - dist;
    ov = std::max(ov, delta / ri);
    const double area = lens ? ph::sjkr_wall_area(ri, delta) : ph::paper_adhesion_area(ri, delta);
    const double fa = K * area * A.p.pr[k];
    const auto law = [&](double& q0, double& q1, double& q2) {
      return ph::contact_law<kRolling>(c, e0, e1, e2, delta, ri, A.p.mass[k], dist, 0.0, A.p.vx[k],
                                       A.p.vy[k], A.p.vz[k], A.p.wx[k], A.p.wy[k], A.p.wz[k], 0.0,
                                       0.0, 0.0, fa, A.h[0][k], A.h[1][k], A.h[2][k], q0, q1, q2);
    };
    const ph::ContactForces out = with_rolling_history<kRolling>(A.h, k, law);
    A.F[0][k] += out.f0;
    A.F[1][k] += out.f1;
    A.F[2][k] += out.f2;
    A.F[3][k] += out.ti0;
    A.F[4][k] += out.ti1;
    A.F[5][k] += out.ti2;
    if constexpr (kImplicit) {
      // The wall is the partner at rest: the grain's block of the contact at κ = ½ (the
      // dashpot's own half, the bound that keeps it stable, docs/dem.md); n nᵀ of a face normal
      // along axis d is its diagonal entry, n is ±e_d.
      const double gn = 0.5 * c.dt * out.damp_n, gt = 0.5 * c.dt * out.damp_t;
      A.aug[0][k] += gt;
      A.aug[1 + d][k] += gn - gt;
      A.aug[7 + d][k] += sgn * gt * dist;
      A.aug[10][k] += gt * dist * dist;
    }
  }
  return ov;
}

}  // namespace

void System::wall_forces(std::uint32_t i0, std::uint32_t i1, std::size_t& contacts,
                         double& max_ov) {
  PairScratch& sc = scratch_[omp_get_thread_num()];  // per thread: stays in its cache
  const double* P[3] = {pa_.x.data(), pa_.y.data(), pa_.z.data()};
  const double* rad = pa_.radius.data();
  std::uint8_t* wtouch = pa_.wall_touch.data();
  const bool epsd2 = p_.rolling == ph::RollingModel::kEpsd2;
  const int nh = epsd2 ? 6 : 3;
  const auto history = [&](int f, int c) {
    return c < 3 ? pa_.wall_xi[f][c].data() : pa_.wall_roll[f][c - 3].data();
  };
  bool solid[6];
  std::uint32_t nw[6] = {0, 0, 0, 0, 0, 0};
  for (int f = 0; f < 6; ++f) {
    solid[f] = !p_.open[f];
    // Eight spare for the full-width compressed stores; written before read, so not zeroed.
    sc.wall[f].resize_for_overwrite(i1 - i0 + 8);
  }
  // (W1) which particles touch which face.
  std::uint32_t i = i0;
  // With sleeping on the scalar loop below runs: a sleeper's wall contacts are skipped (its
  // force from the wall cannot change while it is at rest), their histories and touch bits kept.
  const bool sleep_on = p_.sleep.enabled;
  const std::uint8_t* st = pa_.sleeping.data();
  std::size_t frozen = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  // Eight at a time: compare, compress the touching indices per face (GCC does not vectorise a
  // compaction by itself), reset the history of contacts that just ended.
  {
    const __m512d zero = _mm512_setzero_pd();
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (; !sleep_on && i + 8 <= i1; i += 8) {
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
          for (int c = 0; c < nh; ++c) _mm512_mask_storeu_pd(history(f, c) + i, ended, zero);
      }
      _mm_storel_epi64(reinterpret_cast<__m128i*>(wtouch + i), _mm512_cvtepi64_epi8(now));
    }
  }
#endif
  // One face at a time, branch-free (which faces a grain touches is data the branch predictor
  // cannot learn), its count in a register; then the contacts that just ended, which are rare.
  if (i < i1) {
    sc.now.resize_for_overwrite(i1 - i0);
    std::uint8_t* now = sc.now.data();  // index k − i0
    std::fill(now + (i - i0), now + (i1 - i0), std::uint8_t{0});
    for (int f = 0; f < 6; ++f) {
      if (!solid[f]) continue;
      const double* pd = P[f / 2];
      const double box = p_.box[f / 2];
      const bool lower = f % 2 == 0;
      std::uint32_t* out = sc.wall[f].data();
      std::uint32_t m = nw[f];
      if (!sleep_on) {
        for (std::uint32_t k = i; k < i1; ++k) {
          const double dist = lower ? pd[k] : box - pd[k];
          const std::uint32_t touch = rad[k] - dist > 0.0 ? 1u : 0u;
          out[m] = k;
          m += touch;
          now[k - i0] |= static_cast<std::uint8_t>(touch << f);
        }
      } else {
        std::uint32_t fr = 0;
        for (std::uint32_t k = i; k < i1; ++k) {
          const double dist = lower ? pd[k] : box - pd[k];
          const std::uint32_t touch = rad[k] - dist > 0.0 ? 1u : 0u;
          const std::uint32_t awake = st[k] != kAsleep ? 1u : 0u;
          out[m] = k;
          m += touch & awake;
          fr += touch & (awake ^ 1u);
          now[k - i0] |= static_cast<std::uint8_t>(touch << f);
        }
        frozen += fr;
      }
      nw[f] = m;
    }
    for (std::uint32_t k = i; k < i1; ++k) {
      const std::uint32_t ended = wtouch[k] & ~static_cast<std::uint32_t>(now[k - i0]);
      if (ended) {
        for (int f = 0; f < 6; ++f)
          if (ended & (1u << f))
            for (int c = 0; c < nh; ++c) history(f, c)[k] = 0.0;
      }
      wtouch[k] = now[k - i0];
    }
  }

  // (W2) the law per face over its touching particles.
  const bool adh = p_.adhesion.enabled && p_.adhesion.k > 0 && p_.adhesion.wall;
  const double K = adh ? p_.adhesion.k : 0.0;
  const bool lens = p_.adhesion.area == ph::AdhesionArea::kSjkrLens;
  double ov = 0.0;
  std::size_t count = 0;
  for (int f = 0; f < 6; ++f) {
    if (!solid[f] || nw[f] == 0) continue;
    count += nw[f];
    const int d = f / 2;
    const WallLawArrays A{
        sc.wall[f].data(),
        P[d],
        law_particles(pa_, p_ratio_.data()),
        {history(f, 0), history(f, 1), history(f, 2), epsd2 ? history(f, 3) : nullptr,
         epsd2 ? history(f, 4) : nullptr, epsd2 ? history(f, 5) : nullptr},
        {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(), pa_.tx.data(), pa_.ty.data(), pa_.tz.data()},
        {aug_[0].data(), aug_[1].data(), aug_[2].data(), aug_[3].data(), aug_[4].data(),
         aug_[5].data(), aug_[6].data(), aug_[7].data(), aug_[8].data(), aug_[9].data(),
         aug_[10].data()}};
    const bool implicit = p_.implicit_damping;
    const double face_ov = ph::visit_rolling(p_.rolling, [&](auto model) {
      constexpr auto m = decltype(model)::value;
      return implicit ? wall_law<m, true>(law_pw_, K, lens, f, p_.box[d], A, nw[f])
                      : wall_law<m, false>(law_pw_, K, lens, f, p_.box[d], A, nw[f]);
    });
    ov = std::max(ov, face_ov);
  }
  contacts = count + frozen;
  max_ov = ov;
}

}  // namespace fracopt::dem
