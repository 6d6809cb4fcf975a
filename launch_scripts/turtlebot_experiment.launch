<launch>
  <!-- The paper's two-turtlebot experiment: two planner nodes over LCM and the
       physics simulator (ODE turtlebots with the PID), or the kinematic simulator with physics:=false.
         roslaunch dtpp turtlebot_experiment.launch [physics:=true] [sim_time:=false] [rviz:=false] [task_generator:=false]
       LCM multicast needs a route to 224.0.0.0/4 (launch_scripts/netns_run.sh provides one). -->
  <arg name="scenario" default="$(find dtpp)/scenarios/turtlebot_experiment.yaml"/>
  <arg name="physics" default="true"/>     <!-- true: simulator_node (ODE); false: kinematic_simulator_node -->
  <arg name="sim_time" default="false"/>   <!-- physics only: /use_sim_time, run as fast as the CPU allows -->
  <arg name="rviz" default="false"/>
  <!-- true: the tasks come from scripts/task_generator.py on /dtpp/tasks (planners' external_tasks) -->
  <arg name="task_generator" default="false"/>
  <arg name="seed" default="1"/>
  <arg name="steps" default="40"/>
  <!-- record: prefix of per-robot step records (PREFIX_<id>.jsonl); empty = none.
       exit_when_done: shut the graph down when the planners finish their steps. -->
  <arg name="record" default=""/>
  <arg name="exit_when_done" default="false"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <!-- Issue 13: team key (64 hex chars; launch_scripts/make_team_key.sh), empty = $DTPP_TEAM_KEY_FILE or none -->
  <arg name="team_key_file" default="$(optenv DTPP_TEAM_KEY_FILE)"/>
  <arg name="member_timeout" default="5.0"/>  <!-- s: a silent (or only replayed) member is dropped -->
  <arg name="step_timeout" default="10.0"/>   <!-- s (> member_timeout): simulator completes a step without a silent robot -->
  <arg name="segway_config" default="$(find dtpp)/launch_scripts/config/segway.yaml"/>
  <arg name="turtlebot_config" default="$(find dtpp)/launch_scripts/config/turtlebot.yaml"/>

  <!-- MUMPS (inside Ipopt, the Segway MPC's QP solver) threads through OpenBLAS; threads only
       contend here. Harmless for turtlebots; kept so that mixed teams behave the same. -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>
  <param name="/use_sim_time" value="$(eval physics and sim_time)"/>

  <node if="$(arg physics)" pkg="dtpp" type="simulator_node" name="simulator" output="screen">
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
    <param name="segway_config" value="$(arg segway_config)"/>
    <param name="turtlebot_config" value="$(arg turtlebot_config)"/>
    <!-- task_generator.py paces itself in ROS time: a held clock would starve it of time. -->
    <param name="pause_while_planning" value="$(eval not task_generator)"/>
  </node>
  <node unless="$(arg physics)" pkg="dtpp" type="kinematic_simulator_node" name="simulator" output="screen">
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
  </node>

  <node pkg="dtpp" type="planner_node" name="planner_1" output="screen" required="$(arg exit_when_done)">
    <param name="team_key_file" value="$(arg team_key_file)"/> <param name="member_timeout" value="$(arg member_timeout)"/>
    <param name="robot_id" value="1"/>
    <param name="record" value="$(arg record)_1.jsonl" unless="$(eval record == '')"/> <param name="scenario" value="$(arg scenario)"/>
    <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/> <param name="external_tasks" value="$(arg task_generator)"/>
  </node>
  <node pkg="dtpp" type="planner_node" name="planner_2" output="screen" required="$(arg exit_when_done)">
    <param name="team_key_file" value="$(arg team_key_file)"/> <param name="member_timeout" value="$(arg member_timeout)"/>
    <param name="robot_id" value="2"/>
    <param name="record" value="$(arg record)_2.jsonl" unless="$(eval record == '')"/> <param name="scenario" value="$(arg scenario)"/>
    <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/> <param name="external_tasks" value="$(arg task_generator)"/>
  </node>

  <node if="$(arg task_generator)" pkg="dtpp" type="task_generator.py" name="task_generator" output="screen">
    <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find dtpp)/rviz/dtpp.rviz"/>
</launch>
