#pragma once
/// @file
/// @brief Clusters of coated proppant: connected components of the adhesive contact graph
/// (DESIGN.md §2) and their statistics.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fracopt::metrics {

/// @brief Label the connected components of a graph of `n` particles whose edges are the pairs
/// (first[k], second[k]) (indices into the particle arrays, e.g. adhesive contacts). Returns one
/// label per particle, 0..components−1, numbered in order of each component's lowest index;
/// an isolated particle is a component of its own. Throws std::invalid_argument on an index ≥ n
/// or mismatched pair spans.
std::vector<std::int32_t> connected_components(std::size_t n, std::span<const std::uint32_t> first,
                                               std::span<const std::uint32_t> second);

/// @brief Sizes of the clusters. A cluster is a component of at least `min_cluster_size`
/// particles (default 2: a lone particle is not a cluster).
struct ClusterStats {
  std::size_t count = 0;  ///< clusters of size ≥ min_cluster_size
  std::size_t particles_in_clusters = 0;
  std::size_t largest = 0;         ///< size of the largest cluster (0 if none)
  double mean_size = 0.0;          ///< over the clusters (0 if none)
  std::vector<std::size_t> sizes;  ///< every cluster's size, largest first
  /// histogram[k] = number of clusters with size in [2^k, 2^(k+1)), k = 0, 1, ... (bin 0 holds
  /// size 1 only when min_cluster_size is 1).
  std::vector<std::size_t> histogram;
};

/// @brief Statistics from per-particle component labels (any non-negative integers; a negative
/// label means "in no component" and is skipped).
ClusterStats cluster_statistics(std::span<const std::int32_t> labels,
                                std::size_t min_cluster_size = 2);

}  // namespace fracopt::metrics
