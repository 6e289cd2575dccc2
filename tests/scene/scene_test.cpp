// The scene room: format and refusals, abstraction (positions, stepping stones, adjacency, no
// crossings, determinism), planning end to end on scenes with known answers, skills, generator,
// pictures.
#include "flax/scene.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"
#include "scene/internal.hpp"

namespace flax::scene {
namespace {

std::string example(const std::string& name) {
  return std::string(FLAX_SOURCE_DIR) + "/data/examples/" + name;
}

// A corridor one unit wide between two racks from x = 0 to x = length, robot at its west end.
nlohmann::json corridor(double length) {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "format": "flax-scene", "version": 1, "name": "corridor", "unit": 1.0,
    "bounds": {"min": [0, 0], "max": [0, 3]},
    "fixed": [], "movable": [],
    "robot": {"pose": [0.5, 1.5, 0.0], "footprint": [0.7, 0.5]},
    "goal": {"point": [0, 1.5]}})");
  doc["bounds"]["max"] = {length, 3};
  doc["fixed"].push_back(
      {{"id", "rack_s"}, {"kind", "rack"}, {"center", {length / 2, 0.5}}, {"size", {length, 1}}});
  doc["fixed"].push_back(
      {{"id", "rack_n"}, {"kind", "rack"}, {"center", {length / 2, 2.5}}, {"size", {length, 1}}});
  return doc;
}

Scene parse(const nlohmann::json& doc) { return parse_scene(doc.dump(), "test.json"); }

const Skill* find_skill(const std::vector<Skill>& skills, const std::string& kind,
                        const std::string& object) {
  for (const Skill& s : skills) {
    if (s.skill == kind && s.object == object) return &s;
  }
  return nullptr;
}

ScenePlanResult plan(const Scene& scene, int packings = 3) {
  ScenePlanOptions options;
  options.max_packings = packings;
  options.time_limit = 60;
  return plan_scene(scene, options);
}

// ---- Known answers ---------------------------------------------------------------------------

TEST(ScenePlan, AisleBlockedByALightBoxIsClearedByPickingItUp) {
  Scene scene = load_scene(example("scene_aisle.json"));
  ScenePlanResult result = plan(scene);
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound) << result.message;
  EXPECT_EQ(result.method, "flax");
  // The goal is the aisle's last position: pushing the box would park it on the goal.
  EXPECT_NE(find_skill(result.skills, "pick_up", "carton_1"), nullptr);
}

TEST(ScenePlan, AHeavyBoxInTheWayIsPushed) {
  nlohmann::json doc = corridor(8);
  doc["movable"] = {
      {{"id", "crate"}, {"class", "heavy"}, {"center", {3.5, 1.5}}, {"size", {0.8, 0.8}}}};
  doc["goal"]["point"] = {5.5, 1.5};
  ScenePlanResult result = plan(parse(doc));
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound) << result.message;
  const Skill* push = find_skill(result.skills, "push", "crate");
  ASSERT_NE(push, nullptr);
  EXPECT_EQ(find_skill(result.skills, "pick_up", "crate"), nullptr);
  // A push names where the robot stands, the box, and where the box goes, along one axis.
  ASSERT_EQ(push->targets.size(), 3u);
  EXPECT_EQ(push->targets[0].role, "robot");
  EXPECT_NEAR(push->targets[1].at.x - push->targets[0].at.x,
              push->targets[2].at.x - push->targets[1].at.x, 0.25);
}

TEST(ScenePlan, ALightBoxOnAHeavyOneIsLiftedOffBeforeTheHeavyOneIsPushed) {
  Scene scene = load_scene(example("scene_stacked.json"));
  ScenePlanResult result = plan(scene);
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound) << result.message;
  size_t pick = 0, place = 0, push = 0;
  for (size_t i = 0; i < result.skills.size(); ++i) {
    const Skill& s = result.skills[i];
    if (s.skill == "pick_up" && s.object == "carton_1" && s.from_object == "crate_1") pick = i + 1;
    if (s.skill == "place" && s.object == "carton_1" && !place) place = i + 1;
    if (s.skill == "push" && s.object == "crate_1" && !push) push = i + 1;
  }
  ASSERT_GT(pick, 0u);
  ASSERT_GT(place, pick);
  ASSERT_GT(push, place);  // a push needs an empty hand
}

TEST(SceneAbstraction, ARackSpansOnePositionPerUnitAlongItsLength) {
  nlohmann::json doc = corridor(6);
  doc["fixed"].push_back(
      {{"id", "rack_3"}, {"kind", "rack"}, {"center", {4.5, 1.5}}, {"size", {1, 3}}, {"yaw", 0}});
  doc["bounds"]["max"] = {6, 3};
  doc["fixed"][0]["size"] = {6, 1};
  doc["fixed"][1]["size"] = {6, 1};
  // The vertical rack overlaps the two horizontal ones at its ends: fixed obstacles may meet.
  doc["goal"]["point"] = {2.5, 1.5};
  Abstraction a = abstract_scene(parse(doc), 0);
  std::vector<Vec2> parts;
  for (const Position& p : a.positions) {
    if (p.obstacle == "rack_3") parts.push_back(p.at);
  }
  ASSERT_EQ(parts.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(parts[i].x, 4.5, 1e-9);
    EXPECT_NEAR(parts[i].y, 0.5 + static_cast<double>(i), 1e-9);
  }
  int symbols = 0;
  for (const ObstacleSymbol& o : a.obstacles) {
    if (o.scene_id == "rack_3") {
      EXPECT_EQ(o.parts, 3);
      EXPECT_FALSE(o.movable);
      ++symbols;
    }
  }
  EXPECT_EQ(symbols, 3);
  // A rotated rack spans its positions along its own long axis.
  nlohmann::json turned = corridor(8);
  turned["fixed"].push_back(
      {{"id", "diag"}, {"kind", "rack"}, {"center", {5, 1.5}}, {"size", {0.6, 0.3}}, {"yaw", 0.3}});
  turned["fixed"][0]["size"] = {8, 0.2};
  turned["fixed"][0]["center"] = {4, 0.1};
  Abstraction b = abstract_scene(parse(turned), 0);
  int diag = 0;
  for (const Position& p : b.positions) diag += p.obstacle == "diag";
  EXPECT_EQ(diag, 1);
}

TEST(SceneAbstraction, GoalRegionsAndGoalsUnderABox) {
  // A region whose centre lies in a rack: the goal is the clear point of the region nearest it.
  nlohmann::json doc = corridor(8);
  doc["goal"] = {{"region", {{"min", {5, 1}}, {"max", {7, 3}}}}};
  Scene scene = parse(doc);
  Abstraction a = abstract_scene(scene, 0);
  const Vec2 g = a.positions[a.goal_position].at;
  EXPECT_EQ(a.positions[a.goal_position].kind, PositionKind::kGoal);
  EXPECT_GE(g.x, 5);
  EXPECT_LE(g.x, 7);
  EXPECT_NEAR(g.y, 1.5, 1e-9);  // the only row of the region a robot's circle fits in
  // A goal point under a box: the robot must stand where the box is.
  nlohmann::json boxed = corridor(8);
  boxed["movable"] = {
      {{"id", "carton"}, {"class", "light"}, {"center", {6.5, 1.5}}, {"size", {0.6, 0.6}}}};
  boxed["goal"]["point"] = {6.6, 1.4};
  Abstraction b = abstract_scene(parse(boxed), 0);
  EXPECT_EQ(b.positions[b.goal_position].obstacle, "carton");
  ScenePlanResult result = plan(parse(boxed));
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound) << result.message;
  EXPECT_TRUE(find_skill(result.skills, "pick_up", "carton") ||
              find_skill(result.skills, "push", "carton"));
}

TEST(ScenePlan, AGoalBehindAWallIsReachedOnlyThroughSteppingStones) {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "format": "flax-scene", "version": 1, "name": "room", "unit": 1.0,
    "bounds": {"min": [0, 0], "max": [6, 5]},
    "fixed": [{"id": "partition", "kind": "wall", "center": [3, 2], "size": [0.2, 4]}],
    "robot": {"pose": [1, 1, 1.5708], "footprint": [0.6, 0.6]},
    "goal": {"point": [5, 1]}})");
  Scene scene = parse(doc);
  ScenePlanResult result = plan(scene);
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound) << result.message;
  const Abstraction& a = *result.abstraction;
  std::map<std::string, PositionKind> kind;
  for (const Position& p : a.positions) kind[p.name] = p.kind;
  int stones = 0;
  double highest = 0;
  for (const Skill& s : result.skills) {
    if (s.skill != "move") continue;
    const Skill::Target& to = s.targets[1];
    EXPECT_TRUE(kind[to.position] == PositionKind::kSteppingStone ||
                kind[to.position] == PositionKind::kGoal);
    stones += kind[to.position] == PositionKind::kSteppingStone;
    highest = std::max(highest, to.at.y);
  }
  EXPECT_GE(stones, 3);
  EXPECT_GT(highest, 4.0);  // around the partition's north end (it stops at y = 4)
}

TEST(ScenePlan, AGoalInAClosedRoomIsProvenUnsolvableOnEveryPacking) {
  nlohmann::json doc = nlohmann::json::parse(R"({
    "format": "flax-scene", "version": 1, "name": "vault", "unit": 1.0,
    "bounds": {"min": [0, 0], "max": [8, 5]},
    "fixed": [
      {"id": "vault_w", "kind": "wall", "center": [4.5, 2.5], "size": [0.2, 3.2]},
      {"id": "vault_e", "kind": "wall", "center": [7.5, 2.5], "size": [0.2, 3.2]},
      {"id": "vault_s", "kind": "wall", "center": [6, 1], "size": [3.2, 0.2]},
      {"id": "vault_n", "kind": "wall", "center": [6, 4], "size": [3.2, 0.2]}],
    "movable": [{"id": "carton", "class": "light", "center": [2, 3], "size": [0.5, 0.5]}],
    "robot": {"pose": [1, 1, 0], "footprint": [0.6, 0.6]},
    "goal": {"point": [6, 2.5]}})");
  ScenePlanResult result = plan(parse(doc), 2);
  EXPECT_EQ(result.exit_code, ExitCode::kUnsolvable);
  EXPECT_EQ(result.attempts.size(), 2u);
  EXPECT_NE(result.message.find("proven unsolvable"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("every packing tried"), std::string::npos) << result.message;
  EXPECT_TRUE(result.skills.empty());
  EXPECT_EQ(result.attempts[0].seed, 0u);
  EXPECT_EQ(result.attempts[1].seed, 1u);
}

// ---- Skills are the plan's, and the plan is the task's ---------------------------------------

TEST(SceneSkills, TargetsAreTheMappingsCoordinatesAndThePlanValidates) {
  Scene scene = load_scene(example("scene_stacked.json"));
  ScenePlanResult result = plan(scene);
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound) << result.message;
  const Abstraction& a = *result.abstraction;
  LiftedTask task = abstraction_task(a);
  Plan reparsed = parse_plan(result.plan_text, "plan", task);
  EXPECT_TRUE(validate(task, reparsed).valid);
  EXPECT_EQ(reparsed.steps.size(), result.skills.size());

  nlohmann::json mapping = nlohmann::json::parse(mapping_json(scene, a));
  nlohmann::json skills = nlohmann::json::parse(skills_json(scene, "scene_stacked.json", result));
  ASSERT_EQ(skills["skills"].size(), result.skills.size());
  int targets = 0;
  for (const auto& s : skills["skills"]) {
    for (const auto& [role, t] : s["targets"].items()) {
      const auto& at = mapping["positions"][t["position"].get<std::string>()]["at"];
      EXPECT_DOUBLE_EQ(t["at"][0].get<double>(), at[0].get<double>()) << role;
      EXPECT_DOUBLE_EQ(t["at"][1].get<double>(), at[1].get<double>()) << role;
      ++targets;
    }
    EXPECT_TRUE(s.contains("heading_after"));
    EXPECT_FALSE(s["action"].get<std::string>().empty());
  }
  EXPECT_GT(targets, 0);
  // The mapping traces every obstacle symbol to a scene id.
  for (const auto& [name, o] : mapping["obstacles"].items()) {
    EXPECT_FALSE(o["scene_id"].get<std::string>().empty()) << name;
  }
  // Headings follow the turns: the last turn's heading persists to the next turn.
  Direction heading = static_cast<Direction>(a.heading);
  for (const Skill& s : result.skills) {
    if (s.skill == "turn") {
      const int d = static_cast<int>(heading);
      heading = static_cast<Direction>(s.turn == "right" ? (d + 1) % 4 : (d + 3) % 4);
    }
    EXPECT_EQ(s.heading_after, heading) << s.action;
  }
}

// ---- Abstraction properties ------------------------------------------------------------------

Scene warehouse(int size, uint64_t seed) {
  SceneGeneratorOptions options;
  options.size = size;
  return generate_scene(options, seed);
}

TEST(SceneAbstraction, IsDeterministicForASeedAndChangesWithIt) {
  Scene scene = warehouse(15, 7);
  Abstraction a = abstract_scene(scene, 3), b = abstract_scene(scene, 3);
  EXPECT_EQ(a.problem_pddl, b.problem_pddl);
  EXPECT_EQ(mapping_json(scene, a), mapping_json(scene, b));
  Abstraction c = abstract_scene(scene, 4);
  EXPECT_NE(a.problem_pddl, c.problem_pddl);
  // The task parses against the shipped domain.
  LiftedTask task = abstraction_task(a);
  EXPECT_EQ(task.domain->name, "mazenamo");
}

TEST(SceneAbstraction, EveryEdgeFollowsTheAdjacencyRuleAndNoneCrossesAFixedObstacle) {
  for (uint64_t seed : {1u, 2u}) {
    Scene scene = warehouse(12, seed);
    Abstraction a = abstract_scene(scene, seed);
    const double r = a.radius;
    std::set<std::pair<int, int>> edges;
    for (const Edge& e : a.edges) {
      Vec2 p = a.positions[e.from].at, q = a.positions[e.to].at;
      const double dx = q.x - p.x, dy = q.y - p.y, d = std::hypot(dx, dy);
      ASSERT_LT(d, kLongReach * r);
      if (d >= kReach * r) {
        const double off =
            std::min(std::abs(dx), std::abs(dy)) / std::max(std::abs(dx), std::abs(dy));
        EXPECT_LE(off, std::tan(kLongConeDegrees * M_PI / 180) + 1e-12);
      }
      Direction expected = std::abs(dx) >= std::abs(dy)
                               ? (dx > 0 ? Direction::kRight : Direction::kLeft)
                               : (dy > 0 ? Direction::kUp : Direction::kDown);
      EXPECT_EQ(e.direction, expected);
      edges.insert({e.from, e.to});
      for (const FixedObstacle& f : scene.fixed) {
        if (a.positions[e.from].obstacle == f.id || a.positions[e.to].obstacle == f.id) continue;
        EXPECT_FALSE(segment_crosses_rect(p, q, f.rect))
            << a.positions[e.from].name << "-" << a.positions[e.to].name << " crosses " << f.id;
      }
    }
    // Symmetric, and complete: every pair the rule admits and no obstacle blocks is an edge.
    for (const Edge& e : a.edges) EXPECT_TRUE(edges.count({e.to, e.from}));
    for (size_t i = 0; i < a.positions.size(); ++i) {
      for (size_t j = 0; j < a.positions.size(); ++j) {
        if (i == j || !neighbour_direction(a.positions[i].at, a.positions[j].at, r)) continue;
        bool blocked = false;
        for (const FixedObstacle& f : scene.fixed) {
          if (a.positions[i].obstacle == f.id || a.positions[j].obstacle == f.id) continue;
          blocked = blocked || segment_crosses_rect(a.positions[i].at, a.positions[j].at, f.rect);
        }
        EXPECT_EQ(edges.count({static_cast<int>(i), static_cast<int>(j)}) > 0, !blocked);
      }
    }
  }
}

TEST(SceneAbstraction, SteppingStonesOverlapNothingStayInsideAndTouchACircle) {
  Scene scene = warehouse(14, 5);
  Abstraction a = abstract_scene(scene, 9);
  const double r = a.radius;
  int stones = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    const Position& p = a.positions[i];
    if (p.kind != PositionKind::kSteppingStone) continue;
    ++stones;
    EXPECT_GE(p.at.x, scene.bounds_min.x + r - 1e-6);
    EXPECT_LE(p.at.y, scene.bounds_max.y - r + 1e-6);
    double touch = 1e300;  // how far from touching the nearest-to-touching earlier circle is
    for (size_t j = 0; j < a.positions.size(); ++j) {
      if (j == i) continue;
      const double d = std::hypot(p.at.x - a.positions[j].at.x, p.at.y - a.positions[j].at.y);
      // 2r from every other robot circle; obstacles' positions may be a little nearer, as the
      // obstacle itself is kept clear by its rectangle (below).
      const bool obstacle = a.positions[j].kind == PositionKind::kObstacle;
      EXPECT_GE(d, (obstacle ? 1.8 : 2.0) * r - 1e-5);
      if (j < i) touch = std::min(touch, std::abs(d - 2 * r));
    }
    // It touched a circle placed before it.
    EXPECT_LT(touch, 1e-5);
    for (const FixedObstacle& f : scene.fixed)
      EXPECT_GE(distance_to_rect(p.at, f.rect), r - 1e-5) << f.id;
    for (const MovableObstacle& m : scene.movable) {
      EXPECT_GE(distance_to_rect(p.at, m.rect), r - 1e-5) << m.id;
    }
  }
  EXPECT_GT(stones, 20);
}

TEST(SceneGeometry, SegmentsAndTheDirectionalRule) {
  Rect box{{0, 0}, {2, 2}, 0};
  EXPECT_TRUE(segment_crosses_rect({-2, 0}, {2, 0}, box));
  EXPECT_TRUE(segment_crosses_rect({-2, 0.9}, {0, 0.9}, box));
  EXPECT_FALSE(segment_crosses_rect({-2, 1.0}, {2, 1.0}, box));  // grazing an edge
  EXPECT_FALSE(segment_crosses_rect({-3, 0}, {-1.5, 0}, box));
  EXPECT_FALSE(segment_crosses_rect({1.5, 2}, {2.5, 0.5}, box));  // passes by a corner
  Rect turned{{0, 0}, {2, 0.2}, M_PI / 4};
  EXPECT_TRUE(segment_crosses_rect({-1, 1}, {1, -1}, turned));
  EXPECT_FALSE(segment_crosses_rect({0.5, -0.5}, {1.5, -1.5}, turned));

  const double r = 0.5;
  EXPECT_EQ(neighbour_direction({0, 0}, {1, 0}, r), Direction::kRight);
  EXPECT_EQ(neighbour_direction({0, 0}, {0, -1}, r), Direction::kDown);
  EXPECT_EQ(neighbour_direction({0, 0}, {-0.6, 0.7}, r), Direction::kUp);
  EXPECT_FALSE(neighbour_direction({0, 0}, {1.1, 0}, r));                     // 2.2 r: too far
  EXPECT_EQ(neighbour_direction({0, 0}, {1.07, 0.1}, r), Direction::kRight);  // long, in the cone
  EXPECT_FALSE(neighbour_direction({0, 0}, {0.9, 0.6}, r));  // long, outside the cone
}

// ---- Malformed and non-abstractable scenes -----------------------------------------------------

struct Fault {
  const char* name;
  std::function<void(nlohmann::json&)> mutate;
  const char* path;    // expected in the message
  const char* reason;  // expected in the message
};

TEST(SceneFormat, EachKindOfFaultNamesItsJsonPathAndReason) {
  const nlohmann::json good = nlohmann::json::parse(read_file(example("scene_stacked.json")));
  ASSERT_NO_THROW(parse(good));
  const std::vector<Fault> faults = {
      {"wrong format", [](auto& d) { d["format"] = "mazenamo"; }, "$.format", "flax-scene"},
      {"future version", [](auto& d) { d["version"] = 2; }, "$.version", "not supported"},
      {"missing unit", [](auto& d) { d.erase("unit"); }, "$.unit", "missing"},
      {"unit not positive", [](auto& d) { d["unit"] = -1; }, "$.unit", "positive"},
      {"unit a string", [](auto& d) { d["unit"] = "1m"; }, "$.unit", "expected a number"},
      {"unknown field", [](auto& d) { d["obstacles"] = 1; }, "$.obstacles", "unknown field"},
      {"bounds inverted",
       [](auto& d) {
         d["bounds"]["max"] = {0, 0};
       },
       "$.bounds", "at least one unit"},
      {"workspace too large",
       [](auto& d) {
         d["bounds"]["max"] = {1e9, 3};
       },
       "$.bounds", "more than 200 units"},
      {"point of three",
       [](auto& d) {
         d["bounds"]["min"] = {0, 0, 0};
       },
       "$.bounds.min", "[x, y]"},
      {"fixed not a list", [](auto& d) { d["fixed"] = 3; }, "$.fixed", "expected an array"},
      {"zero size",
       [](auto& d) {
         d["fixed"][0]["size"] = {0, 1};
       },
       "$.fixed[0].size", "positive"},
      {"bad kind", [](auto& d) { d["fixed"][1]["kind"] = "shelf"; }, "$.fixed[1].kind", "\"rack\""},
      {"duplicate id", [](auto& d) { d["movable"][0]["id"] = "rack_north"; }, "$.movable[0].id",
       "also used at $.fixed[1]"},
      {"bad class", [](auto& d) { d["movable"][0]["class"] = "medium"; }, "$.movable[0].class",
       "\"light\" or \"heavy\""},
      {"on nothing", [](auto& d) { d["movable"][1]["on"] = "ghost"; }, "$.movable[1].on",
       "'ghost'"},
      {"heavy on top", [](auto& d) { d["movable"][1]["class"] = "heavy"; }, "$.movable[1].on",
       "only a light box"},
      {"on a light box", [](auto& d) { d["movable"][0]["class"] = "light"; }, "$.movable[1].on",
       "which is light"},
      {"box too big",
       [](auto& d) {
         d["movable"][0]["size"] = {1.5, 0.8};
       },
       "$.movable[0].size", "larger than the unit"},
      {"box outside",
       [](auto& d) {
         d["movable"][0]["center"] = {7.8, 1.5};
       },
       "$.movable[0]", "outside the bounds"},
      {"boxes overlap",
       [](auto& d) {
         d["movable"][1].erase("on");
         d["movable"][1]["center"] = {3.9, 1.5};
       },
       "$.movable[1]", "overlaps box 'crate_1'"},
      {"box in a rack",
       [](auto& d) {
         d["movable"].erase(1);
         d["movable"][0]["center"] = {3.5, 1.0};
       },
       "$.movable[0]", "overlaps fixed obstacle 'rack_south'"},
      {"pose of two",
       [](auto& d) {
         d["robot"]["pose"] = {1, 1};
       },
       "$.robot.pose", "[x, y, yaw]"},
      {"robot outside",
       [](auto& d) {
         d["robot"]["pose"] = {9, 1.5, 0};
       },
       "$.robot.pose", "outside the bounds"},
      {"robot in a box",
       [](auto& d) {
         d["robot"]["pose"] = {3.2, 1.5, 0};
       },
       "$.robot.pose", "overlaps box 'crate_1'"},
      {"robot too big",
       [](auto& d) {
         d["robot"]["footprint"] = {1.2, 0.8};
       },
       "$.robot.footprint", "larger than the unit"},
      {"goal in a rack",
       [](auto& d) {
         d["goal"]["point"] = {6, 2.5};
       },
       "$.goal.point", "inside fixed obstacle 'rack_north'"},
      {"goal outside",
       [](auto& d) {
         d["goal"]["point"] = {6, -1};
       },
       "$.goal.point", "outside the bounds"},
      {"two goals",
       [](auto& d) {
         d["goal"]["region"] = {{"min", {1, 1}}, {"max", {2, 2}}};
       },
       "$.goal", "exactly one"},
      {"empty region",
       [](auto& d) {
         d["goal"] = {{"region", {{"min", {2, 1}}, {"max", {1, 2}}}}};
       },
       "$.goal.region", "max > min"},
  };
  for (const Fault& fault : faults) {
    nlohmann::json doc = good;
    fault.mutate(doc);
    try {
      parse(doc);
      ADD_FAILURE() << fault.name << ": accepted";
    } catch (const FlaxError& error) {
      EXPECT_EQ(error.code(), ExitCode::kBadInput) << fault.name;
      const std::string what = error.what();
      EXPECT_EQ(what.rfind("test.json: ", 0), 0u) << fault.name << ": " << what;
      EXPECT_NE(what.find(fault.path), std::string::npos) << fault.name << ": " << what;
      EXPECT_NE(what.find(fault.reason), std::string::npos) << fault.name << ": " << what;
    }
  }
  // Not JSON at all: the line and column.
  try {
    parse_scene("{\n  \"format\": \"flax-scene\",\n  oops\n}", "bad.json");
    ADD_FAILURE() << "accepted";
  } catch (const FlaxError& error) {
    EXPECT_EQ(error.code(), ExitCode::kBadInput);
    EXPECT_EQ(std::string(error.what()).rfind("bad.json:3:", 0), 0u) << error.what();
  }
}

// ---- Generator and pictures ------------------------------------------------------------------

TEST(SceneGenerator, WarehousesAreValidDeterministicAndSized) {
  for (int size : {10, 20, 30}) {
    Scene a = warehouse(size, 11), b = warehouse(size, 11);
    EXPECT_EQ(scene_to_json(a), scene_to_json(b));
    Scene back = parse_scene(scene_to_json(a), "generated");
    EXPECT_EQ(scene_to_json(back), scene_to_json(a));
    int racks = 0, light = 0, heavy = 0, stacked_heavy = 0;
    for (const FixedObstacle& f : a.fixed) racks += f.kind == FixedKind::kRack;
    for (const MovableObstacle& m : a.movable) {
      light += m.box_class == BoxClass::kLight;
      heavy += m.box_class == BoxClass::kHeavy;
      stacked_heavy += !m.on.empty() && m.box_class == BoxClass::kHeavy;
    }
    EXPECT_GT(racks, 0) << size;
    EXPECT_GT(light, 0) << size;
    EXPECT_GT(heavy, 0) << size;
    EXPECT_EQ(stacked_heavy, 0) << size;  // only light boxes are ever stacked
    EXPECT_DOUBLE_EQ(a.bounds_max.x, size);
  }
  EXPECT_NE(scene_to_json(warehouse(12, 1)), scene_to_json(warehouse(12, 2)));
  SceneGeneratorOptions bad;
  bad.size = 9;
  try {
    generate_scene(bad, 0);
    ADD_FAILURE();
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kUsage);
  }
}

uint32_t pixel(cairo_surface_t* s, int x, int y) {
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  return *reinterpret_cast<const uint32_t*>(data + y * stride + 4 * x) & 0xffffff;
}

TEST(SceneRender, DrawsStonesObstaclePositionsAndThePathToScale) {
  const std::string dir = testing::TempDir() + "/scene_render";
  std::filesystem::create_directories(dir);
  Scene scene = load_scene(example("scene_aisle.json"));
  ScenePlanResult result = plan(scene);
  ASSERT_EQ(result.exit_code, ExitCode::kPlanFound);
  const std::string skills = dir + "/skills.json";
  std::ofstream(skills) << skills_json(scene, "scene_aisle.json", result);
  SkillTrace trace = load_skill_trace(scene, skills);
  EXPECT_EQ(trace.frames.size(), result.skills.size() + 1);
  EXPECT_GT(trace.robot_path.size(), 3u);
  EXPECT_NEAR(trace.robot_path.back().x, 7.5, 1e-9);

  SceneRenderOptions options;
  options.pixels_per_unit = 40;
  render_scene(scene, skills, dir + "/aisle.png", options);
  render_scene(scene, "", dir + "/aisle.svg", options);
  cairo_surface_t* png = cairo_image_surface_create_from_png((dir + "/aisle.png").c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  // 8 x 3 m at 40 px per metre, with a 12 px margin.
  EXPECT_EQ(cairo_image_surface_get_width(png), 8 * 40 + 24);
  EXPECT_EQ(cairo_image_surface_get_height(png), 3 * 40 + 24);
  // A rack pixel (away from dots), and the black centre dot of a rack position at (2.5, 0.5).
  EXPECT_EQ(pixel(png, 12 + 40 * 2, 12 + 40 * 3 - 5), colors::kRack);
  EXPECT_EQ(pixel(png, 12 + 100, 12 + 100), colors::kObstaclePosition);
  cairo_surface_destroy(png);
  const std::string svg = read_file(dir + "/aisle.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_THROW(render_scene(scene, "", dir + "/aisle.bmp", options), FlaxError);
  // A skill file made for another scene is refused, not drawn wrongly.
  Scene other = load_scene(example("scene_stacked.json"));
  EXPECT_THROW(load_skill_trace(other, skills), FlaxError);
}

}  // namespace
}  // namespace flax::scene
