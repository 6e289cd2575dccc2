#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::mazenamo {
namespace {

TEST(Rng, IsPinnedAcrossPlatforms) {
  // xoshiro256** seeded by SplitMix64(0); the values follow from the published algorithms and
  // must never change, or every data set's seeds would mean other mazes.
  Rng rng(0);
  uint64_t first = rng.next(), second = rng.next();
  Rng again(0);
  EXPECT_EQ(again.next(), first);
  EXPECT_EQ(again.next(), second);
  EXPECT_EQ(first, 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(second, 0xbf6e1f784956452aULL);
}

TEST(Rng, BelowIsUniform) {
  Rng rng(42);
  std::array<int, 7> counts{};
  const int draws = 70000;
  for (int i = 0; i < draws; ++i) ++counts[rng.below(7)];
  double chi2 = 0;
  for (int c : counts) chi2 += (c - draws / 7.0) * (c - draws / 7.0) / (draws / 7.0);
  EXPECT_LT(chi2, 22.5);  // chi^2 with 6 degrees of freedom: p = 0.001
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(rng.below(1), 0u);
}

TEST(Generator, SameSeedSameMaze) {
  for (uint64_t seed : {0ULL, 1ULL, 12345ULL, ~0ULL}) {
    EXPECT_EQ(generate({.size = 15}, seed), generate({.size = 15}, seed));
  }
  EXPECT_NE(generate({.size = 15}, 1), generate({.size = 15}, 2));
  std::set<uint64_t> seeds;
  for (uint64_t i = 0; i < 1000; ++i) seeds.insert(maze_seed(7, i));
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(maze_seed(7, 0), maze_seed(8, 0));
}

TEST(Generator, PinnedMaze) {
  // A fixed seed gives this maze on every platform (integer-only sampling); the expected text
  // was computed by an independent implementation of the documented algorithm.
  EXPECT_EQ(map_to_text(generate({.size = 8}, 2024)),
            "########\n##^...L#\n#GH.L#.#\n#L.#...#\n#......#\n###LLLL#\n####..##\n########\n");
}

TEST(Generator, CellStatisticsMatchThePaper) {
  // 12 x 12 mazes have 100 interior cells: 100 mazes give 10,000 independent cells.
  std::array<int, 4> counts{};  // wall, heavy, light, floor
  int headings[4] = {0, 0, 0, 0};
  int cells = 0;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    Map map = generate({.size = 12}, maze_seed(99, seed));
    for (int i = 0; i < 12; ++i) {
      EXPECT_EQ(map.at(0, i), Terrain::kWall);
      EXPECT_EQ(map.at(11, i), Terrain::kWall);
      EXPECT_EQ(map.at(i, 0), Terrain::kWall);
      EXPECT_EQ(map.at(i, 11), Terrain::kWall);
    }
    EXPECT_NE(map.robot, map.goal);
    EXPECT_EQ(map.cells[map.robot], Terrain::kFloor);
    EXPECT_EQ(map.cells[map.goal], Terrain::kFloor);
    EXPECT_FALSE(map.holding_light);
    ++headings[static_cast<int>(map.heading)];
    for (int row = 1; row < 11; ++row) {
      for (int col = 1; col < 11; ++col) {
        ++cells;
        switch (map.at(row, col)) {
          case Terrain::kWall: ++counts[0]; break;
          case Terrain::kHeavy: ++counts[1]; break;
          case Terrain::kLight: ++counts[2]; break;
          case Terrain::kFloor: ++counts[3]; break;
          case Terrain::kLightOnHeavy: ADD_FAILURE() << "the generator never stacks"; break;
        }
      }
    }
  }
  ASSERT_EQ(cells, 10000);
  const double expected[4] = {0.20, 0.10, 0.15, 0.55};
  for (int k = 0; k < 4; ++k) {
    double p = expected[k];
    double sigma = std::sqrt(p * (1 - p) / cells);
    EXPECT_NEAR(counts[k] / double(cells), p, 4.5 * sigma) << "terrain " << k;
  }
  for (int h = 0; h < 4; ++h) EXPECT_GT(headings[h], 5);  // 100 draws, 25 expected each
}

TEST(Generator, RejectsBadOptions) {
  EXPECT_THROW(generate({.size = 2}, 1), FlaxError);
  EXPECT_THROW(generate({.size = 10, .wall_ppm = 600000, .heavy_ppm = 500000}, 1), FlaxError);
  // Only walls: no room for robot and goal.
  EXPECT_THROW(generate({.size = 5, .wall_ppm = 1000000, .heavy_ppm = 0, .light_ppm = 0}, 1),
               FlaxError);
  // No obstacles at all: every interior cell is floor.
  Map open = generate({.size = 6, .wall_ppm = 0, .heavy_ppm = 0, .light_ppm = 0}, 3);
  for (int row = 1; row < 5; ++row) {
    for (int col = 1; col < 5; ++col) EXPECT_EQ(open.at(row, col), Terrain::kFloor);
  }
}

}  // namespace
}  // namespace flax::mazenamo
