# A batch of transitions sampled from the replay buffer, packed for the learner.
# Arrays are batch-major; images are uint8, uncropped (the learner crops).
uint32 batch_size      # number of transitions N
uint16 height          # [px]
uint16 width           # [px]
uint8 channels         # per observation
uint8[] obs            # N x channels x height x width
uint8[] next_obs       # N x channels x height x width
float32[] actions      # N x 4, each in [-1, 1]
float32[] rewards      # N
uint8[] terminals      # N, 1 where the step was terminal (no bootstrapping)
uint8[] is_demo        # N, 1 where the transition is a demonstration
uint8[] rewarded       # N, 1 where its episode has earned a reward (a transition paying > 0)
