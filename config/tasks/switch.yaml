# switch: flip the light switch lever past centre, toward the robot.
episode_length: 50        # [steps]
threshold: 0.25           # [rad] lever angle past centre (starts at 0.5 on the far side)
object_x: [0.33, 0.47]    # [m] switch base centre
object_y: [-0.12, 0.12]
