<launch>
  <!-- Demonstrations into a replay directory: in the simulator by the scripted
       expert (the actor collects `demos` episodes and exits). Export them to a
       bag afterwards with
         coder_demo_bag export <run_dir>/replay demos.bag
       and `rosbag play demos.bag` fills any running replay_buffer. -->
  <arg name="task" default="pickup" doc="reach, pickup, move, pull, switch or drawer"/>
  <arg name="demos" default="10" doc="demonstration episodes"/>
  <arg name="run_dir" default="$(env HOME)/.ros/coder/$(arg task)" doc="replay directory parent"/>
  <include file="$(find coder)/launch/sim.launch">
    <arg name="task" value="$(arg task)"/>
  </include>
  <node name="replay_buffer" pkg="coder" type="replay_buffer" output="screen">
    <param name="directory" value="$(arg run_dir)/replay"/>
  </node>
  <node name="actor" pkg="coder" type="actor" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="demos" value="$(arg demos)"/>
    <param name="episodes" value="0"/>
    <param name="final_eval_episodes" value="0"/>
  </node>
</launch>
