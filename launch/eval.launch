<launch>
  <!-- Success rate of a saved policy: N deterministic episodes in the
       simulator; the actor logs each episode and the success rate, then the
       launch ends. The learner writes its newest policy to <run_dir>/policy.pt. -->
  <arg name="task" default="pickup" doc="reach, pickup, move, pull, switch or drawer"/>
  <arg name="policy" doc="policy file, e.g. ~/.ros/coder/pickup/policy.pt"/>
  <arg name="episodes" default="30" doc="evaluation episodes"/>
  <include file="$(find coder)/launch/sim.launch">
    <arg name="task" value="$(arg task)"/>
  </include>
  <node name="actor" pkg="coder" type="actor" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="policy_file" value="$(arg policy)"/>
    <param name="final_eval_episodes" value="$(arg episodes)"/>
  </node>
</launch>
