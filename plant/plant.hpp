#pragma once
// The plant: a top-down Box2D world (zero gravity) with the arena, the balls and the robot's
// chassis, collector, storage and serve mechanism. The caller owns time: it sends commands,
// calls step(t, dt), then reads truth() and events() of that step.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/sim_time.hpp"
#include "plant/chassis.hpp"
#include "plant/collector.hpp"
#include "plant/events.hpp"
#include "plant/plant_def.hpp"
#include "plant/serve.hpp"
#include "plant/storage.hpp"
#include "plant/truth.hpp"

class b2Body;
class b2World;

namespace hil::plant {

// Target wheel speeds, as a CAN motor driver receives them.
struct WheelCommand {
  double left_rpm = 0.0;
  double right_rpm = 0.0;
};

struct MechanismCommand {
  bool brush = false;        // collector brush and lift wheel
  bool turntable = false;    // storage turntable
  bool feed = false;         // feed-rod motor
  bool serve_wheel = false;  // serve friction wheel
};

class Plant {
 public:
  // Validates `def` (throws ConfigError) and builds the world; `seed` seeds the ball scatter.
  Plant(const PlantDef& def, std::uint64_t seed);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Commands take effect from the next step. The wheel command is what the motor driver
  // received at time t; when none arrives for the driver's timeout it stops the wheels.
  void commandWheels(const WheelCommand& cmd, SimTime t);
  void commandMechanisms(const MechanismCommand& cmd);

  // Advances from t (which must be now()) to t + dt.
  void step(SimTime t, SimTime dt);

  SimTime now() const { return truth_.time; }
  const Truth& truth() const { return truth_; }
  // Events of the last step, in the order they happened.
  std::span<const PlantEvent> events() const { return events_; }
  const PlantDef& def() const { return def_; }
  // Balls created so far (ids are 0 .. ballCount()-1).
  std::size_t ballCount() const { return balls_.size(); }

 private:
  struct Collision {
    ContactTarget target;
    SimTime last_touch;
  };
  struct Touch {
    ContactTarget target;
    Eigen::Vector2d point;  // m
    double speed;           // m/s, approach speed along the contact normal
  };
  struct Flight {
    FlyingBall ball;
    Eigen::Vector2d landing_velocity;
  };

  void spawnBall(const BallSpawn& spawn);
  void applyCommandTimeout(SimTime t, SimTime t_end);
  void applyRollingResistance(SimTime dt);
  void readChassisContacts(const Eigen::Vector2d& v_during);
  void updateCollisions(SimTime t_end);
  void captureBrushedBalls(SimTime t_end);
  void capture(BallId id, SimTime t_end);
  void runMechanisms(SimTime t_end, SimTime dt);
  void launch(const LaunchRequest& req, SimTime t_end);
  void landFlights(SimTime t_end);
  void updateTruth(SimTime t_end, SimTime dt, const Eigen::Vector2d& v_before, double w_before);

  PlantDef def_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<Chassis> chassis_;
  Collector collector_;
  Storage storage_;
  ServeMechanism serve_;
  std::vector<b2Body*> balls_;  // by id; null while the ball is off the floor
  std::vector<Flight> flights_;
  std::vector<Collision> collisions_;  // open collisions, by target
  WheelCommand wheel_cmd_;
  SimTime last_wheel_cmd_;
  bool commanded_ = false;  // a wheel command has arrived since the start or the last timeout
  bool timed_out_ = false;  // the driver stopped the wheels for want of commands
  MechanismCommand mech_cmd_;
  Truth truth_;
  std::vector<PlantEvent> events_;
  std::vector<Touch> touches_;   // chassis against walls/obstacles in the last step
  std::vector<BallId> brushed_;  // balls touching the brush in the last step, by id
  std::vector<BallId> refused_, scratch_refused_;  // brushed balls a full storage turned away, by id
  std::vector<BallId> scratch_ids_;
  std::vector<LaunchRequest> scratch_launches_;
};

}  // namespace hil::plant
