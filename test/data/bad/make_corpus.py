#!/usr/bin/env python3
"""Writes the malformed-input corpus of test/tools/bad_inputs_test.cpp into this directory.

Every file is a small variation of a valid input that breaks one rule. expect.tsv lists, per
file, the tools it is fed to and a piece of the error message (the field) that must appear:
    PATH <TAB> TOOLS (comma-separated, * for all that read this kind) <TAB> SUBSTRING
Files over 64 KB are not kept in git: `make_corpus.py --large DIR` writes only those (and their
DIR/expect.tsv), which the test does in a temporary directory; files over a size limit, /dev/zero,
a directory and a missing file are made by the test itself.
Run again after changing it: python3 test/data/bad/make_corpus.py
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LARGE = 65536
OUT = sys.argv[2] if len(sys.argv) == 3 and sys.argv[1] == "--large" else None
rows = []

BASE_GRID = [".......", ".#.u.#.", "...#...", ".#.U.#.", "......."]


def yaml_scenario(**over):
    """The render test world as YAML text, with top-level fields replaced by `over` (raw YAML)."""
    fields = {
        "name": "bad_case",
        "cell_size": "1.0",
        "grid": "\n" + "".join(f'  - "{r}"\n' for r in BASE_GRID),
        "uncertain": "\n  - {cell: [3, 3], prior: 0.3}\n  - {cell: [3, 1], prior: 0.8}\n",
        "agents": "\n  - {id: 1, start: [0, 4], kind: segway}\n"
        "  - {id: 2, start: [0, 0], kind: turtlebot}\n",
        "tasks": "\n  - {id: 7, goal: [[6, 2]], t0: 0, tf: 8, reward: [0, 50, 50]}\n",
    }
    fields.update(over)
    out = ""
    for k, v in fields.items():
        if v is None:
            continue
        v = v if v.startswith("\n") else " " + v + "\n"
        out += f"{k}:{v}"
    return out


def task(**kw):
    t = {"id": "7", "goal": "[[6, 2]]", "t0": "0", "tf": "8", "reward": "[0, 50, 50]"}
    t.update(kw)
    return "\n  - {" + ", ".join(f"{k}: {v}" for k, v in t.items() if v is not None) + "}\n"


def agents(*items):
    return "\n" + "".join(f"  - {{{a}}}\n" for a in items)


def add(path, text, tools, expect):
    if (len(text) > LARGE) != (OUT is not None):
        return
    full = os.path.join(OUT or HERE, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    mode = "wb" if isinstance(text, bytes) else "w"
    with open(full, mode) as f:
        f.write(text)
    rows.append((path, tools, expect))


def scenario(name, text, expect, tools="*"):
    add(f"scenario/{name}.yaml", text, tools, expect)


# --- scenarios: read by dtpp_policy, dtpp_run and dtpp_render ------------------------------------
S = yaml_scenario
scenario("no_grid", S(grid=None), "'grid'")
scenario("grid_not_list", S(grid='"......."'), "'grid'")
scenario("grid_empty", S(grid="[]"), "'grid'")
scenario("grid_ragged", S(grid='\n  - "......."\n  - "...."\n'), "grid[1]")
scenario("grid_bad_char", S(grid='\n  - "..x...."\n'), "grid[0]")
scenario("grid_empty_row", S(grid='\n  - ""\n  - ""\n'), "grid[0]")
scenario("grid_row_number", S(grid="\n  - 12345\n"), "grid[0]")
scenario("grid_row_list", S(grid="\n  - [1, 2]\n"), "grid[0]")
big = "\n" + "".join('  - "' + "." * 1100 + '"\n' for _ in range(1000))
scenario("grid_1100x1000", S(grid=big, uncertain=None, tasks=None,
                             agents=agents("id: 1, start: [0, 0]")), "'grid'")
wide = '\n  - "' + "." * 2000000 + '"\n'
scenario("grid_one_row_2000000", S(grid=wide, uncertain=None, tasks=None,
                                   agents=agents("id: 1, start: [0, 0]")), "'grid'")
mid = "\n" + "".join('  - "' + "." * 1000 + '"\n' for _ in range(1000))
scenario("grid_1000x1000", S(grid=mid, uncertain=None, agents=agents("id: 1, start: [0, 0]"),
                             tasks=task(goal="[[999, 999]]", tf="2000")),
         "(synthesis)", "dtpp_policy,dtpp_run")
if OUT:  # one file, two expectations
    rows.append(("scenario/grid_1000x1000.yaml", "dtpp_render", "'grid'"))
row12 = "u" * 12 + "."
scenario("uncertain_12_cells",
         S(grid=f'\n  - "{row12}"\n  - "............."\n', uncertain=None,
           model="{max_uncertain_cells: 12}",
           agents=agents("id: 1, start: [0, 0]"), tasks=task(goal="[[12, 1]]", tf="10")),
         "--max-memory", "dtpp_policy,dtpp_run")
row13 = "u" * 13 + "."
scenario("uncertain_13_cells",
         S(grid=f'\n  - "{row13}"\n  - ".............."\n', uncertain=None,
           model="{max_uncertain_cells: 12}", agents=agents("id: 1, start: [0, 0]"),
           tasks=task(goal="[[13, 1]]")), "model.max_uncertain_cells")
scenario("uncertain_7_default_limit",
         S(grid='\n  - "uuuuuuu."\n  - "........"\n', uncertain=None,
           agents=agents("id: 1, start: [0, 0]"), tasks=task(goal="[[7, 1]]")), "'grid'")
scenario("tf_1000000", S(tasks=task(tf="1000000")), "tasks[0].tf")
scenario("tf_2e9", S(tasks=task(tf="2000000000")), "tasks[0].tf")
scenario("tf_overflow", S(tasks=task(tf="99999999999")), "tasks[0].tf")
scenario("tf_float", S(tasks=task(tf="8.5")), "tasks[0].tf")
scenario("tf_missing", S(tasks=task(tf=None)), "tasks[0].tf")
scenario("tf_before_t0", S(tasks=task(t0="5", tf="5")), "tasks[0].tf")
scenario("horizon_20000", S(tasks=task(t0="100", tf="20100")), "tasks[0].tf")
scenario("t0_negative", S(tasks=task(t0="-1")), "tasks[0].t0")
scenario("task_id_int32_min", S(tasks=task(id="-2147483648")), "tasks[0].id")
scenario("task_id_uint64_max", S(tasks=task(id="18446744073709551615")), "tasks[0].id")
scenario("task_id_string", S(tasks=task(id="seven")), "tasks[0].id")
scenario("task_duplicate_id", S(tasks=task() + task()[1:]), "tasks[1].id")
scenario("task_unknown_field", S(tasks=task(colour="red")), "tasks[0].colour")
scenario("task_duplicate_key", S(tasks="\n  - {id: 7, id: 8, goal: [[6, 2]], tf: 8, reward: [0, 1]}\n"),
         "tasks[0].id")
scenario("goal_empty", S(tasks=task(goal="[]")), "tasks[0].goal")
scenario("goal_outside", S(tasks=task(goal="[[60, 2]]")), "tasks[0].goal[0]")
scenario("goal_obstacle", S(tasks=task(goal="[[1, 1]]")), "tasks[0].goal[0]")
scenario("goal_duplicate", S(tasks=task(goal="[[6, 2], [6, 2]]")), "tasks[0].goal[1]")
scenario("goal_not_cell", S(tasks=task(goal="[[6]]")), "tasks[0].goal[0]")
# Uncertain goal candidates ({cell, prior, truth} goal entries) and the secondary objective.
scenario("goal_candidate_prior_high",
         S(tasks=task(goal="[{cell: [0, 2], prior: 1.5, truth: true}]")), "tasks[0].goal[0].prior")
scenario("goal_candidate_no_truth", S(tasks=task(goal="[{cell: [0, 2], prior: 0.5}]")),
         "tasks[0].goal[0].truth")
scenario("goal_candidate_truth_text",
         S(tasks=task(goal="[{cell: [0, 2], prior: 0.5, truth: maybe}]")), "tasks[0].goal[0].truth")
scenario("goal_candidate_on_uncertain",
         S(tasks=task(goal="[{cell: [3, 3], prior: 0.5, truth: true}]")), "tasks[0].goal[0].cell")
scenario("goal_candidate_unknown_field",
         S(tasks=task(goal="[{cell: [0, 2], prior: 0.5, truth: true, weight: 2}]")),
         "tasks[0].goal[0].weight")
scenario("goal_candidate_duplicate",
         S(tasks=task(goal="[[0, 2], {cell: [0, 2], prior: 0.5, truth: true}]")),
         "tasks[0].goal[1].cell")
scenario("goal_candidates_over_limit",
         S(tasks=task(goal="[" + ", ".join(f"{{cell: [{x}, 0], prior: 0.5, truth: false}}"
                                           for x in range(5)) + "]")),
         "uncertain goal candidates")
scenario("task_secondary_bad", S(tasks=task(secondary="fast")), "tasks[0].secondary")
scenario("planner_secondary_bad", S(planner="{secondary: distance}"), "planner.secondary")
scenario("model_goal_accuracy_high", S(model="{goal_accuracy_by_distance: [1, 1.5]}"),
         "model.goal_accuracy_by_distance[1]")
scenario("reward_empty", S(tasks=task(reward="[]")), "tasks[0].reward")
scenario("reward_string", S(tasks=task(reward="[0, lots]")), "tasks[0].reward[1]")
scenario("reward_nan", S(tasks=task(reward="[0, .nan]")), "tasks[0].reward[1]")
scenario("reward_inf", S(tasks=task(reward="[0, .inf]")), "tasks[0].reward[1]")
scenario("reward_2000", S(tasks=task(reward="[" + ", ".join(["1"] * 2000) + "]")),
         "tasks[0].reward")
scenario("candidates_unknown", S(tasks=task(candidates="[9]")), "tasks[0].candidates[0]")
scenario("candidates_duplicate", S(tasks=task(candidates="[1, 1]")), "tasks[0].candidates[1]")
scenario("tasks_not_list", S(tasks="{id: 7}"), "'tasks'")
scenario("agent_id_uint64_max",
         S(agents=agents("id: 18446744073709551615, start: [0, 4]", "id: 2, start: [0, 0]")),
         "agents[0].id")
scenario("agent_id_float", S(agents=agents("id: 1.5, start: [0, 4]")), "agents[0].id")
scenario("agent_duplicate_id", S(agents=agents("id: 1, start: [0, 4]", "id: 1, start: [0, 0]")),
         "agents[1].id")
scenario("agent_duplicate_key", S(agents=agents("id: 1, id: 3, start: [0, 4]")), "agents[0].id")
scenario("agent_outside", S(agents=agents("id: 1, start: [70, 4]")), "agents[0].start")
scenario("agent_on_obstacle", S(agents=agents("id: 1, start: [1, 1]")), "agents[0].start")
scenario("agent_on_uncertain", S(agents=agents("id: 1, start: [3, 3]")), "agents[0].start")
scenario("agent_same_start", S(agents=agents("id: 1, start: [0, 4]", "id: 2, start: [0, 4]")),
         "agents[1].start")
scenario("agent_bad_kind", S(agents=agents("id: 1, start: [0, 4], kind: tank")), "agents[0].kind")
scenario("agent_unknown_field", S(agents=agents("id: 1, start: [0, 4], speed: 3")),
         "agents[0].speed")
scenario("agent_start_triple", S(agents=agents("id: 1, start: [0, 4, 1]")), "agents[0].start")
scenario("agents_empty", S(agents="[]"), "'agents'")
scenario("agents_missing", S(agents=None), "'agents'")
scenario("agents_map", S(agents="{id: 1}"), "'agents'")
scenario("cell_size_zero", S(cell_size="0"), "cell_size")
scenario("cell_size_negative", S(cell_size="-2"), "cell_size")
scenario("cell_size_text", S(cell_size="big"), "cell_size")
scenario("name_nested", S(name="[[[[[[1]]]]]]"), "'name'")
scenario("uncertain_not_uncertain", S(uncertain="\n  - {cell: [0, 0], prior: 0.3}\n"),
         "uncertain[0].cell")
scenario("uncertain_prior_high", S(uncertain="\n  - {cell: [3, 3], prior: 1.5}\n"),
         "uncertain[0].prior")
scenario("uncertain_prior_text", S(uncertain="\n  - {cell: [3, 3], prior: half}\n"),
         "uncertain[0].prior")
scenario("uncertain_unknown_field", S(uncertain="\n  - {cell: [3, 3], p: 0.5}\n"),
         "uncertain[0].p")
scenario("model_move_failure_1", S(model="{move_failure_probability: 1.0}"),
         "model.move_failure_probability")
scenario("model_flip_negative", S(model="{flip_probability: -0.1}"), "model.flip_probability")
scenario("model_accuracy_high", S(model="{accuracy_by_distance: [1.2]}"),
         "model.accuracy_by_distance[0]")
scenario("model_move_cost_negative", S(model="{move_cost: -1}"), "model.move_cost")
scenario("model_max_uncertain_13", S(model="{max_uncertain_cells: 13}"),
         "model.max_uncertain_cells")
scenario("model_guard_negative", S(model="{flip_guard_distance: -1}"), "model.flip_guard_distance")
scenario("model_unknown_field", S(model="{gravity: 9.81}"), "model.gravity")
scenario("planner_lookahead_0", S(planner="{lookahead: 0}"), "planner.lookahead")
scenario("planner_iterations_0", S(planner="{max_iterations: 0}"), "planner.max_iterations")
scenario("planner_damping_1", S(planner="{damping: 1.0}"), "planner.damping")
scenario("planner_candidates_21", S(planner="{max_candidates: 21}"), "planner.max_candidates")
scenario("planner_points_5000", S(planner="{max_belief_points: 5000}"),
         "planner.max_belief_points")
scenario("planner_threshold_1", S(planner="{candidate_threshold: 1}"),
         "planner.candidate_threshold")
scenario("planner_unknown_field", S(planner="{speed: 1}"), "planner.speed")
scenario("generator_horizon_1e9", S(task_generator="{horizon: [1, 1000000000]}"),
         "task_generator.horizon")
scenario("generator_horizon_one", S(task_generator="{horizon: [5]}"), "task_generator.horizon")
scenario("generator_alive_0", S(task_generator="{tasks_alive: 0}"), "task_generator.tasks_alive")
scenario("generator_goal_size_10", S(task_generator="{goal_size: 10}"),
         "task_generator.goal_size")
scenario("generator_seed_negative", S(task_generator="{seed: -1}"), "task_generator.seed")
scenario("generator_unknown_field", S(task_generator="{rate: 2}"), "task_generator.rate")
scenario("unknown_top_field", S(colour="blue"), "colour")
scenario("duplicate_top_key", S() + "agents:\n  - {id: 3, start: [6, 0]}\n", "agents")
scenario("not_yaml", "grid: [\"...\"\nagents: {[\n", "(document)")
scenario("root_list", "- 1\n- 2\n", "expected a mapping")
scenario("empty_file", "", "expected a mapping")
scenario("only_comment", "# nothing here\n", "expected a mapping")
scenario("deep_nesting", "grid: " + "[" * 100000 + "]" * 100000 + "\n", "(document)")
scenario("deep_map_nesting", "grid: " + "{a: " * 5000 + "1" + "}" * 5000 + "\n", "(document)")
scenario("binary", bytes(range(256)) * 8, "expected a mapping")
scenario("tab_indent", "grid:\n\t- \".\"\n", "(document)")

# --- allocation instances: read by dtpp_allocate ---------------------------------------------------
BASE_INSTANCE = {
    "agents": [1, 2],
    "tasks": [{"id": 1, "reward": [0, 10, 18], "candidates": [
        {"agent": 1, "reach_probability": 0.9, "expected_cost": 2.0},
        {"agent": 2, "reach_probability": 0.5, "expected_cost": 1.0}]}],
}


def instance(name, doc_or_text, expect):
    text = doc_or_text if isinstance(doc_or_text, str) else json.dumps(doc_or_text)
    add(f"instance/{name}.json", text, "dtpp_allocate", expect)


def inst(mutate):
    d = json.loads(json.dumps(BASE_INSTANCE))
    mutate(d)
    return d


def setp(path, value):
    def m(d):
        x = d
        for k in path[:-1]:
            x = x[k]
        if value is KeyError:
            del x[path[-1]]
        else:
            x[path[-1]] = value
    return m


instance("not_json", "{agents: [1]}", "(document)")
instance("truncated", json.dumps(BASE_INSTANCE)[:40], "(document)")
instance("empty", "", "(document)")
instance("root_array", "[1, 2]", "(document)")
instance("root_number", "42", "(document)")
instance("deep_document", "[" * 200000 + "]" * 200000, "(document)")
instance("deep_agents", '{"agents": ' + "[" * 100000 + "]" * 100000 + ', "tasks": []}',
         "(document)")
instance("deep_reward", '{"agents": [1], "tasks": [{"id": 1, "reward": ' + "[" * 100000 +
         "]" * 100000 + ', "candidates": []}]}', "(document)")
instance("deep_objects", '{"a":' * 100000 + "1" + "}" * 100000, "(document)")
instance("duplicate_root_key", '{"agents": [1], "agents": [2], "tasks": []}', "agents")
instance("duplicate_candidate_key", '{"agents": [1], "tasks": [{"id": 1, "reward": [0, 1], '
         '"candidates": [{"agent": 1, "agent": 2, "reach_probability": 0.5, '
         '"expected_cost": 1}]}]}', "duplicate key")
instance("agents_missing", inst(setp(["agents"], KeyError)), "agents")
instance("agents_object", inst(setp(["agents"], {"1": 1})), "agents")
instance("agent_string", inst(setp(["agents", 0], "one")), "agents[0]")
instance("agent_float", inst(setp(["agents", 0], 1.5)), "agents[0]")
instance("agent_uint64_max", '{"agents": [18446744073709551615, 2], "tasks": []}', "agents[0]")
instance("agent_2pow40", inst(setp(["agents", 0], 2 ** 40)), "agents[0]")
instance("agents_100001", {"agents": list(range(100001)), "tasks": []}, "agents")
instance("tasks_missing", inst(setp(["tasks"], KeyError)), "tasks")
instance("tasks_object", inst(setp(["tasks"], {})), "tasks")
instance("task_not_object", inst(setp(["tasks", 0], 3)), "tasks[0]")
instance("task_id_int32_min", inst(setp(["tasks", 0, "id"], -2147483648)), "tasks[0].id")
instance("task_id_uint64_max", json.dumps(BASE_INSTANCE).replace('"id": 1', '"id": 18446744073709551615'),
         "tasks[0].id")
instance("task_id_string", inst(setp(["tasks", 0, "id"], "a")), "tasks[0].id")
instance("task_id_missing", inst(setp(["tasks", 0, "id"], KeyError)), "tasks[0].id")
instance("task_unknown_field", inst(setp(["tasks", 0, "deadline"], 3)), "tasks[0].deadline")
instance("reward_missing", inst(setp(["tasks", 0, "reward"], KeyError)), "tasks[0].reward")
instance("reward_number", inst(setp(["tasks", 0, "reward"], 5)), "tasks[0].reward")
instance("reward_string_item", inst(setp(["tasks", 0, "reward", 1], "ten")), "tasks[0].reward[1]")
instance("reward_overflow", json.dumps(BASE_INSTANCE).replace("[0, 10, 18]", "[0, 1e400, 18]"),
         "(document)")
instance("reward_1001", inst(setp(["tasks", 0, "reward"], [1] * 1001)), "tasks[0].reward")
instance("candidates_missing", inst(setp(["tasks", 0, "candidates"], KeyError)),
         "tasks[0].candidates")
instance("candidate_not_object", inst(setp(["tasks", 0, "candidates", 0], [1])),
         "tasks[0].candidates[0]")
instance("candidate_unknown_field", inst(setp(["tasks", 0, "candidates", 0, "colour"], 1)),
         "tasks[0].candidates[0].colour")
instance("candidate_agent_missing", inst(setp(["tasks", 0, "candidates", 0, "agent"], KeyError)),
         "tasks[0].candidates[0].agent")
instance("candidate_reach_text", inst(setp(["tasks", 0, "candidates", 0, "reach_probability"], "x")),
         "tasks[0].candidates[0].reach_probability")
instance("candidate_cost_negative", inst(setp(["tasks", 0, "candidates", 0, "expected_cost"], -1)),
         "tasks[0].candidates[0].expected_cost")
instance("candidate_cost_null", inst(setp(["tasks", 0, "candidates", 0, "expected_cost"], None)),
         "tasks[0].candidates[0].expected_cost")
instance("arrived_number", inst(setp(["tasks", 0, "arrived"], 1)), "tasks[0].arrived")
instance("arrived_string_item", inst(setp(["tasks", 0, "arrived"], ["x"])), "tasks[0].arrived[0]")
instance("unknown_root_field", inst(setp(["solver"], "x")), "solver")
instance("long_string_value", inst(setp(["agents", 0], "x" * 100000)), "agents[0]")

# --- traces: read by dtpp_render --trace (with the valid render scenario) --------------------------
with open(os.path.join(HERE, "..", "render", "two_robots.jsonl")) as f:
    good = [json.loads(l) for l in f if l.strip()]


def trace(name, lines_or_text, expect):
    if isinstance(lines_or_text, str):
        text = lines_or_text
    else:
        text = "".join((l if isinstance(l, str) else json.dumps(l)) + "\n" for l in lines_or_text)
    add(f"trace/{name}.jsonl", text, "dtpp_render", expect)


def first(mutate):
    d = json.loads(json.dumps(good[0]))
    mutate(d)
    return [d] + good[1:]


trace("empty", "", "no records")
trace("not_json", "{t: 0}\n", "(document)")
trace("root_array", "[1, 2]\n", "(line)")
trace("t_missing", first(setp(["t"], KeyError)), "'t'")
trace("t_negative", first(setp(["t"], -1)), "'t'")
trace("t_string", first(setp(["t"], "zero")), "'t'")
trace("t_uint64_max", json.dumps(good[0]).replace('"t": 0', '"t": 18446744073709551615') + "\n",
      "'t'")
trace("t_not_increasing", [good[0], good[0]], "'t'")
trace("robots_missing", first(setp(["robots"], KeyError)), "robots")
trace("robots_object", first(setp(["robots"], {})), "robots")
trace("robot_cell_bad", first(setp(["robots", 0, "cell"], [1])), "robots[0].cell")
trace("robot_id_string", first(setp(["robots", 0, "id"], "a")), "robots[0].id")
trace("robot_id_uint64_max", json.dumps(good[0]).replace('"id": 1,', '"id": 18446744073709551615,', 1) + "\n",
      "robots[0].id")
trace("robot_action_number", first(setp(["robots", 0, "action"], 3)), "robots[0].action")
trace("robot_duplicate_id", first(setp(["robots", 1, "id"], 1)), "robots[1].id")
trace("task_goal_empty", first(setp(["tasks", 0, "goal"], [])), "tasks[0].goal")
trace("task_reward_text", first(setp(["tasks", 0, "reward", 1], "x")), "tasks[0].reward[1]")
trace("belief_missing", first(setp(["belief"], KeyError)), "belief")
trace("belief_high", first(setp(["belief", 0], 1.5)), "belief[0]")
trace("belief_text", first(setp(["belief", 0], "x")), "belief[0]")
trace("belief_deep_200000", '{"t": 0, "robots": [], "belief": ' + "[" * 200000 + "]" * 200000 +
      "}\n", "(document)")
trace("robots_deep", '{"t": 0, "robots": ' + "[" * 5000 + "]" * 5000 + ', "belief": []}\n',
      "(document)")
trace("duplicate_key", '{"t": 0, "t": 1, "robots": [], "belief": []}\n', "duplicate key")
trace("collisions_array", first(setp(["collisions"], [])), "collisions")
trace("true_blocked_number", first(setp(["true_blocked", 0], 2)), "true_blocked[0]")

with open(os.path.join(OUT or HERE, "expect.tsv"), "w") as f:
    f.write("# path\ttools\tsubstring of the error message (written by make_corpus.py)\n")
    for path, tools, expect in rows:
        f.write(f"{path}\t{tools}\t{expect}\n")
print(f"{len(rows)} expectations, {len(set(r[0] for r in rows))} files")
