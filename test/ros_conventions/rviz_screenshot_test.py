#!/usr/bin/python3
"""rostest node: the shipped rviz layout, for real (issue 14, item 3).

The team (launched beside this node) runs far more steps than its task needs, so that its
markers stay on the master while rviz looks. Waits until every planner's trace (its ~record file)
has reached ~settle_step (after it, every robot idles: no task is left), takes every robot's cell
from its latest record (cell and action) and checks it against the simulator's odometry. Then, for the screens 1280x720 and 1920x1080, starts Xvfb
and rviz through scripts/dtpp_rviz.py (the launch files' rviz:=true) and takes screenshots
(ImageMagick's import) until the picture is complete or ~timeout seconds have passed, and checks
pixels:
  - the 3D view (the largest dark block of the window) covers at least half of the window;
  - projected with the config's camera (rviz Orbit, 45 degree vertical field of view), every
    robot's final cell shows the URDF model's blue and every known obstacle the obstacle red,
    while a cell the trace leaves empty (robot 1's start cell) shows neither;
  - the Displays panel shows no Warn (192, 128, 0) or Error (192, 0, 0) status text.
The screenshots are kept in ~shots_dir (default: ROS_HOME) as dtpp_rviz_<W>x<H>.png.
Parameters: ~scenario, ~records (prefix), ~settle_step, ~timeout (s per screen), ~team_timeout (s), ~shots_dir.
"""

import json
import os
import signal
import subprocess
import sys
import time
import unittest

import numpy as np
import rospkg
import rospy
import rostest
import yaml
from nav_msgs.msg import Odometry

PKG = rospkg.RosPack().get_path("dtpp")
sys.path.insert(0, os.path.join(PKG, "scripts"))
import dtpp_rviz  # noqa: E402  (the camera model the config is generated with)
import dtpp_records  # noqa: E402  (the record-file reader every checker shares)

BACKGROUND = np.array([48, 48, 48])
WARN, ERROR = np.array([192, 128, 0]), np.array([192, 0, 0])
MOVES = {"N": (0, 1), "S": (0, -1), "W": (-1, 0), "E": (1, 0), "IDLE": (0, 0)}


def read_ppm(data):
    """A binary PPM (P6, maxval 255) as an HxWx3 uint8 array."""
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b"P6" and fields[3] == b"255", fields
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(data[pos + 1:pos + 1 + w * h * 3], np.uint8).reshape(h, w, 3)


def longest_run(flags):
    """(start, length) of the longest run of True."""
    best, start = (0, 0), None
    for i, f in enumerate(list(flags) + [False]):
        if f and start is None:
            start = i
        elif not f and start is not None:
            if i - start > best[1]:
                best = (start, i - start)
            start = None
    return best


def scenario_cells(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    rows = doc["grid"]
    h = len(rows)
    obstacles = [(x, h - 1 - r) for r, row in enumerate(rows) for x, c in enumerate(row) if c == "#"]
    return doc, obstacles


def bluish(px):
    px = px.astype(int)
    return (px[..., 2] >= px[..., 0] + 40) & (px[..., 2] >= px[..., 1] + 15)


def reddish(px):
    px = px.astype(int)
    return (px[..., 0] >= px[..., 1] + 60) & (px[..., 0] >= px[..., 2] + 60)


class RvizScreenshot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("rviz_screenshot_test")
        cls.scenario = rospy.get_param("~scenario")
        cls.sc = dtpp_rviz.load_scenario(cls.scenario)
        cls.doc, cls.obstacles = scenario_cells(cls.scenario)
        team = [rid for rid, _ in cls.sc["robots"]]
        prefix, settle = rospy.get_param("~records"), rospy.get_param("~settle_step")
        last, odom = {}, {}
        subs = [rospy.Subscriber("robot_%d/odom" % rid, Odometry,
                                 lambda m, rid=rid: odom.__setitem__(rid, m)) for rid in team]
        deadline = time.time() + rospy.get_param("~team_timeout", 300.0)
        while not rospy.is_shutdown() and time.time() < deadline:
            for rid in team:
                last_line = dtpp_records.last_step_record("%s_%d.jsonl" % (prefix, rid))
                if last_line and last_line["t"] >= settle:
                    last[rid] = last_line
            if set(last) >= set(team) and set(odom) >= set(team):
                break
            time.sleep(0.2)
        cls.team_done = set(last) >= set(team)
        cs = cls.sc["cell_size"]
        cls.final = {}
        for rid, r in last.items():
            dx, dy = MOVES[r["action"]]
            target = (r["cell"][0] + dx, r["cell"][1] + dy)
            cls.final[rid] = target if target not in cls.obstacles else tuple(r["cell"])
        cls.odom_cells = {rid: (int(o.pose.pose.position.x // cs), int(o.pose.pose.position.y // cs))
                          for rid, o in odom.items()}
        for s in subs:
            s.unregister()
        cls.record_files = ["%s_%d.jsonl" % (prefix, rid) for rid in team]

    @classmethod
    def tearDownClass(cls):
        for path in cls.record_files:  # the team keeps stepping: its records only grow
            if os.path.exists(path):
                os.remove(path)

    def test_trace_and_simulator_agree(self):
        self.assertTrue(self.team_done, "the team did not finish its steps in time")
        self.assertEqual(self.final, self.odom_cells)

    def check_screen(self, width, height):
        self.assertTrue(self.team_done, "the team did not finish its steps in time")
        shots = rospy.get_param("~shots_dir", os.environ.get("ROS_HOME", os.path.expanduser("~/.ros")))
        os.makedirs(shots, exist_ok=True)
        cfg_path = os.path.join(shots, "dtpp_rviz_%dx%d.rviz" % (width, height))
        xvfb = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0",
                                 "%dx%dx24" % (width, height), "-nolisten", "tcp"],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        display = ":" + xvfb.stdout.readline().decode().strip()
        env = dict(os.environ, DISPLAY=display)
        rviz = subprocess.Popen([os.path.join(PKG, "scripts", "dtpp_rviz.py"), "--scenario",
                                 self.scenario, "--robot-models", "--output", cfg_path,
                                 "__name:=rviz_%dx%d" % (width, height)], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        result, img = None, None
        try:
            deadline = time.time() + rospy.get_param("~timeout", 120.0)
            while time.time() < deadline and rviz.poll() is None:
                shot = subprocess.run(["import", "-display", display, "-window", "root", "-depth", "8", "ppm:-"],
                                      capture_output=True, timeout=60)
                if shot.returncode == 0 and os.path.exists(cfg_path):
                    img = read_ppm(shot.stdout)
                    try:  # rviz itself may be rewriting its config file right now
                        with open(cfg_path) as f:
                            cfg = yaml.safe_load(f)
                    except yaml.YAMLError:
                        cfg = None
                    if isinstance(cfg, dict) and "Window Geometry" in cfg:
                        result = self.analyse(img, cfg)
                        if result["complete"]:
                            break
                time.sleep(1.0)  # polls the picture; the assertions below decide
        finally:
            rviz.send_signal(signal.SIGINT)
            try:
                rviz.wait(20)
            except subprocess.TimeoutExpired:
                rviz.kill()
            if img is not None:
                png = os.path.join(shots, "dtpp_rviz_%dx%d.png" % (width, height))
                header = b"P6 %d %d 255\n" % (img.shape[1], img.shape[0])
                subprocess.run(["convert", "ppm:-", png], input=header + img.tobytes())
            xvfb.terminate()
            xvfb.wait(20)
        self.assertIsNotNone(result, "rviz showed nothing (exit %s)" % rviz.returncode)
        where = "%dx%d: %s" % (width, height, json.dumps(result["details"]))
        self.assertGreaterEqual(result["view_fraction"], 0.5, where)
        for name, ok in result["checks"].items():
            self.assertTrue(ok, name + " / " + where)

    def analyse(self, img, cfg):
        geo = cfg["Window Geometry"]
        win = img[:min(geo["Height"], img.shape[0]), :min(geo["Width"], img.shape[1])]
        dark = win.astype(int).sum(axis=2) < 3 * 140
        x0, w = longest_run(dark.mean(axis=0) > 0.6)
        y0, h = longest_run(dark[:, x0:x0 + w].mean(axis=1) > 0.6)
        details = {"window": [win.shape[1], win.shape[0]], "view": [x0, y0, w, h]}
        view = cfg["Visualization Manager"]["Views"]["Current"]
        focal = [view["Focal Point"][k] for k in "XYZ"]
        eye = dtpp_rviz.orbit_eye(focal, view["Distance"], view["Yaw"], view["Pitch"])
        cs = self.sc["cell_size"]

        def patch(x, y, z, r=3):
            ndc = dtpp_rviz.project(eye, focal, ((x + 0.5) * cs, (y + 0.5) * cs, z), w / max(h, 1))
            if ndc is None:
                return np.zeros((1, 1, 3), np.uint8)
            px = int(round(x0 + (ndc[0] + 1) / 2 * w))
            py = int(round(y0 + (1 - ndc[1]) / 2 * h))
            return win[max(py - r, 0):py + r + 1, max(px - r, 0):px + r + 1]

        checks = {}
        for rid, cell in sorted(self.final.items()):
            share = float(bluish(patch(cell[0], cell[1], 0.21, r=4)).mean())
            details["robot_%d" % rid] = [list(cell), round(share, 2)]
            checks["robot %d blue at %s" % (rid, list(cell))] = share >= 0.25
        block_top = 0.5 * cs
        for c in self.obstacles:
            share = float(reddish(patch(c[0], c[1], block_top)).mean())
            details["obstacle_%d_%d" % c] = round(share, 2)
            checks["obstacle red at %s" % list(c)] = share >= 0.5
        start = tuple(next(a["start"] for a in self.doc["agents"] if a["id"] == 1))
        if start not in self.final.values():
            p = patch(start[0], start[1], 0.21, r=4)
            details["start_cell"] = [round(float(bluish(p).mean()), 2), round(float(reddish(p).mean()), 2)]
            checks["empty start cell %s" % list(start)] = \
                float(bluish(p).mean()) < 0.05 and float(reddish(p).mean()) < 0.05
        panel = win[:, 45:max(x0 - 5, 46)].astype(int)
        for name, colour in (("Warn", WARN), ("Error", ERROR)):
            n = int((np.abs(panel - colour).max(axis=2) <= 12).sum())
            details[name + "_pixels"] = n
            checks["no %s status in the Displays panel" % name] = n < 5
        view_fraction = (w * h) / float(win.shape[0] * win.shape[1])
        details["view_fraction"] = round(view_fraction, 3)
        return {"complete": all(checks.values()) and view_fraction >= 0.5,
                "view_fraction": view_fraction, "checks": checks, "details": details}

    def test_screen_1280x720(self):
        self.check_screen(1280, 720)

    def test_screen_1920x1080(self):
        self.check_screen(1920, 1080)


if __name__ == "__main__":
    rostest.rosrun("dtpp", "rviz_screenshot", RvizScreenshot)
