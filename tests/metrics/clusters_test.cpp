#include "fracopt/metrics/clusters.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace fracopt::metrics {
namespace {

TEST(Clusters, ComponentsOfAContactGraph) {
  // 0-1-2 chain, 3 alone, 4-5, 6-7-8-9 ring, 10 alone.
  const std::vector<std::uint32_t> a = {1, 1, 5, 6, 7, 8, 9};
  const std::vector<std::uint32_t> b = {0, 2, 4, 7, 8, 9, 6};
  const auto label = connected_components(11, a, b);
  EXPECT_EQ(label, (std::vector<std::int32_t>{0, 0, 0, 1, 2, 2, 3, 3, 3, 3, 4}));
  const ClusterStats s = cluster_statistics(label);
  EXPECT_EQ(s.count, 3u);
  EXPECT_EQ(s.sizes, (std::vector<std::size_t>{4, 3, 2}));
  EXPECT_EQ(s.largest, 4u);
  EXPECT_EQ(s.particles_in_clusters, 9u);
  EXPECT_DOUBLE_EQ(s.mean_size, 3.0);
  EXPECT_EQ(s.histogram, (std::vector<std::size_t>{0, 2, 1}));  // [1,2): 0, [2,4): 2, [4,8): 1
}

TEST(Clusters, NoContactsNoClusters) {
  const auto label = connected_components(5, {}, {});
  const ClusterStats s = cluster_statistics(label);
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.largest, 0u);
  EXPECT_TRUE(s.histogram.empty());
  EXPECT_EQ(cluster_statistics(label, 1).count, 5u);
}

TEST(Clusters, NegativeLabelsAreSkippedAndBadPairsThrow) {
  const std::vector<std::int32_t> label = {-1, 5, 5, -1, 9};
  EXPECT_EQ(cluster_statistics(label).sizes, (std::vector<std::size_t>{2}));
  const std::vector<std::uint32_t> a = {0}, b = {3};
  EXPECT_THROW(connected_components(3, a, b), std::invalid_argument);
  EXPECT_THROW(connected_components(3, a, {}), std::invalid_argument);
}

}  // namespace
}  // namespace fracopt::metrics
