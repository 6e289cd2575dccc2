// ImportanceModel: construction, scoring, and the JSON model file (docs/model-format.md).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "flax/work_meter.hpp"
#include "jsonio/read.hpp"
#include "learn/model_impl.hpp"

namespace flax {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormatName = "flax-importance-model";
constexpr int kFormatVersion = 1;
// Virtual-clock units (flax/work_meter.hpp) per node and edge of a scored graph.
constexpr uint64_t kGnnWorkPerElement = 4;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

[[noreturn]] void bad_model(const std::string& label, const std::string& what) {
  throw FlaxError(ExitCode::kBadInput, label + ": bad model file: " + what);
}

Json number_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

double number_or_nan(const Json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

namespace learn {

GnnDims dims_for(const Vocabulary& vocabulary, const NetworkShape& shape) {
  GnnDims dims;
  dims.node_features = vocabulary.node_feature_size();
  dims.edge_features = vocabulary.edge_feature_size();
  dims.hidden = shape.hidden;
  dims.latent = shape.latent;
  dims.rounds = shape.rounds;
  return dims;
}

template <typename T>
GraphBatch<T> make_batch(const std::vector<const RelationalGraph*>& graphs) {
  GraphBatch<T> batch;
  if (graphs.empty()) return batch;
  const int node_size = graphs.front()->node_feature_size;
  const int edge_size = graphs.front()->edge_feature_size;
  for (const RelationalGraph* graph : graphs) {
    batch.num_nodes += graph->num_nodes;
    batch.num_edges += graph->num_edges;
  }
  batch.node_features.resize(batch.num_nodes, node_size);
  batch.edge_features.resize(batch.num_edges, edge_size);
  batch.senders.reserve(batch.num_edges);
  batch.receivers.reserve(batch.num_edges);
  int node_offset = 0;
  int edge_offset = 0;
  for (const RelationalGraph* graph : graphs) {
    std::copy(graph->node_features.begin(), graph->node_features.end(),
              batch.node_features.data() + static_cast<size_t>(node_offset) * node_size);
    std::copy(graph->edge_features.begin(), graph->edge_features.end(),
              batch.edge_features.data() + static_cast<size_t>(edge_offset) * edge_size);
    for (int k = 0; k < graph->num_edges; ++k) {
      batch.senders.push_back(graph->senders[k] + node_offset);
      batch.receivers.push_back(graph->receivers[k] + node_offset);
    }
    node_offset += graph->num_nodes;
    edge_offset += graph->num_edges;
  }
  return batch;
}

template GraphBatch<float> make_batch<float>(const std::vector<const RelationalGraph*>&);
template GraphBatch<double> make_batch<double>(const std::vector<const RelationalGraph*>&);

}  // namespace learn

ImportanceModel::ImportanceModel() : impl_(std::make_unique<Impl>()) {}
ImportanceModel::~ImportanceModel() = default;
ImportanceModel::ImportanceModel(const ImportanceModel& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
ImportanceModel& ImportanceModel::operator=(const ImportanceModel& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
ImportanceModel::ImportanceModel(ImportanceModel&&) noexcept = default;
ImportanceModel& ImportanceModel::operator=(ImportanceModel&&) noexcept = default;

ImportanceModel::ImportanceModel(std::string domain_name, Vocabulary vocabulary,
                                 NetworkShape shape, uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  if (shape.hidden < 1 || shape.latent < 1 || shape.rounds < 0)
    throw FlaxError(ExitCode::kUsage, "object importance: network widths must be positive");
  impl_->domain_name = lower(std::move(domain_name));
  impl_->vocabulary = std::move(vocabulary);
  impl_->shape = shape;
  impl_->network = learn::Gnn<float>(learn::dims_for(impl_->vocabulary, shape));
  impl_->network.initialize(seed);
}

const std::string& ImportanceModel::domain_name() const { return impl_->domain_name; }
const Vocabulary& ImportanceModel::vocabulary() const { return impl_->vocabulary; }
const NetworkShape& ImportanceModel::shape() const { return impl_->shape; }
TrainingProvenance& ImportanceModel::provenance() { return impl_->provenance; }
const TrainingProvenance& ImportanceModel::provenance() const { return impl_->provenance; }
const std::vector<float>& ImportanceModel::parameters() const {
  return impl_->network.parameters().values;
}

std::vector<float> ImportanceModel::logits(const RelationalGraph& graph) const {
  if (graph.node_feature_size != impl_->vocabulary.node_feature_size() ||
      graph.edge_feature_size != impl_->vocabulary.edge_feature_size()) {
    throw FlaxError(ExitCode::kInternal,
                    "object importance: graph built with another vocabulary than the model's");
  }
  if (graph.num_nodes == 0) return {};
  const learn::GraphBatch<float> batch = learn::make_batch<float>({&graph});
  // One workspace per thread, kept between calls: its matrices keep their capacity, so repeated
  // scoring (training evaluation, benchmarks, a long-lived planner) does not churn the allocator.
  thread_local learn::GnnWorkspace<float> workspace;
  impl_->network.forward(batch, workspace);
  // The portfolio's virtual clock (flax/work_meter.hpp): message passing is linear in the graph.
  count_work(kGnnWorkPerElement * static_cast<uint64_t>(graph.num_nodes + graph.num_edges));
  return std::vector<float>(workspace.logits.data(), workspace.logits.data() + graph.num_nodes);
}

std::vector<double> ImportanceModel::score(const RelationalGraph& graph) const {
  std::vector<double> scores;
  scores.reserve(graph.num_nodes);
  for (float logit : logits(graph)) scores.push_back(1.0 / (1.0 + std::exp(-double(logit))));
  return scores;
}

std::vector<double> ImportanceModel::score(const LiftedTask& task) const {
  if (lower(task.domain->name) != impl_->domain_name) {
    throw FlaxError(ExitCode::kBadInput, "object importance: the model is for domain '" +
                                             impl_->domain_name + "', the task is of domain '" +
                                             task.domain->name + "'");
  }
  return score(build_graph(task, impl_->vocabulary));
}

std::string ImportanceModel::to_json() const {
  const Impl& m = *impl_;
  const TrainingProvenance& p = m.provenance;
  Json file;
  file["format"] = kFormatName;
  file["version"] = kFormatVersion;
  file["domain"] = m.domain_name;
  file["architecture"] = {
      {"network", "ploi-encode-process-decode"},
      {"mlp", "linear-relu-linear-layernorm"},
      {"shared_core", true},
      {"node_features", m.vocabulary.node_feature_size()},
      {"edge_features", m.vocabulary.edge_feature_size()},
      {"hidden", m.shape.hidden},
      {"latent", m.shape.latent},
      {"rounds", m.shape.rounds},
  };
  file["vocabulary"] = {{"types", m.vocabulary.types},
                        {"unary_predicates", m.vocabulary.unary_predicates},
                        {"binary_predicates", m.vocabulary.binary_predicates}};
  file["training"] = {
      {"problem_sources", p.problem_sources},
      {"tasks", p.num_tasks},
      {"validation_tasks", p.num_validation},
      {"skipped_tasks", p.num_skipped},
      {"seed", p.seed},
      {"epochs", p.epochs},
      {"batch_size", p.batch_size},
      {"learning_rate", p.learning_rate},
      {"positive_weight", p.positive_weight},
      {"final_train_loss", number_or_null(p.final_train_loss)},
      {"final_validation_loss", number_or_null(p.final_validation_loss)},
      {"best_epoch", p.best_epoch},
      {"label_engine", p.label_engine},
      {"label_time_cap_seconds", p.label_time_cap_seconds},
  };
  Json weights = Json::object();
  const auto& params = m.network.parameters();
  for (const learn::TensorSlot& slot : params.slots) {
    std::vector<float> values(params.values.begin() + slot.offset,
                              params.values.begin() + slot.offset + slot.size());
    weights[slot.name] = {{"shape", {slot.rows, slot.cols}}, {"values", values}};
  }
  file["weights"] = std::move(weights);
  return file.dump(1) + "\n";
}

void ImportanceModel::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw FlaxError(ExitCode::kBadInput, path + ": cannot write the model file");
  out << to_json();
  if (!out) throw FlaxError(ExitCode::kBadInput, path + ": writing the model file failed");
}

ImportanceModel ImportanceModel::load(const std::string& path,
                                      const std::string& expected_domain) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FlaxError(ExitCode::kBadInput, path + ": cannot open the model file");
  std::stringstream text;
  text << in.rdbuf();
  return from_json(text.str(), path, expected_domain);
}

ImportanceModel ImportanceModel::from_json(const std::string& text, const std::string& label,
                                           const std::string& expected_domain) {
  const Json document = jsonio::parse<Json>(text, label, "a flax model file");
  // Every error names the member: "FILE: bad model file: $.architecture.hidden: expected ...".
  const jsonio::Node<Json> file(document, label, "bad model file: ");
  if (!file.is_object() || file.string_or("format", "") != kFormatName) {
    bad_model(label, std::string("\"format\" is not \"") + kFormatName + "\"");
  }
  const int64_t version = file["version"].integer();
  if (version != kFormatVersion) {
    bad_model(label, "format version " + std::to_string(version) +
                         " is not supported (this flax reads version " +
                         std::to_string(kFormatVersion) + ")");
  }
  const std::string domain = lower(file["domain"].string());
  if (!expected_domain.empty() && domain != lower(expected_domain)) {
    bad_model(label, "the model is for domain '" + domain + "', not for domain '" +
                         lower(expected_domain) + "'");
  }
  Vocabulary vocabulary;
  const auto vocab = file["vocabulary"];
  vocabulary.types = vocab["types"].strings();
  vocabulary.unary_predicates = vocab["unary_predicates"].strings();
  vocabulary.binary_predicates = vocab["binary_predicates"].strings();

  const auto arch = file["architecture"];
  if (arch.string_or("network", "") != "ploi-encode-process-decode" ||
      arch.string_or("mlp", "") != "linear-relu-linear-layernorm" || !arch.has("shared_core") ||
      !arch["shared_core"].boolean()) {
    bad_model(label, "unknown architecture (expected the shared-core PLOI network)");
  }
  NetworkShape shape;
  shape.hidden = static_cast<int>(arch["hidden"].integer(1, 4096));
  shape.latent = static_cast<int>(arch["latent"].integer(1, 4096));
  shape.rounds = static_cast<int>(arch["rounds"].integer(0, 64));
  if (arch["node_features"].integer() != vocabulary.node_feature_size() ||
      arch["edge_features"].integer() != vocabulary.edge_feature_size()) {
    bad_model(label, "feature sizes do not match the vocabulary");
  }

  ImportanceModel model(domain, vocabulary, shape, 0);
  TrainingProvenance& p = model.provenance();
  if (file.has("training")) {
    // Provenance only: read what is there, each value checked for its type.
    const auto t = file["training"];
    constexpr int64_t kMaxCount = std::numeric_limits<int>::max();
    if (t.has("problem_sources")) p.problem_sources = t["problem_sources"].strings();
    p.num_tasks = static_cast<int>(t.integer_or("tasks", 0, 0, kMaxCount));
    p.num_validation = static_cast<int>(t.integer_or("validation_tasks", 0, 0, kMaxCount));
    p.num_skipped = static_cast<int>(t.integer_or("skipped_tasks", 0, 0, kMaxCount));
    p.seed = static_cast<uint64_t>(
        t.integer_or("seed", 0, 0, std::numeric_limits<int64_t>::max()));
    p.epochs = static_cast<int>(t.integer_or("epochs", 0, 0, kMaxCount));
    p.batch_size = static_cast<int>(t.integer_or("batch_size", 0, 0, kMaxCount));
    p.learning_rate = t.number_or("learning_rate", 0.0);
    p.positive_weight = t.number_or("positive_weight", 0.0);
    p.final_train_loss = t.has("final_train_loss") ? number_or_nan(t["final_train_loss"].json())
                                                    : std::numeric_limits<double>::quiet_NaN();
    p.final_validation_loss = t.has("final_validation_loss")
                                  ? number_or_nan(t["final_validation_loss"].json())
                                  : std::numeric_limits<double>::quiet_NaN();
    p.best_epoch = static_cast<int>(t.integer_or("best_epoch", 0, 0, kMaxCount));
    p.label_engine = t.string_or("label_engine", "");
    p.label_time_cap_seconds = t.number_or("label_time_cap_seconds", 0.0);
  }

  const auto weights = file["weights"];
  if (!weights.is_object()) weights.fail("expected an object of weight tensors");
  auto& params = model.impl_->network.parameters();
  if (weights.size() != params.slots.size()) {
    bad_model(label, "expected " + std::to_string(params.slots.size()) + " weight tensors, found " +
                         std::to_string(weights.size()));
  }
  for (const learn::TensorSlot& slot : params.slots) {
    if (!weights.has(slot.name)) bad_model(label, "missing weight tensor '" + slot.name + "'");
    const auto tensor = weights[slot.name];
    const auto dims = tensor["shape"];
    if (dims.size() != 2 || dims.at(0).integer() != slot.rows || dims.at(1).integer() != slot.cols) {
      bad_model(label, "weight tensor '" + slot.name + "' should have shape [" +
                           std::to_string(slot.rows) + ", " + std::to_string(slot.cols) + "]");
    }
    const auto values = tensor["values"];
    if (!values.json().is_array() || values.size() != slot.size()) {
      bad_model(label, "weight tensor '" + slot.name + "' should hold " +
                           std::to_string(slot.size()) + " numbers");
    }
    for (size_t i = 0; i < slot.size(); ++i) {
      const Json& entry = values.json()[i];
      if (!entry.is_number()) values.at(i).fail("expected a number, got " + jsonio::kind_of(entry));
      const float value = entry.template get<float>();
      if (!std::isfinite(value)) values.at(i).fail("not a finite number");
      params.values[slot.offset + i] = value;
    }
  }
  return model;
}

double ImportanceQuality::recall() const {
  const int64_t positives = true_positives + false_negatives;
  return positives == 0 ? 1.0 : static_cast<double>(true_positives) / positives;
}

double ImportanceQuality::precision() const {
  const int64_t predicted = true_positives + false_positives;
  return predicted == 0 ? 1.0 : static_cast<double>(true_positives) / predicted;
}

double ImportanceQuality::kept_fraction() const {
  return objects == 0 ? 0.0 : static_cast<double>(kept) / objects;
}

void ImportanceQuality::add(const LiftedTask& task, const std::vector<double>& scores,
                            const std::vector<ObjectId>& important) {
  std::vector<char> is_important(task.num_objects(), 0);
  for (ObjectId o : important) is_important.at(o) = 1;
  std::vector<char> is_goal(task.num_objects(), 0);
  for (const GoalLiteral& literal : task.goal) {
    for (ObjectId o : literal.atom.args) is_goal.at(o) = 1;
  }
  for (ObjectId o = 0; o < task.num_objects(); ++o) {
    const bool predicted = scores.at(o) >= threshold;
    if (predicted && is_important[o]) ++true_positives;
    if (predicted && !is_important[o]) ++false_positives;
    if (!predicted && is_important[o]) ++false_negatives;
    if (predicted || is_goal[o]) ++kept;
    ++objects;
  }
}

}  // namespace flax
