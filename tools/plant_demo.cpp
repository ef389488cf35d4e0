// Plant-only demo: the robot drives a scripted route through the scattered balls (nearest ball
// first, using the ground truth), collecting `capacity` per trip, returns to the clearing point
// after each trip and serves until the track-end laser reads empty. No firmware, no sensors:
// it shows the plant working on its own and prints what it collected.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>

#include "common/error.hpp"
#include "common/units.hpp"
#include "plant/plant.hpp"

namespace {

using hil::SimTime;
using namespace hil::plant;

struct Options {
  std::uint64_t seed = 1;
  int balls = 16;
  int capacity = 8;
  double speed = 0.5;       // m/s, the paper's v0
  double time_limit = 600;  // s, simulated
  bool quiet = false;
};

// Differential-drive go-to-point: turn towards the goal, slow down while facing away.
WheelCommand steerTo(const ChassisTruth& c, const Eigen::Vector2d& goal, double v0, const ChassisDef& def) {
  const Eigen::Vector2d d = goal - c.pose.position;
  const double err = hil::wrapAngle(std::atan2(d.y(), d.x()) - c.pose.heading);
  const double w = std::clamp(3.0 * err, -2.0, 2.0);
  const double v = v0 * std::max(0.0, std::cos(err)) * std::min(1.0, d.norm() / 0.3 + 0.2);
  const double half = 0.5 * def.track_width;
  return {hil::radPerSecToRpm((v - w * half) / def.wheel_radius),
          hil::radPerSecToRpm((v + w * half) / def.wheel_radius)};
}

std::optional<FloorBall> nearestBall(const Truth& t, const Eigen::Vector2d& from) {
  std::optional<FloorBall> best;
  for (const FloorBall& b : t.floor)
    if (!best || (b.position - from).squaredNorm() < (best->position - from).squaredNorm()) best = b;
  return best;
}

void printEvent(const PlantEvent& e) {
  if (e.kind == EventKind::BallStored || e.kind == EventKind::BallFed) return;
  const std::string_view name = toString(e.kind);
  std::printf("%9.3f s  %-16.*s", e.time.toSeconds(), static_cast<int>(name.size()), name.data());
  if (e.ball != kNoBall) std::printf(" ball %-3u", e.ball);
  std::printf(" at (%6.2f, %6.2f)\n", e.where.x(), e.where.y());
}

class Demo {
 public:
  Demo(const Options& o, Plant& p) : opt_(o), plant_(p) {}

  void run() {
    while (plant_.now() < SimTime::seconds(opt_.time_limit) && !done_) {
      if (plant_.now().count() % 5000 == 0) control();  // a 5 ms control period
      plant_.step(plant_.now(), kDefaultStep);
      distance_ += plant_.truth().chassis.velocity.norm() * kDefaultStep.toSeconds();
      if (!opt_.quiet)
        for (const PlantEvent& e : plant_.events()) printEvent(e);
    }
  }
  double distance() const { return distance_; }

 private:
  enum class Mode { Collect, Return, Serve };

  void control() {
    const Truth& t = plant_.truth();
    const StorageTruth& s = t.storage;
    const ChassisDef& chassis = plant_.def().chassis;
    // The start laser reads about the start gap with a full track, a ball diameter more without;
    // a ball rolling past the laser on its way in reads short too, so the reading must hold.
    const bool short_reading = s.start_distance < plant_.def().storage.start_gap + plant_.def().ball.radius;
    full_since_ = short_reading ? std::min(full_since_, t.time) : SimTime::max();
    const bool full = t.time - full_since_ >= SimTime::ms(400);
    const int aboard = s.aboard();
    switch (mode_) {
      case Mode::Collect:
        if (const auto target = nearestBall(t, t.chassis.pose.position); target && !full) {
          drive(steerTo(t.chassis, target->position, opt_.speed, chassis), {.brush = true, .turntable = true});
        } else {
          mode_ = Mode::Return;
          done_ = !target && aboard == 0 && t.flying.empty();
        }
        break;
      case Mode::Return:
        if (t.chassis.pose.position.norm() < 0.1) mode_ = Mode::Serve;
        drive(steerTo(t.chassis, Eigen::Vector2d::Zero(), opt_.speed, chassis), {.turntable = true});
        break;
      case Mode::Serve:
        // Until the end laser sees no ball and nothing is left aboard.
        if (s.end_distance >= s.track_length - 1e-3 && aboard == 0) mode_ = Mode::Collect;
        drive({0.0, 0.0}, {.turntable = true, .feed = true, .serve_wheel = true});
        break;
    }
  }

  void drive(const WheelCommand& w, const MechanismCommand& m) {
    plant_.commandWheels(w, plant_.now());
    plant_.commandMechanisms(m);
  }

  Options opt_;
  Plant& plant_;
  Mode mode_ = Mode::Collect;
  SimTime full_since_ = SimTime::max();
  bool done_ = false;
  double distance_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"hilbench plant demo: the robot collects scattered balls and serves them at the clearing point"};
  app.add_option("--seed", opt.seed, "seed of the ball scatter")->capture_default_str();
  app.add_option("--balls", opt.balls, "balls to scatter")->check(CLI::Range(0, 2000))->capture_default_str();
  app.add_option("--capacity", opt.capacity, "storage-track capacity, balls per trip")
      ->check(CLI::Range(1, 100))->capture_default_str();
  app.add_option("--speed", opt.speed, "base speed v0, m/s")->check(CLI::Range(0.05, 1.0))->capture_default_str();
  app.add_option("--time-limit", opt.time_limit, "simulated seconds before giving up")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("-q,--quiet", opt.quiet, "print only the summary");
  CLI11_PARSE(app, argc, argv);

  PlantDef def;
  def.scatter.count = opt.balls;
  def.storage.track_capacity = opt.capacity;
  try {
    Plant plant(def, opt.seed);
    const auto wall_start = std::chrono::steady_clock::now();
    Demo demo(opt, plant);
    demo.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const Truth& t = plant.truth();
    std::printf("\nseed %llu: %d balls, collected %d, cleared %d, left on the floor %zu\n",
                static_cast<unsigned long long>(opt.seed), opt.balls, t.captured, t.cleared, t.floor.size());
    std::printf("simulated %.1f s in %.3f s wall (%.0fx real time), drove %.1f m, truth hash %016llx\n",
                t.time.toSeconds(), wall, t.time.toSeconds() / wall, demo.distance(),
                static_cast<unsigned long long>(hashTruth(t)));
    return t.cleared == opt.balls ? 0 : 1;
  } catch (const hil::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
