// NeighbourExchange: which ranks count as neighbours (blocks within one cell, across periodic faces), and that
// each rank receives exactly what its neighbours sent, in their order.
#include <gtest/gtest.h>

#include <vector>

#include "lbm/parallel/neighbour_exchange.h"
#include "test_util.h"

namespace {

using lbm::LocalGrid;
using lbm::NeighbourExchange;
using lbm::test::rank;
using lbm::test::ranks;

// The ranks r - 1, r, r + 1 (periodic), each once, in ascending order.
std::vector<int> slab_neighbours(int r, int n) {
  std::vector<int> v;
  for (int k = 0; k < n; ++k)
    if (k == r || k == (r + 1) % n || k == (r + n - 1) % n) v.push_back(k);
  return v;
}

// What rank r sends: r + 1 values, so that the lengths differ.
std::vector<double> payload(int r) {
  std::vector<double> v;
  for (int k = 0; k <= r; ++k) v.push_back(100.0 * r + k);
  return v;
}

TEST(NeighbourExchange, SlabsTouchOnlyTheNextOnes) {
  const LocalGrid g = lbm::test::split({8, 8, 40}, 2);  // 40 / 4 = 10 cells per slab: slabs 0 and 2 are apart
  const NeighbourExchange x(g);
  EXPECT_EQ(x.neighbours(), slab_neighbours(rank(), ranks()));
  EXPECT_TRUE(x.built_for(g));
}

TEST(NeighbourExchange, EachRankGetsWhatItsNeighboursSent) {
  const LocalGrid g = lbm::test::split({8, 40, 8}, 1);
  const NeighbourExchange x(g);
  std::vector<double> expected;
  for (int r : x.neighbours())
    for (double v : payload(r)) expected.push_back(v);
  for (int call = 0; call < 3; ++call) EXPECT_EQ(x.exchange(payload(rank())), expected) << "call " << call;
  EXPECT_EQ(x.exchange({}), std::vector<double>{}) << "nothing to send";
}

TEST(NeighbourExchange, EdgesAndCornersAcrossPeriodicFacesCount) {
  if (ranks() != 4) GTEST_SKIP() << "needs 4 ranks";
  // 2 x 2 blocks in x and y: every block touches every other one, through a face or an edge.
  LocalGrid g;
  g.comm = MPI_COMM_WORLD;
  g.global = {20, 20, 6};
  g.size = {10, 10, 6};
  g.offset = {10 * (rank() % 2), 10 * (rank() / 2), 0};
  EXPECT_EQ(NeighbourExchange(g).neighbours(), (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
