// The cuts of keyword balance: even cost gives even cuts, a cost step the cut where the two sides' sums meet, the
// covered cells per plane add up to the spheres' volume, and fractions that do not fit are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/coupling_error.h"
#include "core/load_balance.h"

namespace lc = liggghts_coupling;

namespace {

std::string error_of_fractions(const std::vector<double>& f, int planes, int parts) {
  try {
    lc::cuts_from_fractions(f, planes, parts);
  } catch (const lc::CouplingError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(LoadBalance, EvenCostGivesEvenCuts) {
  const std::vector<double> cost(60, 1.0);
  EXPECT_EQ(lc::balanced_cuts(cost, 2), (std::vector<int>{30}));
  EXPECT_EQ(lc::balanced_cuts(cost, 3), (std::vector<int>{20, 40}));
  EXPECT_EQ(lc::balanced_cuts(cost, 4), (std::vector<int>{15, 30, 45}));
  EXPECT_DOUBLE_EQ(lc::imbalance(cost, {30}), 1.0);
}

TEST(LoadBalance, CostStepMovesTheCut) {
  // 20 planes of cost 6 (a bed), 40 of cost 1: total 160, half 80 reached after 13 1/3 bed planes: cut at 13
  std::vector<double> cost(60, 1.0);
  for (int k = 0; k < 20; ++k) cost[k] = 6.0;
  EXPECT_EQ(lc::balanced_cuts(cost, 2), (std::vector<int>{13}));
  EXPECT_NEAR(lc::imbalance(cost, {13}), 2 * 82.0 / 160, 1e-12);  // sides 78 and 82
  EXPECT_NEAR(lc::imbalance(cost, {30}), 2 * 130.0 / 160, 1e-12);  // even cuts: 130 against 30
}

TEST(LoadBalance, EveryPartKeepsAPlane) {
  std::vector<double> cost(6, 0.0);
  cost[0] = 1000.0;  // all of the cost in the first plane
  const std::vector<int> cuts = lc::balanced_cuts(cost, 4);
  ASSERT_EQ(cuts.size(), 3u);
  EXPECT_EQ(cuts, (std::vector<int>{1, 2, 3}));
}

TEST(LoadBalance, CoveredCellsAddUpToTheVolume) {
  // Midpoint rule on pi (r^2 - z^2), h = 1: the rule's error h^2/24 |integral f''| = pi r / 6 (0.5 % of the volume
  // at r = 4), and at each pole a cap of height up to h/2 between the last sampled plane centre and the pole
  // (pi (h/2)^2 (r - h/6), 1.1 % each): within 3 %.
  const double r = 4.0, volume = 4.0 / 3.0 * M_PI * r * r * r;
  for (double centre : {10.0, 10.5, 10.25}) {
    const std::vector<double> c = lc::covered_per_plane(30, false, {{centre, r}});
    EXPECT_NEAR(std::accumulate(c.begin(), c.end(), 0.0), volume, 0.03 * volume) << "centre " << centre;
  }
  // across the periodic face the sphere is split between both ends, its volume kept; without periodicity the part
  // outside is dropped
  const std::vector<double> p = lc::covered_per_plane(30, true, {{1.0, r}});
  const std::vector<double> n = lc::covered_per_plane(30, false, {{1.0, r}});
  const std::vector<double> inside = lc::covered_per_plane(30, false, {{10.0, r}});
  EXPECT_GT(p[29], 0.0);
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), std::accumulate(inside.begin(), inside.end(), 0.0), 1e-9);
  EXPECT_EQ(n[29], 0.0);
  EXPECT_LT(std::accumulate(n.begin(), n.end(), 0.0), 0.8 * volume);
}

TEST(LoadBalance, FractionsAreCheckedAgainstTheGrid) {
  EXPECT_EQ(lc::cuts_from_fractions({0.25}, 60, 2), (std::vector<int>{15}));
  EXPECT_EQ(lc::cuts_from_fractions({0.2, 0.5}, 60, 3), (std::vector<int>{12, 30}));
  EXPECT_EQ(error_of_fractions({0.3, 0.6}, 60, 2),
            "keyword 'balance': 2 fraction(s) given for 2 processors along the axis; give 1 (or auto)");
  EXPECT_EQ(error_of_fractions({0.01}, 20, 2),
            "keyword 'balance': the cut at fraction 0.010000 leaves a processor no lattice plane of the 20 along the "
            "axis");
}
