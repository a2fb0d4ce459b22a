#pragma once

#include <string>

namespace coder {
namespace core {

class YamlReader;

/// What the agent sees: both cameras stacked on channels.
struct ObservationConfig {
  int image_size = 100;  ///< [px] side of each square camera image
  int crop_size = 84;    ///< [px] random crop for updates, center crop for acting
  int cameras = 2;       ///< RGB cameras stacked on channels (3 channels each)
};

/// Convolutional encoder shared by actor and critic.
struct EncoderConfig {
  int conv_layers = 4;   ///< 3x3 convolutions; the first has stride 2, the rest 1
  int filters = 32;      ///< channels of every convolution
  int feature_dim = 50;  ///< output of Linear + LayerNorm
};

struct ActorConfig {
  int hidden_dim = 1024;
  double log_std_min = -10.0;  ///< lower bound of the squashed log standard deviation
  double log_std_max = 2.0;    ///< upper bound (the paper's real-robot runs used 0)
};

struct CriticConfig {
  int hidden_dim = 1024;
  /// LayerNorm after each hidden layer of the Q heads (before the ReLU), so
  /// that no input drives a head's features past unit scale (a probe for
  /// critics that overestimate at many updates per step; off, as the paper).
  bool layer_norm = false;
};

/// Soft Actor-Critic schedule and optimisers.
struct SacConfig {
  int batch_size = 128;
  double discount = 0.99;
  double init_temperature = 0.1;
  double actor_lr = 1e-3;
  double actor_beta1 = 0.9;
  double critic_lr = 1e-3;
  double critic_beta1 = 0.9;
  double alpha_lr = 1e-4;
  double alpha_beta1 = 0.5;
  double critic_tau = 0.01;       ///< Polyak rate of the critic heads' targets
  double encoder_tau = 0.05;      ///< Polyak rate of the target encoder
  int actor_update_every = 2;     ///< [updates]
  int target_update_every = 2;    ///< [updates]
  double updates_per_step = 1.0;  ///< update-to-data ratio, [0, kMaxUpdatesPerStep]
  int warmup_steps = 0;           ///< [env steps] of uniform random actions before acting
  /// Warn when the critic loss averages above this over critic_loss_window
  /// updates (a diverging critic; see CriticWatch); 0 = never.
  double critic_loss_alarm = 10.0;
  int critic_loss_window = 1000;  ///< [updates]
  /// Upper bound on the critic's TD target (reward + discount * soft value of
  /// the next state), 0 = none. With a reward of at most 1 per step no return
  /// exceeds 1 / (1 - discount) (the entropy bonus adds alpha * entropy per
  /// step, small once the policy is sharp), so a target far above it is the
  /// critic's own overestimate fed back; bounding it (as HER's clipped returns
  /// do) keeps one such value from spreading through the bootstrap.
  double critic_target_max = 0.0;
  /// Weight of a Q-filtered behaviour-cloning term in the actor's loss, 0 =
  /// none (SAC's own actor loss, as the paper). For each batch transition
  /// whose action the critic (min of both heads) rates above the policy's
  /// deterministic action, the actor's mean is pulled toward that action:
  /// loss += weight * mean|Q| * mean(filter * |mu - a|^2). The filter keeps
  /// the actor from copying actions its critic values less than its own, and
  /// the factor mean|Q| keeps the term's share as the critic's scale grows.
  double actor_bc_weight = 0.0;
  /// Updates over which the cloning term's weight falls linearly from
  /// actor_bc_weight to 0 (weight * max(0, 1 - updates / this)), 0 = no
  /// decay: the term guides the early policy and then leaves it to SAC, so
  /// a policy that outgrows the demos is not held to them. A count, kept as a
  /// double like the other fields a run may override from the command line.
  double actor_bc_decay_updates = 0.0;
  /// Whether the cloning term copies only the batch's demonstration
  /// transitions (batch.is_demo), as behaviour cloning from demos does,
  /// rather than every transition the critic rates above the policy (the
  /// agent's own earlier actions too).
  bool actor_bc_demos_only = false;
  /// Whether the cloning term copies only transitions of episodes that
  /// earned a reward (batch.rewarded: the demos and the agent's successful
  /// episodes), so that the agent's failed attempts are never cloned. With
  /// actor_bc_demos_only both must hold.
  bool actor_bc_rewarded_only = false;
  /// Whether the cloning term drops its Q filter and pulls the actor toward
  /// every batch action it may copy (a behaviour-regularising term, as in
  /// TD3+BC), however the critic rates them against the policy's own.
  bool actor_bc_unfiltered = false;
  /// Whether the cloning term copies the batch's demo transitions whatever
  /// the critic says and the agent's own only where the Q filter passes
  /// them: the filter cannot switch the demos off when the critic comes to
  /// overvalue the policy's own actions.
  bool actor_bc_keep_demos = false;

  /// Upper bound of updates_per_step in the file and every override of it.
  static constexpr double kMaxUpdatesPerStep = 1000.0;
};

/// Contrastive (InfoNCE) pre-training of the encoder on demo frames.
struct PretrainConfig {
  bool enabled = true;
  int iterations = 1600;
  int batch_size = 128;
  double lr = 1e-3;
  double key_tau = 0.05;  ///< EMA rate of the key encoder
};

/// Behaviour cloning baseline: MSE between demo actions and tanh(mu).
struct BcConfig {
  int epochs = 200;
  int batch_size = 128;
  double lr = 1e-3;
};

struct ReplayConfig {
  int capacity = 100000;       ///< [transitions]; demos are never evicted
  double demo_fraction = 0.0;  ///< share of demos per batch; 0 samples uniformly
};

struct AugmentationConfig {
  bool random_crop = true;
};

/// The whole algorithm: one set of hyperparameters for every task.
struct CoderConfig {
  std::string device = "cpu";  ///< cpu | cuda
  /// fp32 | bf16 | auto: bf16 runs convolutions and encoder-head Linears of updates,
  /// pre-training and behaviour cloning in bfloat16 (CPU autocast via oneDNN; fp32
  /// weights, LayerNorms and MLPs), and exported policies act in bf16; auto is bf16
  /// where the CPU has native bf16 and the device is cpu, else fp32 (TorchRuntime).
  std::string precision = "fp32";
  int seed = 0;
  int threads = 2;  ///< intra-op threads of the learner, [1, kMaxThreads]
  ObservationConfig observation;
  EncoderConfig encoder;
  ActorConfig actor;
  CriticConfig critic;
  SacConfig sac;
  PretrainConfig pretrain;
  BcConfig bc;
  ReplayConfig replay;
  AugmentationConfig augmentation;

  /// Upper bound of threads in the file and every override of it.
  static constexpr int kMaxThreads = 256;

  /// The check every entry point applies to a precision value (config file,
  /// learner ~precision, --precision options): empty when `value` is fp32, bf16
  /// or auto, else "'<value>' is not one of fp32, bf16, auto" for the caller to
  /// prefix with what it read the value from.
  static std::string precisionError(const std::string& value);

  /// The device and precision rules, for a config built or changed in code
  /// (load() applies them too). @throws ConfigError for an unknown device or
  /// precision, or bf16 on a device other than cpu.
  void validateDevice() const;

  /// Loads a file like config/coder.yaml; absent keys keep the defaults.
  /// @throws ConfigError naming the file and key for unknown keys, wrong types,
  ///         out-of-range values and inconsistent combinations.
  static CoderConfig load(const std::string& path);

  /// Same as load() on an already parsed document; calls reader.finish().
  static CoderConfig parse(const YamlReader& reader);
};

}  // namespace core
}  // namespace coder
