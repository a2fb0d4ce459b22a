# CoDER algorithm: one set of hyperparameters for every task, as in the paper.
# Loaded by coder::CoderConfig::load; unknown keys and out-of-range values are
# rejected with the file and key named. Absent keys keep the built-in defaults,
# which are the values below except three: the built-in CoderConfig is the
# plain method in fp32 with 1 update per step, sampling batches uniformly; this
# file sets precision auto, 4 updates per step and half of every batch from the
# demos, the protocol of docs/RESULTS.md.

device: cpu          # cpu | cuda (cuda needs a CUDA LibTorch and a GPU)
precision: auto      # fp32 | bf16 | auto (bf16 where the CPU has native bf16, e.g. avx512_bf16, else fp32).
                     # bf16: convolutions and encoder-head Linear of updates in bfloat16, fp32 weights,
                     # policies act in bf16 (about 2x faster); cpu only
seed: 0              # [0, 2^30]
threads: 2           # intra-op threads of the learner [1, 256]

observation:
  image_size: 100    # [px] side of each square camera image [16, 1024]
  crop_size: 84      # [px] random crop for updates, center crop for acting; <= image_size
  cameras: 2         # RGB cameras stacked on channels: shoulder, gripper [1, 4]

encoder:
  conv_layers: 4     # 3x3 convolutions, stride 2 then 1 [1, 8]
  filters: 32        # channels per convolution [1, 512]
  feature_dim: 50    # Linear -> LayerNorm output [1, 4096]

actor:
  hidden_dim: 1024   # two hidden layers [1, 16384]
  log_std_min: -10   # squashed log-std bounds [-20, 5], min < max
  log_std_max: 2

critic:
  hidden_dim: 1024   # two hidden layers per Q head [1, 16384]
  layer_norm: false  # LayerNorm on each hidden layer of the Q heads (off, as the paper; a probe
                     # for critics that overestimate at many updates per step: docs/RESULTS.md)

sac:
  batch_size: 128
  discount: 0.99           # [0, 1]
  init_temperature: 0.1    # initial alpha
  actor_lr: 1.0e-3
  actor_beta1: 0.9
  critic_lr: 1.0e-3
  critic_beta1: 0.9
  alpha_lr: 1.0e-4
  alpha_beta1: 0.5
  critic_tau: 0.01         # Polyak rate of the critic targets [0, 1]
  encoder_tau: 0.05        # Polyak rate of the target encoder [0, 1]
  actor_update_every: 2    # [updates]
  target_update_every: 2   # [updates]
  updates_per_step: 4      # update-to-data ratio: pickup learned with 4, not with 1 (docs/RESULTS.md);
                           # the paper used 10 on its robot
  warmup_steps: 0          # [env steps] of random actions; demos give the signal
  critic_loss_alarm: 10.0  # warn when the critic loss averages above this over the window: a
                           # diverging critic (healthy runs stay below 5; docs/RESULTS.md); 0 = never
  critic_loss_window: 1000 # [updates]
  critic_target_max: 0     # cap on the critic's TD target, 0 = none; a reward of at most 1 per
                           # step returns at most 1 / (1 - discount) = 100 (never acted on move: docs/RESULTS.md)
  actor_bc_weight: 0.2     # Q-filtered cloning of the batch's actions in the actor's loss, 0 = none
                           # (SAC's own loss, as the paper); 0.2 took move from 43 to 95 of 150
                           # over five seeds and kept the other tasks within a scene of their
                           # results without it (docs/RESULTS.md); CoDER only, RAD and BC run without
  actor_bc_decay_updates: 0 # [updates] over which that weight falls linearly to 0, 0 = it stays
  actor_bc_demos_only: false # clone only the batch's demo transitions (else any the critic prefers)
  actor_bc_rewarded_only: false # clone only transitions of episodes that earned a reward
  actor_bc_unfiltered: false # clone without the Q filter (even actions the critic rates lower)
  actor_bc_keep_demos: false # clone the demo transitions past the Q filter, the agent's through it

pretrain:
  enabled: true
  iterations: 1600         # contrastive iterations on demo frames only
  batch_size: 128          # [2, 65536]
  lr: 1.0e-3
  key_tau: 0.05            # EMA rate of the key encoder

bc:
  epochs: 200              # passes over the demos
  batch_size: 128
  lr: 1.0e-3

replay:
  capacity: 100000         # [transitions]; demos are never evicted
  demo_fraction: 0.5       # [0, 1] of every SAC batch from the demos; 0 = uniform
                           # (move: 0/30 uniform, 18/30 at 0.5; docs/RESULTS.md)

augmentation:
  random_crop: true        # off only for the no-augmentation ablation
