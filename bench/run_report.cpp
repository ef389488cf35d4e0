#include "bench/run_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "bench/version.hpp"
#include "common/text_file.hpp"

namespace hil::bench {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

OrderedJson checkJson(const CheckResult& c) {
  OrderedJson e = OrderedJson::array();
  for (const Evidence& ev : c.evidence) e.push_back({{"t_s", ev.t.toSeconds()}, {"what", ev.what}, {"frame", ev.frame}});
  OrderedJson m = OrderedJson::object();
  for (const auto& [k, v] : c.metrics) m[k] = v;
  return {{"name", c.name}, {"passed", c.passed()}, {"status", toString(c.status)}, {"budget", c.budget}, {"summary", c.summary}, {"evidence", e}, {"metrics", m}};
}

OrderedJson faultsJson(const std::vector<faults::AppliedWindow>& windows) {
  OrderedJson out = OrderedJson::array();
  for (const faults::AppliedWindow& w : windows)
    out.push_back({{"fault", w.fault}, {"opened_s", w.opened.toSeconds()},
                   {"closed_s", w.closed == SimTime::max() ? OrderedJson(nullptr) : OrderedJson(w.closed.toSeconds())}});
  return out;
}

// Typed access to one JSON object of a report; every miss names the file and the field.
struct Fields {
  const Json& j;
  const std::string& file;
  std::string at;  // "checks[2]." or ""

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ReportError(file + ": " + at + key + ": " + why);
  }
  const Json& get(const std::string& key, Json::value_t type, const char* expected) const {
    const auto it = j.find(key);
    if (it == j.end()) fail(key, "missing");
    const bool number_ok = type == Json::value_t::number_float && it->is_number();
    if (it->type() != type && !number_ok) fail(key, std::string("expected ") + expected);
    return *it;
  }
  std::string string(const std::string& key) const { return get(key, Json::value_t::string, "a string").get<std::string>(); }
  double number(const std::string& key) const { return get(key, Json::value_t::number_float, "a number").get<double>(); }
  bool boolean(const std::string& key) const { return get(key, Json::value_t::boolean, "true or false").get<bool>(); }
  const Json& object(const std::string& key) const { return get(key, Json::value_t::object, "an object"); }
  const Json& array(const std::string& key) const { return get(key, Json::value_t::array, "a list"); }
};

// The checks' pass/fail and metrics (NaN was written as null); returns the names of those that ran.
std::set<std::string> readChecks(const Fields& top, RunSummary& out) {
  std::set<std::string> ran;
  const Json& checks = top.array("checks");
  for (std::size_t i = 0; i < checks.size(); ++i) {
    if (!checks[i].is_object()) top.fail("checks[" + std::to_string(i) + "]", "expected an object");
    const Fields c{checks[i], top.file, "checks[" + std::to_string(i) + "]."};
    const std::string name = c.string("name");
    ran.insert(name);
    // A report from before `status` has `passed` only; an inconclusive check did not fail.
    const bool passed = c.boolean("passed");
    const bool failed = c.j.contains("status") ? c.string("status") == "failed" : !passed;
    if (failed) out.failed_checks.push_back(name);
    for (const auto& [k, v] : c.object("metrics").items()) {
      if (!v.is_number() && !v.is_null()) c.fail("metrics." + k, "expected a number");
      out.metrics[name + "." + k] = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
    }
  }
  return ran;
}

}  // namespace

double realTimeFactor(const RunResult& r) { return r.wall_seconds > 0.0 ? r.reached.toSeconds() / r.wall_seconds : 0.0; }

std::string hexHash(std::uint64_t v) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

std::string reportJson(const Scenario& s, const RunResult& r) {
  OrderedJson j;
  j["schema"] = std::string(kReportSchema);
  j["bench"] = {{"version", std::string(kBenchVersion)}, {"command", r.command}, {"started_utc", r.started_utc}};
  j["verdict"] = std::string(toString(r.verdict));
  j["reason"] = r.reason;
  j["scenario"] = {{"name", s.name}, {"description", s.description}, {"files", s.files}, {"hash", hexHash(s.hash)}};
  j["seed"] = s.loop.seed;
  j["firmware"] = {{"identity", r.firmware}, {"hash", hexHash(r.firmware_hash)}};
  j["catalogue"] = {{"dbc", r.dbc},
                    {"signal_map", r.signal_map},
                    {"strict", s.catalogue.strict},
                    {"hash", hexHash(r.catalogue_hash)},
                    {"warnings", r.dbc_warnings}};
  j["sim_time_s"] = r.reached.toSeconds();
  j["wall_time_s"] = r.wall_seconds;
  j["real_time_factor"] = realTimeFactor(r);
  j["timing"] = r.bench_timing ? "realtime" : "lockstep";
  if (!r.rechecked.empty()) j["rechecked_from"] = r.rechecked;  // hilbench check --log: judged again, offline
  j["lockstep_stops"] = r.stops;
  j["lockstep"] = {{"delivery", r.delivery}, {"time_marks", r.time_marks}};
  if (const auto& b = r.bench_timing)  // the bench's own lateness: what a realtime verdict rests on
    j["bench_timing"] = {{"steps", b->steps},
                         {"frames_sent", b->frames},
                         {"lateness_budget_us", b->budget.count()},
                         {"late_steps", b->late_steps},
                         {"missed_deadlines", b->missed},
                         {"step_lateness_us", {{"p50", b->step_p50_us}, {"p99", b->step_p99_us}, {"max", b->step_max_us}}},
                         {"frame_lateness_us", {{"p50", b->frame_p50_us}, {"p99", b->frame_p99_us}, {"max", b->frame_max_us}}},
                         {"work_per_step_us", {{"p50", b->work_p50_us}, {"p99", b->work_p99_us}, {"max", b->work_max_us}}},
                         {"scheduling", b->scheduling},
                         {"frames_before_start", b->before_start},
                         {"reset_before_start", b->reset_before_start}};
  if (r.nmea) j["gnss_nmea"] = {{"port", r.nmea->port}, {"sentences_written", r.nmea->written}, {"sentences_dropped", r.nmea->dropped},
                         {"sentences_damaged", r.nmea->damaged}};
  const fwif::TransportStats& l = r.link_stats;
  j["link"] = {{"url", r.link},
               {"frames_sent", l.sent},
               {"frames_received", l.received},
               {"bytes_sent", l.bytes_sent},  // serial lines only (slcan, cobs)
               {"bytes_received", l.bytes_received},
               {"protocol_errors", l.protocol_errors},
               {"send_failures", l.send_failures}};
  OrderedJson checks = OrderedJson::array(), metrics = OrderedJson::object();
  for (const CheckResult& c : r.checks) {
    checks.push_back(checkJson(c));
    for (const auto& [k, v] : c.metrics) metrics[c.name + "." + k] = v;
  }
  j["checks"] = checks;
  j["faults"] = faultsJson(r.fault_windows);
  j["metrics"] = metrics;
  return j.dump(2, ' ', false, OrderedJson::error_handler_t::replace) + "\n";
}

ReportedRun parseReport(std::string_view text, const std::string& name) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw ReportError(name + ": not JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw ReportError(name + ": expected a JSON object");
  const Fields top{j, name, ""};
  if (top.string("schema") != kReportSchema) top.fail("schema", "expected " + std::string(kReportSchema));
  ReportedRun out;
  const std::string verdict = top.string("verdict");
  const std::optional<Verdict> v = verdictNamed(verdict);
  if (!v) top.fail("verdict", "unknown verdict '" + verdict + "'");
  out.summary.verdict = *v;
  out.reason = top.string("reason");
  const Fields fw{top.object("firmware"), name, "firmware."};
  out.firmware = fw.string("identity");
  out.firmware_hash = fw.string("hash");
  const Fields cat{top.object("catalogue"), name, "catalogue."};
  out.catalogue = cat.string("dbc") + " + " + cat.string("signal_map");
  out.catalogue_hash = cat.string("hash");
  cat.boolean("strict");
  for (const Json& w : cat.array("warnings")) {
    if (!w.is_string()) cat.fail("warnings", "expected a list of strings");
    out.dbc_warnings.push_back(w.get<std::string>());
  }
  out.sim_s = top.number("sim_time_s");
  const std::set<std::string> ran = readChecks(top, out.summary);
  for (const ComparedMetric& c : comparedMetrics())
    if (ran.count(std::string(c.key.check)) && !out.summary.metrics.count(c.key.path()))
      throw ReportError(name + ": check '" + std::string(c.key.check) + "' ran without its metric '" + std::string(c.key.name) +
                        "', which campaigns compare with the golden run");
  return out;
}

ReportedRun readReport(const std::filesystem::path& path) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw ReportError(path.string() + ": cannot read");
  return parseReport(*text, path.string());
}

}  // namespace hil::bench
