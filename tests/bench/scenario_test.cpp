#include "bench/scenario.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "tests/scratch_dir.hpp"

namespace hil::bench {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "s.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ReadsTheWorldTheRobotTheFirmwareAndTheBudgets) {
  const Scenario s = parseScenario(R"(
name: t
seed: 7
duration: 2 min
firmware: exec:build/firmware/targets/host/hil_fw_host --verbose {link}
lockstep: {step_timeout: 500 ms}
plant:
  arena: {size: [8, 6], obstacles: [{circle: [1, 1], radius: 0.05}, {box: [-2, 0], half_extents: [0.1, 0.3], angle_deg: 30}]}
  balls: [[1, 2], [-1.5, 0.5]]
  scatter: {count: 4}
  start: {position: [0.5, 0], heading_deg: 0}
  storage: {track_capacity: 6}
sensors:
  gnss: {noise: 0.2, latency: 100 ms}
  camera: {enabled: false}
checks:
  cycles: {tolerance: 500 us}
  serve: {require_full: true}
)",
                                   "t.yaml");
  EXPECT_EQ(s.loop.seed, 7u);
  EXPECT_EQ(s.duration, SimTime::s(120));
  EXPECT_EQ(s.firmware.kind, FirmwareSpec::Kind::Exec);
  EXPECT_EQ(s.firmware.command, "build/firmware/targets/host/hil_fw_host --verbose {link}");
  EXPECT_EQ(s.loop.lockstep.step_timeout.count(), 500);
  EXPECT_EQ(s.loop.plant.arena.size_x, 8.0);
  ASSERT_EQ(s.loop.plant.arena.obstacles.size(), 2u);
  EXPECT_EQ(s.loop.plant.arena.obstacles[1].shape, plant::ObstacleDef::Shape::Box);
  EXPECT_NEAR(s.loop.plant.arena.obstacles[1].angle, 0.5235988, 1e-6);
  EXPECT_EQ(s.loop.plant.balls.size(), 2u);
  EXPECT_EQ(s.loop.plant.scatter.count, 4);
  EXPECT_EQ(s.loop.plant.start.heading, 0.0);
  EXPECT_EQ(s.loop.plant.storage.track_capacity, 6);
  EXPECT_EQ(s.loop.sensors.gnss.noise, 0.2);
  EXPECT_EQ(s.loop.sensors.gnss.rate.latency, SimTime::ms(100));
  EXPECT_FALSE(s.loop.sensors.enabled.camera);
  EXPECT_EQ(s.checks.get<CycleCheckDef>().tolerance, SimTime::us(500));
  EXPECT_TRUE(s.checks.get<ServeCheckDef>().require_full);
}

TEST(Scenario, NamesFileLineAndKeyForAnUnknownKey) {
  const std::string e = errorOf("seed: 1\nplant:\n  chassis:\n    wheel_radiu: 0.05\n");
  EXPECT_NE(e.find("s.yaml:4:5: plant.chassis.wheel_radiu"), std::string::npos) << e;
  EXPECT_NE(e.find("wheel_radius"), std::string::npos) << e;  // lists the known keys
}

TEST(Scenario, NamesFileLineAndKeyForAWrongType) {
  const std::string e = errorOf("plant:\n  scatter: {count: many}\n");
  EXPECT_NE(e.find("s.yaml:2:20: plant.scatter.count"), std::string::npos) << e;
  EXPECT_NE(e.find("many"), std::string::npos) << e;
}

TEST(Scenario, RequiresAUnitOnDurations) {
  const std::string e = errorOf("duration: 300\n");
  EXPECT_NE(e.find("s.yaml:1:11: duration"), std::string::npos) << e;
  EXPECT_NE(e.find("unit"), std::string::npos) << e;
}

TEST(Scenario, RejectsImpossibleValuesByKey) {
  EXPECT_NE(errorOf("plant:\n  chassis: {wheel_radius: -1}\n").find("plant.chassis.wheel_radius"), std::string::npos);
  EXPECT_NE(errorOf("duration: 0 s\n").find("duration"), std::string::npos);
  EXPECT_NE(errorOf("firmware: qemu\n").find("s.yaml:1:11: firmware"), std::string::npos);
  EXPECT_NE(errorOf("plant:\n  balls: [[1, 2, 3]]\n").find("plant.balls[0]"), std::string::npos);
  EXPECT_NE(errorOf("seed: [1\n").find("s.yaml:"), std::string::npos);  // a YAML syntax error
}

// What a hostile tester fed the bench (issue 17): each was accepted by `check` and then crashed
// Box2D, ran for minutes at gigabytes, or was silently ignored; now each names its place and key.
TEST(Scenario, RefusesPhysicallyImpossibleWorldsWhereTheyAreWritten) {
  const std::pair<const char*, const char*> cases[] = {
      {"plant:\n  chassis: {mass: 1e39}\n", "s.yaml:2:19: plant.chassis.mass: must be in [0.1, 1000] kg"},
      {"plant:\n  chassis: {mass: 1e308}\n", "plant.chassis.mass"},
      {"plant:\n  ball: {mass: 50}\n", "plant.ball.mass"},
      {"plant:\n  start: {heading_deg: 1e308}\n", "plant.start.heading_deg: must be finite"},
      {"plant:\n  scatter: {count: 10000}\n", "s.yaml:2:20: plant.scatter.count"},
      {"plant:\n  balls: [[1, 1], [1.01, 1]]\n", "plant.balls[1].position: overlaps balls[0]"},
      {"plant:\n  arena: {obstacles: [{box: [1, 1], half_extents: [1e308, 1]}]}\n", "half_extents: must be in (0, 500] m"},
      {"firmware: reference\nlink: bogus://x\n", "link: the in-process reference firmware has no link"},
      {"plant:\n  arena: {obstacles: [{box: [0, 0.1], half_extents: [0.3, 0.3]}]}\n",
       "s.yaml:2:23: plant.arena.obstacles[0]: overlaps the robot at its start pose"},
      {"plant:\n  arena: {obstacles: [{circle: [2, 2], radius: 0.1}]}\n  balls: [[2.05, 2]]\n",
       "plant.balls[0].position: overlaps arena.obstacles[0]"},
      {"plant:\n  arena: {size: [0, 10]}\n", "plant.arena.size_x: must be in [1, 1000] m"},
      {"plant:\n  arena: {size: [1e6, 10]}\n", "plant.arena.size_x: must be in [1, 1000] m"},
      {"plant:\n  chassis: {mass: .nan}\n", "plant.chassis.mass"},
      {"plant:\n  chassis: {length: -0.4}\n", "plant.chassis.length"},
      {"duration: -5 s\n", "duration"},
      {"duration: 0 s\n", "duration"},
  };
  for (const auto& [yaml, message] : cases) EXPECT_NE(errorOf(yaml).find(message), std::string::npos) << yaml << " -> " << errorOf(yaml);
}

TEST(Scenario, RefusesFilesThatAreNoScenarioNamingTheFile) {
  EXPECT_NE(errorOf("").find("s.yaml: empty"), std::string::npos) << errorOf("");
  EXPECT_NE(errorOf("\n  \n").find("s.yaml: empty"), std::string::npos);
  EXPECT_NE(errorOf(std::string("\x7f""ELF\x02\x01\x01\0\0\0", 10)).find("s.yaml"), std::string::npos);
  EXPECT_NE(errorOf("- seed: 1\n- duration: 5 s\n").find("s.yaml:1:1: (top level): expected a map of keys"), std::string::npos)
      << errorOf("- seed: 1\n");
  const std::string big(50u << 20, 'a');  // 50 MB: refused before YAML spends seconds on it
  EXPECT_NE(errorOf(big).find("s.yaml: 52428800 bytes: no scenario is over 1 MiB"), std::string::npos);
}

TEST(Scenario, AnExtendsCycleIsRefusedNamingTheFileThatCloses) {
  const auto dir = test_support::scratchDir("scenario_test", "scenario_cycle");
  std::ofstream(dir / "a.yaml") << "extends: b.yaml\n";
  std::ofstream(dir / "b.yaml") << "extends: a.yaml\n";
  try {
    parseScenario("extends: a.yaml\n", "s.yaml", dir);
    FAIL() << "a cycle of extends was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("levels of 'extends' (a cycle?)"), std::string::npos) << e.what();
  }
}

TEST(Scenario, ExtendsAnotherFileAndOverridesItKeyByKey) {
  const auto dir = test_support::scratchDir("scenario_test", "scenario_test");
  std::ofstream(dir / "base.yaml") << "seed: 3\nduration: 60 s\nplant:\n  scatter: {count: 5, keep_out: 1.5}\n";
  std::ofstream(dir / "bad.yaml") << "plant:\n  scatter: {cont: 5}\n";
  const Scenario s = parseScenario("extends: base.yaml\nplant:\n  scatter: {count: 9}\n", "child.yaml", dir);
  EXPECT_EQ(s.loop.seed, 3u);
  EXPECT_EQ(s.duration, SimTime::s(60));
  EXPECT_EQ(s.loop.plant.scatter.count, 9);
  EXPECT_EQ(s.loop.plant.scatter.keep_out, 1.5);
  ASSERT_EQ(s.files.size(), 2u);
  EXPECT_EQ(s.name, "child");
  try {  // an error in the base file names the base file
    parseScenario("extends: bad.yaml\n", "child.yaml", dir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:13: plant.scatter.cont"), std::string::npos) << e.what();
  }
  try {
    parseScenario("extends: missing.yaml\n", "child.yaml", dir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("child.yaml:1:10: extends"), std::string::npos) << e.what();
  }
}

TEST(Scenario, ReadsFaultsWithTheirSchedulesAndRefusesOnesThatCannotApply) {
  const Scenario s = parseScenario(R"(
faults:
  - {target: gnss, mode: dropout, at: 30 s, for: 5 s}
  - {name: flaky_laser, target: start_laser, mode: intermittent, every: 20 s, at: 10 s, for: 4 s, period: 300 ms}
  - {target: to_firmware, mode: drop, frame_id: 0x100, probability: 0.5, rate_per_s: 0.1, for: 1 s}
  - {target: encoders, mode: slip, magnitude: 0.3, on: serve_start, nth: 2, at: 1 s, for: 3 s}
)",
                                   "f.yaml");
  ASSERT_EQ(s.loop.faults.size(), 4u);
  EXPECT_EQ(s.loop.faults[0].schedule.duration, SimTime::s(5));
  EXPECT_EQ(s.loop.faults[1].name, "flaky_laser");
  EXPECT_EQ(s.loop.faults[1].schedule.kind, faults::ScheduleDef::Kind::Periodic);
  EXPECT_EQ(s.loop.faults[2].frame_id, 0x100u);
  EXPECT_EQ(s.loop.faults[2].schedule.kind, faults::ScheduleDef::Kind::Random);
  EXPECT_EQ(s.loop.faults[3].schedule.event, faults::ScheduleDef::Event::ServeStart);
  EXPECT_NE(errorOf("faults:\n  - {target: gnss, mode: stall}\n").find("s.yaml:2:26: faults[0].mode"), std::string::npos);
  EXPECT_NE(errorOf("faults:\n  - {target: lidar, mode: dropout}\n").find("faults[0].target: unknown value 'lidar' (expected one of: camera"),
            std::string::npos);
  EXPECT_NE(errorOf("faults:\n  - {target: imu, mode: noise, magnitude: -1}\n").find("s.yaml:2:43: faults[0].magnitude"),
            std::string::npos);
  EXPECT_NE(errorOf("faults:\n  - {mode: dropout}\n").find("s.yaml:2:5: faults[0].target: missing"), std::string::npos);
  EXPECT_NE(errorOf("faults:\n  - {target: imu, mode: dropout, nth: 2, atx: 1 s}\n").find("s.yaml:2:42: faults[0].atx: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("faults:\n  - {target: imu, mode: dropout, on: sunrise}\n").find("faults[0].on"), std::string::npos);
}

TEST(Scenario, RefusesBudgetsThatMakeAChecksVerdictMeaningless) {
  EXPECT_NE(errorOf("checks:\n  latency: {max: -1 ms}\n").find("checks.latency.max"), std::string::npos);
  EXPECT_NE(errorOf("checks:\n  commands: {max_rpm: -5}\n").find("checks.commands.max_rpm"), std::string::npos);
  EXPECT_NE(errorOf("end_after_standby: 0 s\n").find("checks.safety.settle"), std::string::npos);
  EXPECT_NE(errorOf("? [a, b]\n: 1\n").find("s.yaml:1:3"), std::string::npos) << errorOf("? [a, b]\n: 1\n");
  EXPECT_NE(errorOf("seed: 1\nseed: 2\n").find("s.yaml:2:1: seed: given twice"), std::string::npos) << errorOf("seed: 1\nseed: 2\n");
}

TEST(Scenario, AnImpossibleValueIsReportedWhereItWasWrittenEvenInABaseFile) {
  EXPECT_NE(errorOf("seed: 2\nplant:\n  chassis:\n    wheel_radius: -1\n").find("s.yaml:4:19: plant.chassis.wheel_radius"),
            std::string::npos);
  const auto dir = test_support::scratchDir("scenario_test", "scenario_marks");
  std::ofstream(dir / "base.yaml") << "seed: 3\nplant:\n  storage: {track_capacity: 0}\n";
  try {
    parseScenario("extends: base.yaml\nduration: 10 s\n", "child.yaml", dir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("base.yaml:3:29: plant.storage.track_capacity"), std::string::npos) << e.what();
  }
}

TEST(Scenario, ReadsDegreesAndObstaclesOfEitherShape) {
  const Scenario s = parseScenario("plant:\n  serve: {elevation_deg: 45}\n  arena: {obstacles: [{box: [1, 2]}]}\n", "d.yaml");
  EXPECT_NEAR(s.loop.plant.serve.elevation, 0.7853981634, 1e-9);
  EXPECT_EQ(s.loop.plant.arena.obstacles.at(0).shape, plant::ObstacleDef::Shape::Box);
  EXPECT_EQ(s.loop.plant.arena.obstacles.at(0).position, Eigen::Vector2d(1, 2));
  const std::string e = errorOf("plant:\n  arena: {obstacles: [{circle: [1, 2], box: [1, 2]}]}\n");
  EXPECT_NE(e.find("s.yaml:2:32: plant.arena.obstacles[0].circle: an obstacle is either"), std::string::npos) << e;
}

TEST(Scenario, EveryExampleInItsDocReads) {
  std::ifstream in(HIL_SOURCE_DIR "/docs/scenario.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int examples = 0;
  for (auto at = doc.find("```yaml\n"); at != std::string::npos; at = doc.find("```yaml\n", at + 1)) {
    const auto from = at + 8, to = doc.find("```", from);
    SCOPED_TRACE(doc.substr(from, to - from));
    EXPECT_NO_THROW(parseScenario(doc.substr(from, to - from), "example.yaml", HIL_SOURCE_DIR "/bench/scenarios"));
    ++examples;
  }
  EXPECT_GE(examples, 1);
}

TEST(Scenario, ReadsRealTimeKeysAndABoardNeedsALinkUrl) {
  const Scenario s = parseScenario("timing: realtime\nfirmware: board\nlink: socketcan://can0\n"
                                   "realtime: {lateness_budget: 2 ms, priority: 50, reset_at_start: true}\n",
                                   "s.yaml");
  EXPECT_EQ(s.loop.timing, Timing::Realtime);
  EXPECT_EQ(s.firmware.kind, FirmwareSpec::Kind::Board);
  EXPECT_EQ(s.loop.realtime.lateness_budget, SimTime::ms(2));
  EXPECT_EQ(s.loop.realtime.priority, 50);
  EXPECT_TRUE(s.loop.realtime.reset_at_start);
  EXPECT_NE(errorOf("firmware: board\n").find("link: a board is on a link URL"), std::string::npos) << errorOf("firmware: board\n");
  EXPECT_NE(errorOf("timing: real\n").find("s.yaml:1:9: timing"), std::string::npos) << errorOf("timing: real\n");
  EXPECT_NE(errorOf("realtime: {priority: 100}\n").find("realtime.priority"), std::string::npos);
}

TEST(Scenario, EveryShippedScenarioLoads) {
  for (const auto& f : std::filesystem::directory_iterator(HIL_SOURCE_DIR "/bench/scenarios")) {
    SCOPED_TRACE(f.path().string());
    EXPECT_NO_THROW(loadScenario(f.path()));
  }
}

}  // namespace
}  // namespace hil::bench
