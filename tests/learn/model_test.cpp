// Training and the model file: fitting a tiny dataset, determinism, save/load, refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/pddl.hpp"
#include "learn/layers.hpp"

namespace flax {
namespace {

// A chain of cells; the goal marks one cell. Important: the goal cell and its neighbours, which
// the network can only tell from one round of message passing.
constexpr const char* kDomain = R"(
(define (domain chain)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (next ?a - cell ?b - cell) (marked ?c - cell) (lit ?c - cell))
  (:action mark :parameters (?a - cell ?b - cell)
    :precondition (and (next ?a ?b) (lit ?a)) :effect (and (marked ?b))))
)";

struct ChainSet {
  std::shared_ptr<const Domain> domain;
  std::vector<LabeledTask> examples;
};

ChainSet chain_examples(int count, uint64_t seed, const char* domain_text = kDomain) {
  ChainSet set;
  set.domain = parse_domain(domain_text, "<chain>");
  learn::SplitMix64 rng(seed);
  for (int t = 0; t < count; ++t) {
    const int length = 6 + static_cast<int>(rng.below(6));
    const int goal = static_cast<int>(rng.below(length));
    // ostringstream rather than string concatenation: g++ 12 -Wrestrict misfires on the latter.
    std::ostringstream text;
    text << "(define (problem c" << t << ") (:domain chain) (:objects";
    for (int i = 0; i < length; ++i) text << " c" << i;
    text << " - cell) (:init (lit c0)";
    for (int i = 0; i + 1 < length; ++i) text << " (next c" << i << " c" << i + 1 << ")";
    text << ") (:goal (marked c" << goal << ")))";
    LabeledTask example{parse_problem(text.str(), "<chain-problem>", set.domain), {}};
    for (int i = std::max(0, goal - 1); i <= std::min(length - 1, goal + 1); ++i) {
      std::ostringstream name;
      name << "c" << i;
      example.important.push_back(*example.task.find_object(name.str()));
    }
    set.examples.push_back(std::move(example));
  }
  return set;
}

TrainingOptions quick_options(int epochs) {
  TrainingOptions options;
  options.seed = 7;
  options.epochs = epochs;
  options.batch_size = 8;
  options.learning_rate = 1e-2;
  return options;
}

TEST(Training, FitsATinyDataset) {
  const ChainSet set = chain_examples(24, 1);
  TrainingOptions options = quick_options(150);
  options.validation_fraction = 0.0;
  std::vector<EpochReport> reports;
  options.on_epoch = [&](const EpochReport& r) { reports.push_back(r); };
  const ImportanceModel model = train_importance_model(set.examples, options);
  ASSERT_EQ(reports.size(), 150u);
  EXPECT_TRUE(std::isnan(reports.back().validation_loss));
  EXPECT_LT(reports.back().train_loss, 0.2 * reports.front().train_loss);

  int correct = 0, total = 0;
  for (const LabeledTask& example : set.examples) {
    const std::vector<double> scores = model.score(example.task);
    for (ObjectId o = 0; o < example.task.num_objects(); ++o) {
      const bool important = std::find(example.important.begin(), example.important.end(), o) !=
                             example.important.end();
      correct += (scores[o] >= 0.5) == important;
      ++total;
    }
  }
  EXPECT_GE(correct, total - 1) << correct << " of " << total;
}

TEST(Training, SameSeedSameWeights) {
  const ChainSet set = chain_examples(12, 2);
  const ImportanceModel a = train_importance_model(set.examples, quick_options(5));
  const ImportanceModel b = train_importance_model(set.examples, quick_options(5));
  EXPECT_EQ(a.parameters(), b.parameters());
  TrainingOptions other = quick_options(5);
  other.seed = 8;
  const ImportanceModel c = train_importance_model(set.examples, other);
  EXPECT_NE(a.parameters(), c.parameters());
}

TEST(Training, ValidationSplitKeepsBestEpoch) {
  const ChainSet set = chain_examples(20, 3);
  TrainingOptions options = quick_options(10);
  std::vector<EpochReport> reports;
  options.on_epoch = [&](const EpochReport& r) { reports.push_back(r); };
  const ImportanceModel model = train_importance_model(set.examples, options);
  EXPECT_EQ(model.provenance().num_validation, 2);
  EXPECT_EQ(model.provenance().num_tasks, 20);
  double best = reports.front().validation_loss;
  for (const EpochReport& r : reports) best = std::min(best, r.validation_loss);
  EXPECT_EQ(reports[model.provenance().best_epoch].validation_loss, best);
}

TEST(ModelFile, RoundTripGivesIdenticalScores) {
  const ChainSet set = chain_examples(12, 4);
  ImportanceModel model = train_importance_model(set.examples, quick_options(3));
  model.provenance().problem_sources = {"somewhere/train"};
  const std::string path =
      (std::filesystem::temp_directory_path() / "flax_learn_roundtrip_model.json").string();
  model.save(path);
  const ImportanceModel loaded = ImportanceModel::load(path, "chain");
  std::remove(path.c_str());
  EXPECT_EQ(loaded.parameters(), model.parameters());
  EXPECT_EQ(loaded.vocabulary(), model.vocabulary());
  EXPECT_EQ(loaded.provenance().problem_sources, model.provenance().problem_sources);
  for (const LabeledTask& example : set.examples)
    EXPECT_EQ(loaded.score(example.task), model.score(example.task));
  // Saving is deterministic: the same model gives the same bytes.
  EXPECT_EQ(loaded.to_json(), model.to_json());
}

void expect_bad_model(const std::string& text, const std::string& expected_domain,
                      const std::string& message_part) {
  try {
    ImportanceModel::from_json(text, "model.json", expected_domain);
    FAIL() << "accepted a bad model file (expected: " << message_part << ")";
  } catch (const FlaxError& e) {
    EXPECT_EQ(e.code(), ExitCode::kBadInput);
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("model.json", 0), 0u) << e.what();
  }
}

TEST(ModelFile, RefusesDamagedOrForeignFiles) {
  const ChainSet set = chain_examples(4, 5);
  const ImportanceModel model = train_importance_model(set.examples, quick_options(1));
  const std::string text = model.to_json();
  expect_bad_model(text, "mazenamo", "for domain 'chain'");
  expect_bad_model(text.substr(0, text.size() / 2), "", "malformed JSON, expected a flax model file: syntax error");
  expect_bad_model("", "", "model.json:1:1: malformed JSON");
  auto edited = [&](const std::function<void(nlohmann::ordered_json&)>& edit) {
    nlohmann::ordered_json file = nlohmann::ordered_json::parse(text);
    edit(file);
    return file.dump();
  };
  expect_bad_model(edited([](auto& f) { f["format"] = "blah"; }), "", "format");
  expect_bad_model(edited([](auto& f) { f["version"] = 9; }), "", "version 9");
  expect_bad_model(
      edited([](auto& f) { f["weights"]["decoder.weight"]["shape"] = {16, 2}; }), "", "shape");
  expect_bad_model(edited([](auto& f) { f["weights"]["decoder.bias"]["values"][0] = "x"; }), "",
                   "bad model file: $.weights.decoder.bias.values[0]: expected a number, got string");
  expect_bad_model(edited([](auto& f) { f["weights"].erase("decoder.bias"); }), "",
                   "weight tensors");
  expect_bad_model(edited([](auto& f) { f["vocabulary"]["types"].push_back("extra"); }), "",
                   "feature sizes");
  expect_bad_model(edited([](auto& f) { f["architecture"]["hidden"] = "wide"; }), "",
                   "bad model file: $.architecture.hidden: expected an integer from 1 to 4096, got string");
  EXPECT_THROW(ImportanceModel::load("/nonexistent/flax/model.json"), FlaxError);
}

TEST(ModelFile, TaskOfAnotherDomainIsRefused) {
  const ChainSet set = chain_examples(4, 6);
  const ImportanceModel model = train_importance_model(set.examples, quick_options(1));
  auto other = parse_domain("(define (domain other) (:predicates (p ?x)))", "<other>");
  const LiftedTask task =
      parse_problem("(define (problem o) (:domain other) (:objects a) (:init) (:goal (p a)))",
                    "<other-problem>", other);
  EXPECT_THROW(model.score(task), FlaxError);
}

TEST(ModelFile, UnknownPredicatesOfANewTaskAreIgnored) {
  const ChainSet set = chain_examples(6, 7);
  const ImportanceModel model = train_importance_model(set.examples, quick_options(2));
  // The same domain with one more predicate, used in the task: the model scores as before.
  const char* extended = R"(
(define (domain chain)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (next ?a - cell ?b - cell) (marked ?c - cell) (lit ?c - cell) (painted ?c - cell)
               (wired ?a - cell ?b - cell))
  (:action mark :parameters (?a - cell ?b - cell)
    :precondition (and (next ?a ?b) (lit ?a)) :effect (and (marked ?b))))
)";
  auto domain = parse_domain(extended, "<chain-extended>");
  const LiftedTask& original = set.examples.front().task;
  std::string text = write_problem(original);
  text.replace(text.find("(:init") + 6, 0, " (painted c1) (wired c0 c2)");
  const LiftedTask task = parse_problem(text, "<extended-problem>", domain);
  EXPECT_EQ(model.score(task), model.score(original));
}

TEST(Quality, CountsAtAThreshold) {
  const ChainSet set = chain_examples(1, 8);
  const LabeledTask& example = set.examples.front();
  std::vector<double> scores(example.task.num_objects(), 0.1);
  scores[example.important.front()] = 0.9;
  ImportanceQuality quality;
  quality.threshold = 0.5;
  quality.add(example.task, scores, example.important);
  EXPECT_EQ(quality.true_positives, 1);
  EXPECT_EQ(quality.false_positives, 0);
  EXPECT_EQ(quality.false_negatives, static_cast<int64_t>(example.important.size()) - 1);
  EXPECT_DOUBLE_EQ(quality.precision(), 1.0);
  EXPECT_EQ(quality.objects, example.task.num_objects());
  EXPECT_GE(quality.kept, 1);
}

}  // namespace
}  // namespace flax
