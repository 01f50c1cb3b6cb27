#include "fracopt/metrics/clusters.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace fracopt::metrics {
namespace {

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<std::int32_t> connected_components(std::size_t n, std::span<const std::uint32_t> first,
                                               std::span<const std::uint32_t> second) {
  if (first.size() != second.size())
    throw std::invalid_argument("connected_components: pair spans differ in length");
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (std::size_t k = 0; k < first.size(); ++k) {
    if (first[k] >= n || second[k] >= n)
      throw std::invalid_argument("connected_components: pair index beyond the particle count");
    const auto a = find_root(parent, first[k]);
    const auto b = find_root(parent, second[k]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // root = lowest index
  }
  std::vector<std::int32_t> label(n, -1);
  std::int32_t next = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto r = find_root(parent, i);
    if (label[r] < 0) label[r] = next++;
    label[i] = label[r];
  }
  return label;
}

ClusterStats cluster_statistics(std::span<const std::int32_t> labels,
                                std::size_t min_cluster_size) {
  std::unordered_map<std::int32_t, std::size_t> size_of;
  for (const auto l : labels)
    if (l >= 0) ++size_of[l];
  ClusterStats s;
  for (const auto& [label, size] : size_of)
    if (size >= std::max<std::size_t>(min_cluster_size, 1)) s.sizes.push_back(size);
  std::sort(s.sizes.begin(), s.sizes.end(), std::greater<>());
  s.count = s.sizes.size();
  for (const auto size : s.sizes) {
    s.particles_in_clusters += size;
    const auto bin = static_cast<std::size_t>(std::bit_width(size) - 1);
    if (bin >= s.histogram.size()) s.histogram.resize(bin + 1, 0);
    ++s.histogram[bin];
  }
  if (s.count > 0) {
    s.largest = s.sizes.front();
    s.mean_size = static_cast<double>(s.particles_in_clusters) / s.count;
  }
  return s;
}

}  // namespace fracopt::metrics
