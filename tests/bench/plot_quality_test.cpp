// The pure parts of `ajar plot quality`: the grid and the continuation order.
#include "plot_quality.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <vector>

namespace ajar::bench {
namespace {

TEST(GridOffsetsTest, CellsAreMultiplesOfTheResolutionWithTheStartAmongThem) {
  const std::vector<double> offsets = GridOffsets(0.05, 0.02);
  ASSERT_EQ(offsets.size(), 5u);  // floor(2.5) = 2 cells each side
  EXPECT_DOUBLE_EQ(offsets[0], -0.04);
  EXPECT_DOUBLE_EQ(offsets[2], 0.0);
  EXPECT_DOUBLE_EQ(offsets[4], 0.04);
}

TEST(GridOffsetsTest, ARangeThatIsAMultipleUpToRoundingKeepsItsEdge) {
  // 0.3 / 0.1 is 2.9999999999999996 in doubles: still three cells each side.
  const std::vector<double> offsets = GridOffsets(0.3, 0.1);
  ASSERT_EQ(offsets.size(), 7u);
  EXPECT_NEAR(offsets.front(), -0.3, 1e-12);
  EXPECT_NEAR(offsets.back(), 0.3, 1e-12);
  EXPECT_EQ(GridOffsets(0.4, 0.02).size(), 41u);
  EXPECT_EQ(GridOffsets(0.1, 0.1).size(), 3u);
}

// Calls of the solver, in order.
struct Call {
  int cell;
  int seed;
};

bool Adjacent(int a, int b, int side) {
  return a != b && std::abs(a % side - b % side) <= 1 && std::abs(a / side - b / side) <= 1;
}

TEST(ContinueFromCentreTest, ThreeByThreeIsSolvedFromTheCentreEdgesBeforeCorners) {
  std::vector<Call> calls;
  const std::vector<int> seeds = ContinueFromCentre(3, [&](int cell, int seed) {
    calls.push_back({cell, seed});
    return true;
  });
  // Centre first without a seed; then the four edge cells (distance 1), then the corners
  // (distance^2 2), all from the centre, each in index order.
  const std::vector<int> order{4, 1, 3, 5, 7, 0, 2, 6, 8};
  ASSERT_EQ(calls.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(calls[i].cell, order[i]) << "call " << i;
    EXPECT_EQ(calls[i].seed, i == 0 ? kNoSeed : 4) << "call " << i;
  }
  EXPECT_EQ(seeds, (std::vector<int>{4, 4, 4, 4, kNoSeed, 4, 4, 4, 4}));
}

TEST(ContinueFromCentreTest, ACellThatFailsFromOneNeighbourIsTriedFromTheNextSolved) {
  // Cell 1 (above the centre, in index terms iy = 0) cannot be reached from the centre itself.
  std::vector<Call> calls;
  const std::vector<int> seeds = ContinueFromCentre(3, [&](int cell, int seed) {
    calls.push_back({cell, seed});
    return !(cell == 1 && seed == 4);
  });
  ASSERT_GE(calls.size(), 3u);
  EXPECT_EQ(calls[1].cell, 1);
  EXPECT_EQ(calls[1].seed, 4);
  // Cell 3 is solved next (distance 1, from the centre) and offers itself to 1 at distance^2 1
  // from the centre: that attempt comes before 5 and 7 (its seed is farther out than theirs, but
  // the cell's own distance and index order first).
  EXPECT_EQ(calls[2].cell, 3);
  EXPECT_EQ(calls[3].cell, 1);
  EXPECT_EQ(calls[3].seed, 3);
  EXPECT_EQ(seeds[1], 3);
}

TEST(ContinueFromCentreTest, AWallIsWalkedAroundAndUnreachableCellsAreMarked) {
  // 5 x 5, a wall in column ix = 3 for iy = 0..3; only its bottom cell (iy = 4) lets through.
  // Beyond the wall (ix = 4) everything is reached around it, from neighbours only.
  const int side = 5;
  const auto wall = [](int cell) { return cell % 5 == 3 && cell / 5 <= 3; };
  std::set<int> solved;
  const std::vector<int> seeds = ContinueFromCentre(side, [&](int cell, int seed) {
    if (seed != kNoSeed) {
      EXPECT_TRUE(Adjacent(cell, seed, side)) << cell << " from " << seed;
      EXPECT_TRUE(solved.count(seed)) << "seed " << seed << " of " << cell << " not solved yet";
    }
    if (wall(cell)) return false;
    solved.insert(cell);
    return true;
  });
  for (int cell = 0; cell < side * side; ++cell) {
    if (wall(cell)) {
      EXPECT_EQ(seeds[cell], kUnreachable) << cell;
    } else {
      EXPECT_NE(seeds[cell], kUnreachable) << cell;
    }
  }
  EXPECT_EQ(seeds[12], kNoSeed);  // the centre
  // The top-right corner (ix 4, iy 0) comes down the far column from the gap: from ix 4, iy 1.
  EXPECT_EQ(seeds[4], 9);
}

TEST(ContinueFromCentreTest, AnUnsolvableCentreLeavesEverythingUnreachable) {
  int calls = 0;
  const std::vector<int> seeds = ContinueFromCentre(3, [&](int, int) {
    ++calls;
    return false;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seeds, std::vector<int>(9, kUnreachable));
}

}  // namespace
}  // namespace ajar::bench
