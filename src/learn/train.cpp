// Training the importance network (contract in include/flax/learn.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "flax/errors.hpp"
#include "flax/learn.hpp"
#include "learn/loss.hpp"
#include "learn/model_impl.hpp"

namespace flax {
namespace {

struct PreparedBatch {
  learn::GraphBatch<float> graphs;
  std::vector<float> labels;
};

PreparedBatch prepare(const std::vector<RelationalGraph>& graphs,
                      const std::vector<std::vector<float>>& labels,
                      const std::vector<size_t>& members) {
  PreparedBatch batch;
  std::vector<const RelationalGraph*> chosen;
  for (size_t index : members) {
    chosen.push_back(&graphs[index]);
    batch.labels.insert(batch.labels.end(), labels[index].begin(), labels[index].end());
  }
  batch.graphs = learn::make_batch<float>(chosen);
  return batch;
}

void shuffle(std::vector<size_t>& items, learn::SplitMix64& rng) {
  for (size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[rng.below(i)]);
}

}  // namespace

int validation_set_size(int num_examples, double fraction) {
  const long held_out = std::lround(fraction * static_cast<double>(num_examples));
  return held_out >= num_examples ? 0 : static_cast<int>(held_out);
}

ImportanceModel train_importance_model(const std::vector<LabeledTask>& examples,
                                       const TrainingOptions& options) {
  if (examples.empty())
    throw FlaxError(ExitCode::kBadInput, "object importance: no labelled tasks to train on");
  if (options.epochs < 0 || options.batch_size < 1 || !(options.learning_rate > 0) ||
      !(options.validation_fraction >= 0 && options.validation_fraction < 1)) {
    throw FlaxError(ExitCode::kUsage, "object importance: bad training options");
  }
  const std::string domain = examples.front().task.domain->name;
  std::vector<const LiftedTask*> tasks;
  for (const LabeledTask& example : examples) {
    if (example.task.domain->name != domain) {
      throw FlaxError(ExitCode::kBadInput, "object importance: training tasks mix domains '" +
                                               domain + "' and '" +
                                               example.task.domain->name + "'");
    }
    tasks.push_back(&example.task);
  }
  const Vocabulary vocabulary = Vocabulary::from_tasks(tasks);

  std::vector<RelationalGraph> graphs;
  std::vector<std::vector<float>> labels;
  graphs.reserve(examples.size());
  for (const LabeledTask& example : examples) {
    graphs.push_back(build_graph(example.task, vocabulary));
    std::vector<float> target(example.task.num_objects(), 0.f);
    for (ObjectId o : example.important) {
      if (o < 0 || o >= example.task.num_objects())
        throw FlaxError(ExitCode::kInternal, "object importance: label names no object");
      target[o] = 1.f;
    }
    labels.push_back(std::move(target));
  }

  learn::SplitMix64 rng(options.seed ^ 0x5DEECE66Dull);
  std::vector<size_t> order(examples.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  shuffle(order, rng);
  const size_t num_validation = static_cast<size_t>(
      validation_set_size(static_cast<int>(examples.size()), options.validation_fraction));
  std::vector<size_t> validation(order.begin(), order.begin() + num_validation);
  std::vector<size_t> training(order.begin() + num_validation, order.end());
  std::sort(validation.begin(), validation.end());
  std::sort(training.begin(), training.end());

  std::vector<PreparedBatch> validation_batches;
  for (size_t start = 0; start < validation.size(); start += options.batch_size) {
    const size_t end = std::min(validation.size(), start + options.batch_size);
    validation_batches.push_back(prepare(
        graphs, labels, std::vector<size_t>(validation.begin() + start, validation.begin() + end)));
  }

  ImportanceModel model(domain, vocabulary, options.shape, options.seed);
  learn::Gnn<float>& network = model.internals().network;
  learn::Parameters<float>& params = network.parameters();
  learn::Adam adam(params.values.size(), options.learning_rate);
  learn::GnnWorkspace<float> workspace;
  learn::Matrix<float> d_logits;

  std::vector<float> best_values = params.values;
  double best_validation = std::numeric_limits<double>::infinity();
  int best_epoch = options.epochs > 0 ? options.epochs - 1 : 0;
  EpochReport report;
  report.train_loss = std::numeric_limits<double>::quiet_NaN();
  report.validation_loss = std::numeric_limits<double>::quiet_NaN();
  std::vector<size_t> epoch_order = training;
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    shuffle(epoch_order, rng);
    double loss_sum = 0.0;
    int batches = 0;
    for (size_t start = 0; start < epoch_order.size(); start += options.batch_size) {
      const size_t end = std::min(epoch_order.size(), start + options.batch_size);
      const PreparedBatch batch = prepare(
          graphs, labels,
          std::vector<size_t>(epoch_order.begin() + start, epoch_order.begin() + end));
      if (batch.graphs.num_nodes == 0) continue;
      network.forward(batch.graphs, workspace);
      loss_sum += learn::weighted_bce(workspace.logits, batch.labels, options.positive_weight,
                                      &d_logits);
      ++batches;
      params.zero_gradients();
      network.backward(batch.graphs, workspace, d_logits);
      adam.step(params.values, params.gradients);
    }
    report.epoch = epoch;
    report.train_loss = batches > 0 ? loss_sum / batches : std::numeric_limits<double>::quiet_NaN();
    if (!validation_batches.empty()) {
      double total = 0.0;
      int64_t nodes = 0;
      for (const PreparedBatch& batch : validation_batches) {
        if (batch.graphs.num_nodes == 0) continue;
        network.forward(batch.graphs, workspace);
        total += learn::weighted_bce(workspace.logits, batch.labels, options.positive_weight,
                                     static_cast<learn::Matrix<float>*>(nullptr)) *
                 batch.graphs.num_nodes;
        nodes += batch.graphs.num_nodes;
      }
      report.validation_loss = nodes > 0 ? total / nodes : std::numeric_limits<double>::quiet_NaN();
      if (report.validation_loss < best_validation) {
        best_validation = report.validation_loss;
        best_values = params.values;
        best_epoch = epoch;
      }
    }
    if (options.on_epoch) options.on_epoch(report);
  }
  if (!validation_batches.empty()) params.values = best_values;

  TrainingProvenance& p = model.provenance();
  p.num_tasks = static_cast<int>(examples.size());
  p.num_validation = static_cast<int>(validation.size());
  p.seed = options.seed;
  p.epochs = options.epochs;
  p.batch_size = options.batch_size;
  p.learning_rate = options.learning_rate;
  p.positive_weight = options.positive_weight;
  p.final_train_loss = report.train_loss;
  p.final_validation_loss = report.validation_loss;
  p.best_epoch = best_epoch;
  return model;
}

}  // namespace flax
