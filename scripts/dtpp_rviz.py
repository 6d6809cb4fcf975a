#!/usr/bin/python3
"""dtpp_rviz: rviz with the shipped layout (rviz/dtpp.rviz) fitted to one scenario.

    rosrun dtpp dtpp_rviz.py --scenario FILE [--robot-models [true|false]] [--output FILE] [--no-exec]
                             [--window WxH] [--view orbit|top] [rviz options...]

Reads the scenario YAML (grid size, cell_size, agents and their kinds) and writes an rviz config
from the template: the camera looks at the centre of the world from the south-west like
dtpp_render's default view (Orbit: yaw -1.35 rad, pitch 0.9 rad; or TopDownOrtho with
--view top), at the distance that fits the whole grid into the 3D view; the ground grid matches
the cells; the window fits the X screen (or --window); with --robot-models one RobotModel display
per robot (robot_<id>/robot_description, frames <prefix>robot_<id>/...) and the marker shapes of
the robots hidden. Topics and frames follow the node's namespace (ROS_NAMESPACE, as roslaunch
sets it for `<group ns=...>`): the markers of /team_a come from /team_a/dtpp/markers. Then
execs rviz -d CONFIG (unless --no-exec). Exit status 2 for a bad scenario or option.
"""

import argparse
import math
import os
import subprocess
import sys

import yaml

FOV_Y = math.pi / 4  # rviz's (Ogre's default) vertical field of view
YAW, PITCH = -1.35, 0.9  # dtpp_render's default oblique view (docs/render.md)
# Space the window spends outside the 3D view (menu, tool bar, Displays dock, status bar) [px].
CHROME_W, CHROME_H = 380, 130


def fail(msg):
    sys.stderr.write("dtpp_rviz: %s\n" % msg)
    sys.exit(2)


def load_scenario(path):
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail("%s: %s" % (path, e))
    if not isinstance(doc, dict) or not isinstance(doc.get("grid"), list) or not doc["grid"]:
        fail("%s: field 'grid': needs a list of rows" % path)
    rows = doc["grid"]
    agents = doc.get("agents") or []
    try:
        cs = float(doc.get("cell_size", 1.0))
        robots = [(int(a["id"]), str(a.get("kind", "segway"))) for a in agents]
    except (TypeError, ValueError, KeyError) as e:
        fail("%s: field 'cell_size' or 'agents': %s" % (path, e))
    return {"width": max(len(r) for r in rows), "height": len(rows), "cell_size": cs,
            "robots": robots}


def orbit_eye(focal, distance, yaw=YAW, pitch=PITCH):
    """rviz Orbit camera position."""
    return [focal[0] + distance * math.cos(yaw) * math.cos(pitch),
            focal[1] + distance * math.sin(yaw) * math.cos(pitch),
            focal[2] + distance * math.sin(pitch)]


def project(eye, focal, point, aspect, fov_y=FOV_Y):
    """Normalised device coordinates (x right, y up, in [-1, 1] when visible) of a point seen by
    a camera at `eye` looking at `focal` with z up (rviz Orbit). None behind the camera."""
    f = [focal[i] - eye[i] for i in range(3)]
    n = math.sqrt(sum(v * v for v in f))
    f = [v / n for v in f]
    r = [f[1], -f[0], 0.0]  # f x z
    rn = math.sqrt(r[0] ** 2 + r[1] ** 2)
    r = [v / rn for v in r]
    u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]]
    d = [point[i] - eye[i] for i in range(3)]
    z = sum(d[i] * f[i] for i in range(3))
    if z <= 1e-9:
        return None
    t = math.tan(fov_y / 2)
    return (sum(d[i] * r[i] for i in range(3)) / (z * t * aspect),
            sum(d[i] * u[i] for i in range(3)) / (z * t))


def world_corners(sc, top=1.0):
    w, h = sc["width"] * sc["cell_size"], sc["height"] * sc["cell_size"]
    return [(x, y, z) for x in (0.0, w) for y in (0.0, h) for z in (0.0, top * sc["cell_size"])]


def fitted_distance(sc, aspect, margin=0.9):
    """Smallest orbit distance at which every corner of the world (floor to one cell high) lies
    within `margin` of the view's edges."""
    focal = (0.5 * sc["width"] * sc["cell_size"], 0.5 * sc["height"] * sc["cell_size"], 0.0)
    lo, hi = 0.1, 1000.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        eye = orbit_eye(focal, mid)
        pts = [project(eye, focal, c, aspect) for c in world_corners(sc)]
        if all(p and abs(p[0]) <= margin and abs(p[1]) <= margin for p in pts):
            hi = mid
        else:
            lo = mid
    return hi


def screen_size():
    try:
        out = subprocess.run(["xdpyinfo"], capture_output=True, text=True, timeout=10).stdout
        for line in out.splitlines():
            if "dimensions:" in line:
                w, h = line.split()[1].split("x")
                return int(w), int(h)
    except (OSError, subprocess.SubprocessError, ValueError):
        pass
    return 1280, 720


def robot_model_display(ns, prefix, robot_id):
    return {"Class": "rviz/RobotModel", "Enabled": True, "Name": "Robot %d" % robot_id,
            "Robot Description": "%s/robot_%d/robot_description" % (ns, robot_id),
            "TF Prefix": "%srobot_%d" % (prefix, robot_id), "Alpha": 1,
            "Update Interval": 0, "Visual Enabled": True, "Collision Enabled": False,
            "Value": True}


def build_config(template, sc, ns, window, view, robot_models):
    cfg = yaml.safe_load(template)
    prefix = ns.strip("/") + "/" if ns.strip("/") else ""
    cs = sc["cell_size"]
    cx, cy = 0.5 * sc["width"] * cs, 0.5 * sc["height"] * cs
    ww, wh = window
    aspect = max(ww - CHROME_W, 100) / max(wh - CHROME_H, 100)
    vm = cfg["Visualization Manager"]
    displays = []
    for d in vm["Displays"]:
        if d["Class"] == "rviz/Grid":
            d["Cell Size"] = cs
            d["Plane Cell Count"] = max(sc["width"], sc["height"]) + 4
            d["Offset"] = {"X": cx, "Y": cy, "Z": 0}
        elif d["Class"] == "rviz/MarkerArray":
            d["Marker Topic"] = ns + "/dtpp/markers"
            if robot_models:  # the URDF models replace the marker shapes (footprints stay)
                for rid, _ in sc["robots"]:
                    d["Namespaces"]["robot_%d" % rid] = False
        elif d["Class"] == "rviz/RobotModel":  # the template's; replaced below
            continue
        elif d["Class"] == "rviz/Map":
            d["Topic"] = ns + "/" + d["Topic"].lstrip("/")
        displays.append(d)
    if robot_models:
        displays += [robot_model_display(ns, prefix, rid) for rid, _ in sc["robots"]]
    vm["Displays"] = displays
    orbit = vm["Views"]["Current"] if vm["Views"]["Current"]["Class"] == "rviz/Orbit" else None
    top = next(v for v in vm["Views"]["Saved"] if v["Class"] == "rviz/TopDownOrtho")
    top["X"], top["Y"] = cx, cy
    top["Scale"] = 0.9 * min((ww - CHROME_W) / (sc["width"] * cs), (wh - CHROME_H) / (sc["height"] * cs))
    orbit["Focal Point"] = {"X": cx, "Y": cy, "Z": 0}
    orbit["Distance"] = round(fitted_distance(sc, aspect), 3)
    orbit["Yaw"], orbit["Pitch"] = YAW, PITCH
    if view == "top":
        vm["Views"]["Current"] = dict(top, Name="Current View")
        vm["Views"]["Saved"] = [dict(orbit, Name="Oblique")]
    geo = cfg["Window Geometry"]
    geo["Width"], geo["Height"], geo["X"], geo["Y"] = ww, wh, 0, 0
    return cfg


def main(argv):
    pkg = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--scenario", required=True)
    p.add_argument("--template", default=None, help="default: rviz/dtpp.rviz of the package")
    p.add_argument("--output", default=None, help="default: ~/.ros/dtpp_rviz<ns>.rviz")
    p.add_argument("--robot-models", nargs="?", const="true", default="false",
                   help="[true|false]: a RobotModel display per robot")
    p.add_argument("--window", default=None, help="WxH; default: the screen less a margin")
    p.add_argument("--view", choices=["orbit", "top"], default="orbit")
    p.add_argument("--no-exec", action="store_true")
    args, rviz_args = p.parse_known_args(argv)
    template = args.template
    if template is None:
        template = os.path.join(pkg, "rviz", "dtpp.rviz")
        if not os.path.exists(template):  # installed: share/dtpp/rviz
            import rospkg
            template = os.path.join(rospkg.RosPack().get_path("dtpp"), "rviz", "dtpp.rviz")
    ns = "/" + os.environ.get("ROS_NAMESPACE", "").strip("/")
    ns = ns.rstrip("/")
    if args.window:
        try:
            window = tuple(int(v) for v in args.window.lower().split("x"))
            assert len(window) == 2 and min(window) >= 200
        except (ValueError, AssertionError):
            fail("--window %s: needs WxH, both >= 200" % args.window)
    else:
        sw, sh = screen_size()
        window = (min(sw - 40, 1880), min(sh - 40, 1040))
    sc = load_scenario(args.scenario)
    with open(template) as f:
        models = args.robot_models.lower() in ("true", "1", "yes")
        cfg = build_config(f.read(), sc, ns, window, args.view, models)
    out = args.output or os.path.expanduser(
        "~/.ros/dtpp_rviz%s.rviz" % ns.replace("/", "_"))
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    # Written whole, then renamed: a reader (rviz, a test) never sees a half-written file.
    tmp = out + ".tmp%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write("# Generated by dtpp_rviz.py from %s for %s\n" % (template, args.scenario))
        yaml.safe_dump(cfg, f, default_flow_style=False, sort_keys=False)
    os.replace(tmp, out)
    if args.no_exec:
        print(out)
        return 0
    # roslaunch's __name/__log remappings are for rviz as well.
    os.execvp("rviz", ["rviz", "-d", out] + rviz_args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
