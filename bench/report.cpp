#include "bench/report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench/run_recording.hpp"
#include "bench/run_report.hpp"
#include "bench/trajectory_picture.hpp"
#include "common/text_file.hpp"

namespace hil::bench {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // XML 1.0 forbids most control characters even escaped.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

std::string junitXml(const Scenario& s, const RunResult& r) {
  int failures = r.verdict == Verdict::Hang || r.verdict == Verdict::Crash ? 1 : 0;
  const int errors = r.verdict == Verdict::Error ? 1 : 0;
  int skipped = 0;
  for (const CheckResult& c : r.checks) {
    failures += c.failed() ? 1 : 0;
    skipped += c.status == CheckStatus::Inconclusive || c.status == CheckStatus::NotJudged ? 1 : 0;
  }
  std::ostringstream x;
  const std::string suite = "hilbench." + s.name;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites tests=\"" << r.checks.size() + 1 << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\""
    << skipped << "\">\n";
  x << "  <testsuite name=\"" << xmlEscape(suite) << "\" tests=\"" << r.checks.size() + 1 << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" skipped=\"" << skipped << "\" time=\"" << r.wall_seconds << "\">\n";
  x << "    <properties><property name=\"seed\" value=\"" << s.loop.seed << "\"/><property name=\"scenario_hash\" value=\""
    << hexHash(s.hash) << "\"/><property name=\"firmware\" value=\"" << xmlEscape(r.firmware) << "\"/></properties>\n";
  x << "    <testcase classname=\"" << xmlEscape(suite) << "\" name=\"firmware_alive\">";
  if (r.verdict == Verdict::Hang || r.verdict == Verdict::Crash)
    x << "<failure type=\"" << toString(r.verdict) << "\" message=\"" << xmlEscape(r.reason) << "\"/>";
  if (r.verdict == Verdict::Error) x << "<error message=\"" << xmlEscape(r.reason) << "\"/>";
  x << "</testcase>\n";
  for (const CheckResult& c : r.checks) {
    x << "    <testcase classname=\"" << xmlEscape(suite) << "\" name=\"" << xmlEscape(c.name) << "\">";
    if (!c.passed()) {  // failed; inconclusive or not judged: JUnit's skipped, with the reason
      const char* tag = c.failed() ? "failure" : "skipped";
      const std::string message = c.status == CheckStatus::Inconclusive ? "inconclusive: the bench was late; " + c.summary : c.summary;
      x << "<" << tag << " message=\"" << xmlEscape(message) << "\">" << xmlEscape("budget: " + c.budget) << "\n";
      for (const Evidence& e : c.evidence)
        x << xmlEscape(formatSeconds(e.t) + ": " + e.what + (e.frame.empty() ? "" : " [" + e.frame + "]")) << "\n";
      x << "</" << tag << ">";
    }
    x << "<system-out>" << xmlEscape(c.summary) << "</system-out></testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

std::string verdictTable(const Scenario& s, const RunResult& r) {
  std::ostringstream t;
  char b[256];
  const double rtf = realTimeFactor(r);
  std::snprintf(b, sizeof b, rtf < 10 ? "%s (seed %llu): %.1f s simulated in %.2f s wall (%.2fx)\n"
                                      : "%s (seed %llu): %.1f s simulated in %.2f s wall (%.0fx)\n",
                s.name.c_str(), static_cast<unsigned long long>(s.loop.seed), r.reached.toSeconds(), r.wall_seconds, rtf);
  t << b;
  if (!r.rechecked.empty()) {
    t << "  rechecked offline, " << r.stops << " stops, from " << r.rechecked << "\n";
  } else if (const auto& bt = r.bench_timing) {
    std::snprintf(b, sizeof b,
                  "  realtime: bench lateness p50 %.0f / p99 %.0f / max %.0f us (own work per step p99 %.0f / max %.0f us); %llu of %llu "
                  "steps over the %.0f us budget, %llu deadlines missed; %s\n",
                  bt->step_p50_us, bt->step_p99_us, bt->step_max_us, bt->work_p99_us, bt->work_max_us,
                  static_cast<unsigned long long>(bt->late_steps),
                  static_cast<unsigned long long>(bt->steps), static_cast<double>(bt->budget.count()),
                  static_cast<unsigned long long>(bt->missed), bt->scheduling.c_str());
    t << b;
  } else {
    std::snprintf(b, sizeof b, "  lockstep %s, %llu stops (%.0f per simulated s)\n", r.delivery.c_str(),
                  static_cast<unsigned long long>(r.stops), r.reached.toSeconds() > 0 ? static_cast<double>(r.stops) / r.reached.toSeconds() : 0.0);
    t << b;
  }
  if (r.link_stats.bytes_sent > 0 && r.reached.toSeconds() > 0) {  // a serial line: its bytes bound an emulated run
    const double per_s = 1e-3 / r.reached.toSeconds();
    std::snprintf(b, sizeof b, "  link %s: %.1f KB sent, %.1f KB received per simulated s, %llu protocol errors\n", r.link.c_str(),
                  static_cast<double>(r.link_stats.bytes_sent) * per_s, static_cast<double>(r.link_stats.bytes_received) * per_s,
                  static_cast<unsigned long long>(r.link_stats.protocol_errors));
    t << b;
  }
  if (!s.catalogue.dbc.empty() || !r.dbc_warnings.empty()) {
    t << "  catalogue " << r.dbc << " + " << r.signal_map << ", " << r.dbc_warnings.size() << " tolerated irregularities\n";
    for (const std::string& w : r.dbc_warnings) t << "              " << w << "\n";
  }
  for (const CheckResult& c : r.checks) {
    const char* status = c.passed() ? "ok" : c.failed() ? "FAIL" : c.status == CheckStatus::NotJudged ? "--" : "INCONCLUSIVE";
    std::snprintf(b, sizeof b, "  %-4s %-10s ", status, c.name.c_str());
    t << b << c.summary << "\n";
    for (const Evidence& e : c.evidence) t << "              " << formatSeconds(e.t) << ": " << e.what << (e.frame.empty() ? "" : "  [" + e.frame + "]") << "\n";
  }
  for (const faults::AppliedWindow& w : r.fault_windows)
    t << "  fault " << w.fault << " from " << formatSeconds(w.opened) << (w.closed == SimTime::max() ? " to the end" : " to " + formatSeconds(w.closed)) << "\n";
  t << "verdict: " << toString(r.verdict) << " — " << r.reason << "\n";
  return t.str();
}

void writeReports(const Scenario& s, const RunResult& r, const std::filesystem::path& dir) {
  createDirectories(dir);
  writeTextFile(dir / "report.json", reportJson(s, r));
  writeTextFile(dir / "junit.xml", junitXml(s, r));
  drawTrajectory(s.loop.plant, r.trajectory, dir / "trajectory.png");
  if (r.signals && wantsCsv(r.record)) writeTextFile(dir / "signals.csv", signalsCsv(*r.signals, r.fault_windows));
  if (r.signals && wantsMcap(r.record)) writeTextFile(dir / "run.mcap", runMcap(*r.signals, r, s.loop.plant));
}

}  // namespace hil::bench
