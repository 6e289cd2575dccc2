// The relational graph: exact features on a hand-made task, and the shape of a MazeNamo graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/pddl.hpp"

namespace flax {
namespace {

constexpr const char* kDomain = R"(
(define (domain tiny)
  (:requirements :strips :typing)
  (:types cell robot - object)
  (:predicates (adj ?a - cell ?b - cell) (at ?r - robot ?c - cell) (free ?c - cell)
               (ready) (painted ?c - cell))
  (:action go :parameters (?r - robot ?a - cell ?b - cell)
    :precondition (and (at ?r ?a) (adj ?a ?b) (free ?b))
    :effect (and (at ?r ?b) (not (at ?r ?a)))))
)";

constexpr const char* kProblem = R"(
(define (problem p) (:domain tiny)
  (:objects c0 c1 c2 - cell r - robot)
  (:init (adj c0 c1) (adj c1 c0) (adj c1 c2) (at r c0) (free c1) (free c2) (ready))
  (:goal (and (at r c2) (painted c2))))
)";

LiftedTask tiny_task() {
  auto domain = parse_domain(kDomain, "<tiny-domain>");
  return parse_problem(kProblem, "<tiny-problem>", domain);
}

float node_feature(const RelationalGraph& g, int node, int column) {
  return g.node_features[static_cast<size_t>(node) * g.node_feature_size + column];
}

int edge_index(const RelationalGraph& g, int sender, int receiver) {
  for (int k = 0; k < g.num_edges; ++k)
    if (g.senders[k] == sender && g.receivers[k] == receiver) return k;
  return -1;
}

TEST(Vocabulary, FromDomainInDeclarationOrder) {
  const LiftedTask task = tiny_task();
  const Vocabulary vocabulary = Vocabulary::from_tasks({&task});
  EXPECT_EQ(vocabulary.types, (std::vector<std::string>{"object", "cell", "robot"}));
  EXPECT_EQ(vocabulary.unary_predicates, (std::vector<std::string>{"free", "painted"}));
  EXPECT_EQ(vocabulary.binary_predicates, (std::vector<std::string>{"adj", "at"}));
  EXPECT_EQ(vocabulary.node_feature_size(), 3 + 2 + 2);
  EXPECT_EQ(vocabulary.edge_feature_size(), 8);
}

TEST(RelationalGraph, ExactFeatures) {
  const LiftedTask task = tiny_task();
  const Vocabulary vocabulary = Vocabulary::from_tasks({&task});
  const RelationalGraph g = build_graph(task, vocabulary);
  const int c0 = *task.find_object("c0"), c1 = *task.find_object("c1"),
            c2 = *task.find_object("c2"), r = *task.find_object("r");
  ASSERT_EQ(g.num_nodes, 4);
  // Columns: types object, cell, robot | init free, painted | goal free, painted.
  EXPECT_EQ(node_feature(g, c0, 1), 1.f);
  EXPECT_EQ(node_feature(g, c0, 0), 0.f);
  EXPECT_EQ(node_feature(g, r, 2), 1.f);
  EXPECT_EQ(node_feature(g, c1, 3), 1.f);  // free c1 in init
  EXPECT_EQ(node_feature(g, c0, 3), 0.f);
  EXPECT_EQ(node_feature(g, c2, 6), 1.f);  // painted c2 in the goal
  EXPECT_EQ(node_feature(g, c2, 4), 0.f);

  // Pairs: c0-c1 (both ways), c1-c2, r-c0 (init), r-c2 (goal): 8 directed edges.
  EXPECT_EQ(g.num_edges, 8);
  EXPECT_TRUE(std::is_sorted(g.senders.begin(), g.senders.end()));
  auto edge = [&](int s, int t, int column) {
    const int k = edge_index(g, s, t);
    EXPECT_GE(k, 0) << s << "->" << t;
    return k < 0 ? -1.f : g.edge_features[static_cast<size_t>(k) * g.edge_feature_size + column];
  };
  // adj: columns 0-3 (init ab, init ba, goal ab, goal ba); at: columns 4-7.
  EXPECT_EQ(edge(c0, c1, 0), 1.f);
  EXPECT_EQ(edge(c0, c1, 1), 1.f);  // adj c1 c0 read backwards
  EXPECT_EQ(edge(c1, c2, 0), 1.f);
  EXPECT_EQ(edge(c1, c2, 1), 0.f);
  EXPECT_EQ(edge(c2, c1, 1), 1.f);
  EXPECT_EQ(edge(c2, c1, 0), 0.f);
  EXPECT_EQ(edge(r, c0, 4), 1.f);
  EXPECT_EQ(edge(c0, r, 5), 1.f);
  EXPECT_EQ(edge(r, c2, 6), 1.f);  // goal at r c2
  EXPECT_EQ(edge(r, c2, 4), 0.f);
  EXPECT_EQ(edge(c2, r, 7), 1.f);
  EXPECT_EQ(edge_index(g, c0, c2), -1);
}

TEST(RelationalGraph, UnknownNamesAreIgnored) {
  const LiftedTask task = tiny_task();
  Vocabulary vocabulary;
  vocabulary.types = {"object", "cell"};  // "robot" unknown: falls back to "object"
  vocabulary.unary_predicates = {"free"};
  vocabulary.binary_predicates = {"adj"};
  const RelationalGraph g = build_graph(task, vocabulary);
  const int r = *task.find_object("r");
  EXPECT_EQ(node_feature(g, r, 0), 1.f);
  EXPECT_EQ(g.node_feature_size, 4);
  EXPECT_EQ(g.num_edges, 4);  // only adj pairs remain
}

TEST(RelationalGraph, RefusesTernaryPredicates) {
  auto domain = parse_domain(R"((define (domain tri) (:predicates (link ?a ?b ?c))
      (:action a :parameters (?x) :precondition (link ?x ?x ?x) :effect (not (link ?x ?x ?x)))))",
                             "<tri>");
  const LiftedTask task =
      parse_problem("(define (problem t) (:domain tri) (:objects a) (:init) (:goal (link a a a)))",
                    "<tri-problem>", domain);
  try {
    build_graph(task, Vocabulary{});
    FAIL() << "a ternary predicate must be refused";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kUnsupported);
    EXPECT_NE(std::string(e.what()).find("link"), std::string::npos);
  }
  EXPECT_THROW(Vocabulary::from_tasks({&task}), FlaxError);
}

TEST(RelationalGraph, MazeNamoTaskShape) {
  const std::string root = FLAX_TEST_DATA_DIR "/reference";
  const LiftedTask task = load_task(root + "/domains/mazenamo.pddl",
                                    root + "/mazenamo/10x10_train/mazenamo_problem_300.pddl");
  const Vocabulary vocabulary = Vocabulary::from_tasks({&task});
  const RelationalGraph g = build_graph(task, vocabulary);
  EXPECT_EQ(g.num_nodes, task.num_objects());
  EXPECT_GT(g.num_edges, 400);
  // Every pair appears in both directions, and no pair twice.
  std::set<std::pair<int, int>> pairs;
  for (int k = 0; k < g.num_edges; ++k) {
    EXPECT_NE(g.senders[k], g.receivers[k]);
    EXPECT_TRUE(pairs.emplace(g.senders[k], g.receivers[k]).second);
  }
  for (const auto& [s, t] : pairs) EXPECT_TRUE(pairs.count({t, s})) << s << "->" << t;
}

}  // namespace
}  // namespace flax
