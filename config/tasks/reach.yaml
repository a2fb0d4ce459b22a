# reach: touch the block (TCP within `threshold` of the centre of its top face).
episode_length: 50        # [steps]
threshold: 0.03           # [m] TCP to block-top distance for success
object_x: [0.30, 0.50]    # [m] block centre, base frame
object_y: [-0.14, 0.14]
