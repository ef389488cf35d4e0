#include "plant/events.hpp"

namespace hil::plant {

std::string_view toString(EventKind kind) {
  switch (kind) {
    case EventKind::BallCaptured: return "ball_captured";
    case EventKind::BallRefused: return "ball_refused";
    case EventKind::BallStored: return "ball_stored";
    case EventKind::BallFed: return "ball_fed";
    case EventKind::BallLaunched: return "ball_launched";
    case EventKind::BallLanded: return "ball_landed";
    case EventKind::BallCleared: return "ball_cleared";
    case EventKind::CollisionBegin: return "collision_begin";
    case EventKind::CollisionEnd: return "collision_end";
    case EventKind::WheelCommandTimeout: return "wheel_command_timeout";
  }
  return "unknown";
}

}  // namespace hil::plant
