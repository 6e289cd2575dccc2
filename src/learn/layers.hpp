// Dense layers with hand-written backward passes, templated on the scalar so that the float
// network used for training and inference and the double network used by the finite-difference
// gradient checks are the same code.
//
// Conventions: a batch is a row-major matrix with one row per item (node or edge); a Linear layer
// computes y = x W + b with W of shape in x out. All parameters of a network live in one flat
// Parameters buffer (values and gradients side by side), which keeps Adam, serialization and the
// gradient checks simple. backward() ADDS parameter gradients into Parameters::gradients, so a
// caller zeroes them once per batch.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flax::learn {

template <typename T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <typename T>
using RowVector = Eigen::Matrix<T, 1, Eigen::Dynamic>;
template <typename T>
using ColumnVector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

// One named tensor of a Parameters buffer.
struct TensorSlot {
  std::string name;
  size_t offset = 0;
  int rows = 0;
  int cols = 0;
  size_t size() const { return static_cast<size_t>(rows) * static_cast<size_t>(cols); }
};

template <typename T>
struct Parameters {
  std::vector<T> values;
  std::vector<T> gradients;
  std::vector<TensorSlot> slots;

  size_t add(const std::string& name, int rows, int cols) {
    TensorSlot slot{name, values.size(), rows, cols};
    values.resize(values.size() + slot.size(), T(0));
    gradients.resize(values.size(), T(0));
    slots.push_back(slot);
    return slot.offset;
  }
  void zero_gradients() { std::fill(gradients.begin(), gradients.end(), T(0)); }

  Eigen::Map<Matrix<T>> value(size_t offset, int rows, int cols) {
    return Eigen::Map<Matrix<T>>(values.data() + offset, rows, cols);
  }
  Eigen::Map<const Matrix<T>> value(size_t offset, int rows, int cols) const {
    return Eigen::Map<const Matrix<T>>(values.data() + offset, rows, cols);
  }
  Eigen::Map<Matrix<T>> gradient(size_t offset, int rows, int cols) {
    return Eigen::Map<Matrix<T>>(gradients.data() + offset, rows, cols);
  }
};

// splitmix64: a tiny, portable, seeded generator, so that initial weights and data shuffles are
// identical on every platform and standard library.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [0, bound); the slight modulo bias is irrelevant for shuffling datasets.
  uint64_t below(uint64_t bound) { return next() % bound; }

 private:
  uint64_t state_;
};

template <typename T>
class Linear {
 public:
  Linear() = default;
  Linear(Parameters<T>& params, const std::string& name, int in, int out)
      : in_(in), out_(out) {
    weight_ = params.add(name + ".weight", in, out);
    bias_ = params.add(name + ".bias", 1, out);
  }

  int in() const { return in_; }
  int out() const { return out_; }

  // PyTorch's default: weights and biases uniform in +-1/sqrt(fan_in).
  void initialize(Parameters<T>& params, SplitMix64& rng) const {
    const double bound = 1.0 / std::sqrt(static_cast<double>(in_));
    auto fill = [&](size_t offset, size_t count) {
      for (size_t i = 0; i < count; ++i)
        params.values[offset + i] = static_cast<T>((2.0 * rng.uniform() - 1.0) * bound);
    };
    fill(weight_, static_cast<size_t>(in_) * out_);
    fill(bias_, static_cast<size_t>(out_));
  }

  auto weight(const Parameters<T>& params) const { return params.value(weight_, in_, out_); }
  auto bias(const Parameters<T>& params) const { return params.value(bias_, 1, out_); }

  template <typename Input>
  void forward(const Parameters<T>& params, const Eigen::MatrixBase<Input>& x,
               Matrix<T>& y) const {
    y.noalias() = x * weight(params);
    y.rowwise() += bias(params).row(0);
  }

  // Adds dL/dW and dL/db; writes dL/dx when `dx` is not null.
  template <typename Input>
  void backward(Parameters<T>& params, const Eigen::MatrixBase<Input>& x, const Matrix<T>& dy,
                Matrix<T>* dx) const {
    params.gradient(weight_, in_, out_).noalias() += x.transpose() * dy;
    // Eigen's column sums of a matrix without rows offset its null data pointer (undefined
    // behaviour that clang's UBSan reports); with no rows there is nothing to add.
    if (dy.rows() > 0) params.gradient(bias_, 1, out_) += dy.colwise().sum();
    if (dx != nullptr) dx->noalias() = dy * weight(params).transpose();
  }

  size_t weight_offset() const { return weight_; }
  size_t bias_offset() const { return bias_; }

 private:
  int in_ = 0;
  int out_ = 0;
  size_t weight_ = 0;
  size_t bias_ = 0;
};

// ReLU in place; the mask for backward is the sign of the stored pre-activation.
template <typename T>
void relu_forward(const Matrix<T>& pre, Matrix<T>& post) {
  post = pre.cwiseMax(T(0));
}
template <typename T>
void relu_backward(const Matrix<T>& pre, Matrix<T>& grad) {
  const T* p = pre.data();
  T* g = grad.data();
  const Eigen::Index n = grad.size();
  for (Eigen::Index i = 0; i < n; ++i) g[i] = p[i] > T(0) ? g[i] : T(0);
}

template <typename T>
struct LayerNormCache {
  Matrix<T> normalized;          // (x - mean) / std, per row
  ColumnVector<T> inverse_std;   // per row
};

// LayerNorm over each row, with learned per-column gain and offset (PyTorch's eps).
template <typename T>
class LayerNorm {
 public:
  static constexpr double kEpsilon = 1e-5;

  LayerNorm() = default;
  LayerNorm(Parameters<T>& params, const std::string& name, int dim) : dim_(dim) {
    gain_ = params.add(name + ".gain", 1, dim);
    offset_ = params.add(name + ".offset", 1, dim);
  }
  void initialize(Parameters<T>& params) const {
    params.value(gain_, 1, dim_).setOnes();
    params.value(offset_, 1, dim_).setZero();
  }
  int dim() const { return dim_; }

  // Plain pointer loops: rows are short (16), and Eigen's per-row expressions cost more than
  // the arithmetic there.
  void forward(const Parameters<T>& params, const Matrix<T>& x, LayerNormCache<T>& cache,
               Matrix<T>& y) const {
    const Eigen::Index rows = x.rows();
    cache.normalized.resize(rows, dim_);
    cache.inverse_std.resize(rows);
    y.resize(rows, dim_);
    const T* gain = params.values.data() + gain_;
    const T* offset = params.values.data() + offset_;
    const T inv_dim = T(1) / static_cast<T>(dim_);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const T* in = x.data() + r * dim_;
      T* normalized = cache.normalized.data() + r * dim_;
      T* out = y.data() + r * dim_;
      T mean = 0;
      for (int j = 0; j < dim_; ++j) mean += in[j];
      mean *= inv_dim;
      T variance = 0;
      for (int j = 0; j < dim_; ++j) {
        normalized[j] = in[j] - mean;
        variance += normalized[j] * normalized[j];
      }
      const T inv_std = T(1) / std::sqrt(variance * inv_dim + static_cast<T>(kEpsilon));
      cache.inverse_std(r) = inv_std;
      for (int j = 0; j < dim_; ++j) {
        normalized[j] *= inv_std;
        out[j] = normalized[j] * gain[j] + offset[j];
      }
    }
  }

  // dy -> dx; adds gain and offset gradients. With g = dy * gain, per row:
  // dx = inv_std * (g - mean(g) - xhat * mean(g * xhat)).
  void backward(Parameters<T>& params, const LayerNormCache<T>& cache, const Matrix<T>& dy,
                Matrix<T>& dx) const {
    const Eigen::Index rows = dy.rows();
    dx.resize(rows, dim_);
    const T* gain = params.values.data() + gain_;
    T* d_gain = params.gradients.data() + gain_;
    T* d_offset = params.gradients.data() + offset_;
    const T inv_dim = T(1) / static_cast<T>(dim_);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const T* d_out = dy.data() + r * dim_;
      const T* normalized = cache.normalized.data() + r * dim_;
      T* g = dx.data() + r * dim_;
      T sum_g = 0;
      T sum_gx = 0;
      for (int j = 0; j < dim_; ++j) {
        d_gain[j] += d_out[j] * normalized[j];
        d_offset[j] += d_out[j];
        g[j] = d_out[j] * gain[j];
        sum_g += g[j];
        sum_gx += g[j] * normalized[j];
      }
      const T mean_g = sum_g * inv_dim;
      const T mean_gx = sum_gx * inv_dim;
      const T inv_std = cache.inverse_std(r);
      for (int j = 0; j < dim_; ++j) g[j] = (g[j] - mean_g - normalized[j] * mean_gx) * inv_std;
    }
  }

  size_t gain_offset() const { return gain_; }

 private:
  int dim_ = 0;
  size_t gain_ = 0;
  size_t offset_ = 0;
};

template <typename T>
struct MlpCache {
  Matrix<T> hidden_pre;    // first Linear's output, before ReLU
  Matrix<T> hidden;        // after ReLU
  Matrix<T> output_pre;    // second Linear's output, before LayerNorm
  LayerNormCache<T> norm;
  // Scratch for backward.
  Matrix<T> d_output_pre;
  Matrix<T> d_hidden;
};

// Linear - ReLU - Linear - LayerNorm, the one MLP shape of the PLOI network. The first layer can
// be computed by the caller (forward_from_hidden / backward_to_hidden), which lets the edge update
// evaluate its [receiver, sender, edge] product per node instead of per edge.
template <typename T>
class Mlp {
 public:
  Mlp() = default;
  Mlp(Parameters<T>& params, const std::string& name, int in, int hidden, int out)
      : first_(params, name + ".linear1", in, hidden),
        second_(params, name + ".linear2", hidden, out),
        norm_(params, name + ".norm", out) {}

  void initialize(Parameters<T>& params, SplitMix64& rng) const {
    first_.initialize(params, rng);
    second_.initialize(params, rng);
    norm_.initialize(params);
  }
  const Linear<T>& first() const { return first_; }
  int in() const { return first_.in(); }
  int out() const { return second_.out(); }

  template <typename Input>
  void forward(const Parameters<T>& params, const Eigen::MatrixBase<Input>& x, MlpCache<T>& cache,
               Matrix<T>& y) const {
    first_.forward(params, x, cache.hidden_pre);
    forward_from_hidden(params, cache, y);
  }

  // Expects cache.hidden_pre to hold the first Linear's output.
  void forward_from_hidden(const Parameters<T>& params, MlpCache<T>& cache, Matrix<T>& y) const {
    relu_forward(cache.hidden_pre, cache.hidden);
    second_.forward(params, cache.hidden, cache.output_pre);
    norm_.forward(params, cache.output_pre, cache.norm, y);
  }

  // dy -> dL/d(hidden_pre) in `d_hidden_pre`; adds gradients of the second Linear and the norm.
  void backward_to_hidden(Parameters<T>& params, MlpCache<T>& cache, const Matrix<T>& dy,
                          Matrix<T>& d_hidden_pre) const {
    norm_.backward(params, cache.norm, dy, cache.d_output_pre);
    second_.backward(params, cache.hidden, cache.d_output_pre, &d_hidden_pre);
    relu_backward(cache.hidden_pre, d_hidden_pre);
  }

  template <typename Input>
  void backward(Parameters<T>& params, const Eigen::MatrixBase<Input>& x, MlpCache<T>& cache,
                const Matrix<T>& dy, Matrix<T>* dx) const {
    backward_to_hidden(params, cache, dy, cache.d_hidden);
    first_.backward(params, x, cache.d_hidden, dx);
  }

 private:
  Linear<T> first_;
  Linear<T> second_;
  LayerNorm<T> norm_;
};

}  // namespace flax::learn
