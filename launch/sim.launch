<launch>
  <!-- The simulated xArm (MuJoCo) with both cameras, and tf for rviz. -->
  <arg name="task" default="pickup" doc="reach, pickup, move, pull, switch or drawer"/>
  <arg name="seed" default="0" doc="first scene seed"/>
  <arg name="description" default="true" doc="also publish the URDF and tf (off for extra arms)"/>
  <include if="$(arg description)" file="$(find coder)/launch/robot_description.launch"/>
  <node name="xarm_sim" pkg="coder" type="xarm_sim" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
