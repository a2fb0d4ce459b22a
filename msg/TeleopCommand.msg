# What the operator asks for through the joystick (teleop node), published
# at the teleop rate while the deadman is held and on every button press.
Header header
bool deadman        # the deadman button is held
Action action       # the displacement and gripper command the sticks give
bool start          # start an episode (pressed since the last message)
bool end            # end the episode
bool success        # the task is done: sparse reward on the real arm
bool reset          # move the arm home
