#include "coder/learning/sac_agent.h"

#include <ATen/CPUGeneratorImpl.h>
#include <ATen/Context.h>
#include <torch/autograd.h>
#include <torch/nn/functional/loss.h>
#include <torch/optim/adam.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <sstream>

#include "coder/core/atomic_file.h"
#include "coder/core/error.h"
#include "coder/core/random_state.h"
#include "coder/learning/image_crop.h"
#include "coder/learning/torch_runtime.h"
#include "networks.h"
#include "policy_archive.h"

namespace coder {
namespace learning {

namespace {

constexpr const char* kCheckpointFormat = "coder-checkpoint-1";

std::vector<torch::Tensor> join(std::initializer_list<std::vector<torch::Tensor>> lists) {
  std::vector<torch::Tensor> out;
  for (const auto& l : lists) {
    out.insert(out.end(), l.begin(), l.end());
  }
  return out;
}

torch::optim::Adam makeAdam(const std::vector<torch::Tensor>& params, double lr, double beta1) {
  return torch::optim::Adam(params, torch::optim::AdamOptions(lr).betas({beta1, 0.999}));
}

void requireFinite(const torch::Tensor& value, const std::string& what) {
  if (!std::isfinite(value.item<double>())) {
    throw InvalidInput("update refused: " + what + " is not finite; weights left untouched");
  }
}

}  // namespace

struct SacAgent::Impl {
  core::CoderConfig cfg;
  torch::Device device{torch::kCPU};
  int channels;
  int image;
  int crop;

  ConvTrunk trunk{nullptr};
  Projection critic_proj{nullptr};
  QHead q1{nullptr}, q2{nullptr};
  ConvTrunk target_trunk{nullptr};
  Projection target_proj{nullptr};
  QHead target_q1{nullptr}, target_q2{nullptr};
  Actor actor{nullptr};
  torch::Tensor log_alpha;
  torch::Tensor contrastive_w;  // undefined once pre-training is over
  double target_entropy = -kActionDim;

  std::unique_ptr<torch::optim::Adam> critic_opt, actor_opt, alpha_opt, pretrain_opt, bc_opt;
  std::int64_t updates = 0;
  std::int64_t pretrain_iterations = 0;
  bool pretrained = false;
  std::mt19937_64 rng;
  std::vector<std::uint8_t> crop_a, crop_b;

  explicit Impl(const core::CoderConfig& config)
      : cfg(config),
        channels(3 * config.observation.cameras),
        image(config.observation.image_size),
        crop(config.observation.crop_size),
        rng(static_cast<std::uint64_t>(config.seed) * 7919U + 17U) {
    cfg.validateDevice();  // a config built in code has not been through load()
    cfg.precision = TorchRuntime::resolvePrecision(cfg.precision, cfg.device);
    if (cfg.device == "cuda") {
      if (!at::hasCUDA()) {
        throw ConfigError(
            "device: cuda requested but this LibTorch has no CUDA support or no GPU is present; "
            "build against a CUDA LibTorch (Torch_DIR) or set device: cpu");
      }
      device = torch::Device(torch::kCUDA);
    }
    torch::manual_seed(static_cast<std::uint64_t>(cfg.seed));
    const int feat = cfg.encoder.feature_dim;
    trunk = ConvTrunk(channels, crop, cfg.encoder);
    critic_proj = Projection(trunk->outFeatures(), feat);
    q1 = QHead(feat, kActionDim, cfg.critic.hidden_dim, cfg.critic.layer_norm);
    q2 = QHead(feat, kActionDim, cfg.critic.hidden_dim, cfg.critic.layer_norm);
    actor = Actor(trunk->outFeatures(), kActionDim, cfg);
    target_trunk = ConvTrunk(channels, crop, cfg.encoder);
    target_proj = Projection(trunk->outFeatures(), feat);
    target_q1 = QHead(feat, kActionDim, cfg.critic.hidden_dim, cfg.critic.layer_norm);
    target_q2 = QHead(feat, kActionDim, cfg.critic.hidden_dim, cfg.critic.layer_norm);
    for (torch::nn::Module* m : onlineModules()) {
      initWeights(*m);
      m->to(device);
    }
    for (torch::nn::Module* m : targetModules()) {
      m->to(device);
    }
    copyTargets();
    log_alpha =
        torch::full({1}, std::log(cfg.sac.init_temperature), torch::TensorOptions().device(device))
            .requires_grad_(true);
    contrastive_w =
        torch::rand({feat, feat}, torch::TensorOptions().device(device)).requires_grad_(true);
    makeOptimisers();
  }

  // Conv features of `images` for learning, in the configured precision:
  // bfloat16 features under bf16, which the Projection heads consume as
  // such (acting and the policy export stay fp32 throughout).
  torch::Tensor features(ConvTrunk& net, const torch::Tensor& images) {
    if (cfg.precision != "bf16") {
      return net->forward(images);
    }
    Bf16Autocast bf16;
    return net->forward(images);
  }

  // The cloning term's weight at this update: sac.actor_bc_weight, falling
  // linearly to 0 over sac.actor_bc_decay_updates updates when that is set.
  double cloningWeight() const {
    const double w = cfg.sac.actor_bc_weight;
    const double span = cfg.sac.actor_bc_decay_updates;
    if (span <= 0.0) {
      return w;
    }
    return w * std::max(0.0, 1.0 - static_cast<double>(updates) / span);
  }

  // A batch's per-transition flags (n of them, 0 or 1) as an n x 1 float
  // column on the device.
  torch::Tensor flagColumn(const std::vector<std::uint8_t>& flags, int n) const {
    return torch::from_blob(const_cast<std::uint8_t*>(flags.data()), {n, 1}, torch::kUInt8)
        .to(device, torch::kFloat);
  }

  // N x 1: 1 where a batch's flag is set, 0 for the rest (all 0 when the
  // batch carries no such flags).
  torch::Tensor maskOf(const std::vector<std::uint8_t>& flags, int n) const {
    if (flags.empty()) {
      return torch::zeros({n, 1}, torch::TensorOptions().device(device));
    }
    return flagColumn(flags, n);
  }

  // Clipped double Q: the lower of the two heads' values of actions `a`
  // in projected features `z`, of the online heads or the target ones.
  torch::Tensor minQ(const torch::Tensor& z, const torch::Tensor& a) {
    return torch::min(q1->forward(z, a), q2->forward(z, a));
  }
  torch::Tensor minTargetQ(const torch::Tensor& z, const torch::Tensor& a) {
    return torch::min(target_q1->forward(z, a), target_q2->forward(z, a));
  }

  std::vector<torch::nn::Module*> onlineModules() {
    return {trunk.get(), critic_proj.get(), q1.get(), q2.get(), actor.get()};
  }
  std::vector<torch::nn::Module*> targetModules() {
    return {target_trunk.get(), target_proj.get(), target_q1.get(), target_q2.get()};
  }

  void copyTargets() {
    softUpdate(*target_trunk, *trunk, 1.0);
    softUpdate(*target_proj, *critic_proj, 1.0);
    softUpdate(*target_q1, *q1, 1.0);
    softUpdate(*target_q2, *q2, 1.0);
  }

  std::vector<torch::Tensor> criticParams() {
    return join(
        {trunk->parameters(), critic_proj->parameters(), q1->parameters(), q2->parameters()});
  }

  void makeOptimisers() {
    const auto& s = cfg.sac;
    critic_opt =
        std::make_unique<torch::optim::Adam>(makeAdam(criticParams(), s.critic_lr, s.critic_beta1));
    actor_opt = std::make_unique<torch::optim::Adam>(
        makeAdam(actor->parameters(), s.actor_lr, s.actor_beta1));
    alpha_opt =
        std::make_unique<torch::optim::Adam>(makeAdam({log_alpha}, s.alpha_lr, s.alpha_beta1));
    if (contrastive_w.defined()) {
      pretrain_opt = std::make_unique<torch::optim::Adam>(
          makeAdam(join({trunk->parameters(), critic_proj->parameters(), {contrastive_w}}),
                   cfg.pretrain.lr, 0.9));
    } else {
      pretrain_opt.reset();
    }
    bc_opt = std::make_unique<torch::optim::Adam>(
        makeAdam(join({trunk->parameters(), actor->parameters()}), cfg.bc.lr, 0.9));
  }

  void checkImages(const std::vector<std::uint8_t>& pixels, int n, const char* field) const {
    const std::size_t expected =
        static_cast<std::size_t>(n) * channels * static_cast<std::size_t>(image) * image;
    if (pixels.size() != expected) {
      std::ostringstream msg;
      msg << "batch." << field << ": expected " << n << " x " << channels << " x " << image << " x "
          << image << " = " << expected << " bytes, got " << pixels.size();
      throw InvalidInput(msg.str());
    }
  }

  void checkBatch(const Batch& b, bool transitions) const {
    if (b.size < 1) {
      throw InvalidInput("batch.size: expected at least 1, got " + std::to_string(b.size));
    }
    if (b.channels != channels || b.height != image || b.width != image) {
      std::ostringstream msg;
      msg << "batch images: expected " << channels << " x " << image << " x " << image
          << " (channels x height x width), got " << b.channels << " x " << b.height << " x "
          << b.width;
      throw InvalidInput(msg.str());
    }
    checkImages(b.obs, b.size, "obs");
    if (!transitions) {
      return;
    }
    checkImages(b.next_obs, b.size, "next_obs");
    const auto n = static_cast<std::size_t>(b.size);
    if (b.actions.size() != n * kActionDim || b.rewards.size() != n || b.terminals.size() != n) {
      throw InvalidInput(
          "batch: expected " + std::to_string(n * kActionDim) + " actions, " + std::to_string(n) +
          " rewards and terminals; got " + std::to_string(b.actions.size()) + ", " +
          std::to_string(b.rewards.size()) + ", " + std::to_string(b.terminals.size()));
    }
    for (std::size_t i = 0; i < b.actions.size(); ++i) {
      if (!std::isfinite(b.actions[i])) {
        throw InvalidInput("batch.actions[" + std::to_string(i) + "] is not finite");
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(b.rewards[i])) {
        throw InvalidInput("batch.rewards[" + std::to_string(i) + "] is not finite");
      }
    }
    auto check_flags = [n](const std::vector<std::uint8_t>& flags, const char* field) {
      if (!flags.empty() && flags.size() != n) {
        throw InvalidInput(std::string("batch.") + field + ": expected " + std::to_string(n) +
                           " flags or none, got " + std::to_string(flags.size()));
      }
    };
    check_flags(b.is_demo, "is_demo");
    check_flags(b.rewarded, "rewarded");
  }

  torch::Tensor cropped(const std::vector<std::uint8_t>& pixels, int n, bool random,
                        std::vector<std::uint8_t>* buffer) {
    buffer->resize(static_cast<std::size_t>(n) * channels * crop * crop);
    if (random) {
      ImageCrop::random(pixels.data(), n, channels, image, image, crop, &rng, buffer->data());
    } else {
      ImageCrop::center(pixels.data(), n, channels, image, image, crop, buffer->data());
    }
    return imagesToTensor(buffer, n, channels, crop, device);
  }

  torch::Tensor alpha() const { return log_alpha.exp(); }

  // Everything a checkpoint holds, by archive key (save and load agree on it).
  std::vector<std::pair<std::string, torch::nn::Module*>> namedModules() {
    return {{"trunk", trunk.get()},
            {"critic_proj", critic_proj.get()},
            {"q1", q1.get()},
            {"q2", q2.get()},
            {"actor", actor.get()},
            {"target_trunk", target_trunk.get()},
            {"target_proj", target_proj.get()},
            {"target_q1", target_q1.get()},
            {"target_q2", target_q2.get()}};
  }
  // pretrain_opt is null once pre-training is over.
  std::vector<std::pair<std::string, torch::optim::Adam*>> namedOptimisers() {
    return {{"critic_opt", critic_opt.get()},
            {"actor_opt", actor_opt.get()},
            {"alpha_opt", alpha_opt.get()},
            {"bc_opt", bc_opt.get()},
            {"pretrain_opt", pretrain_opt.get()}};
  }
};

SacAgent::SacAgent(const core::CoderConfig& config) : impl_(std::make_unique<Impl>(config)) {}

SacAgent::~SacAgent() = default;

SacAgent::ActionArray SacAgent::act(const std::vector<std::uint8_t>& obs, bool eval) {
  Impl& m = *impl_;
  m.checkImages(obs, 1, "obs");
  torch::NoGradGuard no_grad;
  const torch::Tensor x = m.cropped(obs, 1, false, &m.crop_a);
  const ActorOutput out = m.actor->forward(m.trunk->forward(x), !eval);
  const torch::Tensor a = (eval ? out.mu : out.pi).to(torch::kCPU).contiguous();
  ActionArray action{};
  std::copy(a.data_ptr<float>(), a.data_ptr<float>() + kActionDim, action.begin());
  return action;
}

double SacAgent::criticValue(const std::vector<std::uint8_t>& obs, const ActionArray& action) {
  Impl& m = *impl_;
  m.checkImages(obs, 1, "obs");
  torch::NoGradGuard no_grad;
  const torch::Tensor x = m.cropped(obs, 1, false, &m.crop_a);
  const torch::Tensor z = m.critic_proj->forward(m.trunk->forward(x));
  const torch::Tensor a = torch::tensor(std::vector<float>(action.begin(), action.end()))
                              .reshape({1, kActionDim})
                              .to(m.device);
  return m.minQ(z, a).item<double>();
}

Metrics SacAgent::update(const Batch& batch) {
  Impl& m = *impl_;
  m.checkBatch(batch, true);
  const int n = batch.size;
  const bool random = m.cfg.augmentation.random_crop;
  const torch::Tensor obs = m.cropped(batch.obs, n, random, &m.crop_a);
  const torch::Tensor next_obs = m.cropped(batch.next_obs, n, random, &m.crop_b);
  auto opts = torch::TensorOptions().dtype(torch::kFloat);
  const torch::Tensor action =
      torch::from_blob(const_cast<float*>(batch.actions.data()), {n, kActionDim}, opts)
          .to(m.device);
  const torch::Tensor reward =
      torch::from_blob(const_cast<float*>(batch.rewards.data()), {n, 1}, opts).to(m.device);
  const torch::Tensor not_done = 1.0 - m.flagColumn(batch.terminals, n);

  torch::Tensor target_q;
  double max_target = 0.0;
  {
    torch::NoGradGuard no_grad;
    const ActorOutput next = m.actor->forward(m.features(m.trunk, next_obs), true);
    const torch::Tensor z = m.target_proj->forward(m.features(m.target_trunk, next_obs));
    const torch::Tensor v = m.minTargetQ(z, next.pi) - m.alpha() * next.log_pi;
    target_q = reward + not_done * m.cfg.sac.discount * v;
    max_target = target_q.max().item<double>();
    if (m.cfg.sac.critic_target_max > 0.0) {
      target_q = target_q.clamp_max(m.cfg.sac.critic_target_max);
    }
  }

  // The conv features of obs are computed once: with gradients for the
  // critic, detached for the actor (whose loss must not reach the convs).
  const torch::Tensor h = m.features(m.trunk, obs);
  const torch::Tensor z = m.critic_proj->forward(h);
  const torch::Tensor current_q1 = m.q1->forward(z, action);
  const torch::Tensor current_q2 = m.q2->forward(z, action);
  const torch::Tensor critic_loss = torch::nn::functional::mse_loss(current_q1, target_q) +
                                    torch::nn::functional::mse_loss(current_q2, target_q);

  Metrics metrics;
  const bool actor_step = m.updates % m.cfg.sac.actor_update_every == 0;
  torch::Tensor actor_loss, alpha_loss, entropy, policy_entropy;
  if (actor_step) {
    const torch::Tensor hd = h.detach();
    const ActorOutput out = m.actor->forward(hd, true);
    const torch::Tensor zd = m.critic_proj->forward(hd);
    const torch::Tensor q = m.minQ(zd, out.pi);
    actor_loss = (m.alpha().detach() * out.log_pi - q).mean();
    const double bc_weight = m.cloningWeight();
    if (bc_weight > 0.0) {
      // Q-filtered cloning: only the batch actions the critic rates above the
      // policy's own deterministic action pull the actor's mean toward them
      // (every batch action, with sac.actor_bc_unfiltered; the demo actions
      // whatever the critic says, with sac.actor_bc_keep_demos).
      torch::Tensor filter;
      {
        torch::NoGradGuard no_grad;
        if (m.cfg.sac.actor_bc_unfiltered) {
          filter = torch::ones({batch.size, 1}, torch::TensorOptions().device(m.device));
        } else {
          // The critic's own values of the batch actions, from its loss above.
          const torch::Tensor q_batch = torch::min(current_q1, current_q2).detach();
          const torch::Tensor mu = out.mu.detach();
          const torch::Tensor q_mu = m.minQ(zd, mu);
          filter = (q_batch > q_mu).to(torch::kFloat);
          if (m.cfg.sac.actor_bc_keep_demos) {
            filter = torch::max(filter, m.maskOf(batch.is_demo, batch.size));
          }
        }
        if (m.cfg.sac.actor_bc_demos_only) {
          filter = filter * m.maskOf(batch.is_demo, batch.size);
        }
        if (m.cfg.sac.actor_bc_rewarded_only) {
          filter = filter * m.maskOf(batch.rewarded, batch.size);
        }
      }
      const torch::Tensor cloning = (filter * (out.mu - action).pow(2).sum(1, true)).mean();
      actor_loss = actor_loss + bc_weight * q.detach().abs().mean() * cloning;
      metrics["actor_bc_share"] = filter.mean().item<double>();
    } else if (m.cfg.sac.actor_bc_weight > 0.0) {
      // The term has decayed away: a NaN share says so (the loop's logs keep
      // the last value of a metric that an update leaves out).
      metrics["actor_bc_share"] = std::nan("");
    }
    alpha_loss = (m.alpha() * (-out.log_pi - m.target_entropy).detach()).mean();
    // The Gaussian's entropy before tanh, and the squashed policy's, -E[log pi]
    // over the batch (one sample per state), which the temperature steers
    // towards target_entropy; tanh contracts, so the squashed one is the
    // lower in expectation, far lower when the mean saturates.
    entropy = (0.5 * static_cast<double>(out.log_std.size(1)) * (1.0 + std::log(2.0 * M_PI)) +
               out.log_std.sum(1))
                  .mean();
    policy_entropy = -out.log_pi.detach().mean();
  }

  // Nothing is stepped unless every loss is finite.
  requireFinite(critic_loss, "critic loss");
  if (actor_step) {
    requireFinite(actor_loss, "actor loss");
    requireFinite(alpha_loss, "temperature loss");
  }

  m.critic_opt->zero_grad();
  critic_loss.backward();
  if (actor_step) {
    // Gradients for the actor only: the critic's heads in its loss stay put.
    const auto actor_params = m.actor->parameters();
    const auto grads = torch::autograd::grad({actor_loss}, actor_params);
    for (std::size_t i = 0; i < actor_params.size(); ++i) {
      actor_params[i].mutable_grad() = grads[i];
    }
    m.alpha_opt->zero_grad();
    alpha_loss.backward();
  }
  m.critic_opt->step();
  if (actor_step) {
    m.actor_opt->step();
    m.alpha_opt->step();
    metrics["actor_loss"] = actor_loss.item<double>();
    metrics["alpha_loss"] = alpha_loss.item<double>();
    metrics["entropy"] = entropy.item<double>();
    metrics["policy_entropy"] = policy_entropy.item<double>();
  }
  if (m.updates % m.cfg.sac.target_update_every == 0) {
    softUpdate(*m.target_q1, *m.q1, m.cfg.sac.critic_tau);
    softUpdate(*m.target_q2, *m.q2, m.cfg.sac.critic_tau);
    softUpdate(*m.target_trunk, *m.trunk, m.cfg.sac.encoder_tau);
    softUpdate(*m.target_proj, *m.critic_proj, m.cfg.sac.encoder_tau);
  }
  ++m.updates;
  metrics["critic_loss"] = critic_loss.item<double>();
  metrics["mean_q"] = current_q1.mean().item<double>();
  metrics["max_target"] = max_target;
  metrics["alpha"] = m.alpha().item<double>();
  return metrics;
}

Metrics SacAgent::pretrainStep(const Batch& frames) {
  Impl& m = *impl_;
  if (!m.contrastive_w.defined()) {
    throw Error("contrastive pre-training already finished; W was discarded");
  }
  m.checkBatch(frames, false);
  const int n = frames.size;
  if (n < 2) {
    throw InvalidInput("pre-training batch: needs at least 2 frames for negatives, got 1");
  }
  const torch::Tensor anchor = m.cropped(frames.obs, n, true, &m.crop_a);
  const torch::Tensor positive = m.cropped(frames.obs, n, true, &m.crop_b);
  const torch::Tensor query = m.critic_proj->forward(m.features(m.trunk, anchor));
  torch::Tensor key;
  {
    torch::NoGradGuard no_grad;
    key = m.target_proj->forward(m.features(m.target_trunk, positive));
  }
  torch::Tensor logits = torch::matmul(torch::matmul(query, m.contrastive_w), key.t());
  logits = logits - std::get<0>(logits.max(1, true));
  const torch::Tensor labels =
      torch::arange(n, torch::TensorOptions().dtype(torch::kLong)).to(m.device);
  const torch::Tensor loss = torch::nn::functional::cross_entropy(logits, labels);
  requireFinite(loss, "contrastive loss");
  m.pretrain_opt->zero_grad();
  loss.backward();
  m.pretrain_opt->step();
  softUpdate(*m.target_trunk, *m.trunk, m.cfg.pretrain.key_tau);
  softUpdate(*m.target_proj, *m.critic_proj, m.cfg.pretrain.key_tau);
  ++m.pretrain_iterations;
  const double accuracy =
      (std::get<1>(logits.max(1)) == labels).to(torch::kFloat).mean().item<double>();
  return {{"contrastive_loss", loss.item<double>()}, {"contrastive_accuracy", accuracy}};
}

void SacAgent::finishPretraining() {
  Impl& m = *impl_;
  m.contrastive_w = torch::Tensor();
  m.pretrain_opt.reset();
  m.pretrained = true;
}

Metrics SacAgent::behaviourCloningStep(const Batch& batch) {
  Impl& m = *impl_;
  m.checkBatch(batch, false);
  const auto n = static_cast<std::size_t>(batch.size);
  if (batch.actions.size() != n * kActionDim) {
    throw InvalidInput("batch.actions: expected " + std::to_string(n * kActionDim) +
                       " values, got " + std::to_string(batch.actions.size()));
  }
  const torch::Tensor obs =
      m.cropped(batch.obs, batch.size, m.cfg.augmentation.random_crop, &m.crop_a);
  const torch::Tensor target = torch::from_blob(const_cast<float*>(batch.actions.data()),
                                                {batch.size, kActionDim}, torch::kFloat)
                                   .to(m.device);
  const ActorOutput out = m.actor->forward(m.features(m.trunk, obs), false);
  const torch::Tensor loss = torch::nn::functional::mse_loss(out.mu, target);
  requireFinite(loss, "behaviour cloning loss");
  m.bc_opt->zero_grad();
  loss.backward();
  m.bc_opt->step();
  return {{"bc_loss", loss.item<double>()}};
}

void SacAgent::save(const std::string& path) const {
  Impl& m = *impl_;
  torch::serialize::OutputArchive archive;
  archive.write("format", c10::IValue(std::string(kCheckpointFormat)));
  writeShape(&archive, m.cfg);
  const auto modules = m.namedModules();
  for (const auto& entry : modules) {
    torch::serialize::OutputArchive sub;
    entry.second->save(sub);
    archive.write(entry.first, sub);
  }
  const auto optimisers = m.namedOptimisers();
  for (const auto& entry : optimisers) {
    if (entry.second != nullptr) {
      torch::serialize::OutputArchive sub;
      entry.second->save(sub);
      archive.write(entry.first, sub);
    }
  }
  archive.write("log_alpha", m.log_alpha.detach());
  if (m.contrastive_w.defined()) {
    archive.write("contrastive_w", m.contrastive_w.detach());
  }
  archive.write("updates", c10::IValue(m.updates));
  archive.write("pretrain_iterations", c10::IValue(m.pretrain_iterations));
  archive.write("pretrained", c10::IValue(m.pretrained));
  // The random streams too, so that a run resumed from here draws the crops
  // and the policy's noise an uninterrupted one would.
  archive.write("crop_rng", c10::IValue(core::randomStateToText(m.rng)));
  {
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    archive.write("torch_cpu_rng", generator.get_state());
  }
  std::ostringstream bytes;
  archive.save_to(bytes);
  core::AtomicFile::write(path, bytes.str());
}

core::CoderConfig SacAgent::withShapeOf(const std::string& path, core::CoderConfig config) {
  torch::serialize::InputArchive archive =
      openArchive(path, kCheckpointFormat, torch::Device(torch::kCPU));
  readShape(&archive, &config, path);
  return config;
}

void SacAgent::load(const std::string& path) {
  Impl& m = *impl_;
  torch::serialize::InputArchive archive = openArchive(path, kCheckpointFormat, m.device);
  checkShape(&archive, m.cfg, path);
  try {
    const auto modules = m.namedModules();
    for (const auto& entry : modules) {
      torch::serialize::InputArchive sub;
      archive.read(entry.first, sub);
      entry.second->load(sub);
    }
    torch::Tensor log_alpha;
    archive.read("log_alpha", log_alpha);
    {
      torch::NoGradGuard no_grad;
      m.log_alpha.copy_(log_alpha);
    }
    c10::IValue value;
    archive.read("pretrained", value);
    m.pretrained = value.toBool();
    archive.read("updates", value);
    m.updates = value.toInt();
    archive.read("pretrain_iterations", value);
    m.pretrain_iterations = value.toInt();
    // Checkpoints written before the random streams were saved lack them;
    // those streams then go on from this agent's seed.
    if (archive.try_read("crop_rng", value)) {
      m.rng = core::randomStateFromText(value.toStringRef(), path + ": crop_rng");
    }
    torch::Tensor rng_state;
    if (archive.try_read("torch_cpu_rng", rng_state)) {
      at::Generator generator = at::detail::getDefaultCPUGenerator();
      std::lock_guard<std::mutex> lock(generator.mutex());
      generator.set_state(rng_state.cpu());
    }
    torch::Tensor w;
    if (archive.try_read("contrastive_w", w)) {
      m.contrastive_w = w.clone().to(m.device).requires_grad_(true);
    } else {
      m.contrastive_w = torch::Tensor();
    }
    m.makeOptimisers();
    const auto optimisers = m.namedOptimisers();
    for (const auto& entry : optimisers) {
      if (entry.second != nullptr) {
        torch::serialize::InputArchive sub;
        archive.read(entry.first, sub);
        entry.second->load(sub);
      }
    }
  } catch (const c10::Error& e) {
    throw Error(path + ": checkpoint does not match this agent: " + e.what_without_backtrace());
  }
}

std::vector<std::uint8_t> SacAgent::exportPolicy(std::uint64_t version) const {
  Impl& m = *impl_;
  return writePolicyArchive(m.cfg, *m.trunk, *m.actor, version);
}

std::int64_t SacAgent::updates() const { return impl_->updates; }
double SacAgent::cloningWeight() const { return impl_->cloningWeight(); }
std::int64_t SacAgent::pretrainIterations() const { return impl_->pretrain_iterations; }
bool SacAgent::pretrained() const { return impl_->pretrained; }
double SacAgent::alpha() const { return impl_->alpha().item<double>(); }
const core::CoderConfig& SacAgent::config() const { return impl_->cfg; }

}  // namespace learning
}  // namespace coder
