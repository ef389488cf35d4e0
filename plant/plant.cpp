#include "plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <box2d/b2_body.h>
#include <box2d/b2_contact.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_timer.h>
#include <box2d/b2_world.h>

#include "common/random.hpp"
#include "common/units.hpp"
#include "plant/fixture_tag.hpp"
#include "plant/length_scale.hpp"

namespace hil::plant {

static const PlantDef& validated(const PlantDef& def) {
  def.validate();
  return def;
}

Plant::Plant(const PlantDef& def, std::uint64_t seed)
    : def_(validated(def)),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      collector_(def.collector),
      storage_(def.storage, def.ball.radius),
      serve_(def.serve) {
  const float threshold = toB2(def.ball.restitution_threshold);
  buildArena(*world_, def.arena, threshold);
  chassis_ = std::make_unique<Chassis>(*world_, def.chassis, def.start, threshold);
  collector_.attachBrush(*chassis_->body(), def.chassis);

  for (const BallSpawn& b : def.balls) spawnBall(b);
  Rng rng = Rng::stream(seed, "plant.scatter");
  for (const auto& p : scatterBalls(def.scatter, def.arena, def.start, def.balls, rng))
    spawnBall({p, Eigen::Vector2d::Zero()});

  truth_.storage.track_capacity = def.storage.track_capacity;
  truth_.storage.track_length = storage_.trackLength();
  updateTruth(SimTime::zero(), SimTime::zero(), chassis_->velocity(), chassis_->yawRate());
  truth_.step = 0;
}

Plant::~Plant() = default;

void Plant::spawnBall(const BallSpawn& spawn) {
  const auto id = static_cast<BallId>(balls_.size());
  balls_.push_back(createBallBody(*world_, def_.ball, id, spawn));
}

void Plant::commandWheels(const WheelCommand& cmd, SimTime t) {
  wheel_cmd_ = cmd;
  last_wheel_cmd_ = t;
  commanded_ = true;
  timed_out_ = false;
}

void Plant::commandMechanisms(const MechanismCommand& cmd) { mech_cmd_ = cmd; }

void Plant::step(SimTime t, SimTime dt) {
  if (t != now())
    throw std::invalid_argument("Plant::step: called at " + t.str() + " but the plant is at " +
                                now().str());
  if (dt <= SimTime::zero()) throw std::invalid_argument("Plant::step: dt must be > 0");
  events_.clear();
  const SimTime t_end = t + dt;

  applyCommandTimeout(t, t_end);
  const double left = commanded_ ? rpmToRadPerSec(wheel_cmd_.left_rpm) : 0.0;
  const double right = commanded_ ? rpmToRadPerSec(wheel_cmd_.right_rpm) : 0.0;
  chassis_->stepMotors(left, right, dt);

  const Eigen::Vector2d v_before = chassis_->velocity();
  const double w_before = chassis_->yawRate();
  chassis_->applyTraction(dt);
  applyRollingResistance(dt);
  const Eigen::Vector2d v_during = chassis_->velocity();
  world_->Step(static_cast<float>(dt.toSeconds()), def_.velocity_iterations, def_.position_iterations);
  chassis_->wrapHeading();

  readChassisContacts(v_during);
  updateCollisions(t_end);
  captureBrushedBalls(t_end);
  runMechanisms(t_end, dt);
  landFlights(t_end);
  updateTruth(t_end, dt, v_before, w_before);
}

void Plant::applyCommandTimeout(SimTime t, SimTime t_end) {
  if (commanded_ && t - last_wheel_cmd_ > def_.chassis.command_timeout) {
    commanded_ = false;
    timed_out_ = true;
    events_.push_back({.time = t_end, .kind = EventKind::WheelCommandTimeout,
                       .where = chassis_->pose().position});
  }
}

void Plant::applyRollingResistance(SimTime dt) {
  // Constant rolling deceleration on top of Box2D's viscous damping; a ball comes to rest
  // exactly, so it can fall asleep.
  const float dv = toB2(def_.ball.rolling_decel * dt.toSeconds());
  for (b2Body* body : balls_) {
    if (body == nullptr || !body->IsAwake()) continue;
    const b2Vec2 v = body->GetLinearVelocity();
    const float speed = v.Length();
    if (speed <= dv)
      body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    else
      body->SetLinearVelocity((1.0f - dv / speed) * v);
  }
}

void Plant::readChassisContacts(const Eigen::Vector2d& v_during) {
  touches_.clear();
  brushed_.clear();
  for (b2ContactEdge* e = chassis_->body()->GetContactList(); e != nullptr; e = e->next) {
    b2Contact* c = e->contact;
    if (!c->IsTouching()) continue;
    FixtureTag mine = FixtureTag::of(c->GetFixtureA());
    FixtureTag other = FixtureTag::of(c->GetFixtureB());
    if (c->GetFixtureA()->GetBody() != chassis_->body()) std::swap(mine, other);
    if (mine.kind == FixtureKind::Brush && other.kind == FixtureKind::Ball) {
      brushed_.push_back(other.index);
    } else if (mine.kind == FixtureKind::ChassisBody &&
               (other.kind == FixtureKind::Wall || other.kind == FixtureKind::Obstacle)) {
      b2WorldManifold wm;
      c->GetWorldManifold(&wm);
      const Eigen::Vector2d n{wm.normal.x, wm.normal.y};
      const auto kind = other.kind == FixtureKind::Wall ? ContactTarget::Kind::Wall
                                                        : ContactTarget::Kind::Obstacle;
      const Eigen::Vector2d point =
          c->GetManifold()->pointCount > 0 ? fromB2(wm.points[0]) : chassis_->pose().position;
      touches_.push_back({{kind, other.index}, point, std::abs(v_during.dot(n))});
    }
  }
  std::sort(touches_.begin(), touches_.end(), [](const Touch& a, const Touch& b) { return a.target < b.target; });
  std::sort(brushed_.begin(), brushed_.end());
}

void Plant::updateCollisions(SimTime t_end) {
  std::vector<ContactTarget> now;
  for (const Touch& t : touches_) {
    if (!now.empty() && now.back() == t.target) continue;
    now.push_back(t.target);
    auto open = std::find_if(collisions_.begin(), collisions_.end(),
                             [&](const Collision& c) { return c.target == t.target; });
    if (open != collisions_.end()) {
      open->last_touch = t_end;
      continue;
    }
    collisions_.push_back({t.target, t_end});
    events_.push_back({.time = t_end, .kind = EventKind::CollisionBegin, .target = t.target,
                       .where = t.point, .speed = t.speed});
  }
  // A collision ends once the touch has been broken for contact_release (never in the step it touched).
  auto released = [&](const Collision& c) {
    if (c.last_touch == t_end || t_end - c.last_touch < def_.contact_release) return false;
    events_.push_back({.time = t_end, .kind = EventKind::CollisionEnd, .target = c.target,
                       .where = chassis_->pose().position});
    return true;
  };
  collisions_.erase(std::remove_if(collisions_.begin(), collisions_.end(), released), collisions_.end());
  truth_.chassis_contacts = std::move(now);
}

void Plant::captureBrushedBalls(SimTime t_end) {
  scratch_refused_.clear();
  if (mech_cmd_.brush)
    for (BallId id : brushed_) {
      if (storage_.hasRoom(collector_.inTransit())) {
        capture(id, t_end);
        continue;
      }
      // The brush pushes it instead; reported once per touch, not once per step.
      scratch_refused_.push_back(id);
      if (!std::binary_search(refused_.begin(), refused_.end(), id))
        events_.push_back({.time = t_end, .kind = EventKind::BallRefused, .ball = id, .where = fromB2(balls_[id]->GetPosition())});
    }
  refused_.swap(scratch_refused_);
  truth_.storage.collector_blocked = !storage_.hasRoom(collector_.inTransit());
}

void Plant::capture(BallId id, SimTime t_end) {
  b2Body*& body = balls_[id];
  events_.push_back({.time = t_end, .kind = EventKind::BallCaptured, .ball = id,
                     .where = fromB2(body->GetPosition())});
  world_->DestroyBody(body);
  body = nullptr;
  collector_.capture(id, t_end);
  ++truth_.captured;
}

void Plant::runMechanisms(SimTime t_end, SimTime dt) {
  scratch_ids_.clear();
  collector_.takeArrived(t_end, scratch_ids_);
  for (BallId id : scratch_ids_) storage_.receive(id);
  storage_.step(t_end, dt, mech_cmd_.turntable, events_);

  scratch_launches_.clear();
  serve_.step(t_end, dt, mech_cmd_.feed, mech_cmd_.serve_wheel, storage_, events_, scratch_launches_);
  for (const LaunchRequest& req : scratch_launches_) launch(req, t_end);
}

void Plant::launch(const LaunchRequest& req, SimTime t_end) {
  const ServeDef& s = def_.serve;
  const Pose2 pose = chassis_->pose();
  const Eigen::Vector2d from = pose.toWorld(s.exit_offset);
  const double yaw = pose.heading + s.yaw;
  const Eigen::Vector2d robot_v = chassis_->velocity();
  const Eigen::Vector3d v0{req.speed * std::cos(s.elevation) * std::cos(yaw) + robot_v.x(),
                           req.speed * std::cos(s.elevation) * std::sin(yaw) + robot_v.y(),
                           req.speed * std::sin(s.elevation)};
  const Landing land = simulateFlight({from.x(), from.y(), s.exit_height}, v0, s.flight,
                                      def_.ball.radius, def_.ball.mass);
  flights_.push_back({{req.id, t_end, t_end + land.flight_time, from, land.point}, land.velocity});
  events_.push_back({.time = t_end, .kind = EventKind::BallLaunched, .ball = req.id, .where = from,
                     .speed = req.speed});
}

void Plant::landFlights(SimTime t_end) {
  auto landed = [&](const Flight& f) {
    if (f.ball.lands > t_end) return false;
    if (f.ball.to.norm() <= def_.arena.bin_radius) {
      events_.push_back({.time = t_end, .kind = EventKind::BallCleared, .ball = f.ball.id,
                         .where = f.ball.to});
      ++truth_.cleared;
      return true;
    }
    // A ball flying over a wall bounces back in: it lands just inside.
    const double hx = 0.5 * def_.arena.size_x - def_.ball.radius;
    const double hy = 0.5 * def_.arena.size_y - def_.ball.radius;
    const Eigen::Vector2d at{std::clamp(f.ball.to.x(), -hx, hx), std::clamp(f.ball.to.y(), -hy, hy)};
    balls_[f.ball.id] = createBallBody(*world_, def_.ball, f.ball.id, {at, f.landing_velocity});
    events_.push_back({.time = t_end, .kind = EventKind::BallLanded, .ball = f.ball.id, .where = at,
                       .speed = f.landing_velocity.norm()});
    return true;
  };
  flights_.erase(std::remove_if(flights_.begin(), flights_.end(), landed), flights_.end());
}

void Plant::updateTruth(SimTime t_end, SimTime dt, const Eigen::Vector2d& v_before, double w_before) {
  Truth& tr = truth_;
  tr.time = t_end;
  ++tr.step;

  ChassisTruth& c = tr.chassis;
  c.pose = chassis_->pose();
  c.velocity = chassis_->velocity();
  c.velocity_body = {c.velocity.dot(c.pose.forward()), c.velocity.dot(c.pose.left())};
  c.yaw_rate = chassis_->yawRate();
  const double h = dt.toSeconds();
  c.accel = h > 0.0 ? Eigen::Vector2d((c.velocity - v_before) / h) : Eigen::Vector2d::Zero();
  c.accel_body = {c.accel.dot(c.pose.forward()), c.accel.dot(c.pose.left())};
  c.yaw_accel = h > 0.0 ? (c.yaw_rate - w_before) / h : 0.0;

  for (Side s : {kLeft, kRight}) {
    const WheelMotor& m = chassis_->motor(s);
    tr.wheels[s] = {m.angle(), m.speed(), m.target(), chassis_->groundSpeed(s), chassis_->slipping(s)};
  }
  tr.wheel_command_timed_out = timed_out_;

  tr.floor.clear();
  for (BallId id = 0; id < balls_.size(); ++id)
    if (const b2Body* b = balls_[id])
      tr.floor.push_back({id, fromB2(b->GetPosition()), fromB2(b->GetLinearVelocity())});
  tr.flying.clear();
  for (const Flight& f : flights_) tr.flying.push_back(f.ball);

  StorageTruth& st = tr.storage;
  st.in_collector = collector_.inTransit();
  st.in_turntable = storage_.inTurntable();
  st.in_track = storage_.inTrack();
  st.in_channel = serve_.inChannel();
  st.start_distance = storage_.startDistance();
  st.end_distance = storage_.endDistance();

  tr.mechanisms = {mech_cmd_.brush, mech_cmd_.turntable, mech_cmd_.feed, mech_cmd_.serve_wheel,
                   serve_.wheelFraction()};
}

}  // namespace hil::plant

// Box2D 2.4 times each step, island and continuous-collision pass for its b2Profile with
// gettimeofday: 28 calls per 1 ms plant step here, a quarter of an in-process run on this VM's
// kvm-clock (perf, BENCHMARKS.md). The plant never reads b2Profile, and the time of a
// simulation must not come from the wall clock anyway, so the timer does nothing: these
// definitions take the place of the shared library's own (ELF symbol interposition: the
// library calls them through its PLT). b2World::GetProfile() reads zeros.
b2Timer::b2Timer() = default;
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
