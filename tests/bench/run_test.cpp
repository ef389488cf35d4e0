#include "bench/run.hpp"


#include <utility>

#include <gtest/gtest.h>

#include <fstream>

#include "bench/report.hpp"
#include "bench/run_report.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"
#include "tests/bench/run_helpers.hpp"
#include "firmware_iface/robot_dbc.hpp"

namespace hil::bench {
namespace {

std::string slurp(const std::filesystem::path& p) { return readTextFile(p).value_or(""); }

std::filesystem::path outDir(const std::string& name) { return run_helpers::outDir("run_test", name); }

using run_helpers::check;
using run_helpers::scripted;
using run_helpers::shipped;

// A frames.log up to and with the firmware's last frame (candump lines, channel f2b).
std::string untilTheFirmwaresLastFrame(const std::string& log) {
  const std::size_t last = log.rfind(" f2b ");
  return last == std::string::npos ? log : log.substr(0, log.find('\n', last) + 1);
}

double stopsPerSecond(const RunResult& r) { return static_cast<double>(r.stops) / r.reached.toSeconds(); }

TEST(Run, Paper16BallsPassesAllItsChecksWithTheReferenceFirmware) {
  const Scenario s = shipped("paper_16_balls.yaml");
  const auto out = outDir("paper16");
  const RunResult r = runScenario(s, {out, false});
  writeReports(s, r, out);
  for (const CheckResult& c : r.checks) EXPECT_TRUE(c.passed()) << c.name << ": " << c.summary;
  EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
  EXPECT_EQ(check(r, "mission").metrics.at("cleared"), 16.0);
  for (const char* f : {"report.json", "junit.xml", "frames.log", "trajectory.png"}) EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const std::string junit = slurp(out / "junit.xml");
  EXPECT_NE(junit.find("failures=\"0\""), std::string::npos);
  EXPECT_NE(junit.find("name=\"serve\""), std::string::npos);
}

TEST(Run, Paper16BallsLatchedGivesTheFrameLogOfExactByteForByteAtHalfTheStops) {
  // The reference firmware handles each input at its own time and acts only at its 5 ms cycle,
  // so handing its inputs over latched, at its wake-ups, must change nothing it sends.
  Scenario s = shipped("paper_16_balls.yaml");
  const auto a = outDir("p16_exact"), b = outDir("p16_latched");
  s.loop.lockstep.delivery = fwif::Delivery::Exact;
  const RunResult exact = runScenario(s, {a, false});
  s.loop.lockstep.delivery = fwif::Delivery::Declared;  // the firmware declares latched
  const RunResult latched = runScenario(s, {b, false});
  const std::string la = slurp(a / "frames.log"), lb = slurp(b / "frames.log");
  EXPECT_GT(la.size(), 1000000u);
  EXPECT_TRUE(la == lb) << "frames.log differs between exact and latched delivery";
  EXPECT_EQ(latched.verdict, exact.verdict) << latched.reason;
  ASSERT_EQ(latched.checks.size(), exact.checks.size());
  for (std::size_t i = 0; i < exact.checks.size(); ++i)
    EXPECT_EQ(latched.checks[i].passed(), exact.checks[i].passed()) << exact.checks[i].name;
  EXPECT_EQ(latched.reached, exact.reached);
  EXPECT_NE(latched.delivery.find("latched"), std::string::npos) << latched.delivery;
  EXPECT_GT(stopsPerSecond(exact), 400.0);
  EXPECT_LE(stopsPerSecond(latched), 201.0);
}

TEST(Run, TheSameSeedGivesAByteIdenticalFrameLog) {
  const Scenario s = shipped("smoke.yaml");
  const auto a = outDir("same_a"), b = outDir("same_b");
  runScenario(s, {a, false});
  runScenario(s, {b, false});
  const std::string la = slurp(a / "frames.log"), lb = slurp(b / "frames.log");
  EXPECT_GT(la.size(), 100000u);
  EXPECT_TRUE(la == lb) << "frame logs differ";
  Scenario other = s;
  other.loop.seed = 2;
  const auto c = outDir("same_c");
  runScenario(other, {c, false});
  EXPECT_FALSE(slurp(c / "frames.log") == la) << "a different seed should change the run";
}

TEST(Run, RefusesAnNmeaPortThatCannotOpenNamingTheKeyAndTheDevice) {
  Scenario s = shipped("smoke.yaml");
  s.loop.sensors.gnss.nmea_port = "/dev/no-such-gnss";
  try {
    runScenario(s, {outDir("nmea-missing"), false});
    FAIL() << "ran with a missing NMEA device";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "sensors.gnss.nmea_port");
    EXPECT_NE(std::string(e.what()).find("/dev/no-such-gnss"), std::string::npos) << e.what();
  }
}

TEST(Run, NmeaOnlyGnssGoesToItsPortAloneAndLeavesTheLink) {
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(5);
  s.loop.sensors.gnss.nmea_port = "pty";  // unread: after one write timeout its sentences are counted as dropped
  s.loop.sensors.gnss.nmea_only = true;
  const auto out = outDir("nmea-only");
  const RunResult r = runScenario(s, {out, false});
  ASSERT_TRUE(r.nmea.has_value());
  EXPECT_EQ(r.nmea->written + r.nmea->dropped, 3u * 50u);  // GGA, RMC and VTG for 5 s of 10 Hz fixes
  const std::string log = slurp(out / "frames.log");
  const fwif::Catalogue cat = fwif::Catalogue::robot();
  for (const fwif::Group g : {fwif::Group::GnssFix, fwif::Group::GnssStatus}) {
    char id[16];
    std::snprintf(id, sizeof id, " b2f %03X#", cat.messageOf(g)->id);
    EXPECT_EQ(log.find(id), std::string::npos) << id << " went to the firmware";
  }
  EXPECT_NE(log.find(" b2f 201#"), std::string::npos);  // the other sensors still do
}

// The key a refused real-time set-up names, and its message ("" when it ran).
std::pair<std::string, std::string> refusal(Scenario s) {
  try {
    runScenario(s, {outDir("realtime-refused"), false});
  } catch (const ConfigError& e) {
    return {e.key(), e.what()};
  }
  return {};
}

TEST(Run, RealTimeNeedsAFirmwareOnItsOwnClockAndABoardNeedsRealTimeAndADeviceThatIsThere) {
  Scenario s = shipped("smoke.yaml");
  s.loop.timing = Timing::Realtime;  // with the in-process reference
  EXPECT_EQ(refusal(s).first, "timing");
  EXPECT_NE(refusal(s).second.find("the in-process reference and the QEMU image run in lockstep only"), std::string::npos);
  s.firmware = parseFirmwareSpec("board");
  s.firmware.link = "slcan:///dev/hilbench-no-such-board";
  const auto [key, why] = refusal(s);
  EXPECT_EQ(key, "link");
  EXPECT_NE(why.find("slcan:///dev/hilbench-no-such-board: open: No such file or directory"), std::string::npos) << why;
  s.loop.timing = Timing::Lockstep;
  EXPECT_NE(refusal(s).second.find("a board keeps its own time"), std::string::npos);
}

TEST(Run, InRealTimeAFirmwareThatSendsNothingOnItsOwnHangsAfterTheSilenceTimeout) {
  // The scripted firmware only answers SYNCs, which real time never sends.
  Scenario s = shipped("smoke.yaml");
  s.loop.timing = Timing::Realtime;
  s.loop.realtime.silence_timeout = SimTime::ms(300);
  s.firmware = parseFirmwareSpec(std::string("exec:") + HIL_SCRIPTED_FIRMWARE + " {link}");
  const RunResult r = runScenario(s, {outDir("realtime-silent"), false});
  EXPECT_EQ(r.verdict, Verdict::Hang) << r.reason;
  EXPECT_NE(r.reason.find("the firmware fell silent: no frame for 0.300 s"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.reached.toSeconds(), 0.3, 0.05);
  ASSERT_TRUE(r.bench_timing);
  EXPECT_GE(r.bench_timing->steps, 290u);
}

TEST(Run, InRealTimeTheBenchResetsTheFirmwareBeforeItsStartAndSendsItsTime) {
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(2);
  s.loop.timing = Timing::Realtime;
  s.firmware = parseFirmwareSpec(std::string("exec:") + HIL_FW_HOST + " {link} --free-running --verbose");
  const auto out = outDir("realtime-reset");
  const RunResult r = runScenario(s, {out, false});
  EXPECT_EQ(r.reached, SimTime::ms(1999));
  ASSERT_TRUE(r.bench_timing);
  EXPECT_TRUE(r.bench_timing->reset_before_start);
  EXPECT_NE(slurp(out / "firmware.stderr.log").find(", 1 resets"), std::string::npos) << slurp(out / "firmware.stderr.log");
  // TIME_MARK with the bench's time, first at 0 and then each second (the firmware maps exposures with it).
  const std::string log = slurp(out / "frames.log");
  EXPECT_EQ(log.rfind("(0.000000) b2f 013#0000000000\n", 0), 0u) << log.substr(0, 200);
  EXPECT_NE(log.find("(1.000000) b2f 013#40420F0000\n"), std::string::npos);
}

TEST(Run, TheHostFirmwareProcessGivesTheSameFramesAsTheInProcessOne) {
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(30);
  const auto a = outDir("inproc"), b = outDir("exec");
  const RunResult in_process = runScenario(s, {a, false});
  s.firmware = parseFirmwareSpec(std::string("exec:") + HIL_FW_HOST + " {link}");
  const RunResult hosted = runScenario(s, {b, false});
  EXPECT_EQ(hosted.verdict, in_process.verdict) << hosted.reason;
  EXPECT_NE(hosted.firmware.find("hil_fw_host"), std::string::npos);
  EXPECT_EQ(hosted.delivery, "latched (the firmware declared latched)");
  EXPECT_TRUE(slurp(a / "frames.log") == slurp(b / "frames.log")) << "host and in-process frames differ";
}

TEST(Run, AFirmwareDeclaringLatchedButReactingToEachInputShowsItsLatencyFromThePublishTime) {
  // It declares latched yet answers inputs at once: latched, the inputs wait up to 20 ms for its
  // wake-up, and the latency check must see that from each frame's publish time, not the stop's.
  Scenario s = scripted("--latched --react --wake-us 20000");
  const RunResult latched = runScenario(s, {});
  EXPECT_FALSE(check(latched, "latency").passed()) << check(latched, "latency").summary;
  EXPECT_GE(check(latched, "latency").metrics.at("max_ms"), 19.0);
  EXPECT_NE(check(latched, "protocol").summary.find("inputs latched"), std::string::npos) << check(latched, "protocol").summary;
  EXPECT_NE(latched.delivery.find("latched (the firmware declared latched)"), std::string::npos) << latched.delivery;
  EXPECT_LT(stopsPerSecond(latched), 60.0);  // its 20 ms wake-ups, not the sensors' publish times
  s.loop.lockstep.delivery = fwif::Delivery::Exact;  // what it really needs
  const RunResult exact = runScenario(s, {});
  EXPECT_TRUE(check(exact, "latency").passed()) << check(exact, "latency").summary;
  EXPECT_EQ(check(exact, "latency").metrics.at("max_ms"), 0.0);
  EXPECT_NE(check(exact, "protocol").summary.find("exact (each at its publish time) at all"), std::string::npos);
  EXPECT_NE(exact.delivery.find("exact (forced; the firmware declared latched)"), std::string::npos) << exact.delivery;
}

TEST(Run, ALatchedFirmwareThatNeverAsksToWakeStillGetsItsInputsWhenDue) {
  const RunResult r = runScenario(scripted("--latched --react --wake-us 0"), {});
  EXPECT_TRUE(check(r, "latency").passed()) << check(r, "latency").summary;
  EXPECT_EQ(check(r, "latency").metrics.at("max_ms"), 0.0);  // a stop at every publish time
  EXPECT_GT(stopsPerSecond(r), 300.0);
  EXPECT_GT(check(r, "protocol").metrics.at("latched_stops"), 1000.0);
}

TEST(Run, AFirmwareAnsweringStepDoneForTheWrongTimeHangsAndTheReasonSaysItDidAnswer) {
  const RunResult r = runScenario(scripted("--wrong-time-after 200"), {});
  EXPECT_EQ(r.verdict, Verdict::Hang);
  EXPECT_NE(r.reason.find("STEP_DONE for other times, the last for "), std::string::npos) << r.reason;
}

TEST(Run, DatagramsOfNoFramesSizeFailTheProtocolCheckWithTheirCount) {
  const RunResult r = runScenario(scripted("--bad-datagrams"), {});
  const CheckResult& p = check(r, "protocol");
  EXPECT_TRUE(p.failed()) << p.summary;
  EXPECT_GT(p.metrics.at("link_errors"), 100.0) << p.summary;  // two a stop
  EXPECT_EQ(static_cast<double>(r.link_stats.protocol_errors), p.metrics.at("link_errors"));
  EXPECT_NE(p.summary.find("of them garbage on the link"), std::string::npos) << p.summary;
}

TEST(Run, AFirmwareThatStopsAnsweringEndsAsAHangWithTheLastTimeReached) {
  const RunResult r = runScenario(scripted("--hang-after 500"), {});
  EXPECT_EQ(r.verdict, Verdict::Hang);
  EXPECT_NE(r.reason.find("no STEP_DONE within 300 ms"), std::string::npos) << r.reason;
  EXPECT_GT(r.reached, SimTime::ms(100));
  EXPECT_LT(r.reached, SimTime::s(5));
  EXPECT_EQ(exitStatus(r.verdict), 1);
}

TEST(Run, AFirmwareThatExitsEndsAsACrash) {
  const RunResult r = runScenario(scripted("--exit-after 200"), {});
  EXPECT_EQ(r.verdict, Verdict::Crash) << r.reason;
  EXPECT_NE(r.reason.find("went away"), std::string::npos) << r.reason;
}

TEST(Run, AFirmwareThatNeverConnectsEndsAsACrash) {
  Scenario s = scripted("");
  s.firmware = parseFirmwareSpec("exec:/bin/true");
  const RunResult r = runScenario(s, {});
  EXPECT_EQ(r.verdict, Verdict::Crash);
  EXPECT_NE(r.reason.find("did not connect"), std::string::npos) << r.reason;
}

TEST(Run, AnInterruptWhileWaitingForTheFirmwareEndsTheRunAsInterruptedNotAsACrash) {
  Scenario s = scripted("");
  s.firmware = parseFirmwareSpec("exec:/bin/sleep 30");  // starts, never connects
  const volatile std::sig_atomic_t interrupted = 1;          // SIGTERM came during the wait
  RunOptions opt;
  opt.interrupted = &interrupted;
  const RunResult r = runScenario(s, opt);
  EXPECT_EQ(r.verdict, Verdict::Error);
  EXPECT_NE(r.reason.find("interrupted (SIGINT/SIGTERM) while waiting for the firmware"), std::string::npos) << r.reason;
}

TEST(Run, GarbageFromTheFirmwareIsCountedNotFatalAndTheChecksJudgeTheRest) {
  const RunResult r = runScenario(scripted("--garbage"), {});
  EXPECT_EQ(r.verdict, Verdict::Fail) << r.reason;  // it never reports state, pose or loop timing
  EXPECT_TRUE(check(r, "commands").passed());
  EXPECT_FALSE(check(r, "loop_time").passed());
  EXPECT_GE(r.reached, SimTime::seconds(4.99));
}

faults::FaultDef firmwareResetAt(SimTime at) {
  faults::FaultDef reset;
  reset.target = faults::Target::Firmware;
  reset.mode = faults::Mode::Reset;
  reset.schedule.at = at;
  return reset;
}

TEST(Run, FaultsAreAppliedListedAndSeenByTheChecks) {
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(20);
  const faults::FaultDef reset = firmwareResetAt(SimTime::s(12));
  faults::FaultDef gnss;
  gnss.target = faults::Target::Gnss;
  gnss.mode = faults::Mode::Dropout;
  gnss.schedule.at = SimTime::s(3);
  gnss.schedule.duration = SimTime::s(2);
  s.loop.faults = {gnss, reset};
  const RunResult r = runScenario(s, {});
  ASSERT_EQ(r.fault_windows.size(), 2u);
  EXPECT_EQ(r.fault_windows[0].fault, "gnss.dropout");
  EXPECT_EQ(r.fault_windows[0].opened, SimTime::s(3));
  EXPECT_EQ(r.fault_windows[0].closed, SimTime::s(5));
  EXPECT_EQ(r.fault_windows[1].opened, SimTime::s(12));
  // The reset firmware starts counting its heartbeat again: the cycle check sees the jump.
  bool restarted = false;
  for (const Evidence& e : check(r, "cycles").evidence) restarted = restarted || e.what.find("-> 0") != std::string::npos;
  EXPECT_TRUE(restarted);
}

TEST(Run, AFirmwareResetGoesAtOnceAndTheRestartedFirmwareGivesTheFramesOfExactDelivery) {
  // A reset reboots the firmware where it is sent: the bench stops for it even when latched,
  // and the restarted firmware is exact until it declares again, so nothing it sends moves.
  Scenario s = shipped("smoke.yaml");
  s.duration = SimTime::s(20);
  s.loop.faults = {firmwareResetAt(SimTime::seconds(12.0013))};  // between two of the firmware's cycles
  const auto a = outDir("reset_exact"), b = outDir("reset_latched");
  s.loop.lockstep.delivery = fwif::Delivery::Exact;
  const RunResult exact = runScenario(s, {a, false});
  s.loop.lockstep.delivery = fwif::Delivery::Declared;
  const RunResult latched = runScenario(s, {b, false});
  // The run ends by its duration: latched, the inputs published after the firmware's last wake-up
  // were never delivered (exact delivered them, and the firmware never acted on them).
  const std::string la = untilTheFirmwaresLastFrame(slurp(a / "frames.log")), lb = slurp(b / "frames.log");
  EXPECT_GT(la.size(), 500000u);
  EXPECT_TRUE(la == untilTheFirmwaresLastFrame(lb)) << "a reset moved the firmware's frames";
  EXPECT_EQ(latched.verdict, exact.verdict);
  EXPECT_EQ(latched.delivery, "latched (the firmware declared latched)");
  EXPECT_LE(stopsPerSecond(latched), 201.0);
}

TEST(Run, AQemuFirmwareWithoutItsElfIsBadInputNamingTheFile) {
  Scenario s = scripted("");
  s.firmware = parseFirmwareSpec("qemu:/nonexistent/fw.elf");
  EXPECT_EQ(s.firmware.kind, FirmwareSpec::Kind::Qemu);
  EXPECT_EQ(s.firmware.toText(), "qemu:/nonexistent/fw.elf");
  try {
    runScenario(s, {});
    ADD_FAILURE() << "ran without its ELF";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/fw.elf"), std::string::npos) << e.what();
  }
}

TEST(Run, AProgramThatCannotStartIsBadInput) {
  Scenario s = scripted("");
  s.firmware = parseFirmwareSpec("exec:/nonexistent/firmware");
  EXPECT_THROW(runScenario(s, {}), ConfigError);
}

}  // namespace
}  // namespace hil::bench

namespace hil::bench {
namespace {

// robot.dbc as a user's hand-edited copy: its node list continued on a second line.
std::filesystem::path irregularRobotDbc(const std::filesystem::path& dir) {
  std::string text(fwif::robotDbcText());
  const std::size_t at = text.find("BU_: Bench Firmware");
  text.replace(at, 19, "BU_: Bench\n  Firmware");
  std::filesystem::create_directories(dir / "dbc");
  const auto path = dir / "dbc" / "ours.dbc";
  std::ofstream(path) << text;
  return path;
}

TEST(Run, AScenarioSpeaksItsOwnDbcLenientlyAndReportsWhatWasTolerated) {
  const auto dir = outDir("own_dbc");
  irregularRobotDbc(dir);
  // Relative to the file that sets it: the scenario is one folder up from the DBC.
  const Scenario s = parseScenario("extends: " HIL_SOURCE_DIR "/bench/scenarios/smoke.yaml\nduration: 20 s\ncatalogue: {dbc: dbc/ours.dbc}\n",
                                   (dir / "s.yaml").string(), dir);
  EXPECT_EQ(s.catalogue.dbc, (dir / "dbc" / "ours.dbc").lexically_normal().string());
  const RunResult r = runScenario(s, {dir / "out", false});
  EXPECT_EQ(check(r, "protocol").passed(), true);
  ASSERT_EQ(r.dbc_warnings.size(), 1u);
  EXPECT_NE(r.dbc_warnings[0].find("ours.dbc:13:3: node-list-continued"), std::string::npos) << r.dbc_warnings[0];
  writeReports(s, r, dir / "out");
  const ReportedRun back = readReport(dir / "out" / "report.json");
  EXPECT_EQ(back.dbc_warnings, r.dbc_warnings);
  EXPECT_NE(back.catalogue.find("ours.dbc + robot.dbc's default map"), std::string::npos) << back.catalogue;

  Scenario strict = s;
  strict.catalogue.strict = true;
  try {
    runScenario(strict, {dir / "strict", false});
    FAIL() << "a strict catalogue took an irregular DBC";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "catalogue.dbc");
    EXPECT_NE(std::string(e.what()).find("ours.dbc:13:3"), std::string::npos) << e.what();
  }
}

TEST(Run, AnUnreadableDbcIsBadInputNamingTheKey) {
  Scenario s = shipped("smoke.yaml");
  s.catalogue.dbc = "/nonexistent/robot.dbc";
  try {
    runScenario(s, {outDir("no_dbc"), false});
    FAIL() << "ran without its DBC";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "catalogue.dbc");
  }
}

}  // namespace
}  // namespace hil::bench
