<!--
  The built-in simulator, the standalone planner and RViz on one scenario, all on simulated time:

    roslaunch dynamic_gap sim.launch                       # intersection, TurtleBot-like diff drive
    roslaunch dynamic_gap sim.launch scenario:=closing_reopening robot:=holonomic rviz:=false

  sim_node publishes /clock, scan, odom, tf, the trial's goal (sim/goal) and global path (sim/plan);
  dynamic_gap_node takes them (its move_base_simple/goal and plan are remapped) and publishes cmd_vel.
-->
<launch>
  <arg name="scenario" default="intersection" doc="a scenario name (python/dynamic_gap/scenarios) or a YAML path"/>
  <arg name="trial" default="0" doc="index of the scenario's start/goal pair"/>
  <arg name="robot" default="diffdrive" doc="diffdrive (the TurtleBot) | holonomic, for the simulator and the planner alike"/>
  <arg name="agents" default="true" doc="false: the scenario without its agents"/>
  <arg name="seed" default="0"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second; 0 = as fast as possible"/>
  <arg name="rviz" default="true"/>
  <arg name="wait_for_planner" default="false" doc="true: sim time starts when the planner publishes cmd_vel"/>
  <arg name="lockstep" default="false" doc="true: after each scan the simulator waits for the planner's command"/>

  <param name="use_sim_time" value="true"/>

  <node name="sim" pkg="dynamic_gap" type="sim_node" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="trial" value="$(arg trial)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="agents" value="$(arg agents)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="wait_for_planner" value="$(arg wait_for_planner)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>

  <node name="dynamic_gap" pkg="dynamic_gap" type="dynamic_gap_node" output="screen">
    <rosparam command="load" file="$(dirname)/dynamic_gap_node.yaml"/>
    <!-- the simulator's robot model, in the core config's names -->
    <param name="robot/model" value="$(eval 'differential_drive' if arg('robot') == 'diffdrive' else 'holonomic')"/>
    <remap from="move_base_simple/goal" to="sim/goal"/>
    <remap from="plan" to="sim/plan"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/sim.rviz"/>
</launch>
