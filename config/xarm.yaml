# The real xArm (coder::xarm::DriverConfig), read by the xarm_driver node.
# Positions are in the arm's base frame (link_base) [m], like config/sim.yaml;
# measure your table and tray and set the box so that the gripper can never
# reach anything but the tray. Unknown keys are rejected.
robot_ip: 192.168.1.185   # controller address (also ~robot_ip, train.launch robot_ip:=)
command_port: 502
report_port: 30003        # 100 Hz real-time reports: pose, state, watchdog
step_size: 0.05           # [m] end-effector displacement of a full action
speed: 0.10               # [m/s] linear speed of each step
acceleration: 1.0         # [m/s^2]
box_min: [0.23, -0.20, 0.015]  # [m] every target is clamped into this box before it is sent
box_max: [0.57, 0.20, 0.25]
home: [0.40, 0.0, 0.15]   # [m] TCP after xarm/reset, inside the box
orientation: [3.14159265358979, 0.0, 0.0]  # [rad] fixed roll, pitch, yaw: gripper pointing down
push_boundary: true       # also set the controller's boundary (box + margin) and turn its fence on
boundary_margin: 0.01     # [m]
gripper_closed: 0         # gripper position for action -1 (0 .. 850)
gripper_open: 850         # gripper position for action +1
gripper_speed: 1500       # [gripper units/s]
gripper_max_aperture: 0.085  # [m] finger distance at 850
connect_timeout: 1.0      # [s] per attempt (5 attempts with backoff at start)
reply_timeout: 0.5        # [s] per command
motion_timeout: 5.0       # [s] a step still moving then is stopped
gripper_timeout: 1.5      # [s] longest wait for the gripper after a step
watchdog_timeout: 0.15    # [s] report silence that counts as a lost connection: the arm is stopped
