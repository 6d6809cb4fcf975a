<launch>
  <!-- The paper's three-Segway task-emergence run (Fig. 6): three planner nodes over LCM and the
       physics simulator (ODE Segways with the MPC), or the kinematic simulator with physics:=false.
         roslaunch dtpp segway_task_emergence.launch [physics:=true] [rviz:=true] [ns:=team_a] [bag:=run.bag] ...
       roslaunch's ros-args option lists every argument with its meaning. Topics are
       relative (ns/dtpp/..., ns/robot_<id>/...) and frames prefixed (ns/robot_<id>/odom, .../base_link),
       so two teams share one master under two `ns` with two lcm_url ports (README, "ROS interface").
       LCM multicast needs a route to 224.0.0.0/4 (launch_scripts/netns_run.sh provides one). -->
  <arg name="ns" default="/" doc="namespace of the whole team: its topics, parameters and frame prefix"/>
  <arg name="scenario" default="$(find dtpp)/scenarios/segway_task_emergence.yaml" doc="scenario YAML (README, 'Scenario format'); robot_models assumes robots 1 and 2 and 3 (segway)"/>
  <arg name="physics" default="true" doc="true: simulator_node (ODE bodies, Segway MPC, turtlebot PID); false: kinematic_simulator_node (robots jump to their cells)"/>
  <arg name="step_period" default="0" doc="kinematic only: wall seconds at least between two steps (0: as fast as the planners decide), to watch a run in rviz"/>
  <arg name="sim_time" default="false" doc="physics only: /use_sim_time, the simulator publishes /clock and runs as fast as the CPU allows"/>
  <arg name="rviz" default="false" doc="start rviz with rviz/dtpp.rviz fitted to the scenario (scripts/dtpp_rviz.py)"/>
  <arg name="robot_models" default="true" doc="URDF models (urdf/) published by one robot_state_publisher per robot, shown in rviz"/>
  <arg name="task_generator" default="false" doc="true: the tasks come from scripts/task_generator.py on dtpp/tasks (planners' external_tasks)"/>
  <arg name="seed" default="1" doc="run seed, as dtpp_run --seed"/>
  <arg name="steps" default="12" doc="steps every planner runs"/>
  <arg name="record" default="-" doc="prefix of the per-robot step records PREFIX_&lt;id&gt;.jsonl (docs/loop.md); '-': none"/>
  <arg name="bag" default="-" doc="rosbag file recording every topic of the run (rosbag record -a); '-': none"/>
  <arg name="exit_when_done" default="false" doc="true: shut the graph down cleanly once every planner has finished its steps (scripts/team_supervisor.py)"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0" doc="LCM URL of the team's messages; each team on one master needs its own port"/>
  <arg name="team_key_file" default="$(optenv DTPP_TEAM_KEY_FILE)" doc="team key file (64 hex characters, launch_scripts/make_team_key.sh); empty: $DTPP_TEAM_KEY_FILE, else unauthenticated (warned)"/>
  <arg name="member_timeout" default="5.0" doc="s: a member silent this long (or only replayed) is dropped from the team"/>
  <arg name="step_timeout" default="10.0" doc="s (greater than member_timeout): the simulator completes a step without a silent robot"/>
  <arg name="segway_config" default="$(find dtpp)/launch_scripts/config/segway.yaml" doc="physics only: Segway parameters (launch_scripts/config)"/>
  <arg name="turtlebot_config" default="$(find dtpp)/launch_scripts/config/turtlebot.yaml" doc="physics only: turtlebot parameters (launch_scripts/config)"/>

  <!-- MUMPS (inside Ipopt, the MPC's QP solver) threads through OpenBLAS; threads only contend here. -->
  <env name="OPENBLAS_NUM_THREADS" value="1"/>
  <param name="/use_sim_time" value="$(eval physics and sim_time)"/>

  <group ns="$(arg ns)">
    <!-- simulator: one of the two, same topics -->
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
      <param name="step_period" value="$(arg step_period)"/>
    </node>

    <!-- planners: one per robot -->
    <node pkg="dtpp" type="planner_node" name="planner_1" output="screen">
      <param name="team_key_file" value="$(arg team_key_file)"/> <param name="member_timeout" value="$(arg member_timeout)"/>
      <param name="robot_id" value="1"/>
      <param name="record" value="$(arg record)_1.jsonl" unless="$(eval record in ('', '-'))"/> <param name="scenario" value="$(arg scenario)"/>
      <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
      <param name="lcm_url" value="$(arg lcm_url)"/> <param name="external_tasks" value="$(arg task_generator)"/>
    </node>
    <node pkg="dtpp" type="planner_node" name="planner_2" output="screen">
      <param name="team_key_file" value="$(arg team_key_file)"/> <param name="member_timeout" value="$(arg member_timeout)"/>
      <param name="robot_id" value="2"/>
      <param name="record" value="$(arg record)_2.jsonl" unless="$(eval record in ('', '-'))"/> <param name="scenario" value="$(arg scenario)"/>
      <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
      <param name="lcm_url" value="$(arg lcm_url)"/> <param name="external_tasks" value="$(arg task_generator)"/>
    </node>
    <node pkg="dtpp" type="planner_node" name="planner_3" output="screen">
      <param name="team_key_file" value="$(arg team_key_file)"/> <param name="member_timeout" value="$(arg member_timeout)"/>
      <param name="robot_id" value="3"/>
      <param name="record" value="$(arg record)_3.jsonl" unless="$(eval record in ('', '-'))"/> <param name="scenario" value="$(arg scenario)"/>
      <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
      <param name="lcm_url" value="$(arg lcm_url)"/> <param name="external_tasks" value="$(arg task_generator)"/>
    </node>

    <!-- robot models: robot_<id>/robot_description and its fixed joints on /tf_static -->
    <group ns="robot_1" if="$(arg robot_models)">
      <param name="robot_description" textfile="$(find dtpp)/urdf/segway.urdf"/>
      <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
        <param name="tf_prefix" value="$(eval (ns.strip('/') + '/' if ns.strip('/') else '') + 'robot_1')"/>
      </node>
    </group>
    <group ns="robot_2" if="$(arg robot_models)">
      <param name="robot_description" textfile="$(find dtpp)/urdf/segway.urdf"/>
      <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
        <param name="tf_prefix" value="$(eval (ns.strip('/') + '/' if ns.strip('/') else '') + 'robot_2')"/>
      </node>
    </group>
    <group ns="robot_3" if="$(arg robot_models)">
      <param name="robot_description" textfile="$(find dtpp)/urdf/segway.urdf"/>
      <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
        <param name="tf_prefix" value="$(eval (ns.strip('/') + '/' if ns.strip('/') else '') + 'robot_3')"/>
      </node>
    </group>

    <node if="$(arg task_generator)" pkg="dtpp" type="task_generator.py" name="task_generator" output="screen">
      <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
    </node>
    <node if="$(arg exit_when_done)" pkg="dtpp" type="team_supervisor.py" name="team_supervisor" output="screen">
      <param name="scenario" value="$(arg scenario)"/>
    </node>
    <node if="$(arg rviz)" pkg="dtpp" type="dtpp_rviz.py" name="rviz"
          args="--scenario $(arg scenario) --robot-models $(arg robot_models)"/>
    <node unless="$(eval bag in ('', '-'))" pkg="rosbag" type="record" name="bag"
          args="-a -O $(arg bag)"/>
  </group>
</launch>
