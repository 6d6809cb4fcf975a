# A multi-robot task (G, J, t0, tf, R): announced on /dtpp/tasks.
int32 id                # unique task id
int32 t0                # first planning step of the task
int32 tf                # deadline step: the reward is collected at tf (> t0)
dtpp/GridCell[] goal        # goal set G
float64[] reward        # [r_0, r_1, ...]: reward for 0, 1, ... arrivals (reward units)
int32[] candidates      # candidate robots J; empty = every robot
int32[] goal_candidates # uncertain goal candidates: indices into the scenario's (issue 17)
string secondary        # "moves", "time", or "" = the scenario's planner.secondary
