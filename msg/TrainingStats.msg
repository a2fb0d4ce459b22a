# Learner metrics, published every few updates (plot with rqt_plot). A metric
# the phase does not measure reads NaN: the SAC fields before "training", the
# contrastive ones outside "pretraining", actor_bc_share without the cloning
# term.
Header header
uint64 updates               # SAC updates so far
uint64 env_steps             # online environment steps stored in the replay buffer
string phase                 # "waiting_for_demos" (1 Hz), "pretraining" or "training"
float32 critic_loss          # mean squared TD error of both Q heads
float32 actor_loss           # alpha * log pi - min Q
float32 alpha                # SAC temperature
float32 entropy              # entropy of the actor's Gaussian before tanh [nats]
float32 policy_entropy       # -E[log pi] of the squashed policy, what alpha steers to -|A| [nats]
float32 mean_q               # mean Q of the sampled batch
float32 max_target           # the batch's largest TD target before sac.critic_target_max clamps it
float32 actor_bc_share       # share of the batch the cloning term copies (sac.actor_bc_weight); NaN when off
float32 contrastive_loss     # InfoNCE loss
float32 contrastive_accuracy # share of anchors whose positive scores highest [0, 1]
float32 updates_per_second   # [1/s] measured over the last publication period
