#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coder/core/agent.h"
#include "coder/core/batch.h"
#include "coder/core/coder_config.h"

namespace coder {
namespace learning {

using core::Batch;
using core::Metrics;

/// The CoDER agent: a conv encoder shared by a tanh-Gaussian actor and twin
/// critics (with target copies), trained by Soft Actor-Critic on random crops,
/// with contrastive (InfoNCE) pre-training of the encoder and a behaviour
/// cloning step for the BC baseline. LibTorch stays behind this header.
///
/// Observations are uint8 C x H x W with C = 3 * cameras and H = W =
/// observation.image_size; they are cropped to observation.crop_size here.
class SacAgent : public core::Agent {
 public:
  static constexpr int kActionDim = 4;
  using ActionArray = std::array<float, kActionDim>;

  /// Builds the networks with orthogonal / delta-orthogonal initialisation,
  /// seeded by config.seed. @throws ConfigError for device cuda without CUDA.
  explicit SacAgent(const core::CoderConfig& config);
  ~SacAgent() override;
  SacAgent(const SacAgent&) = delete;
  SacAgent& operator=(const SacAgent&) = delete;

  /// Action for one observation (center crop). eval: tanh(mean); otherwise a
  /// sample of the policy. @throws InvalidInput for a wrong size.
  ActionArray act(const std::vector<std::uint8_t>& obs, bool eval) override;

  /// min(Q1, Q2) of an action on the center crop of one observation.
  double criticValue(const std::vector<std::uint8_t>& obs, const ActionArray& action);

  /// One SAC update (critic every call; actor, temperature and targets on
  /// their schedule). Metrics: critic_loss, mean_q, max_target (the batch's
  /// largest TD target before sac.critic_target_max caps it), and on actor steps
  /// actor_loss, alpha, alpha_loss, entropy (of the Gaussian before tanh) and
  /// policy_entropy (-E[log pi] of the squashed policy over the batch: what
  /// the temperature steers towards -|A|; below entropy in expectation),
  /// and with sac.actor_bc_weight actor_bc_share (the share of the batch whose
  /// action the critic rates above the policy's, which the actor is cloned to;
  /// NaN once sac.actor_bc_decay_updates has brought the weight to 0).
  /// @throws InvalidInput when the batch is malformed or holds NaN/inf, or a
  ///         loss is not finite; the weights are then left untouched.
  Metrics update(const Batch& batch) override;

  /// One contrastive iteration on a batch of frames (only `obs` is used):
  /// anchor and positive are two random crops of each frame, scored q^T W k
  /// against an EMA key encoder. Metrics: contrastive_loss,
  /// contrastive_accuracy (share of anchors whose positive scores highest).
  Metrics pretrainStep(const Batch& frames) override;

  /// Ends pre-training: the bilinear W is dropped and the target encoder
  /// keeps the EMA key weights, as in the method.
  void finishPretraining() override;

  /// One behaviour cloning step: MSE between tanh(mu) and the batch actions,
  /// training the actor and its encoder. Metrics: bc_loss.
  Metrics behaviourCloningStep(const Batch& batch) override;

  /// Everything needed to resume (networks, targets, optimisers, temperature,
  /// counters, RNG-free), written to a temporary file and renamed.
  void save(const std::string& path) const override;

  /// Restores a save(). @throws Error naming the file and what did not match
  /// (a configuration field, a missing entry) or that it is corrupt.
  void load(const std::string& path) override;

  /// `config` with its network dimensions (image and crop sizes, cameras,
  /// layer sizes, the critic's LayerNorm) replaced by those a save() at
  /// `path` was written with, so that an agent built from it loads the file.
  /// @throws Error naming the file where it is not a readable checkpoint.
  static core::CoderConfig withShapeOf(const std::string& path, core::CoderConfig config);

  /// Compact policy (encoder convs + actor) that a Policy loads.
  std::vector<std::uint8_t> exportPolicy(std::uint64_t version) const;

  std::int64_t updates() const override;
  /// The cloning term's weight the next update uses: sac.actor_bc_weight,
  /// falling linearly to 0 over sac.actor_bc_decay_updates updates if set.
  double cloningWeight() const;
  std::int64_t pretrainIterations() const;
  bool pretrained() const override;
  double alpha() const;
  const core::CoderConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace learning
}  // namespace coder
