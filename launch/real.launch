<launch>
  <!-- The real robot: the xArm driver, both cameras (config/cameras.yaml),
       the Xbox controller (config/joystick/xbox.yaml) and tf for rviz. The
       teleop node only publishes teleop/command here; the actor steps the arm. -->
  <arg name="robot_ip" doc="controller address of the xArm"/>
  <arg name="joystick" default="/dev/input/js0" doc="joystick device"/>
  <include file="$(find coder)/launch/robot_description.launch"/>
  <node name="xarm_driver" pkg="coder" type="xarm_driver" output="screen" required="true">
    <param name="robot_ip" value="$(arg robot_ip)"/>
  </node>
  <node name="camera_shoulder" pkg="coder" type="camera" output="screen" respawn="true">
    <param name="camera" value="camera_shoulder"/>
  </node>
  <node name="camera_gripper" pkg="coder" type="camera" output="screen" respawn="true">
    <param name="camera" value="camera_gripper"/>
  </node>
  <node name="teleop" pkg="coder" type="teleop" output="screen" respawn="true">
    <param name="device" value="$(arg joystick)"/>
    <param name="drive_arm" value="false"/>
  </node>
</launch>
