# move: carry the block to the green target (within `threshold` in x-y).
episode_length: 50        # [steps]
threshold: 0.04           # [m] block to target distance in the table plane
object_x: [0.30, 0.50]    # [m] block centre, base frame
object_y: [-0.14, 0.14]
goal_x: [0.28, 0.52]      # [m] target centre, at least 10 cm from the block
goal_y: [-0.16, 0.16]
grasp_hold_steps: 3       # [steps] the scripted expert waits with the block gripped before lifting
