// Object importance: the relational graph of a lifted task, the PLOI graph network that scores
// every object, training it from labelled tasks, and the model file.
//
// Contract:
// - A Vocabulary (type names, unary and binary predicate names) fixes the feature layout. It is
//   built from the training tasks and stored in the model, so a model reads any later task of its
//   domain the same way. A task may use names the vocabulary lacks: an unknown predicate is
//   ignored (it carries no feature) and an object of an unknown type takes the one-hot of its
//   nearest ancestor type the vocabulary knows (none if no ancestor is known). Nothing is an
//   error there, since a model must still score tasks of a slightly extended domain.
// - Predicates of arity 0 carry no feature; a domain declaring a predicate of arity > 2 is refused
//   with FlaxError(kUnsupported), both when building a vocabulary and a graph.
// - Node features of object o: [one-hot type | unary predicates true of o in init | unary goal
//   atoms of o]. An edge (sender a, receiver b) exists for every ordered pair of distinct objects
//   that some binary predicate relates in init or in the (positive) goal, in either order; its
//   features are, per binary predicate p: [p(a,b) in init, p(b,a) in init, p(a,b) in goal,
//   p(b,a) in goal]. Edges are sorted by (sender, receiver). Negated goal literals and atoms
//   p(a,a) carry no feature.
// - Scores are in [0, 1], one per object of the task in object-id order. Scoring is
//   deterministic, and a saved and reloaded model scores bit-for-bit the same.
// - Training is deterministic for a given seed and example list (same weights on every run).
// - Model files are JSON (docs/model-format.md). A damaged, truncated or inconsistent file, or one
//   made for another domain than the one asked for, is refused with FlaxError(kBadInput).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flax/lifted_task.hpp"

namespace flax {

struct Vocabulary {
  std::vector<std::string> types;
  std::vector<std::string> unary_predicates;
  std::vector<std::string> binary_predicates;

  int node_feature_size() const {
    return static_cast<int>(types.size() + 2 * unary_predicates.size());
  }
  int edge_feature_size() const { return static_cast<int>(4 * binary_predicates.size()); }

  // Adds the types and the unary and binary predicates of `domain` not yet present, in
  // declaration order (so the layout is stable for a fixed list of training tasks).
  void extend(const Domain& domain);
  static Vocabulary from_tasks(const std::vector<const LiftedTask*>& tasks);

  friend bool operator==(const Vocabulary&, const Vocabulary&) = default;
};

// The relational graph: dense features, row-major, one row per node (object) or edge.
struct RelationalGraph {
  int num_nodes = 0;
  int num_edges = 0;
  int node_feature_size = 0;
  int edge_feature_size = 0;
  std::vector<float> node_features;  // num_nodes x node_feature_size
  std::vector<float> edge_features;  // num_edges x edge_feature_size
  std::vector<int32_t> senders;      // per edge: the object a of the pair (a, b)
  std::vector<int32_t> receivers;    // per edge: the object b
};

RelationalGraph build_graph(const LiftedTask& task, const Vocabulary& vocabulary);

struct NetworkShape {
  int hidden = 16;  // width of every MLP's hidden layer
  int latent = 16;  // width of node and edge embeddings
  int rounds = 3;   // message-passing rounds; one core block shared by all rounds (as PLOI)
  friend bool operator==(const NetworkShape&, const NetworkShape&) = default;
};

// How a model was trained, kept in the file so that a model can be reproduced. No dates: the
// same training run writes the same file.
struct TrainingProvenance {
  std::vector<std::string> problem_sources;  // e.g. the problem directories given to `flax train`
  int num_tasks = 0;             // labelled tasks used (train + validation)
  int num_validation = 0;
  int num_skipped = 0;           // tasks given but left out (labels timed out, unsolvable)
  uint64_t seed = 0;
  int epochs = 0;
  int batch_size = 0;
  double learning_rate = 0.0;
  double positive_weight = 0.0;
  double final_train_loss = 0.0;
  double final_validation_loss = 0.0;  // NaN when there was no validation set
  int best_epoch = 0;                  // the epoch whose weights were kept
  double label_time_cap_seconds = 0.0;
  std::string label_engine;
};

class ImportanceModel {
 public:
  ImportanceModel();
  ~ImportanceModel();
  ImportanceModel(const ImportanceModel&);
  ImportanceModel& operator=(const ImportanceModel&);
  ImportanceModel(ImportanceModel&&) noexcept;
  ImportanceModel& operator=(ImportanceModel&&) noexcept;

  // A freshly initialised (untrained) network for `vocabulary`, weights drawn from `seed`.
  ImportanceModel(std::string domain_name, Vocabulary vocabulary, NetworkShape shape,
                  uint64_t seed);

  // Reads a model file. `expected_domain`, when not empty, must equal the model's domain name
  // (compared case-insensitively). Any problem: FlaxError(kBadInput) naming the file.
  static ImportanceModel load(const std::string& path, const std::string& expected_domain = "");
  static ImportanceModel from_json(const std::string& text, const std::string& label,
                                   const std::string& expected_domain = "");
  void save(const std::string& path) const;
  std::string to_json() const;

  // One score in [0, 1] per object of `task`. The task's domain name must be the model's
  // (FlaxError kBadInput otherwise).
  std::vector<double> score(const LiftedTask& task) const;
  std::vector<double> score(const RelationalGraph& graph) const;
  // Logits (pre-sigmoid) per node.
  std::vector<float> logits(const RelationalGraph& graph) const;

  const std::string& domain_name() const;
  const Vocabulary& vocabulary() const;
  const NetworkShape& shape() const;
  TrainingProvenance& provenance();
  const TrainingProvenance& provenance() const;
  // The flat parameter vector (for tests: same seed -> same weights).
  const std::vector<float>& parameters() const;

  // The network behind the model, for the trainer and the tests (src/learn/model_impl.hpp).
  struct Impl;
  Impl& internals() { return *impl_; }
  const Impl& internals() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// A training example: a task and which of its objects are important.
struct LabeledTask {
  LiftedTask task;
  std::vector<ObjectId> important;
};

struct EpochReport {
  int epoch = 0;                 // 0-based
  double train_loss = 0.0;       // mean over the epoch's batches (weights changing within it)
  double validation_loss = 0.0;  // NaN when there is no validation set
};

struct TrainingOptions {
  uint64_t seed = 0;
  int epochs = 301;
  int batch_size = 16;
  double learning_rate = 1e-3;
  double positive_weight = 10.0;       // weight of the important class in the BCE loss
  double validation_fraction = 0.1;    // rounded to a whole number of tasks
  NetworkShape shape;
  std::function<void(const EpochReport&)> on_epoch;  // progress; may be empty
};

// Trains a model for the domain of the examples (all must share one domain name; otherwise
// FlaxError kBadInput). Keeps the weights of the epoch with the lowest validation loss (the last
// epoch when there is no validation set), as PLOI does. Fills the provenance it knows (counts,
// seed, epochs, losses); the caller adds sources and label settings.
ImportanceModel train_importance_model(const std::vector<LabeledTask>& examples,
                                       const TrainingOptions& options);

// How many of `num_examples` tasks train_importance_model() holds out for validation:
// round(fraction * n), and none when that would leave nothing to train on.
int validation_set_size(int num_examples, double fraction);

// Quality of scores against labels at one threshold.
struct ImportanceQuality {
  double threshold = 0.0;
  int64_t true_positives = 0;
  int64_t false_positives = 0;
  int64_t false_negatives = 0;
  int64_t objects = 0;
  int64_t kept = 0;  // objects scoring >= threshold, plus goal objects (restrict() keeps those)
  double recall() const;
  double precision() const;
  double kept_fraction() const;
  void add(const LiftedTask& task, const std::vector<double>& scores,
           const std::vector<ObjectId>& important);
};

}  // namespace flax
