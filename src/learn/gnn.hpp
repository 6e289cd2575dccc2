// The PLOI encode-process-decode graph network, forward and backward, over a batch of graphs
// stacked into one big disjoint graph (node and edge rows concatenated, edge indices offset).
//
//   encode:  n0 = NodeEncoder(node features), e0 = EdgeEncoder(edge features)
//   process: n = n0, e = e0; repeat `rounds` times with ONE shared core block (as PLOI does):
//              N = [n0 | n], E = [e0 | e]
//              e' = EdgeUpdate([N[receiver] | N[sender] | E])         per edge
//              a  = sum of e' over the edges into each node           per node
//              n' = NodeUpdate([N | a])                               per node
//              n, e = n', e'
//   decode:  logit = n W + b (one per node); score = sigmoid(logit)
// Every MLP is Linear-ReLU-Linear-LayerNorm. The edge update's first Linear is split by input
// block, so the receiver and sender products are computed once per node and gathered per edge;
// this halves the work per edge, which dominates (graphs have a few times more edges than nodes).
#pragma once

#include <cstdint>
#include <vector>

#include "learn/layers.hpp"

namespace flax::learn {

template <typename T>
struct GraphBatch {
  int num_nodes = 0;
  int num_edges = 0;
  Matrix<T> node_features;  // num_nodes x node feature size
  Matrix<T> edge_features;  // num_edges x edge feature size
  std::vector<int32_t> senders;
  std::vector<int32_t> receivers;
};

struct GnnDims {
  int node_features = 0;
  int edge_features = 0;
  int hidden = 16;
  int latent = 16;
  int rounds = 3;
};

template <typename T>
struct RoundCache {
  Matrix<T> receiver_part;  // per node: N W_receiver (the n0 half added from the precomputation)
  Matrix<T> sender_part;    // per node: N W_sender
  MlpCache<T> edge_mlp;     // hidden_pre: the edge update's first Linear, per edge
  Matrix<T> edges_out;      // e'
  Matrix<T> node_pair;      // [n | a]: the round-dependent part of the node update's input
  MlpCache<T> node_mlp;     // hidden_pre: the node update's first Linear, per node
  Matrix<T> nodes_out;      // n'
};

template <typename T>
struct GnnWorkspace {
  MlpCache<T> node_encoder;
  MlpCache<T> edge_encoder;
  Matrix<T> nodes0;
  Matrix<T> edges0;
  // The n0 and e0 halves of every round's first Linear products (the same in each round).
  Matrix<T> receiver0, sender0, edge0_part, node0_part;
  std::vector<RoundCache<T>> rounds;
  Matrix<T> logits;  // num_nodes x 1
  // Backward scratch, and the per-round gradients of the n0/e0 products summed over rounds.
  Matrix<T> d_nodes0, d_edges0, d_nodes, d_edges, d_node_hidden, d_node_pair, d_edges_total;
  Matrix<T> d_edge_hidden, d_receiver, d_sender;
  Matrix<T> sum_d_node_hidden, sum_d_edge_hidden, sum_d_receiver, sum_d_sender;
};

template <typename T>
class Gnn {
 public:
  Gnn() = default;
  explicit Gnn(const GnnDims& dims) : dims_(dims) {
    const int h = dims.hidden;
    const int l = dims.latent;
    node_encoder_ = Mlp<T>(params_, "node_encoder", dims.node_features, h, l);
    edge_encoder_ = Mlp<T>(params_, "edge_encoder", dims.edge_features, h, l);
    // Input rows: [receiver n0 | receiver n | sender n0 | sender n | e0 | e].
    edge_update_ = Mlp<T>(params_, "edge_update", 6 * l, h, l);
    // Input rows: [n0 | n | summed incoming edges].
    node_update_ = Mlp<T>(params_, "node_update", 3 * l, h, l);
    decoder_ = Linear<T>(params_, "decoder", l, 1);
  }

  void initialize(uint64_t seed) {
    SplitMix64 rng(seed);
    node_encoder_.initialize(params_, rng);
    edge_encoder_.initialize(params_, rng);
    edge_update_.initialize(params_, rng);
    node_update_.initialize(params_, rng);
    decoder_.initialize(params_, rng);
  }

  const GnnDims& dims() const { return dims_; }
  Parameters<T>& parameters() { return params_; }
  const Parameters<T>& parameters() const { return params_; }

  // Fills ws.logits (num_nodes x 1).
  //
  // The concatenations [n0 | n] and [e0 | e] are never built: each first-layer product is split
  // by input block, and the n0 and e0 blocks, equal in every round, are computed once.
  void forward(const GraphBatch<T>& batch, GnnWorkspace<T>& ws) const {
    const int l = dims_.latent;
    const int h = dims_.hidden;
    node_encoder_.forward(params_, batch.node_features, ws.node_encoder, ws.nodes0);
    edge_encoder_.forward(params_, batch.edge_features, ws.edge_encoder, ws.edges0);
    ws.rounds.resize(dims_.rounds);
    const auto w = edge_update_.first().weight(params_);
    const auto v = node_update_.first().weight(params_);
    ws.receiver0.noalias() = ws.nodes0 * w.middleRows(0, l);
    ws.sender0.noalias() = ws.nodes0 * w.middleRows(2 * l, l);
    ws.edge0_part.noalias() = ws.edges0 * w.middleRows(4 * l, l);
    ws.edge0_part.rowwise() += edge_update_.first().bias(params_).row(0);
    ws.node0_part.noalias() = ws.nodes0 * v.middleRows(0, l);
    ws.node0_part.rowwise() += node_update_.first().bias(params_).row(0);
    for (int r = 0; r < dims_.rounds; ++r) {
      RoundCache<T>& c = ws.rounds[r];
      const Matrix<T>& nodes = r == 0 ? ws.nodes0 : ws.rounds[r - 1].nodes_out;
      const Matrix<T>& edges = r == 0 ? ws.edges0 : ws.rounds[r - 1].edges_out;

      c.receiver_part = ws.receiver0;
      c.receiver_part.noalias() += nodes * w.middleRows(l, l);
      c.sender_part = ws.sender0;
      c.sender_part.noalias() += nodes * w.middleRows(3 * l, l);
      Matrix<T>& pre = c.edge_mlp.hidden_pre;
      pre = ws.edge0_part;
      pre.noalias() += edges * w.middleRows(5 * l, l);
      for (int k = 0; k < batch.num_edges; ++k) {
        T* row = pre.data() + static_cast<size_t>(k) * h;
        const T* from_receiver =
            c.receiver_part.data() + static_cast<size_t>(batch.receivers[k]) * h;
        const T* from_sender = c.sender_part.data() + static_cast<size_t>(batch.senders[k]) * h;
        for (int j = 0; j < h; ++j) row[j] += from_receiver[j] + from_sender[j];
      }
      edge_update_.forward_from_hidden(params_, c.edge_mlp, c.edges_out);

      c.node_pair.resize(batch.num_nodes, 2 * l);
      c.node_pair.leftCols(l) = nodes;
      c.node_pair.rightCols(l).setZero();
      scatter_add(c.edges_out, batch.receivers, c.node_pair, l);
      Matrix<T>& node_pre = c.node_mlp.hidden_pre;
      node_pre = ws.node0_part;
      node_pre.noalias() += c.node_pair * v.middleRows(l, 2 * l);
      node_update_.forward_from_hidden(params_, c.node_mlp, c.nodes_out);
    }
    const Matrix<T>& last = dims_.rounds == 0 ? ws.nodes0 : ws.rounds.back().nodes_out;
    decoder_.forward(params_, last, ws.logits);
  }

  // Given dL/dlogits (num_nodes x 1) after forward() on the same batch and workspace, ADDS the
  // gradient of every parameter into parameters().gradients.
  void backward(const GraphBatch<T>& batch, GnnWorkspace<T>& ws, const Matrix<T>& d_logits) {
    const int l = dims_.latent;
    const int h = dims_.hidden;
    const int n = batch.num_nodes;
    const int m = batch.num_edges;
    const Matrix<T>& last = dims_.rounds == 0 ? ws.nodes0 : ws.rounds.back().nodes_out;
    decoder_.backward(params_, last, d_logits, &ws.d_nodes);
    ws.d_edges = Matrix<T>::Zero(m, l);
    ws.sum_d_node_hidden = Matrix<T>::Zero(n, h);
    ws.sum_d_edge_hidden = Matrix<T>::Zero(m, h);
    ws.sum_d_receiver = Matrix<T>::Zero(n, h);
    ws.sum_d_sender = Matrix<T>::Zero(n, h);

    const Linear<T>& edge_first = edge_update_.first();
    const Linear<T>& node_first = node_update_.first();
    const auto w = edge_first.weight(params_);
    const auto v = node_first.weight(params_);
    auto dw = params_.gradient(edge_first.weight_offset(), 6 * l, h);
    auto dv = params_.gradient(node_first.weight_offset(), 3 * l, h);
    for (int r = dims_.rounds - 1; r >= 0; --r) {
      RoundCache<T>& c = ws.rounds[r];
      const Matrix<T>& nodes = r == 0 ? ws.nodes0 : ws.rounds[r - 1].nodes_out;
      const Matrix<T>& edges = r == 0 ? ws.edges0 : ws.rounds[r - 1].edges_out;

      node_update_.backward_to_hidden(params_, c.node_mlp, ws.d_nodes, ws.d_node_hidden);
      ws.sum_d_node_hidden += ws.d_node_hidden;
      dv.middleRows(l, 2 * l).noalias() += c.node_pair.transpose() * ws.d_node_hidden;
      ws.d_node_pair.noalias() = ws.d_node_hidden * v.middleRows(l, 2 * l).transpose();

      // The summed edges reach each edge's receiver, so their gradient flows back per edge.
      ws.d_edges_total = ws.d_edges;
      for (int k = 0; k < m; ++k) {
        T* row = ws.d_edges_total.data() + static_cast<size_t>(k) * l;
        const T* from =
            ws.d_node_pair.data() + static_cast<size_t>(batch.receivers[k]) * 2 * l + l;
        for (int j = 0; j < l; ++j) row[j] += from[j];
      }
      edge_update_.backward_to_hidden(params_, c.edge_mlp, ws.d_edges_total, ws.d_edge_hidden);
      ws.sum_d_edge_hidden += ws.d_edge_hidden;
      dw.middleRows(5 * l, l).noalias() += edges.transpose() * ws.d_edge_hidden;
      ws.d_edges.noalias() = ws.d_edge_hidden * w.middleRows(5 * l, l).transpose();

      ws.d_receiver = Matrix<T>::Zero(n, h);
      ws.d_sender = Matrix<T>::Zero(n, h);
      for (int k = 0; k < m; ++k) {
        const T* from = ws.d_edge_hidden.data() + static_cast<size_t>(k) * h;
        T* to_receiver = ws.d_receiver.data() + static_cast<size_t>(batch.receivers[k]) * h;
        T* to_sender = ws.d_sender.data() + static_cast<size_t>(batch.senders[k]) * h;
        for (int j = 0; j < h; ++j) {
          to_receiver[j] += from[j];
          to_sender[j] += from[j];
        }
      }
      ws.sum_d_receiver += ws.d_receiver;
      ws.sum_d_sender += ws.d_sender;
      dw.middleRows(l, l).noalias() += nodes.transpose() * ws.d_receiver;
      dw.middleRows(3 * l, l).noalias() += nodes.transpose() * ws.d_sender;
      ws.d_nodes = ws.d_node_pair.leftCols(l);
      ws.d_nodes.noalias() += ws.d_receiver * w.middleRows(l, l).transpose();
      ws.d_nodes.noalias() += ws.d_sender * w.middleRows(3 * l, l).transpose();
    }
    // Round 0 read n = n0 and e = e0; every round read n0 and e0 through the summed products.
    ws.d_nodes0 = ws.d_nodes;
    ws.d_edges0 = ws.d_edges;
    if (dims_.rounds > 0) {
      dv.middleRows(0, l).noalias() += ws.nodes0.transpose() * ws.sum_d_node_hidden;
      if (ws.sum_d_node_hidden.rows() > 0) {
        params_.gradient(node_first.bias_offset(), 1, h) += ws.sum_d_node_hidden.colwise().sum();
      }
      ws.d_nodes0.noalias() += ws.sum_d_node_hidden * v.middleRows(0, l).transpose();
      dw.middleRows(4 * l, l).noalias() += ws.edges0.transpose() * ws.sum_d_edge_hidden;
      if (ws.sum_d_edge_hidden.rows() > 0) {
        params_.gradient(edge_first.bias_offset(), 1, h) += ws.sum_d_edge_hidden.colwise().sum();
      }
      ws.d_edges0.noalias() += ws.sum_d_edge_hidden * w.middleRows(4 * l, l).transpose();
      dw.middleRows(0, l).noalias() += ws.nodes0.transpose() * ws.sum_d_receiver;
      dw.middleRows(2 * l, l).noalias() += ws.nodes0.transpose() * ws.sum_d_sender;
      ws.d_nodes0.noalias() += ws.sum_d_receiver * w.middleRows(0, l).transpose();
      ws.d_nodes0.noalias() += ws.sum_d_sender * w.middleRows(2 * l, l).transpose();
    }
    node_encoder_.backward(params_, batch.node_features, ws.node_encoder, ws.d_nodes0, nullptr);
    edge_encoder_.backward(params_, batch.edge_features, ws.edge_encoder, ws.d_edges0, nullptr);
  }

 private:
  // target.block(i, column, ., cols(source)) += source rows, summed by index.
  static void scatter_add(const Matrix<T>& source, const std::vector<int32_t>& index,
                          Matrix<T>& target, int column) {
    const Eigen::Index width = source.cols();
    for (size_t k = 0; k < index.size(); ++k) {
      const T* from = source.data() + k * width;
      T* to = target.data() + static_cast<size_t>(index[k]) * target.cols() + column;
      for (Eigen::Index j = 0; j < width; ++j) to[j] += from[j];
    }
  }

  GnnDims dims_;
  Parameters<T> params_;
  Mlp<T> node_encoder_;
  Mlp<T> edge_encoder_;
  Mlp<T> edge_update_;
  Mlp<T> node_update_;
  Linear<T> decoder_;
};

}  // namespace flax::learn
