// Cluster colours: deterministic, the documented formula, and well separated for neighbours.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "primseg/cluster_colors.h"

namespace primseg {
namespace {

double colourDistance(const Rgb8& a, const Rgb8& b) {
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = static_cast<double>(a[k]) - static_cast<double>(b[k]);
    sum += d * d;
  }
  return std::sqrt(sum);
}

TEST(ClusterColors, StableAndHexMatchesBytes) {
  for (uint32_t id : {0u, 1u, 7u, 1000u, 4294967295u}) {
    const Rgb8 rgb = clusterColor(id);
    EXPECT_EQ(rgb, clusterColor(id));
    char expected[8];
    std::snprintf(expected, sizeof expected, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    EXPECT_EQ(clusterColorHex(id), expected);
  }
}

TEST(ClusterColors, FirstColourFollowsTheDocumentedFormula) {
  // id 0: h = 0.0833, s = 0.72, l = 0.52 -> c = 0.6912, h6 = 0.4998, x = c * 0.4998,
  // m = 0.52 - c/2 = 0.1744; sector 0 -> (c + m, x + m, m).
  const double c = (1.0 - std::fabs(2.0 * 0.52 - 1.0)) * 0.72;
  const double x = c * (1.0 - std::fabs(std::fmod(0.0833 * 6.0, 2.0) - 1.0));
  const double m = 0.52 - c / 2.0;
  const Rgb8 expected = {static_cast<uint8_t>(std::floor(255.0 * (c + m) + 0.5)),
                         static_cast<uint8_t>(std::floor(255.0 * (x + m) + 0.5)),
                         static_cast<uint8_t>(std::floor(255.0 * m + 0.5))};
  EXPECT_EQ(clusterColor(0), expected);
}

TEST(ClusterColors, NeighbouringIdsAreWellSeparated) {
  // Ids close to each other (often adjacent clusters) must be clearly different colours.
  double closest = 1e9;
  for (uint32_t id = 0; id < 256; ++id) {
    for (uint32_t step = 1; step <= 3; ++step) {
      closest = std::min(closest, colourDistance(clusterColor(id), clusterColor(id + step)));
    }
  }
  EXPECT_GT(closest, 40.0);

  std::set<Rgb8> distinct;
  for (uint32_t id = 0; id < 64; ++id) distinct.insert(clusterColor(id));
  EXPECT_EQ(distinct.size(), 64u);
}

TEST(ClusterColors, NeverNearBlackOrWhite) {
  for (uint32_t id = 0; id < 1000; ++id) {
    const Rgb8 rgb = clusterColor(id);
    const int brightest = std::max({rgb[0], rgb[1], rgb[2]});
    const int darkest = std::min({rgb[0], rgb[1], rgb[2]});
    EXPECT_GT(brightest, 60) << id;
    EXPECT_LT(darkest, 230) << id;
  }
}

}  // namespace
}  // namespace primseg
