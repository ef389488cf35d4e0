#pragma once
// What happened during a plant step, read after the step (no callbacks).

#include <cstdint>
#include <string_view>

#include <Eigen/Core>

#include "common/sim_time.hpp"
#include "plant/ball.hpp"

namespace hil::plant {

// A static thing the chassis can hit.
struct ContactTarget {
  enum class Kind : std::uint8_t { Wall, Obstacle };
  Kind kind = Kind::Wall;
  std::uint32_t index = 0;  // WallSide for walls, position in ArenaDef::obstacles for obstacles

  auto operator<=>(const ContactTarget&) const = default;
};

enum class EventKind : std::uint8_t {
  BallCaptured,         // the brush took a ball off the floor
  BallRefused,          // the running brush met a ball the full storage could not take (once per touch)
  BallStored,           // the ball dropped from the turntable into the track
  BallFed,              // the feed rod pushed the ball from the track into the serve channel
  BallLaunched,         // the friction wheel launched it
  BallLanded,           // it landed outside the bin and is on the floor again
  BallCleared,          // it landed in the clearing bin
  CollisionBegin,       // the chassis touched a wall or an obstacle
  CollisionEnd,         // ... and left it
  WheelCommandTimeout,  // no wheel command for longer than the driver's timeout: wheels stop
};

std::string_view toString(EventKind kind);

struct PlantEvent {
  SimTime time;                     // end of the step in which it happened
  EventKind kind = EventKind::BallCaptured;
  BallId ball = kNoBall;            // ball events
  ContactTarget target;             // collision events
  Eigen::Vector2d where{0.0, 0.0};  // m, world frame: capture, launch, landing or contact point
  double speed = 0.0;               // m/s: launch speed, landing speed, or approach speed of a collision
};

}  // namespace hil::plant
