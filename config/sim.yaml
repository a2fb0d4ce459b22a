# The simulated xArm: physics, control and cameras (coder::sim::SimConfig).
# Positions are in the robot base frame [m]; the table top is z = 0.
urdf: urdf/xarm6_coder.urdf   # robot description, relative to the package root
timestep: 0.002               # [s] physics step [1e-4, 0.05]
substeps: 20                  # physics steps per action: 0.04 s control period
step_size: 0.05               # [m] end-effector displacement of a full action (like Fetch)
box_min: [0.23, -0.20, 0.015] # [m] workspace box the TCP target is clamped to:
box_max: [0.57, 0.20, 0.25]   #     the 34 x 40 cm tray, up to 25 cm above it
home: [0.40, 0.0, 0.15]       # [m] TCP after reset, inside the box
finger_open: 0.04             # [m] travel of each finger when fully open
image_size: 100               # [px] square images of each camera
shoulder_fovy: 50             # [deg] vertical field of view, over-the-shoulder camera
gripper_fovy: 75              # [deg] in-gripper camera
shadows: false                # shadow maps: about 10x slower renders on llvmpipe
terminate_on_success: false   # true ends an episode at its first success; false (default)
                              # runs to the time limit, reward 1 on every step in the
                              # success state: with SAC's entropy bonus a terminal
                              # success is worth less than staying alive
