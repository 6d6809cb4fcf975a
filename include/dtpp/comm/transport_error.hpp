#pragma once
// Error raised when a transport cannot be started or has failed (no multicast route, LCM not
// initialised, self-test failure). Bad user input (a malformed URL) is dtpp::InputError instead.

#include <stdexcept>

namespace dtpp {

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dtpp
