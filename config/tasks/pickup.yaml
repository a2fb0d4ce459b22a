# pickup: lift the block by `threshold` above the table.
episode_length: 50        # [steps]
threshold: 0.05           # [m] lift height of the block for success
object_x: [0.30, 0.50]    # [m] block centre, base frame
object_y: [-0.14, 0.14]
grasp_hold_steps: 3       # [steps] the scripted expert waits with the block gripped before lifting
