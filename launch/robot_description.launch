<launch>
  <!-- The xArm 6 + gripper + cameras model on robot_description, and tf from
       joint_states. Included by sim.launch and train.launch; usable alone
       with a real driver publishing joint_states. -->
  <arg name="urdf" default="$(find coder)/urdf/xarm6_coder.urdf"
       doc="URDF of the arm, gripper and cameras"/>
  <param name="robot_description" textfile="$(arg urdf)"/>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher">
    <param name="publish_frequency" value="30.0"/>
  </node>
</launch>
