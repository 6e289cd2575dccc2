// What an ImportanceModel holds, shared by the model file code and the trainer.
#pragma once

#include <string>
#include <vector>

#include "flax/learn.hpp"
#include "learn/gnn.hpp"

namespace flax {

struct ImportanceModel::Impl {
  std::string domain_name;
  Vocabulary vocabulary;
  NetworkShape shape;
  TrainingProvenance provenance;
  learn::Gnn<float> network;
};

namespace learn {

GnnDims dims_for(const Vocabulary& vocabulary, const NetworkShape& shape);

// Stacks graphs into one disjoint batch (edge indices shifted by each graph's node offset).
template <typename T>
GraphBatch<T> make_batch(const std::vector<const RelationalGraph*>& graphs);

}  // namespace learn
}  // namespace flax
