<launch>
  <!-- The whole CoDER pipeline: arm (simulated by default), replay buffer,
       learner and actor. In the simulator, missing demonstrations are
       collected first with the scripted expert. -->
  <arg name="task" default="pickup" doc="reach, pickup, move, pull, switch or drawer"/>
  <arg name="sim" default="true" doc="true: MuJoCo xArm; false: the real arm at robot_ip"/>
  <arg name="robot_ip" default="" doc="controller address of the real xArm (sim:=false)"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/coder.rviz"/>
  <arg name="demos" default="10" doc="demonstration episodes before training"/>
  <arg name="run_dir" default="$(env HOME)/.ros/coder/$(arg task)"
       doc="replay log, checkpoints and logs of this run"/>
  <arg name="config" default="$(find coder)/config/coder.yaml" doc="algorithm hyperparameters"/>
  <arg name="episodes" default="-1" doc="training episodes of the actor; -1 runs until stopped"/>
  <arg name="precision" default="" doc="fp32, bf16 (CPUs with avx512_bf16) or auto; empty: the config's (auto)"/>
  <arg name="updates_per_step" default="-1" doc="SAC updates per environment step; -1: the config's (4)"/>
  <arg name="demo_fraction" default="-1" doc="share of each SAC batch drawn from the demos, [0, 1]; -1: the config's"/>

  <group if="$(arg sim)">
    <include file="$(find coder)/launch/sim.launch">
      <arg name="task" value="$(arg task)"/>
    </include>
  </group>
  <group unless="$(arg sim)">
    <include file="$(find coder)/launch/real.launch">
      <arg name="robot_ip" value="$(arg robot_ip)"/>
    </include>
  </group>

  <node name="replay_buffer" pkg="coder" type="replay_buffer" output="screen" required="true">
    <param name="directory" value="$(arg run_dir)/replay"/>
  </node>
  <node name="learner" pkg="coder" type="learner" output="screen">
    <!-- OpenMP threads sleep instead of spinning while they wait: spinning
         threads slowed a learner sharing the cores about 10x
         (docs/PERFORMANCE.md). -->
    <env name="OMP_WAIT_POLICY" value="PASSIVE"/>
    <param name="config" value="$(arg config)"/>
    <param name="run_dir" value="$(arg run_dir)"/>
    <param name="demos" value="$(arg demos)"/>
    <param name="precision" value="$(arg precision)"/>
    <param name="updates_per_step" value="$(arg updates_per_step)"/>
    <param name="demo_fraction" value="$(arg demo_fraction)"/>
  </node>
  <node name="actor" pkg="coder" type="actor" output="screen">
    <param name="task" value="$(arg task)"/>
    <param name="demos" value="$(arg demos)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <!-- Real arm: the operator marks success (B) and gives the demonstrations (LB + sticks). -->
    <param name="reward_source" value="$(eval 'arm' if arg('sim') else 'teleop')"/>
    <param name="demo_source" value="$(eval 'expert' if arg('sim') else 'teleop')"/>
    <param name="interventions" value="$(eval 'false' if arg('sim') else 'true')"/>
    <param name="log_dir" value="$(arg run_dir)"/>
  </node>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(find coder)/rviz/coder.rviz"/>
</launch>
