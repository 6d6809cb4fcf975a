#pragma once
// Max-sum messages (paper eq. for q and r) in binary form. A factor F_k depends on m^i only
// through [m^i = k], so each message reduces to two numbers: its value for "agent i chose task k"
// and its value for "agent i did not" (the max over every other value of m^i). Both messages are
// normalized to sum to zero (the paper's alpha), so only `delta() = chose - not_chose` carries
// information. These structs are what a distributed runtime ships between processes (doubles are
// transported bit-exactly, so any process layout reproduces the in-process driver).

#include "dtpp/core/types.hpp"

namespace dtpp {

/// q_{i -> k}: from the variable node of agent i to the factor node of task k (reward units).
struct QMessage {
  AgentId agent = 0;
  TaskId task = 0;
  double chose = 0.0;
  double not_chose = 0.0;
  double delta() const { return chose - not_chose; }
};

/// r_{k -> i}: from the factor node of task k to the variable node of agent i (reward units).
struct RMessage {
  TaskId task = 0;
  AgentId agent = 0;
  double chose = 0.0;
  double not_chose = 0.0;
  double delta() const { return chose - not_chose; }
};

}  // namespace dtpp
