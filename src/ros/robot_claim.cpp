#include "dtpp/ros/robot_claim.hpp"

#include <netdb.h>
#include <poll.h>
#include <ros/master.h>
#include <ros/network.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace dtpp {

namespace {

// True when a TCP connection to host:port opens within `timeout_ms`: a killed node's XML-RPC
// port refuses at once, a live one accepts.
bool tcpConnects(const std::string& host, std::uint32_t port, int timeout_ms) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) return false;
  bool ok = false;
  for (addrinfo* a = found; a && !ok; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) continue;
    if (connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
      ok = true;
    } else if (errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      int err = 0;
      socklen_t len = sizeof(err);
      ok = poll(&p, 1, timeout_ms) == 1 && getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 &&
           err == 0;
    }
    close(fd);
  }
  freeaddrinfo(found);
  return ok;
}

}  // namespace

bool rosNodeAlive(const std::string& name) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return false;
  if (payload.getType() != XmlRpc::XmlRpcValue::TypeString) return false;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return false;
  return tcpConnects(host, port, 2000);
}

RobotClaim::RobotClaim(ros::NodeHandle& nh, int team, AgentId robot, ros::WallDuration settle)
    : nh_(nh),
      key_("dtpp_planners/team_" + std::to_string(team) + "/robot_" + std::to_string(robot)),
      self_(ros::this_node::getName()) {
  throwIfHeldByOther(robot);
  nh_.setParam(key_, self_);
  settle.sleep();
  throwIfHeldByOther(robot);
}

RobotClaim::~RobotClaim() {
  std::string holder;
  if (nh_.getParam(key_, holder) && holder == self_) nh_.deleteParam(key_);
}

void RobotClaim::throwIfHeldByOther(AgentId robot) const {
  std::string holder;
  if (!nh_.getParam(key_, holder) || holder == self_ || !rosNodeAlive(holder)) return;
  throw DuplicateRobot("robot " + std::to_string(robot) + " already has a planner: " + holder +
                       " (parameter " + nh_.resolveName(key_) +
                       "); stop it or give this planner another ~robot_id");
}

}  // namespace dtpp
