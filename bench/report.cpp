#include "bench/report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/trajectory_picture.hpp"

namespace hil::bench {
namespace {

std::string hex(std::uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}


void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(p.string() + ": cannot write");
}

double rtf(const RunResult& r) { return r.wall_seconds > 0.0 ? r.reached.toSeconds() / r.wall_seconds : 0.0; }

}  // namespace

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

std::string reportJson(const Scenario& s, const RunResult& r) {
  nlohmann::ordered_json j;
  j["schema"] = "hilbench.report/1";
  j["verdict"] = std::string(toString(r.verdict));
  j["reason"] = r.reason;
  j["scenario"] = {{"name", s.name}, {"description", s.description}, {"files", s.files}, {"hash", hex(s.hash)}};
  j["seed"] = s.loop.seed;
  j["firmware"] = {{"identity", r.firmware}, {"hash", hex(r.firmware_hash)}};
  j["sim_time_s"] = r.reached.toSeconds();
  j["wall_time_s"] = r.wall_seconds;
  j["real_time_factor"] = rtf(r);
  j["lockstep_stops"] = r.stops;
  nlohmann::ordered_json checks = nlohmann::ordered_json::array(), metrics = nlohmann::ordered_json::object();
  for (const CheckResult& c : r.checks) {
    nlohmann::ordered_json e = nlohmann::ordered_json::array();
    for (const Evidence& ev : c.evidence) e.push_back({{"t_s", ev.t.toSeconds()}, {"what", ev.what}, {"frame", ev.frame}});
    nlohmann::ordered_json m = nlohmann::ordered_json::object();
    for (const auto& [k, v] : c.metrics) {
      m[k] = v;
      metrics[c.name + "." + k] = v;
    }
    checks.push_back({{"name", c.name}, {"passed", c.passed}, {"budget", c.budget}, {"summary", c.summary}, {"evidence", e}, {"metrics", m}});
  }
  j["checks"] = checks;
  nlohmann::ordered_json faults = nlohmann::ordered_json::array();
  for (const faults::AppliedWindow& w : r.fault_windows)
    faults.push_back({{"fault", w.fault}, {"opened_s", w.opened.toSeconds()},
                      {"closed_s", w.closed == SimTime::max() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(w.closed.toSeconds())}});
  j["faults"] = faults;
  j["metrics"] = metrics;
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string junitXml(const Scenario& s, const RunResult& r) {
  int failures = r.verdict == Verdict::Hang || r.verdict == Verdict::Crash ? 1 : 0;
  const int errors = r.verdict == Verdict::Error ? 1 : 0;
  for (const CheckResult& c : r.checks) failures += c.passed ? 0 : 1;
  std::ostringstream x;
  const std::string suite = "hilbench." + s.name;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites tests=\"" << r.checks.size() + 1 << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n";
  x << "  <testsuite name=\"" << xmlEscape(suite) << "\" tests=\"" << r.checks.size() + 1 << "\" failures=\"" << failures
    << "\" errors=\"" << errors << "\" time=\"" << r.wall_seconds << "\">\n";
  x << "    <properties><property name=\"seed\" value=\"" << s.loop.seed << "\"/><property name=\"scenario_hash\" value=\""
    << hex(s.hash) << "\"/><property name=\"firmware\" value=\"" << xmlEscape(r.firmware) << "\"/></properties>\n";
  x << "    <testcase classname=\"" << xmlEscape(suite) << "\" name=\"firmware_alive\">";
  if (r.verdict == Verdict::Hang || r.verdict == Verdict::Crash)
    x << "<failure type=\"" << toString(r.verdict) << "\" message=\"" << xmlEscape(r.reason) << "\"/>";
  if (r.verdict == Verdict::Error) x << "<error message=\"" << xmlEscape(r.reason) << "\"/>";
  x << "</testcase>\n";
  for (const CheckResult& c : r.checks) {
    x << "    <testcase classname=\"" << xmlEscape(suite) << "\" name=\"" << xmlEscape(c.name) << "\">";
    if (!c.passed) {
      x << "<failure message=\"" << xmlEscape(c.summary) << "\">" << xmlEscape("budget: " + c.budget) << "\n";
      for (const Evidence& e : c.evidence)
        x << xmlEscape(formatSeconds(e.t) + ": " + e.what + (e.frame.empty() ? "" : " [" + e.frame + "]")) << "\n";
      x << "</failure>";
    }
    x << "<system-out>" << xmlEscape(c.summary) << "</system-out></testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

std::string verdictTable(const Scenario& s, const RunResult& r) {
  std::ostringstream t;
  char b[256];
  std::snprintf(b, sizeof b, "%s (seed %llu): %.1f s simulated in %.2f s wall (%.0fx)\n", s.name.c_str(),
                static_cast<unsigned long long>(s.loop.seed), r.reached.toSeconds(), r.wall_seconds, rtf(r));
  t << b;
  for (const CheckResult& c : r.checks) {
    std::snprintf(b, sizeof b, "  %-4s %-10s ", c.passed ? "ok" : "FAIL", c.name.c_str());
    t << b << c.summary << "\n";
    for (const Evidence& e : c.evidence) t << "              " << formatSeconds(e.t) << ": " << e.what << (e.frame.empty() ? "" : "  [" + e.frame + "]") << "\n";
  }
  for (const faults::AppliedWindow& w : r.fault_windows)
    t << "  fault " << w.fault << " from " << formatSeconds(w.opened) << (w.closed == SimTime::max() ? " to the end" : " to " + formatSeconds(w.closed)) << "\n";
  t << "verdict: " << toString(r.verdict) << " — " << r.reason << "\n";
  return t.str();
}

void writeReports(const Scenario& s, const RunResult& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  writeFile(dir / "report.json", reportJson(s, r));
  writeFile(dir / "junit.xml", junitXml(s, r));
  drawTrajectory(s.loop.plant, r.trajectory, dir / "trajectory.png");
}

}  // namespace hil::bench
