#!/usr/bin/python3
"""team_supervisor: ends a launched team cleanly once every planner has finished its steps.

    (launch files, exit_when_done:=true) <node pkg="dtpp" type="team_supervisor.py" .../>

Parameters (private): ~scenario (string, required) the scenario YAML, whose agents are the team.
Subscribes dtpp/planner_status (relative: the team's namespace). When every agent's planner has
reported {"done": true}, it logs "all N planners finished their steps" and ends the launch the way
Ctrl-C does (SIGINT to roslaunch, its parent process), so that a normal finish is not reported as
a "REQUIRED process has died". Started by something other than roslaunch, it only exits. A planner
that fails (non-zero exit) is reported by roslaunch as usual and the graph stays up. Exit status 2
for a bad scenario.
"""

import json
import os
import signal
import sys

import rospy
import yaml
from std_msgs.msg import String


def team_of(path):
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
        return sorted(int(a["id"]) for a in doc["agents"])
    except (OSError, yaml.YAMLError, TypeError, KeyError, ValueError) as e:
        rospy.logfatal("team_supervisor: %s: field 'agents': %s", path, e)
        sys.exit(2)


def parent_is_roslaunch():
    try:
        with open("/proc/%d/cmdline" % os.getppid(), "rb") as f:
            return b"roslaunch" in f.read()
    except OSError:
        return False


def main():
    rospy.init_node("team_supervisor")
    team = team_of(rospy.get_param("~scenario"))
    done = set()

    def on_status(msg):
        try:
            s = json.loads(msg.data)
        except ValueError:
            return
        if s.get("done") is True and s.get("robot") in team:
            done.add(s["robot"])
        if len(done) == len(team):
            rospy.loginfo("team_supervisor: all %d planners finished their steps; shutting the "
                          "team down", len(team))
            if parent_is_roslaunch():
                os.kill(os.getppid(), signal.SIGINT)
            rospy.signal_shutdown("team done")

    rospy.Subscriber("dtpp/planner_status", String, on_status, queue_size=100)
    rospy.spin()


if __name__ == "__main__":
    main()
