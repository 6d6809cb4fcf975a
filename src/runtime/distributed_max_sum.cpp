#include "dtpp/runtime/distributed_max_sum.hpp"

namespace dtpp {

AllocationResult runDistributedMaxSum(const FactorGraph& graph, AgentId self,
                                      const MaxSumParams& params, const MaxSumExchange& exchange) {
  MaxSumAgent agent(graph, self, params);
  while (!agent.done()) agent.receive(exchange(agent.outgoing()));
  return agent.result();
}

}  // namespace dtpp
