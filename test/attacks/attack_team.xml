<launch>
  <!-- Issue 13 attack suite, shared by test/attacks/attack_*.test: three planner_nodes with a
       team key (auth:=false: without), the kinematic simulator, attack_node in ~mode on the
       team's multicast group, and fault_checker: the team must finish and decide exactly what
       dtpp_run decides (~exact), with no planner crashing or exiting. -->
  <arg name="mode"/>
  <arg name="auth" default="true"/>
  <arg name="scenario" default="$(find dtpp)/test/data/runtime/three_robots.yaml"/>
  <arg name="steps" default="15"/>
  <arg name="seed" default="9"/>
  <arg name="lcm_url"/>
  <arg name="count" default="0"/>
  <arg name="rate" default="20000"/>
  <arg name="duration" default="0"/>
  <arg name="step_timeout" default="60"/>  <!-- simulator; > member_timeout (5 s) -->
  <arg name="die" default="-1"/>      <!-- planner 3's die_at_step (-1: lives) -->
  <arg name="exact" default="true"/>  <!-- false with die: the checker expects robot 3 dropped -->
  <!-- Drop counters every finishing planner must have counted (fault_checker ~expect_drops). -->
  <arg name="expect_drops" default=""/>
  <arg name="time_limit" default="300"/>
  <arg name="checker_timeout" default="270"/>
  <arg name="key" default="/tmp/$(anon dtpp_attack_key).key"/>
  <arg name="key_cmd" value="$(find dtpp)/test/attacks/team_key.sh $(arg key)"/>
  <arg name="records" default="/tmp/dtpp_attack_$(arg mode)_$(anon run)"/>
  <!-- Time-outs scale with DTPP_TEST_TIME_SCALE (default 1); the checker scales its own. -->
  <arg name="scale" default="$(optenv DTPP_TEST_TIME_SCALE 1)"/>
  <node pkg="dtpp" type="kinematic_simulator_node" name="simulator">
    <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
    <!-- No step before this checker and every planner observe every robot. -->
    <param name="wait_for_subscribers" value="/robot_1/observation=2,/robot_2/observation=2,/robot_3/observation=2"/>
    <param name="subscriber_timeout" value="$(eval 120 * float(arg('scale')))"/>
  </node>
  <node pkg="dtpp" type="attack_node" name="attack" output="screen">
    <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/> <param name="mode" value="$(arg mode)"/>
    <param name="count" value="$(arg count)"/> <param name="rate" value="$(arg rate)"/>
    <param name="duration" value="$(arg duration)"/>
  </node>
  <node pkg="dtpp" type="planner_node" name="planner_1">
    <param name="robot_id" value="1"/> <param name="scenario" value="$(arg scenario)"/>
    <param name="record" value="$(arg records)_1.jsonl"/>
    <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/> <param name="member_timeout" value="5"/>
    <param if="$(arg auth)" name="team_key_file" command="$(arg key_cmd)"/>
  </node>
  <node pkg="dtpp" type="planner_node" name="planner_2">
    <param name="robot_id" value="2"/> <param name="scenario" value="$(arg scenario)"/>
    <param name="record" value="$(arg records)_2.jsonl"/>
    <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/> <param name="member_timeout" value="5"/>
    <param if="$(arg auth)" name="team_key_file" command="$(arg key_cmd)"/>
  </node>
  <node pkg="dtpp" type="planner_node" name="planner_3">
    <param name="robot_id" value="3"/> <param name="scenario" value="$(arg scenario)"/>
    <param name="record" value="$(arg records)_3.jsonl"/>
    <param name="die_at_step" value="$(arg die)"/>
    <param name="steps" value="$(arg steps)"/> <param name="seed" value="$(arg seed)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/> <param name="member_timeout" value="5"/>
    <param if="$(arg auth)" name="team_key_file" command="$(arg key_cmd)"/>
  </node>
  <test test-name="$(arg mode)" pkg="dtpp" type="fault_checker" time-limit="$(eval float(arg('time_limit')) * float(arg('scale')))">
    <param name="scenario" value="$(arg scenario)"/> <param name="seed" value="$(arg seed)"/>
    <param name="records" value="$(arg records)_1.jsonl,$(arg records)_2.jsonl,$(arg records)_3.jsonl"/>
    <param name="steps" value="$(arg steps)"/> <param name="exact" value="$(arg exact)"/>
    <param name="expect_drops" value="$(arg expect_drops)"/>
    <param name="dead" value="3" unless="$(eval arg('die') &lt; 0)"/>
    <param name="timeout" value="$(arg checker_timeout)"/>
  </test>
</launch>
