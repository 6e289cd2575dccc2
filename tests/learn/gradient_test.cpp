// Finite-difference checks of every hand-written backward pass, in double precision.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "learn/gnn.hpp"
#include "learn/layers.hpp"
#include "learn/loss.hpp"

namespace flax::learn {
namespace {

using Mat = Matrix<double>;

Mat random_matrix(int rows, int cols, SplitMix64& rng, double scale = 1.0) {
  Mat m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = (2.0 * rng.uniform() - 1.0) * scale;
  return m;
}

// Central difference of `loss` w.r.t. `value`, compared against `analytic`.
void expect_gradient(double& value, double analytic, const std::function<double()>& loss,
                     const std::string& what) {
  const double eps = 1e-6;
  const double saved = value;
  value = saved + eps;
  const double up = loss();
  value = saved - eps;
  const double down = loss();
  value = saved;
  const double numeric = (up - down) / (2 * eps);
  const double tolerance = 1e-6 + 1e-5 * std::max(std::abs(numeric), std::abs(analytic));
  EXPECT_NEAR(analytic, numeric, tolerance) << what;
}

// A fixed random linear readout of an output makes every output coefficient matter.
double readout(const Mat& y, const Mat& weights) { return (y.array() * weights.array()).sum(); }

void check_all_parameters(Parameters<double>& params, const std::function<double()>& loss,
                          const std::string& prefix = "") {
  int checked = 0;
  for (const TensorSlot& slot : params.slots) {
    if (slot.name.rfind(prefix, 0) != 0) continue;
    for (size_t i = 0; i < slot.size(); ++i) {
      expect_gradient(params.values[slot.offset + i], params.gradients[slot.offset + i], loss,
                      slot.name + "[" + std::to_string(i) + "]");
      ++checked;
    }
  }
  EXPECT_GT(checked, 0) << "no parameter matched '" << prefix << "'";
}

TEST(GradientCheck, Linear) {
  SplitMix64 rng(1);
  Parameters<double> params;
  Linear<double> layer(params, "linear", 5, 4);
  layer.initialize(params, rng);
  Mat x = random_matrix(7, 5, rng);
  const Mat readout_weights = random_matrix(7, 4, rng);
  auto loss = [&] {
    Mat y;
    layer.forward(params, x, y);
    return readout(y, readout_weights);
  };
  params.zero_gradients();
  Mat dx;
  layer.backward(params, x, readout_weights, &dx);
  check_all_parameters(params, loss);
  for (int r = 0; r < x.rows(); ++r)
    for (int c = 0; c < x.cols(); ++c) expect_gradient(x(r, c), dx(r, c), loss, "x");
}

TEST(GradientCheck, Relu) {
  SplitMix64 rng(2);
  Mat pre = random_matrix(6, 5, rng);
  // Keep inputs away from the kink, where the derivative is undefined.
  for (int i = 0; i < pre.size(); ++i)
    if (std::abs(pre.data()[i]) < 0.05) pre.data()[i] = 0.3;
  const Mat readout_weights = random_matrix(6, 5, rng);
  auto loss = [&] {
    Mat post;
    relu_forward(pre, post);
    return readout(post, readout_weights);
  };
  Mat grad = readout_weights;
  relu_backward(pre, grad);
  for (int r = 0; r < pre.rows(); ++r)
    for (int c = 0; c < pre.cols(); ++c) expect_gradient(pre(r, c), grad(r, c), loss, "relu");
}

TEST(GradientCheck, LayerNorm) {
  SplitMix64 rng(3);
  Parameters<double> params;
  LayerNorm<double> norm(params, "norm", 6);
  // Non-trivial gain and offset, so their role in the input gradient is exercised.
  for (double& v : params.values) v = 2.0 * rng.uniform() - 0.5;
  Mat x = random_matrix(5, 6, rng, 3.0);
  const Mat readout_weights = random_matrix(5, 6, rng);
  auto loss = [&] {
    Mat y;
    LayerNormCache<double> cache;
    norm.forward(params, x, cache, y);
    return readout(y, readout_weights);
  };
  Mat y;
  LayerNormCache<double> cache;
  norm.forward(params, x, cache, y);
  params.zero_gradients();
  Mat dx;
  norm.backward(params, cache, readout_weights, dx);
  check_all_parameters(params, loss);
  for (int r = 0; r < x.rows(); ++r)
    for (int c = 0; c < x.cols(); ++c) expect_gradient(x(r, c), dx(r, c), loss, "x");
}

TEST(GradientCheck, Mlp) {
  SplitMix64 rng(4);
  Parameters<double> params;
  Mlp<double> mlp(params, "mlp", 7, 9, 5);
  mlp.initialize(params, rng);
  Mat x = random_matrix(8, 7, rng, 2.0);
  const Mat readout_weights = random_matrix(8, 5, rng);
  auto loss = [&] {
    Mat y;
    MlpCache<double> cache;
    mlp.forward(params, x, cache, y);
    return readout(y, readout_weights);
  };
  Mat y;
  MlpCache<double> cache;
  mlp.forward(params, x, cache, y);
  params.zero_gradients();
  Mat dx;
  mlp.backward(params, x, cache, readout_weights, &dx);
  check_all_parameters(params, loss);
  for (int r = 0; r < x.rows(); ++r)
    for (int c = 0; c < x.cols(); ++c) expect_gradient(x(r, c), dx(r, c), loss, "x");
}

TEST(GradientCheck, WeightedBce) {
  SplitMix64 rng(5);
  Mat logits = random_matrix(9, 1, rng, 4.0);
  std::vector<double> labels;
  for (int i = 0; i < 9; ++i) labels.push_back(i % 3 == 0 ? 1.0 : 0.0);
  Mat d_logits;
  weighted_bce(logits, labels, 10.0, &d_logits);
  auto loss = [&] { return weighted_bce(logits, labels, 10.0, static_cast<Mat*>(nullptr)); };
  for (int i = 0; i < 9; ++i) expect_gradient(logits(i, 0), d_logits(i, 0), loss, "logit");
  // Against the definition, for one positive and one negative.
  Mat one(2, 1);
  one << 0.5, -1.5;
  const double expected =
      (10.0 * std::log1p(std::exp(-0.5)) + std::log1p(std::exp(-1.5))) / 2.0;
  EXPECT_NEAR(weighted_bce(one, std::vector<double>{1.0, 0.0}, 10.0, static_cast<Mat*>(nullptr)),
              expected, 1e-12);
}

// Two small graphs in one batch, one node without edges, a pair related both ways.
GraphBatch<double> random_batch(SplitMix64& rng, int node_features, int edge_features) {
  GraphBatch<double> batch;
  batch.num_nodes = 9;
  const std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 0}, {1, 2}, {2, 3}, {3, 1},
                                                  {0, 3}, {5, 6}, {6, 5}, {6, 7}, {7, 4}};
  batch.num_edges = static_cast<int>(edges.size());
  for (const auto& [s, r] : edges) {
    batch.senders.push_back(s);
    batch.receivers.push_back(r);
  }
  batch.node_features = random_matrix(batch.num_nodes, node_features, rng);
  batch.edge_features = random_matrix(batch.num_edges, edge_features, rng);
  return batch;
}

void check_network(int rounds, const std::string& prefix, uint64_t seed) {
  SplitMix64 rng(seed);
  GnnDims dims;
  dims.node_features = 4;
  dims.edge_features = 3;
  dims.hidden = 5;
  dims.latent = 4;
  dims.rounds = rounds;
  Gnn<double> network(dims);
  network.initialize(seed);
  const GraphBatch<double> batch = random_batch(rng, dims.node_features, dims.edge_features);
  std::vector<double> labels;
  for (int i = 0; i < batch.num_nodes; ++i) labels.push_back(i % 4 == 1 ? 1.0 : 0.0);
  GnnWorkspace<double> workspace;
  auto loss = [&] {
    GnnWorkspace<double> scratch;
    network.forward(batch, scratch);
    return weighted_bce(scratch.logits, labels, 10.0, static_cast<Mat*>(nullptr));
  };
  network.forward(batch, workspace);
  Mat d_logits;
  weighted_bce(workspace.logits, labels, 10.0, &d_logits);
  network.parameters().zero_gradients();
  network.backward(batch, workspace, d_logits);
  check_all_parameters(network.parameters(), loss, prefix);
}

TEST(GradientCheck, EdgeUpdate) { check_network(1, "edge_update", 11); }
TEST(GradientCheck, NodeUpdate) { check_network(1, "node_update", 12); }
TEST(GradientCheck, WholeNetworkThreeRounds) { check_network(3, "", 13); }
TEST(GradientCheck, WholeNetworkTwoRoundsOtherSeed) { check_network(2, "", 14); }

TEST(Network, BatchingEqualsSeparateGraphs) {
  // Stacking graphs into one batch must not let them see each other.
  SplitMix64 rng(21);
  GnnDims dims;
  dims.node_features = 4;
  dims.edge_features = 3;
  Gnn<double> network(dims);
  network.initialize(21);
  const GraphBatch<double> batch = random_batch(rng, dims.node_features, dims.edge_features);
  GnnWorkspace<double> together;
  network.forward(batch, together);
  // Nodes 0-3 and edges 0-5 form the first graph.
  GraphBatch<double> first;
  first.num_nodes = 4;
  first.num_edges = 6;
  first.node_features = batch.node_features.topRows(4);
  first.edge_features = batch.edge_features.topRows(6);
  first.senders.assign(batch.senders.begin(), batch.senders.begin() + 6);
  first.receivers.assign(batch.receivers.begin(), batch.receivers.begin() + 6);
  GnnWorkspace<double> alone;
  network.forward(first, alone);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(alone.logits(i, 0), together.logits(i, 0), 1e-12);
}

TEST(Network, GraphWithoutEdges) {
  GnnDims dims;
  dims.node_features = 2;
  dims.edge_features = 4;
  Gnn<float> network(dims);
  network.initialize(3);
  GraphBatch<float> batch;
  batch.num_nodes = 3;
  batch.node_features = Matrix<float>::Ones(3, 2);
  batch.edge_features.resize(0, 4);
  GnnWorkspace<float> workspace;
  network.forward(batch, workspace);
  ASSERT_EQ(workspace.logits.rows(), 3);
  EXPECT_TRUE(std::isfinite(workspace.logits(0, 0)));
  Matrix<float> d_logits = Matrix<float>::Ones(3, 1);
  network.parameters().zero_gradients();
  network.backward(batch, workspace, d_logits);
  for (float g : network.parameters().gradients) EXPECT_TRUE(std::isfinite(g));
}

}  // namespace
}  // namespace flax::learn
