# drawer: pull the drawer open toward the robot.
episode_length: 50        # [steps]
threshold: 0.08           # [m] opening of the drawer on its slide
object_x: [0.42, 0.48]    # [m] cabinet centre
object_y: [-0.10, 0.10]
