#include "fracopt/dem/particles.hpp"

#include <algorithm>
#include <cstring>
#include <numbers>
#include <type_traits>

#include <omp.h>

#include "fracopt/design/state_archive.hpp"

namespace fracopt::dem {

namespace {
// Stagger indices: each column gets its own 4 KiB offset class.
std::size_t g_stagger = 0;
}  // namespace

Particles::Particles()
    : id(g_stagger++),
      x(g_stagger++),
      y(g_stagger++),
      z(g_stagger++),
      vx(g_stagger++),
      vy(g_stagger++),
      vz(g_stagger++),
      wx(g_stagger++),
      wy(g_stagger++),
      wz(g_stagger++),
      fx(g_stagger++),
      fy(g_stagger++),
      fz(g_stagger++),
      tx(g_stagger++),
      ty(g_stagger++),
      tz(g_stagger++),
      radius(g_stagger++),
      mass(g_stagger++),
      age(g_stagger++),
      sleeping(g_stagger++),
      drag_k(g_stagger++),
      ufx(g_stagger++),
      ufy(g_stagger++),
      ufz(g_stagger++),
      fext_x(g_stagger++),
      fext_y(g_stagger++),
      fext_z(g_stagger++),
      jx(g_stagger++),
      jy(g_stagger++),
      jz(g_stagger++),
      x_ref(g_stagger++),
      y_ref(g_stagger++),
      z_ref(g_stagger++),
      wall_touch(g_stagger++),
      drag_relax(g_stagger++),
      drag_relax_k(g_stagger++),
      quiet_steps(g_stagger++),
      restless(g_stagger++),
      fref_x(g_stagger++),
      fref_y(g_stagger++),
      fref_z(g_stagger++),
      flref_x(g_stagger++),
      flref_y(g_stagger++),
      flref_z(g_stagger++) {
  for (auto& f : wall_xi)
    for (auto& c : f) c = Column<double>(g_stagger++);
  for (auto& f : wall_roll)
    for (auto& c : f) c = Column<double>(g_stagger++);
}

template <class F>
void Particles::for_each_column(F&& f) {
  f(id);
  for (auto* c :
       {&x,       &y,       &z,      &vx,    &vy,         &vz,           &wx,     &wy,     &wz,
        &fx,      &fy,      &fz,     &tx,    &ty,         &tz,           &radius, &mass,   &age,
        &drag_k,  &ufx,     &ufy,    &ufz,   &fext_x,     &fext_y,       &fext_z, &jx,     &jy,
        &jz,      &x_ref,   &y_ref,  &z_ref, &drag_relax, &drag_relax_k, &fref_x, &fref_y, &fref_z,
        &flref_x, &flref_y, &flref_z})
    f(*c);
  f(sleeping);
  f(quiet_steps);
  f(restless);
  f(wall_touch);
  for (auto& w : wall_xi)
    for (auto& c : w) f(c);
  for (auto& w : wall_roll)
    for (auto& c : w) f(c);
}

template <class Ar>
void Particles::checkpoint_fields(Ar& ar) {
  std::uint64_t columns = 0;
  for_each_column([&](auto&) { ++columns; });
  ar.same("columns", columns, "particle columns:");
  std::size_t k = 0;
  for_each_column([&](auto& c) { ar("column" + std::to_string(k++), c); });
  // Every column has the length of id; a damaged checkpoint that says otherwise is refused here
  // rather than read past later.
  const std::size_t n = size();
  for_each_column([&](auto& c) {
    if (c.size() != n)
      throw InputError("checkpoint: particle columns of different lengths (" +
                       std::to_string(c.size()) + " and " + std::to_string(n) + ")");
  });
}
template void Particles::checkpoint_fields(state::StateWriter&);
template void Particles::checkpoint_fields(state::StateReader&);

void Particles::append(const ParticleInit& p, std::uint64_t new_id, double density) {
  const std::size_t n = size();
  for_each_column([n](auto& c) { c.resize(n + 1); });
  id[n] = new_id;
  x[n] = p.x;
  y[n] = p.y;
  z[n] = p.z;
  vx[n] = p.vx;
  vy[n] = p.vy;
  vz[n] = p.vz;
  radius[n] = p.radius;
  mass[n] = density * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
  age[n] = p.age_s;
  x_ref[n] = p.x;
  y_ref[n] = p.y;
  z_ref[n] = p.z;
}

namespace {

// New index k takes old index order[k]. Columns that are all zero bits (coupling arrays in dry
// scenes, epsd2 history under cdt, an idle face's history) stay so: skip the gather (about 30 of
// the 70 columns).
template <class T>
void permute_column(Column<T>& c, const std::vector<std::uint32_t>& order,
                    std::vector<double>& scratch) {
  const std::size_t m = order.size();
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(c.data());
  const std::size_t nbytes = c.size() * sizeof(T);
  bool zero = true;
  for (std::size_t b = 0; zero && b < nbytes; b += 64) {
    unsigned char acc = 0;
    for (std::size_t q = b; q < std::min(b + 64, nbytes); ++q) acc |= bytes[q];
    zero = acc == 0;
  }
  if (zero) {
    c.resize(m);
    return;
  }
  scratch.resize((m * sizeof(T) + 7) / 8);
  T* tmp = reinterpret_cast<T*>(scratch.data());
  const T* src = c.data();
  for (std::size_t k = 0; k < m; ++k) tmp[k] = src[order[k]];
  c.resize(m);
  std::memcpy(c.data(), tmp, m * sizeof(T));
}

}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order, int threads) {
  // The double columns are independent gathers: threads take whole columns (the result does not
  // depend on which thread moves which column); the three integer columns go first, serially.
  std::vector<Column<double>*> cols;
  for_each_column([&](auto& c) {
    using T = std::remove_reference_t<decltype(c[0])>;
    if constexpr (std::is_same_v<T, double>) {
      if (&c == &x_ref || &c == &y_ref || &c == &z_ref)
        c.resize(order.size());  // rewritten by the System after every reorder
      else
        cols.push_back(&c);
    } else
      permute_column(c, order, scratch_);
  });
  const int nt = std::max(1, std::min(threads, static_cast<int>(order.size() / 1024) + 1));
  if (static_cast<int>(thread_scratch_.size()) < nt) thread_scratch_.resize(nt);
#pragma omp parallel for num_threads(nt) schedule(dynamic, 1)
  for (std::size_t q = 0; q < cols.size(); ++q)
    permute_column(*cols[q], order, thread_scratch_[omp_get_thread_num()]);
}

void Particles::reset_drag_impulse() {
  jx.fill(0.0);
  jy.fill(0.0);
  jz.fill(0.0);
}

}  // namespace fracopt::dem
