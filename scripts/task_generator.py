#!/usr/bin/python3
"""task_generator: publishes dtpp/Task messages on /dtpp/tasks (issue 6, ROS interface).

    rosrun dtpp task_generator.py _scenario:=FILE [_mode:=random] [_seed:=1] [_rate:=10]
                                  [_lookahead:=20]

Parameters (private, ROS parameter server; no command-line flags):
  ~scenario   (string, required) scenario YAML: grid, agents, scripted tasks, task_generator spec
  ~mode       (string, "random") random: the scenario's scripted tasks plus the tasks of its
              task_generator, drawn exactly as the C++ TaskGenerator draws them for run seed ~seed
              (SplitMix64, same draw order), so a team fed by this node decides what dtpp_run
              decides; scripted: the scenario's task list only
  ~seed       (int, 1) the run seed (the planners' and dtpp_run's --seed)
  ~rate       (float, 10) Hz: publishing rate; every period every task that starts within
              ~lookahead steps of the team's current step and has not expired is (re)published
              (planners ignore repeats, so a late subscriber still gets every task)
  ~lookahead  (int, 20) steps ahead of the team's current step (from /dtpp/steps)
The team's current step is the largest step of the dtpp/StepRecord messages on /dtpp/steps (0
before any). Exit status 2 for bad parameters or a bad scenario file.
"""

import sys

import yaml

MASK64 = (1 << 64) - 1
GOLDEN = 0x9E3779B97F4A7C15
N, S, W, E = 0, 1, 2, 3


class SplitMix64:
    """dtpp::SplitMix64 (include/dtpp/core/random.hpp), bit for bit."""

    def __init__(self, seed):
        self.state = seed & MASK64

    def next(self):
        self.state = (self.state + GOLDEN) & MASK64
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
        return z ^ (z >> 31)

    def uniform_int(self, lo, hi):
        """Uniform in [lo, hi] by rejection, as SplitMix64::uniformInt."""
        span = hi - lo + 1
        limit = MASK64 - MASK64 % span
        while True:
            x = self.next()
            if x < limit:
                return lo + x % span


class ScenarioError(Exception):
    pass


def _cell(value, what):
    if not isinstance(value, (list, tuple)) or len(value) != 2 or \
            not all(isinstance(v, int) for v in value):
        raise ScenarioError("%s: %r is not a cell [x, y]" % (what, value))
    return (value[0], value[1])


class Scenario:
    """The parts of a scenario file (format: README, "Scenario files") the generator needs."""

    def __init__(self, path):
        try:
            with open(path) as f:
                doc = yaml.safe_load(f)
        except (OSError, yaml.YAMLError) as e:
            raise ScenarioError("%s: %s" % (path, e))
        if not isinstance(doc, dict) or "grid" not in doc or "agents" not in doc:
            raise ScenarioError("%s: needs 'grid' and 'agents'" % path)
        rows = doc["grid"]
        if not isinstance(rows, list) or not rows or not all(isinstance(r, str) for r in rows):
            raise ScenarioError("%s: 'grid' must be a list of strings" % path)
        self.height = len(rows)
        self.width = len(rows[0])
        self.kind = {}
        for r, text in enumerate(rows):  # top row first, y counts from the bottom
            if len(text) != self.width:
                raise ScenarioError("%s: grid row %d has the wrong length" % (path, r))
            for x, ch in enumerate(text):
                if ch not in ".#uU":
                    raise ScenarioError("%s: unknown cell character %r" % (path, ch))
                self.kind[(x, self.height - 1 - r)] = ch
        # States in order of increasing y, then x; the generator draws among the free ones.
        self.free = [(x, y) for y in range(self.height) for x in range(self.width)
                     if self.kind[(x, y)] == "."]
        self.agents = sorted(int(a["id"]) for a in doc["agents"])
        self.tasks = []
        num_goal_candidates = 0  # {cell, prior, truth} goal entries, numbered in file order
        for t in doc.get("tasks") or []:
            goal, goal_candidates = [], []
            for c in t["goal"]:
                if isinstance(c, dict):
                    goal_candidates.append(num_goal_candidates)
                    num_goal_candidates += 1
                else:
                    goal.append(_cell(c, "task goal"))
            self.tasks.append({
                "id": int(t["id"]),
                "goal": goal,
                "goal_candidates": goal_candidates,
                "secondary": str(t.get("secondary", "")),
                "t0": int(t.get("t0", 0)),
                "tf": int(t["tf"]),
                "reward": [float(r) for r in t["reward"]],
                "candidates": sorted(int(c) for c in t.get("candidates") or []),
            })
        self.tasks.sort(key=lambda k: k["id"])
        g = doc.get("task_generator")
        self.generator = None
        if g is not None:
            horizon = g.get("horizon", [5, 9])
            self.generator = {
                "tasks_alive": int(g.get("tasks_alive", 2)),
                "horizon_min": int(horizon[0]),
                "horizon_max": int(horizon[1]),
                "reward": [float(r) for r in g.get("reward", [0, 10, 18])],
                "candidates": sorted(int(c) for c in g.get("candidates") or []),
                "goal_size": int(g.get("goal_size", 1)),
                "seed": int(g.get("seed", 1)),
            }

    def inside(self, c):
        return 0 <= c[0] < self.width and 0 <= c[1] < self.height


def action_target(c, a):
    x, y = c
    return {N: (x, y + 1), S: (x, y - 1), W: (x - 1, y), E: (x + 1, y)}[a]


class TaskTimeline:
    """Every task of a run in the order the C++ TaskBook adds them (TaskBook::update, advance).

    The generator's draws depend only on this timeline (ids, t0, tf), never on the robots, so it
    can be computed ahead of the team. Random mode: scripted and generated tasks; scripted mode:
    scripted tasks only.
    """

    def __init__(self, scenario, run_seed, mode):
        self.sc = scenario
        self.mode = mode
        self.tasks = []       # every task, in the order added
        self.book = []        # (t0, tf) of the tasks in the task set at the current step
        self.next_step = 0    # first step not yet simulated
        self.rng = None
        gen = scenario.generator
        if mode == "random" and gen is not None:
            # withGeneratorSeed: SplitMix64(seed ^ (run_seed * golden)).next()
            mixed = SplitMix64(gen["seed"] ^ ((run_seed * GOLDEN) & MASK64)).next()
            self.rng = SplitMix64(mixed)
            self.next_id = max([0] + [k["id"] for k in scenario.tasks]) + 1

    def _goal_patch(self, seed):
        patch = [seed]
        size = self.sc.generator["goal_size"]
        i = 0
        while i < len(patch) and len(patch) < size:
            for a in (N, S, W, E):
                c = action_target(patch[i], a)
                if len(patch) >= size:
                    break
                if self.sc.inside(c) and self.sc.kind[c] == "." and c not in patch:
                    patch.append(c)
            i += 1
        return patch

    def _generate(self, t, alive):
        gen = self.sc.generator
        out = []
        if not self.sc.free:
            return out
        for _ in range(alive, gen["tasks_alive"]):
            task = {"id": self.next_id, "t0": t}
            self.next_id += 1
            task["tf"] = t + self.rng.uniform_int(gen["horizon_min"], gen["horizon_max"])
            seed = self.sc.free[self.rng.uniform_int(0, len(self.sc.free) - 1)]
            task["goal"] = self._goal_patch(seed)
            task["reward"] = list(gen["reward"])
            task["candidates"] = list(gen["candidates"])
            out.append(task)
        return out

    def advance_to(self, step):
        """Simulates the task set up to `step` (inclusive)."""
        while self.next_step <= step:
            s = self.next_step
            self.book = [k for k in self.book if k[1] > s]
            for k in self.sc.tasks:
                if k["t0"] == s:
                    self.tasks.append(k)
                    self.book.append((k["t0"], k["tf"]))
            if self.rng is not None:
                alive = sum(1 for k in self.book if k[0] <= s < k[1])
                for k in self._generate(s, alive):
                    self.tasks.append(k)
                    self.book.append((k["t0"], k["tf"]))
            self.next_step += 1


def main():
    import rospy
    from dtpp.msg import GridCell, StepRecord, Task

    rospy.init_node("task_generator")
    path = rospy.get_param("~scenario", "")
    mode = rospy.get_param("~mode", "random")
    seed = rospy.get_param("~seed", 1)
    rate = rospy.get_param("~rate", 10.0)
    lookahead = rospy.get_param("~lookahead", 20)
    node = rospy.get_name()
    if not path:
        rospy.logfatal("%s: ~scenario: required parameter is missing", node)
        return 2
    if mode not in ("random", "scripted"):
        rospy.logfatal("%s: ~mode = '%s': must be random or scripted", node, mode)
        return 2
    if not isinstance(seed, int) or seed < 0:
        rospy.logfatal("%s: ~seed = '%s': must be an integer >= 0", node, seed)
        return 2
    if not isinstance(rate, (int, float)) or not 0.1 <= rate <= 1000:
        rospy.logfatal("%s: ~rate = '%s': must be in [0.1, 1000] Hz", node, rate)
        return 2
    if not isinstance(lookahead, int) or not 0 <= lookahead <= 100000:
        rospy.logfatal("%s: ~lookahead = '%s': must be an integer in [0, 100000]", node,
                       lookahead)
        return 2
    try:
        scenario = Scenario(path)
    except ScenarioError as e:
        rospy.logfatal("%s: ~scenario: %s", node, e)
        return 2
    if mode == "random" and scenario.generator is None:
        rospy.logwarn("%s: %s has no task_generator: only its scripted tasks", node, path)

    timeline = TaskTimeline(scenario, seed, mode)
    current = [0]

    def on_step(msg):
        current[0] = max(current[0], msg.step)

    pub = rospy.Publisher("dtpp/tasks", Task, queue_size=1000)
    rospy.Subscriber("dtpp/steps", StepRecord, on_step, queue_size=1000)
    rospy.loginfo("%s: %s mode, seed %d, %s", node, mode, seed, path)
    period = rospy.Rate(rate)
    while not rospy.is_shutdown():
        now = current[0]
        timeline.advance_to(now + lookahead)
        for k in timeline.tasks:
            if k["t0"] > now + lookahead or k["tf"] <= now:
                continue
            m = Task()
            m.id = k["id"]
            m.t0 = k["t0"]
            m.tf = k["tf"]
            m.goal = [GridCell(x=c[0], y=c[1]) for c in k["goal"]]
            m.reward = k["reward"]
            m.candidates = k["candidates"]
            m.goal_candidates = k.get("goal_candidates", [])
            m.secondary = k.get("secondary", "")  # "": the planners' scenario default
            pub.publish(m)
        try:
            period.sleep()
        except rospy.ROSInterruptException:
            break
    return 0


if __name__ == "__main__":
    sys.exit(main())
