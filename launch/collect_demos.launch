<launch>
  <!-- Demonstrations into a replay directory: in the simulator by the scripted
       expert, on the real arm (sim:=false robot_ip:=...) with the Xbox
       controller (hold LB and steer; B marks success); the actor collects
       `demos` episodes and exits. They are also written to `bag`
       (<run_dir>/demos.bag); `rosbag play demos.bag` fills any running
       replay_buffer, and `coder_demo_bag export <run_dir>/replay demos.bag`
       writes the same bag from the replay directory later. -->
  <arg name="task" default="pickup" doc="reach, pickup, move, pull, switch or drawer"/>
  <arg name="demos" default="10" doc="demonstration episodes"/>
  <arg name="run_dir" default="$(env HOME)/.ros/coder/$(arg task)" doc="replay directory parent"/>
  <arg name="bag" default="$(arg run_dir)/demos.bag" doc="the demonstrations are also written to this bag"/>
  <arg name="sim" default="true" doc="true: MuJoCo xArm; false: the real arm at robot_ip"/>
  <arg name="robot_ip" default="" doc="controller address of the real xArm (sim:=false)"/>
  <include if="$(arg sim)" file="$(find coder)/launch/sim.launch">
    <arg name="task" value="$(arg task)"/>
  </include>
  <include unless="$(arg sim)" file="$(find coder)/launch/real.launch">
    <arg name="robot_ip" value="$(arg robot_ip)"/>
  </include>
  <node name="replay_buffer" pkg="coder" type="replay_buffer" output="screen">
    <param name="directory" value="$(arg run_dir)/replay"/>
  </node>
  <node name="actor" pkg="coder" type="actor" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="demos" value="$(arg demos)"/>
    <param name="episodes" value="0"/>
    <param name="final_eval_episodes" value="0"/>
    <param name="demo_bag" value="$(arg bag)"/>
    <param name="reward_source" value="$(eval 'arm' if arg('sim') else 'teleop')"/>
    <param name="demo_source" value="$(eval 'expert' if arg('sim') else 'teleop')"/>
  </node>
</launch>
