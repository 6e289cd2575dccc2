#include <gtest/gtest.h>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::mazenamo {
namespace {

// Every terrain and the robot on the goal; the tests add a box on the goal and a held box.
const char* kTricky =
    "#######\n"
    "#.HLX.#\n"
    "#H....#\n"
    "#.#S..#\n"
    "#.....#\n"
    "#.LX..#\n"
    "#######\n";

TEST(MapText, ParsesEveryNotation) {
  Map map = parse_map_text(kTricky, "tricky");
  EXPECT_EQ(map.size, 7);
  EXPECT_EQ(map.at(0, 0), Terrain::kWall);
  EXPECT_EQ(map.at(1, 2), Terrain::kHeavy);
  EXPECT_EQ(map.at(1, 3), Terrain::kLight);
  EXPECT_EQ(map.at(1, 4), Terrain::kLightOnHeavy);
  EXPECT_EQ(map.at(2, 1), Terrain::kHeavy);
  EXPECT_EQ(map.robot, map.index(3, 3));
  EXPECT_EQ(map.heading, Heading::kDown);
  EXPECT_EQ(map.goal, map.index(3, 3));  // 'S': the robot stands on the goal facing down
  EXPECT_FALSE(map.holding_light);
}

TEST(MapText, RoundTripsExactly) {
  Map map = parse_map_text(kTricky, "tricky");
  EXPECT_EQ(map_to_text(map), kTricky);
  map.holding_light = true;
  map.goal = map.index(5, 3);
  map.heading = Heading::kLeft;
  std::string text = map_to_text(map);
  EXPECT_NE(text.find("holding: light"), std::string::npos);
  EXPECT_NE(text.find("#.Lx..#"), std::string::npos);
  EXPECT_EQ(parse_map_text(text, "t"), map);
}

TEST(MapText, GeneratedMapsRoundTrip) {
  for (uint64_t seed = 0; seed < 50; ++seed) {
    Map map = generate({.size = 12}, seed);
    EXPECT_EQ(parse_map_text(map_to_text(map), "gen"), map) << seed;
    EXPECT_EQ(parse_map_json(map_to_json(map), "gen"), map) << seed;
  }
}

TEST(MapJson, RoundTripsEveryNotation) {
  Map map = parse_map_text(kTricky, "tricky");
  map.holding_light = true;
  std::string json = map_to_json(map);
  EXPECT_NE(json.find("\"heading\": \"down\""), std::string::npos);
  EXPECT_EQ(parse_map_json(json, "j"), map);
}

std::string error_of(const std::string& text, bool json = false) {
  try {
    if (json) {
      parse_map_json(text, "m.json");
    } else {
      parse_map_text(text, "m.txt");
    }
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    return e.what();
  }
  return "no error";
}

TEST(MapText, ReportsPositions) {
  EXPECT_EQ(error_of("###\n#?G\n#>#\n"),
            "m.txt:2:2: unknown map character '?', expected one of # . H L X G h l x ^ > v < N E "
            "S W");
  EXPECT_EQ(error_of("###\n#>G\n##\n"), "m.txt:3:1: row has 2 cells, expected 3 like the first row");
  EXPECT_EQ(error_of("####\n#>G#\n####\n"),
            "m.txt:1:1: map is 4 wide but 3 high, expected a square grid");
  EXPECT_EQ(error_of("###\n#>>\n#G#\n"), "m.txt:2:3: a second robot, expected one");
  EXPECT_NE(error_of("###\n#..\n#G#\n").find("no robot"), std::string::npos);
  EXPECT_NE(error_of("###\n#>.\n#.#\n").find("no goal"), std::string::npos);
  EXPECT_EQ(error_of("###\n#>G\n###\nholding: heavy\n"),
            "m.txt:4:10: unknown held object \"heavy\", expected light or nothing");
  EXPECT_EQ(error_of(""), "m.txt:1:1: empty map, expected rows of cells");
}

TEST(MapJson, ReportsErrors) {
  EXPECT_EQ(error_of("{\n  \"size\": 3,\n  oops\n}", true),
            "m.json:3:3: malformed JSON, expected a MazeNamo map object: syntax error while "
            "parsing object key - invalid literal; last read: '3,<U+000A>  o'; expected string "
            "literal");
  EXPECT_NE(error_of("{\"size\": 3}", true).find("missing \"grid\""), std::string::npos);
  EXPECT_NE(error_of("{\"size\":3,\"grid\":[\"###\",\"#.#\",\"###\"],\"robot\":{\"row\":1,\"col\":"
                     "1,\"heading\":\"north\"},\"goal\":{\"row\":1,\"col\":1}}",
                     true)
                .find("unknown heading \"north\""),
            std::string::npos);
  // The robot on a wall is caught by check_map.
  EXPECT_NE(error_of("{\"size\":3,\"grid\":[\"###\",\"#.#\",\"###\"],\"robot\":{\"row\":0,\"col\":"
                     "0,\"heading\":\"up\"},\"goal\":{\"row\":1,\"col\":1}}",
                     true)
                .find("the robot must stand on a floor cell"),
            std::string::npos);
}

}  // namespace
}  // namespace flax::mazenamo
