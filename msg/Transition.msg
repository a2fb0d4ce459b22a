# One environment step as stored in the replay buffer.
# Images are in a compact form: both cameras stacked on channels, channel-major
# (C x H x W, C = 3 * cameras: shoulder R,G,B then gripper R,G,B), uint8.
Header header          # stamp: when next_obs was taken
uint16 height          # [px] image rows
uint16 width           # [px] image columns
uint8 channels         # 3 per camera (6 for the two-camera setup)
uint8[] obs            # observation before the action, channels*height*width bytes
uint8[] next_obs       # observation after the action, same layout
Action action          # the action taken, each value in [-1, 1]
float32 reward         # sparse task reward: 1 when the task is complete, else 0
bool done              # the episode ended with this step (terminal or time limit)
bool terminal          # the task itself ended the episode (no bootstrapping from next_obs); false on a time limit
bool is_demo           # recorded from a demonstration or a human intervention; never evicted
uint32 episode_id      # unique per recording source and run
uint32 step            # index of this step within its episode, from 0
