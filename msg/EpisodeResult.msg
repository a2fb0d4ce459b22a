# Outcome of one episode run by an actor.
Header header               # stamp: when the episode ended
string task                 # reach, pickup, move, pull, switch or drawer
uint32 episode              # index among this actor's episodes of the same kind, from 0
bool evaluation             # true for a deterministic evaluation episode
bool success                # the task's success detector fired
float32 episode_return      # sum of rewards
uint32 steps                # environment steps taken
float32 wall_time           # [s] from reset to the last step
uint64 policy_version       # version of the policy that acted (0: none yet, random actions)
