#include "bench/run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "bench/closed_loop.hpp"
#include "bench/firmware_attachment.hpp"
#include "bench/nmea_output.hpp"
#include "bench/taps/end_conditions.hpp"
#include "bench/taps/frame_log_tap.hpp"
#include "bench/taps/progress_tap.hpp"
#include "bench/taps/signal_tap.hpp"
#include "bench/truth_log.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"
#include "firmware_iface/frame_log.hpp"

namespace hil::bench {
namespace {

// The verdict of a run that did not reach its end as planned; Pass when it did.
Verdict loopVerdict(LoopEnd end, bool interrupted, const Scenario& s, SimTime reached, const fwif::Transport& link,
                    const fwif::LockstepBench& lockstep, std::string& reason) {
  switch (end) {
    case LoopEnd::FirmwareHang:
      reason = s.loop.timing == Timing::Realtime
                   ? "the firmware fell silent: no frame for " + formatSeconds(s.loop.realtime.silence_timeout)
                   : "the firmware stopped answering: no STEP_DONE within " + std::to_string(s.loop.lockstep.step_timeout.count()) +
                         " ms after SYNC";
      reason += "; last time reached " + formatSeconds(reached);
      if (lockstep.staleStepDones() > 0)  // it did answer, for other times
        reason += "; it sent " + std::to_string(lockstep.staleStepDones()) + " STEP_DONE for other times, the last for " +
                  std::to_string(lockstep.lastStaleTime()) + " us";
      return Verdict::Hang;
    case LoopEnd::FirmwareGone: reason = "the firmware went away (link closed) after " + formatSeconds(reached); return Verdict::Crash;
    case LoopEnd::LinkError: reason = "the link failed (errno " + std::to_string(link.stats().last_errno) + ")"; return Verdict::Error;
    case LoopEnd::Reached: case LoopEnd::Ended: break;
  }
  if (interrupted) {
    reason = "interrupted at " + formatSeconds(reached) + " (SIGINT/SIGTERM)";
    return Verdict::Error;
  }
  return Verdict::Pass;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The delivery the run ended in, and why: the scenario forced it or the firmware declared it.
std::string describeDelivery(const fwif::LockstepBench& l) {
  const std::string mode = l.latched() ? "latched" : "exact";
  const std::optional<fwif::Delivery> d = l.declared();
  const std::string declared = d ? "the firmware declared " + std::string(fwif::deliveryNames()[static_cast<std::size_t>(*d)])
                                 : "the firmware declared none";
  if (l.options().delivery != fwif::Delivery::Declared) return mode + " (forced; " + declared + ")";
  return mode + " (" + declared + ")";
}

// The GNSS's NMEA port and its writer (at the loop's boundaries, after the faults), when the
// scenario asks for one; its path goes to stderr at once, so a reader can open it before the
// first fix.
struct NmeaOutput {
  std::optional<NmeaPort> port;
  std::optional<NmeaWriter> writer;
  NmeaOutput(const ClosedLoopDef& def, const fwif::Catalogue& catalogue, faults::Boundaries& boundaries) {
    const sensors::GnssDef& gnss = def.sensors.gnss;
    if (gnss.nmea_port.empty()) return;
    NmeaWriterDef w{{}, gnss.nmea_only, gnss.nmea_velocity_noise};
    for (const std::string& n : gnss.nmea_sentences) w.sentences.push_back(*nmeaSentenceNamed(n));  // validated
    try {
      port.emplace(NmeaPort::open(gnss.nmea_port, gnss.nmea_baud));
    } catch (const std::runtime_error& e) {  // a missing, busy or unusable device: the scenario cannot run
      throw ConfigError("sensors.gnss.nmea_port", e.what());
    }
    std::fprintf(stderr, "GNSS NMEA on %s\n", port->path().c_str());
    writer.emplace(catalogue, std::move(w), *port, boundaries, Rng::stream(def.seed, "gnss.nmea"));
    boundaries.plant_step.push_back(&*writer);
    boundaries.frame_to_firmware.push_back(&*writer);
  }
};

}  // namespace

void judgeChecks(RunResult& r) {
  std::string failed, inconclusive, not_judged;
  std::size_t judged = 0;
  const auto add = [](std::string& list, const std::string& name) { list += (list.empty() ? "" : ", ") + name; };
  for (const CheckResult& c : r.checks) {
    if (c.failed()) add(failed, c.name);
    if (c.status == CheckStatus::Inconclusive) add(inconclusive, c.name);
    if (c.status == CheckStatus::NotJudged) add(not_judged, c.name);
    else ++judged;
  }
  const std::string unjudged = not_judged.empty() ? "" : "; not judged: " + not_judged;
  if (!failed.empty()) {
    r.verdict = Verdict::Fail;
    r.reason = "failed: " + failed + (inconclusive.empty() ? "" : "; inconclusive: " + inconclusive) + unjudged;
  } else if (!inconclusive.empty()) {
    r.verdict = Verdict::Inconclusive;
    r.reason = "inconclusive (the bench was late): " + inconclusive + unjudged;
  } else if (!not_judged.empty()) {
    r.reason = "all " + std::to_string(judged) + " judged checks passed" + unjudged;
  } else {
    r.reason = "all " + std::to_string(r.checks.size()) + " checks passed";
  }
}

RunResult runScenario(const Scenario& s, const RunOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  using Kind = FirmwareSpec::Kind;
  const bool own_clock = s.firmware.kind == Kind::Exec || s.firmware.kind == Kind::Board;
  if (s.loop.timing == Timing::Realtime && !own_clock)  // checked here: --firmware may set it
    throw ConfigError("timing", "realtime needs a firmware on its own clock (exec:PROGRAM, e.g. hil_fw_host --free-running, or a "
                                "board on its link); the in-process reference and the QEMU image run in lockstep only");
  if (s.firmware.kind == Kind::Board && s.loop.timing != Timing::Realtime)
    throw ConfigError("timing", "a board keeps its own time: run it with timing: realtime (--realtime)");
  RunResult r;
  if (!opt.out.empty()) createDirectories(opt.out);
  LoadedCatalogue loaded = loadCatalogue(s.catalogue);
  const fwif::Catalogue& catalogue = loaded.catalogue;
  r.dbc = loaded.dbc;
  r.signal_map = loaded.signal_map;
  r.catalogue_hash = loaded.hash;
  r.dbc_warnings = std::move(loaded.warnings);
  AttachedFirmware firmware(s.firmware, opt.out, opt.interrupted);
  r.firmware = firmware.identity();
  r.firmware_hash = firmware.hash();
  std::optional<fwif::FrameLog> log;
  std::optional<TruthLogWriter> truth_log;  // what `hilbench check --log` needs besides the frames
  if (!opt.out.empty()) {
    const auto file = [&](bool wanted, const char* name) { return wanted ? opt.out / name : std::filesystem::path(); };
    const auto now = std::chrono::system_clock::now().time_since_epoch();  // the logs' absolute start
    log.emplace(fwif::FrameLog::Paths{opt.out / "frames.log", file(opt.logs.candump_wall, "frames.wall.log"),
                                      file(opt.logs.pcapng, "frames.pcapng"), file(opt.logs.asc, "frames.asc"),
                                      std::chrono::duration_cast<std::chrono::microseconds>(now).count()});
    truth_log.emplace(opt.out / "truth.bin");
  }
  std::vector<std::unique_ptr<Check>> checks = s.checks.make({catalogue, s.loop.plant, s.loop.sensors});
  if (!firmware.connected()) {  // the firmware's failure, or an interrupt during the wait (no crash)
    r.verdict = firmware.interrupted() ? Verdict::Error : Verdict::Crash;
    r.reason = firmware.failure();
    for (auto& c : checks) r.checks.push_back(c->finish(SimTime::zero(), true));
    if (truth_log) truth_log->finish({SimTime::zero(), SimTime::zero(), true, r.verdict, r.reason, {}, {}, {}});
    return r;
  }
  ClosedLoopDef def = s.loop;
  firmware.adjust(def.lockstep);
  ClosedLoop loop(def, catalogue, firmware.link(), firmware.inProcess());

  std::optional<FrameLogTap> log_tap;
  if (log) loop.addTap(log_tap.emplace(*log));
  for (auto& c : checks) loop.addTap(*c);
  if (truth_log) loop.addTap(*truth_log);
  TrajectoryTap trajectory(loop.plant().truth(), loop.faults().windows());
  loop.addTap(trajectory);
  std::optional<SignalTap> signals;
  if (!opt.out.empty() && opt.record != RecordFormats::None)
    loop.addTap(signals.emplace(catalogue, SignalTapDef{.keep_frames = wantsMcap(opt.record)}));
  std::optional<ProgressTap> progress;
  if (opt.progress) loop.addTap(progress.emplace(s.name, s.duration));
  NmeaOutput nmea(def, catalogue, loop.boundaries());
  StandbyEnd standby(s.end_after_standby);
  InterruptEnd interrupt(opt.interrupted);
  loop.addTap(standby);
  loop.addTap(interrupt);

  const LoopEnd end = loop.runUntil(s.duration);
  progress.reset();
  r.reached = std::max(loop.lastReached(), SimTime::zero());  // min(): no step completed
  r.stops = loop.stops();
  r.delivery = loop.realtime() ? "none (realtime)" : describeDelivery(loop.lockstep());
  if (loop.pacer() != nullptr) r.bench_timing = loop.pacer()->timing();
  r.time_marks = loop.lockstep().timeMarks();
  r.link = firmware.link().url();
  r.link_stats = firmware.link().stats();
  const bool interrupted = interrupt.endsRun() && !standby.endsRun();
  r.verdict = loopVerdict(end, interrupted, s, r.reached, firmware.link(), loop.lockstep(), r.reason);
  if (end == LoopEnd::FirmwareGone || end == LoopEnd::FirmwareHang || end == LoopEnd::LinkError)
    if (const std::string note = firmware.exitNote(); !note.empty()) r.reason += "; " + note;
  const bool failed_firmware = end != LoopEnd::Reached && end != LoopEnd::Ended;
  for (auto& c : checks) r.checks.push_back(c->finish(loop.plant().now(), failed_firmware));
  const bool truth_written =
      !truth_log || truth_log->finish({loop.plant().now(), r.reached, failed_firmware, r.verdict, r.reason, loop.plant().truth(),
                                       loop.faults().windows(), loop.pacer() ? loop.pacer()->lateness().spans() : std::vector<BenchLateness::Span>{}});
  if (r.verdict == Verdict::Pass) judgeChecks(r);
  r.fault_windows = loop.faults().windows();
  r.trajectory = trajectory.finish(loop.plant().truth());
  if (signals) {
    r.record = opt.record;
    r.signals = signals->take();
  }
  if (nmea.writer) r.nmea = {nmea.port->path(), nmea.writer->written(), nmea.writer->dropped(), nmea.writer->damaged()};
  if (log && !log->flush()) {
    r.verdict = Verdict::Error;
    r.reason = "frames.log could not be written completely (disk full?)";
  }
  if (!truth_written) {
    r.verdict = Verdict::Error;
    r.reason = "truth.bin could not be written completely (disk full?)";
  }
  r.wall_seconds = secondsSince(wall_start);
  return r;
}

}  // namespace hil::bench
