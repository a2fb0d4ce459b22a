<launch>
  <!-- Scale-out: two simulated arms, each with its own actor in its own
       namespace (arm0, arm1), feeding one replay buffer and one learner.
       arm0 collects the demonstrations; arm1 explores from the start with
       different scenes. Add arms by copying a group. -->
  <arg name="task" default="pickup" doc="reach, pickup, move, pull, switch or drawer"/>
  <arg name="demos" default="10" doc="demonstration episodes before training"/>
  <arg name="run_dir" default="$(env HOME)/.ros/coder/$(arg task)_scaleout"/>
  <arg name="config" default="$(find coder)/config/coder.yaml"/>
  <arg name="episodes" default="-1" doc="training episodes per actor; -1 runs until stopped"/>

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
  </node>

  <group ns="arm0">
    <include file="$(find coder)/launch/sim.launch">
      <arg name="task" value="$(arg task)"/>
      <arg name="seed" value="0"/>
    </include>
    <node name="actor" pkg="coder" type="actor" output="screen">
      <remap from="replay/insert" to="/replay/insert"/>
      <remap from="replay/sample" to="/replay/sample"/>
      <remap from="replay/stats" to="/replay/stats"/>
      <remap from="learner/policy" to="/learner/policy"/>
      <param name="task" value="$(arg task)"/>
      <param name="demos" value="$(arg demos)"/>
      <param name="episodes" value="$(arg episodes)"/>
      <param name="seed" value="0"/>
      <param name="actors" value="2"/>
      <param name="actor_index" value="0"/>
      <param name="log_dir" value="$(arg run_dir)/arm0"/>
    </node>
  </group>

  <group ns="arm1">
    <include file="$(find coder)/launch/sim.launch">
      <arg name="task" value="$(arg task)"/>
      <arg name="seed" value="100000"/>
      <arg name="description" value="false"/>
    </include>
    <node name="actor" pkg="coder" type="actor" output="screen">
      <remap from="replay/insert" to="/replay/insert"/>
      <remap from="replay/sample" to="/replay/sample"/>
      <remap from="replay/stats" to="/replay/stats"/>
      <remap from="learner/policy" to="/learner/policy"/>
      <param name="task" value="$(arg task)"/>
      <param name="demos" value="0"/>
      <param name="episodes" value="$(arg episodes)"/>
      <param name="seed" value="1"/>
      <param name="actors" value="2"/>
      <param name="actor_index" value="1"/>
      <param name="log_dir" value="$(arg run_dir)/arm1"/>
    </node>
  </group>
</launch>
