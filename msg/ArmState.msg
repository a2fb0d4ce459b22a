# State of the arm (real or simulated) after the latest command.
Header header                        # stamp: when the state was read; frame_id: base frame (link_base)
geometry_msgs/Point ee_position      # [m] tool centre point in the base frame
float32 gripper_aperture             # [m] distance between the fingers, 0 = closed
bool moving                          # true while a motion is in progress
bool stopped                         # true after an emergency stop, until clear_error succeeds
int32 error_code                     # controller error code, 0 = no error (see REFERENCE: 1-3 e-stop, 10-17 servo, 21-24 limits, 31 collision, 35 boundary, 40 no IK)
string error_text                    # human-readable name of error_code, empty when 0
