#pragma once
// Safety filter applied to every joint action a planner sends to robots when some robots of the
// team no longer act (issue 6 item 5: "its cell treated as blocked"). Fixpoint: a robot whose move
// targets a cell occupied now by a robot that stays (a frozen robot, an IDLE robot or one whose
// move cannot leave its cell) stays too, until no such move is left.
//
// Why it is safe: staying never creates a vertex or swap collision with a robot that stays or
// moves elsewhere; the only conflicts it can create are moves into the cell of a robot that now
// stays, and those are removed by the next iteration. So a collision-free joint action stays
// collision-free, frozen robots never move, and nobody enters a frozen robot's cell. On a
// collision-free joint action without frozen robots it changes nothing (a move into the cell of
// a robot that stays is a vertex collision), which keeps the team bit-identical to dtpp_run.

#include <map>
#include <set>

#include "dtpp/core/grid_world.hpp"

namespace dtpp {

/// `cells`: current cells of every robot considered (including frozen ones); `actions`: the
/// planned action of every robot whose action is known (robots of `cells` without an entry are
/// treated as stayers only when frozen). Frozen robots get IDLE. Returns how many actions changed.
int holdBackMoves(const GridWorld& world, const std::map<AgentId, Cell>& cells,
                  const std::set<AgentId>& frozen, std::map<AgentId, ActionId>& actions);

}  // namespace dtpp
