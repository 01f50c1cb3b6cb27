#include "fracopt/optimize/latin_hypercube.hpp"

#include <numeric>
#include <random>

namespace fracopt::optimize {

std::vector<std::vector<double>> latin_hypercube(int n, int d, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  auto unit = [&gen] { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> pts(n, std::vector<double>(d));
  std::vector<int> perm(n);
  for (int j = 0; j < d; ++j) {
    std::iota(perm.begin(), perm.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[gen() % (i + 1)]);  // Fisher-Yates
    for (int i = 0; i < n; ++i) pts[i][j] = (perm[i] + unit()) / n;
  }
  return pts;
}

}  // namespace fracopt::optimize
