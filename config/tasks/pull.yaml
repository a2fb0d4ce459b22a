# pull: drag the soft object (four hinged segments, 20 cm) toward the robot.
episode_length: 50        # [steps]
threshold: 0.08           # [m] displacement of its centre toward the robot (-x)
object_x: [0.30, 0.36]    # [m] near end of the object; it lies along +x
object_y: [-0.12, 0.12]
