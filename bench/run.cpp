#include "bench/run.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

#include "bench/checks/checks.hpp"
#include "bench/firmware_process.hpp"
#include "common/error.hpp"
#include "common/hash.hpp"
#include "firmware/targets/link/linked_firmware.hpp"
#include "firmware_iface/frame_log.hpp"
#include "firmware_iface/inproc_transport.hpp"
#include "firmware_iface/link_url.hpp"
#include "firmware_iface/unix_transport.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;

std::uint64_t fileHash(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  Fnv1a h;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) h.bytes(buf, static_cast<std::size_t>(in.gcount()));
  return h.digest();
}

// The firmware on the other end of the link: in-process, or a child process.
struct FirmwareEnd {
  fwif::InprocHub hub;
  std::unique_ptr<fwif::Transport> bench_link, firmware_link;
  std::unique_ptr<fwlink::LinkedFirmware> in_process;
  std::unique_ptr<fwif::UnixListener> listener;
  std::unique_ptr<ChildProcess> child;
  std::string socket_path;
  ~FirmwareEnd() {
    child.reset();  // killed before its link goes
    if (!socket_path.empty()) ::unlink(socket_path.c_str());
  }
};

void startFirmware(const Scenario& s, const RunOptions& opt, FirmwareEnd& f, RunResult& r) {
  if (s.firmware.kind == FirmwareSpec::Kind::Reference) {
    f.bench_link = f.hub.open("firmware");
    f.firmware_link = f.hub.open("firmware");
    f.in_process = std::make_unique<fwlink::LinkedFirmware>(*f.firmware_link);
    r.firmware = "hilbench reference firmware, in-process over inproc://firmware";
    r.firmware_hash = fileHash("/proc/self/exe");
    return;
  }
  std::string url = s.firmware.link;
  std::chrono::microseconds spin{0};
  if (url == "unix" || url.rfind("unix?", 0) == 0) {  // "unix?spin_us=50": both ends spin
    f.socket_path = "/tmp/hilbench-" + std::to_string(::getpid()) + ".sock";
    const std::string query = url.size() > 4 ? url.substr(4) : "";
    url = "unix://" + f.socket_path + query;
    const fwif::LinkUrl parsed = fwif::LinkUrl::parse(url);
    parsed.allowOnly({"spin_us"});
    spin = std::chrono::microseconds(parsed.number("spin_us", 0, 0, 1000000));
    f.listener = std::make_unique<fwif::UnixListener>(f.socket_path);
  } else if (url.rfind("socketcan://", 0) == 0) {
    try {
      f.bench_link = fwif::openTransport(url);
    } catch (const fwif::TransportError& e) {
      throw ConfigError("link", e.what());
    }
  } else {
    throw ConfigError("link", "'" + url + "': an exec firmware attaches over unix or socketcan://");
  }
  std::vector<std::string> argv = splitCommand(s.firmware.command);
  bool substituted = false;
  for (std::string& a : argv)
    if (const auto at = a.find("{link}"); at != std::string::npos) {
      a.replace(at, 6, url);
      substituted = true;
    }
  if (!substituted) argv.push_back(url);
  if (argv.empty()) throw ConfigError("firmware", "exec: needs a program");
  const std::string err = opt.out.empty() ? "" : (opt.out / "firmware.stderr.log").string();
  try {
    f.child = std::make_unique<ChildProcess>(argv, err);
  } catch (const std::runtime_error& e) {
    throw ConfigError("firmware", e.what());
  }
  r.firmware = s.firmware.command + " over " + url;
  r.firmware_hash = fileHash(findProgram(argv[0]));
  if (f.listener) {
    for (int waited = 0; waited < 100 && !f.bench_link; ++waited) {  // 10 s for the firmware to connect
      auto accepted = f.listener->accept(100ms);
      if (accepted) {
        accepted->setSpin(spin);
        f.bench_link = std::move(accepted);
      } else if (!f.child->running()) {
        break;
      }
    }
    if (!f.bench_link) {
      r.verdict = Verdict::Crash;
      r.reason = "the firmware did not connect to " + url + (f.child->running() ? " within 10 s" : " (it exited)");
    }
  }
}

struct Progress {
  bool on;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  void show(const Scenario& s, SimTime t, const plant::Truth& truth) {
    if (!on || std::chrono::steady_clock::now() - last < 200ms) return;
    last = std::chrono::steady_clock::now();
    std::fprintf(stderr, "\r%s: %6.1f / %.0f s sim, collected %d, cleared %d   ", s.name.c_str(), t.toSeconds(),
                 s.duration.toSeconds(), truth.captured, truth.cleared);
  }
  void done() const {
    if (on) std::fprintf(stderr, "\r\033[K");
  }
};

void record(Trajectory& tr, const Observation& o, SimTime& next_sample, const std::optional<Eigen::Vector2d>& estimate,
            bool& serving) {
  for (const plant::PlantEvent& e : o.events)
    if (e.kind == plant::EventKind::BallCaptured) tr.captures.push_back(e.where);
  for (const DecodedFrame& d : o.from_firmware) {
    if (d.group != fwif::Group::MechCmd) continue;
    const bool now = servingCommand(d);
    if (now && !serving) tr.serve_starts.push_back(o.truth.chassis.pose.position);
    serving = now;
  }
  if (o.t < next_sample) return;
  next_sample = o.t + SimTime::ms(100);
  tr.truth.push_back(o.truth.chassis.pose.position);
  if (estimate) tr.estimate.push_back(*estimate);
}

}  // namespace

std::string_view toString(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "fail";
    case Verdict::Hang: return "hang";
    case Verdict::Crash: return "crash";
    case Verdict::Error: return "error";
  }
  return "error";
}

int exitStatus(Verdict v) { return v == Verdict::Pass ? 0 : (v == Verdict::Error ? 3 : 1); }

RunResult runScenario(const Scenario& s, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult r;
  if (!opt.out.empty()) std::filesystem::create_directories(opt.out);
  const fwif::Catalogue catalogue = fwif::Catalogue::robot();
  FirmwareEnd f;
  startFirmware(s, opt, f, r);
  std::unique_ptr<fwif::FrameLog> log;
  if (!opt.out.empty()) log = std::make_unique<fwif::FrameLog>(fwif::FrameLog::Paths{opt.out / "frames.log", {}, {}});
  auto checks = makeChecks(s.checks, catalogue, s.loop.plant);
  if (!f.bench_link) {  // the firmware never came
    for (auto& c : checks) r.checks.push_back(c->finish(SimTime::zero(), true));
    return r;
  }
  ClosedLoopDef def = s.loop;
  if (s.firmware.kind == FirmwareSpec::Kind::Exec && s.firmware.link.rfind("socketcan://", 0) == 0) {
    def.lockstep.first_sync_retry = std::chrono::milliseconds(100);  // until the firmware is listening
    def.lockstep.first_step_timeout = std::chrono::milliseconds(10000);
  }
  ClosedLoop loop(def, catalogue, *f.bench_link, f.in_process.get(), log.get());
  for (const plant::FloorBall& b : loop.plant().truth().floor) r.trajectory.balls_at_start.push_back(b.position);
  std::optional<Eigen::Vector2d> estimate;
  SimTime standby_since = SimTime::max();  // max: not standing by
  SimTime next_sample;
  bool serving = false;
  std::size_t windows_seen = 0;
  bool interrupted = false;
  Progress progress{opt.progress};
  LoopEnd end = LoopEnd::Reached;
  while (loop.plant().now() < s.duration) {
    bool stopped = false;
    end = loop.next(s.duration, stopped);
    if (!stopped) break;
    const StopRecord& stop = loop.lastStop();
    for (const DecodedFrame& d : stop.decoded) {
      if (d.group == fwif::Group::PoseEst) estimate = Eigen::Vector2d{d.values[0], d.values[1]};
      if (d.group == fwif::Group::FwState) {
        if (d.values[0] != kStateStandby) standby_since = SimTime::max();
        else if (standby_since == SimTime::max()) standby_since = stop.t;
      }
    }
    const Observation o{stop.t, loop.plant().truth(), stop.events, stop.decoded, stop.to_firmware.size(), stop.undecodable};
    for (auto& c : checks) c->observe(o);
    record(r.trajectory, o, next_sample, estimate, serving);
    while (windows_seen < loop.faults().windows().size()) {
      r.trajectory.fault_starts.push_back(loop.plant().truth().chassis.pose.position);
      ++windows_seen;
    }
    progress.show(s, stop.t, loop.plant().truth());
    if (end != LoopEnd::Reached) break;
    if (standby_since != SimTime::max() && stop.t - standby_since >= s.end_after_standby) break;
    if (opt.interrupted != nullptr && *opt.interrupted != 0) {
      interrupted = true;
      break;
    }
  }
  progress.done();
  r.reached = std::max(loop.lastReached(), SimTime::zero());  // min(): no step completed
  r.stops = loop.stops();
  const bool failed_firmware = end != LoopEnd::Reached;
  if (end == LoopEnd::FirmwareHang) {
    r.verdict = Verdict::Hang;
    r.reason = "the firmware stopped answering: no STEP_DONE within " +
               std::to_string(s.loop.lockstep.step_timeout.count()) + " ms after SYNC; last time reached " + formatSeconds(r.reached);
  } else if (end == LoopEnd::FirmwareGone) {
    r.verdict = Verdict::Crash;
    r.reason = "the firmware went away (link closed) after " + formatSeconds(r.reached);
  } else if (interrupted) {
    r.verdict = Verdict::Error;
    r.reason = "interrupted at " + formatSeconds(r.reached) + " (SIGINT/SIGTERM)";
  } else if (end == LoopEnd::LinkError) {
    r.verdict = Verdict::Error;
    r.reason = "the link failed (errno " + std::to_string(f.bench_link->stats().last_errno) + ")";
  }
  const SimTime at = loop.plant().now();
  for (auto& c : checks) r.checks.push_back(c->finish(at, failed_firmware));
  if (r.verdict == Verdict::Pass) {
    for (const CheckResult& c : r.checks)
      if (!c.passed) {
        r.verdict = Verdict::Fail;
        r.reason += (r.reason.empty() ? "failed: " : ", ") + c.name;
      }
    if (r.verdict == Verdict::Pass) r.reason = "all " + std::to_string(r.checks.size()) + " checks passed";
  }
  const plant::Truth& t = loop.plant().truth();
  r.fault_windows = loop.faults().windows();
  r.trajectory.final_position = t.chassis.pose.position;
  r.trajectory.final_heading = t.chassis.pose.heading;
  if (log && !log->flush()) {
    r.verdict = Verdict::Error;
    r.reason = "frames.log could not be written completely (disk full?)";
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace hil::bench
