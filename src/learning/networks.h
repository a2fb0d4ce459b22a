#pragma once

// Internal to coder_learning: the LibTorch modules behind SacAgent and Policy.

#include <torch/nn/module.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/normalization.h>
#include <torch/nn/pimpl.h>

#include <vector>

#include "coder/core/coder_config.h"

namespace coder {
namespace learning {

/// The convolutional part of the encoder: 3x3 convs (stride 2, then 1), ReLU.
/// Takes float images in [0, 1]; returns flattened features.
class ConvTrunkImpl : public torch::nn::Module {
 public:
  ConvTrunkImpl(int in_channels, int crop_size, const core::EncoderConfig& config);
  torch::Tensor forward(const torch::Tensor& images);
  std::int64_t outFeatures() const { return out_features_; }

 private:
  std::vector<torch::nn::Conv2d> convs_;
  std::int64_t out_features_ = 0;
};
TORCH_MODULE(ConvTrunk);

/// While alive, the CPU ops that autocast lowers (convolutions, matrix
/// products) run in bfloat16; the fp32 weights they read are cast per use, so
/// gradients reach fp32 master weights.
class Bf16Autocast {
 public:
  Bf16Autocast();
  ~Bf16Autocast();
  Bf16Autocast(const Bf16Autocast&) = delete;
  Bf16Autocast& operator=(const Bf16Autocast&) = delete;

 private:
  bool was_enabled_;
};

/// Linear -> LayerNorm on top of the conv features (the encoder's head).
/// bfloat16 features (from convolutions under Bf16Autocast) run the Linear,
/// the widest matrix product of the networks (39,200 -> 50 at 84 px), in
/// bfloat16 too; the LayerNorm and the output are always fp32.
class ProjectionImpl : public torch::nn::Module {
 public:
  ProjectionImpl(std::int64_t in_features, int feature_dim);
  torch::Tensor forward(const torch::Tensor& features);

 private:
  torch::nn::Linear fc_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
};
TORCH_MODULE(Projection);

/// One Q head: (feature + action) -> hidden -> hidden -> 1, ReLU between;
/// with `layer_norm`, a LayerNorm on each hidden layer before its ReLU.
class QHeadImpl : public torch::nn::Module {
 public:
  QHeadImpl(int feature_dim, int action_dim, int hidden_dim, bool layer_norm);
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& action);

 private:
  torch::nn::Linear l1_{nullptr}, l2_{nullptr}, l3_{nullptr};
  torch::nn::LayerNorm n1_{nullptr}, n2_{nullptr};  // null without layer_norm
};
TORCH_MODULE(QHead);

struct ActorOutput {
  torch::Tensor mu;       ///< tanh(mean)
  torch::Tensor pi;       ///< tanh(sample); equals mu when not sampling
  torch::Tensor log_pi;   ///< log-probability of pi (N x 1), defined when sampling
  torch::Tensor log_std;  ///< squashed into [log_std_min, log_std_max]
};

/// Tanh-Gaussian actor with its own encoder head on the shared conv features.
class ActorImpl : public torch::nn::Module {
 public:
  ActorImpl(std::int64_t conv_features, int action_dim, const core::CoderConfig& config);
  ActorOutput forward(const torch::Tensor& conv_features, bool sample);

 private:
  Projection proj_{nullptr};
  torch::nn::Linear l1_{nullptr}, l2_{nullptr}, l3_{nullptr};
  double log_std_min_;
  double log_std_max_;
};
TORCH_MODULE(Actor);

/// Orthogonal init for linear layers, delta-orthogonal for convolutions
/// (ReLU gain), zero biases.
void initWeights(torch::nn::Module& module);

/// target <- (1 - tau) target + tau source, parameter by parameter.
void softUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau);

/// uint8 N x C x H x W in a host buffer -> float [0, 1] tensor on `device`,
/// in channels-last memory format (the logical shape stays N x C x H x W).
torch::Tensor imagesToTensor(std::vector<std::uint8_t>* pixels, int n, int channels, int side,
                             const torch::Device& device);

}  // namespace learning
}  // namespace coder
