// Binary cross-entropy on logits with a positive-class weight (PyTorch's BCEWithLogitsLoss with
// pos_weight, mean reduction), and Adam.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "learn/layers.hpp"

namespace flax::learn {

// Numerically stable log(1 + exp(x)).
template <typename T>
T softplus(T x) {
  return std::max(x, T(0)) + std::log1p(std::exp(-std::abs(x)));
}

template <typename T>
T sigmoid(T x) {
  return x >= T(0) ? T(1) / (T(1) + std::exp(-x)) : std::exp(x) / (T(1) + std::exp(x));
}

// loss = mean_i [ w y_i softplus(-z_i) + (1 - y_i) softplus(z_i) ]. Writes dloss/dz when
// `d_logits` is not null.
template <typename T>
double weighted_bce(const Matrix<T>& logits, const std::vector<T>& labels, double positive_weight,
                    Matrix<T>* d_logits) {
  const Eigen::Index n = logits.rows();
  if (d_logits != nullptr) d_logits->resize(n, 1);
  if (n == 0) return 0.0;
  double total = 0.0;
  const T w = static_cast<T>(positive_weight);
  const T inv_n = T(1) / static_cast<T>(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T z = logits(i, 0);
    const T y = labels[i];
    total += static_cast<double>(w * y * softplus(-z) + (T(1) - y) * softplus(z));
    if (d_logits != nullptr) {
      const T s = sigmoid(z);
      (*d_logits)(i, 0) = (-w * y * (T(1) - s) + (T(1) - y) * s) * inv_n;
    }
  }
  return total / static_cast<double>(n);
}

// Adam as PyTorch defines it (betas 0.9 and 0.999, eps 1e-8, bias-corrected, no weight decay).
class Adam {
 public:
  Adam(size_t size, double learning_rate) : rate_(learning_rate), m_(size, 0.f), v_(size, 0.f) {}

  void step(std::vector<float>& values, const std::vector<float>& gradients) {
    ++t_;
    const double correction1 = 1.0 - std::pow(kBeta1, t_);
    const double correction2 = 1.0 - std::pow(kBeta2, t_);
    const float step_size = static_cast<float>(rate_ / correction1);
    const float inv_sqrt_correction2 = static_cast<float>(1.0 / std::sqrt(correction2));
    for (size_t i = 0; i < values.size(); ++i) {
      const float g = gradients[i];
      m_[i] = static_cast<float>(kBeta1) * m_[i] + static_cast<float>(1.0 - kBeta1) * g;
      v_[i] = static_cast<float>(kBeta2) * v_[i] + static_cast<float>(1.0 - kBeta2) * g * g;
      const float denominator = std::sqrt(v_[i]) * inv_sqrt_correction2 + static_cast<float>(kEps);
      values[i] -= step_size * m_[i] / denominator;
    }
  }

 private:
  static constexpr double kBeta1 = 0.9;
  static constexpr double kBeta2 = 0.999;
  static constexpr double kEps = 1e-8;
  double rate_;
  int t_ = 0;
  std::vector<float> m_;
  std::vector<float> v_;
};

}  // namespace flax::learn
