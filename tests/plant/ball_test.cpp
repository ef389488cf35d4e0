#include "plant/ball.hpp"

#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "plant/arena.hpp"
#include "plant_test_support.hpp"

namespace hil::plant {
namespace {

using namespace time_literals;
using testing::emptyArena;

void idle(Plant& plant, SimTime duration) {
  const SimTime end = plant.now() + duration;
  while (plant.now() < end) plant.step(plant.now(), 1_ms);
}

const FloorBall& ball(const Plant& plant, BallId id) {
  for (const FloorBall& b : plant.truth().floor)
    if (b.id == id) return b;
  throw std::out_of_range("ball not on the floor");
}

TEST(Ball, RollingBallStopsWhereRollingResistanceAndDampingSay) {
  PlantDef def = emptyArena();
  def.balls.push_back({{-3.0, -3.0}, {1.0, 0.0}});
  Plant plant(def, 1);
  idle(plant, 20_s);
  // dv/dt = -a - c·v  ⇒  distance to rest = v0/c - (a/c²)·ln(1 + c·v0/a)
  const double a = def.ball.rolling_decel, c = def.ball.linear_damping, v0 = 1.0;
  const double expected = v0 / c - a / (c * c) * std::log(1.0 + c * v0 / a);
  const FloorBall& b = ball(plant, 0);
  EXPECT_EQ(b.velocity.norm(), 0.0);
  EXPECT_NEAR(b.position.x() + 3.0, expected, 0.02 * expected);
}

// Speed along x just before and just after the ball's first bounce off the east wall.
std::pair<double, double> bounceOffEastWall(const PlantDef& def) {
  Plant plant(def, 1);
  double before = ball(plant, 0).velocity.x();
  while (plant.now() < 3_s) {
    plant.step(plant.now(), 1_ms);
    const double v = ball(plant, 0).velocity.x();
    if (v <= 0.0) return {before, v};
    before = v;
  }
  return {before, before};
}

TEST(Ball, SlowBallBouncesOffAWall) {
  PlantDef def = emptyArena();
  def.balls.push_back({{4.8, -3.0}, {0.3, 0.0}});  // 0.18 m from the east wall, well under 1 m/s
  const auto [in, out] = bounceOffEastWall(def);
  EXPECT_GT(in, 0.15);
  EXPECT_NEAR(-out / in, def.ball.restitution, 0.03);
  // With Box2D's default threshold (1 m/s) the same ball would stick to the wall.
  def.ball.restitution_threshold = 1.0;
  EXPECT_NEAR(bounceOffEastWall(def).second, 0.0, 1e-6);
}

TEST(Ball, HeadOnHitPassesMostMomentumToTheStillBall) {
  PlantDef def = emptyArena();
  def.ball.rolling_decel = 0.0;
  def.ball.linear_damping = 0.0;
  def.balls.push_back({{-3.0, -3.0}, {0.5, 0.0}});
  def.balls.push_back({{-2.5, -3.0}, {0.0, 0.0}});
  Plant plant(def, 1);
  idle(plant, 2_s);
  // Equal masses, restitution e: v1' = (1-e)/2·v, v2' = (1+e)/2·v.
  const double e = def.ball.restitution;
  EXPECT_NEAR(ball(plant, 0).velocity.x(), 0.5 * (1 - e) / 2, 0.02);
  EXPECT_NEAR(ball(plant, 1).velocity.x(), 0.5 * (1 + e) / 2, 0.02);
}

TEST(BallScatter, IsTheSameForTheSameSeedAndDiffersOtherwise) {
  PlantDef def = emptyArena();
  def.scatter.count = 16;
  Plant a(def, 11), b(def, 11), c(def, 12);
  ASSERT_EQ(a.truth().floor.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_EQ(a.truth().floor[i].position, b.truth().floor[i].position);
  EXPECT_NE(a.truth().floor[0].position, c.truth().floor[0].position);
}

TEST(BallScatter, KeepsClearOfWallsObstaclesEachOtherAndTheStart) {
  ArenaDef arena;
  arena.obstacles.push_back({.position = {1.5, 1.5}, .radius = 0.4});
  ScatterDef s;
  s.count = 200;
  Rng rng(5);
  const Pose2 start{{2.0, -2.0}, 0.0};
  const auto pts = scatterBalls(s, arena, start, {}, rng);
  ASSERT_EQ(pts.size(), 200u);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_TRUE(arena.contains(pts[i], s.wall_margin));
    EXPECT_GE((pts[i] - start.position).norm(), s.keep_out);
    EXPECT_GE(pts[i].norm(), s.keep_out);
    EXPECT_GE((pts[i] - arena.obstacles[0].position).norm() - 0.4, s.min_separation);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((pts[i] - pts[j]).norm(), s.min_separation);
  }
}

TEST(BallScatter, SaysSoWhenTheBallsCannotFit) {
  ArenaDef arena;
  arena.size_x = arena.size_y = 2.0;
  arena.bin_radius = 0.1;
  ScatterDef s;
  s.count = 500;
  s.keep_out = 0.0;
  s.max_attempts = 20000;
  Rng rng(5);
  EXPECT_THROW(scatterBalls(s, arena, Pose2{}, {}, rng), ConfigError);
}

}  // namespace
}  // namespace hil::plant
