#include "bench/campaign_report.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/report.hpp"
#include "common/text_file.hpp"

namespace hil::bench {
namespace {

bool failing(Outcome o) { return severity(o) >= severity(Outcome::Failed); }

}  // namespace

Outcome outcomeOf(const RunRecord& r) { return outcomeNamed(r.outcome).value_or(Outcome::Error); }

std::string campaignSummary(const std::vector<RunRecord>& runs) {
  std::map<std::string, std::array<int, kOutcomes>> table;
  for (const RunRecord& r : runs) ++table[r.fault_kind][static_cast<std::size_t>(outcomeOf(r))];
  std::ostringstream out;
  char b[256];
  std::snprintf(b, sizeof b, "%-32s", "fault");
  out << b;
  for (int o = 0; o < kOutcomes; ++o) {
    std::snprintf(b, sizeof b, "%9s", std::string(toString(static_cast<Outcome>(o))).c_str());
    out << b;
  }
  out << "\n";
  for (const auto& [kind, counts] : table) {
    std::snprintf(b, sizeof b, "%-32s", kind.c_str());
    out << b;
    for (const int c : counts) {
      std::snprintf(b, sizeof b, "%9d", c);
      out << b;
    }
    out << "\n";
  }
  return out.str();
}

std::string campaignJunit(const std::string& name, const std::vector<RunRecord>& runs) {
  int failures = 0;
  for (const RunRecord& r : runs) failures += failing(outcomeOf(r)) ? 1 : 0;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites tests=\"" << runs.size() << "\" failures=\"" << failures << "\">\n";
  x << "  <testsuite name=\"campaign." << xmlEscape(name) << "\" tests=\"" << runs.size() << "\" failures=\"" << failures << "\">\n";
  for (const RunRecord& r : runs) {
    x << "    <testcase classname=\"campaign." << xmlEscape(name) << "." << xmlEscape(r.scenario) << "\" name=\"" << xmlEscape(r.fault_set + "/seed" + std::to_string(r.seed))
      << "\" time=\"" << r.wall_s << "\">";
    if (failing(outcomeOf(r))) x << "<failure type=\"" << xmlEscape(r.outcome) << "\" message=\"" << xmlEscape(r.reason) << "\"/>";
    x << "<system-out>" << xmlEscape(r.outcome + ": " + r.reason) << "</system-out></testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

Comparison compareCampaigns(const std::vector<RunRecord>& a, const std::vector<RunRecord>& b, double tolerance) {
  Comparison c;
  std::map<std::string, const RunRecord*> by_id;
  for (const RunRecord& r : a) by_id[r.id] = &r;
  std::set<std::string> seen;
  for (const RunRecord& rb : b) {
    const auto it = by_id.find(rb.id);
    if (it == by_id.end()) {
      ++c.only_in_b;
      continue;
    }
    seen.insert(rb.id);
    ++c.compared;
    const RunRecord& ra = *it->second;
    const Outcome oa = outcomeOf(ra), ob = outcomeOf(rb);
    if (severity(ob) > severity(oa)) {
      c.regressions.push_back(rb.id + ": " + ra.outcome + " -> " + rb.outcome + " (" + rb.reason + ")");
      continue;
    }
    if (severity(ob) < severity(oa)) c.improvements.push_back(rb.id + ": " + ra.outcome + " -> " + rb.outcome);
    for (const std::string& d : degradations(rb.summary, ra.summary, tolerance)) c.regressions.push_back(rb.id + ": " + d);
  }
  c.only_in_a = static_cast<int>(a.size() - seen.size());
  return c;
}

}  // namespace hil::bench
