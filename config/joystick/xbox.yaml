# Xbox 360 / One controller on the Linux joystick API (coder::teleop::TeleopMapping).
# Axes: 0/1 left stick, 2 LT, 3/4 right stick, 5 RT, 6/7 d-pad.
# Buttons: 0 A, 1 B, 2 X, 3 Y, 4 LB, 5 RB, 6 Back, 7 Start, 8 Guide.
device: /dev/input/js0
deadzone: 0.05           # fraction of full scale read as zero
axes:                    # which axis drives each displacement
  dx: 1                  # left stick forward/back -> base x
  dy: 0                  # left stick left/right   -> base y
  dz: 4                  # right stick up/down     -> base z
scales:                  # action per unit of stick; sticks read -1 when pushed up/left
  dx: -1.0
  dy: -1.0
  dz: -1.0
deadman_button: 4        # LB: hold to move; release sends one zero action
gripper_close_button: 2  # X
gripper_open_button: 3   # Y
start_button: 7          # Start: begin an episode
end_button: 6            # Back: end the episode
success_button: 1        # B: the task is done (sparse reward on the real arm)
reset_button: 0          # A: move the arm home
rate: 10                 # [Hz] steps while the deadman is held
reconnect_period: 1.0    # [s] between attempts to reopen a lost controller
