#include "ode_support.hpp"

#include <atomic>
#include <cmath>
#include <cstdarg>

namespace dtpp::ode {

namespace {

// ODE's informational messages (e.g. "LCP internal error" when two boxes are pushed into each
// other, which ODE recovers from) would go to stderr; library code does not print, so they are
// only counted. ODE's debug and error handlers (fatal) are left as they are.
std::atomic<long> g_ode_messages{0};
void countOdeMessage(int, const char*, va_list) {
  ++g_ode_messages;
}

// ODE is initialised once per process and closed at exit.
struct OdeLibrary {
  OdeLibrary() {
    dInitODE2(0);
    dSetMessageHandler(&countOdeMessage);
  }
  ~OdeLibrary() { dCloseODE(); }
};

}  // namespace

void ensureOde() {
  static OdeLibrary lib;
  dAllocateODEDataForThread(dAllocateMaskAll);
}

long messagesCounted() {
  return g_ode_messages.load();
}

void yawPitchRotation(double yaw, double pitch, dMatrix3 R) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const double m[3][3] = {{cy * cp, -sy, cy * sp}, {sy * cp, cy, sy * sp}, {-sp, 0.0, cp}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[4 * i + j] = m[i][j];
    R[4 * i + 3] = 0.0;
  }
}

Eigen::Matrix3d rotationOf(dBodyID b) {
  const dReal* R = dBodyGetRotation(b);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R[4 * i + j];
  return m;
}

}  // namespace dtpp::ode
