#include "networks.h"

#include <ATen/autocast_mode.h>
#include <torch/nn/init.h>

#include <cmath>

namespace coder {
namespace learning {

ConvTrunkImpl::ConvTrunkImpl(int in_channels, int crop_size, const core::EncoderConfig& config) {
  int side = crop_size;
  int channels = in_channels;
  for (int i = 0; i < config.conv_layers; ++i) {
    const int stride = i == 0 ? 2 : 1;
    convs_.push_back(register_module(
        "conv" + std::to_string(i),
        torch::nn::Conv2d(torch::nn::Conv2dOptions(channels, config.filters, 3).stride(stride))));
    channels = config.filters;
    side = (side - 3) / stride + 1;
  }
  out_features_ = static_cast<std::int64_t>(channels) * side * side;
}

torch::Tensor ConvTrunkImpl::forward(const torch::Tensor& images) {
  torch::Tensor x = images;
  for (auto& conv : convs_) {
    x = torch::relu(conv->forward(x));
  }
  return x.flatten(1);
}

Bf16Autocast::Bf16Autocast() : was_enabled_(at::autocast::is_cpu_enabled()) {
  at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
  at::autocast::set_cpu_enabled(true);
  at::autocast::increment_nesting();
}

Bf16Autocast::~Bf16Autocast() {
  if (at::autocast::decrement_nesting() == 0) {
    at::autocast::clear_cache();
  }
  at::autocast::set_cpu_enabled(was_enabled_);
}

ProjectionImpl::ProjectionImpl(std::int64_t in_features, int feature_dim)
    : fc_(register_module("fc", torch::nn::Linear(in_features, feature_dim))),
      norm_(register_module("norm",
                            torch::nn::LayerNorm(torch::nn::LayerNormOptions({feature_dim})))) {}

torch::Tensor ProjectionImpl::forward(const torch::Tensor& features) {
  if (features.scalar_type() != torch::kBFloat16) {
    return norm_->forward(fc_->forward(features));
  }
  torch::Tensor y;
  {
    Bf16Autocast bf16;
    y = fc_->forward(features);
  }
  return norm_->forward(y.to(torch::kFloat));
}

QHeadImpl::QHeadImpl(int feature_dim, int action_dim, int hidden_dim, bool layer_norm)
    : l1_(register_module("l1", torch::nn::Linear(feature_dim + action_dim, hidden_dim))),
      l2_(register_module("l2", torch::nn::Linear(hidden_dim, hidden_dim))),
      l3_(register_module("l3", torch::nn::Linear(hidden_dim, 1))) {
  if (layer_norm) {
    // Registered after l1-l3, so the heads without them keep their names
    // and their parameter order.
    n1_ = register_module("n1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({hidden_dim})));
    n2_ = register_module("n2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({hidden_dim})));
  }
}

torch::Tensor QHeadImpl::forward(const torch::Tensor& features, const torch::Tensor& action) {
  torch::Tensor x = l1_->forward(torch::cat({features, action}, 1));
  x = torch::relu(n1_ ? n1_->forward(x) : x);
  x = l2_->forward(x);
  x = torch::relu(n2_ ? n2_->forward(x) : x);
  return l3_->forward(x);
}

ActorImpl::ActorImpl(std::int64_t conv_features, int action_dim, const core::CoderConfig& config)
    : proj_(register_module("proj", Projection(conv_features, config.encoder.feature_dim))),
      l1_(register_module("l1",
                          torch::nn::Linear(config.encoder.feature_dim, config.actor.hidden_dim))),
      l2_(register_module("l2",
                          torch::nn::Linear(config.actor.hidden_dim, config.actor.hidden_dim))),
      l3_(register_module("l3", torch::nn::Linear(config.actor.hidden_dim, 2 * action_dim))),
      log_std_min_(config.actor.log_std_min),
      log_std_max_(config.actor.log_std_max) {}

ActorOutput ActorImpl::forward(const torch::Tensor& conv_features, bool sample) {
  torch::Tensor x = proj_->forward(conv_features);
  x = torch::relu(l1_->forward(x));
  x = torch::relu(l2_->forward(x));
  // The Gaussian and its tanh squashing in fp32 even when the layers ran in
  // bf16 (a no-op for fp32 layers).
  auto chunks = l3_->forward(x).to(torch::kFloat).chunk(2, 1);
  const torch::Tensor mean = chunks[0];
  torch::Tensor log_std = torch::tanh(chunks[1]);
  log_std = log_std_min_ + 0.5 * (log_std_max_ - log_std_min_) * (log_std + 1.0);

  ActorOutput out;
  out.log_std = log_std;
  out.mu = torch::tanh(mean);
  if (!sample) {
    out.pi = out.mu;
    return out;
  }
  const torch::Tensor noise = torch::randn_like(mean);
  const torch::Tensor raw = mean + noise * log_std.exp();
  const double log_two_pi = std::log(2.0 * M_PI);
  torch::Tensor log_pi = (-0.5 * noise.pow(2) - log_std).sum(1, true) -
                         0.5 * log_two_pi * static_cast<double>(mean.size(1));
  out.pi = torch::tanh(raw);
  // Change of variables for the tanh squashing.
  log_pi = log_pi - torch::log(torch::relu(1.0 - out.pi.pow(2)) + 1e-6).sum(1, true);
  out.log_pi = log_pi;
  return out;
}

void initWeights(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  const double relu_gain = std::sqrt(2.0);
  for (auto& child : module.modules(/*include_self=*/true)) {
    if (auto* linear = child->as<torch::nn::Linear>()) {
      torch::nn::init::orthogonal_(linear->weight);
      linear->bias.zero_();
    } else if (auto* conv = child->as<torch::nn::Conv2d>()) {
      auto& w = conv->weight;
      w.zero_();
      torch::Tensor center = torch::empty({w.size(0), w.size(1)});
      torch::nn::init::orthogonal_(center, relu_gain);
      w.select(2, w.size(2) / 2).select(2, w.size(3) / 2).copy_(center);
      conv->bias.zero_();
    }
  }
}

void softUpdate(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  auto target_params = target.parameters();
  const auto source_params = source.parameters();
  for (std::size_t i = 0; i < target_params.size(); ++i) {
    target_params[i].mul_(1.0 - tau).add_(source_params[i], tau);
  }
}

torch::Tensor imagesToTensor(std::vector<std::uint8_t>* pixels, int n, int channels, int side,
                             const torch::Device& device) {
  // Channels-last (NHWC) strides: oneDNN's convolutions take them without the
  // reorder into their blocked layout that plain NCHW costs on every call.
  return torch::from_blob(pixels->data(), {n, channels, side, side}, torch::kUInt8)
      .to(device, torch::kFloat, /*non_blocking=*/false, /*copy=*/false,
          torch::MemoryFormat::ChannelsLast)
      .div_(255.0);
}

}  // namespace learning
}  // namespace coder
