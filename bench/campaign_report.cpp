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

Outcome outcomeOf(const RunRecord& r) { return outcomeNamed(r.outcome).value_or(Outcome::Error); }
bool failing(Outcome o) { return severity(o) >= severity(Outcome::Failed); }

const char* colour(Outcome o) {
  static const char* kColours[kOutcomes] = {"#b7e1a1", "#f3e59a", "#f5b26b", "#e8685a", "#b28dd6", "#8a6bbd", "#999999"};
  return kColours[static_cast<int>(o)];
}

}  // namespace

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

void writeCampaignHtml(const std::string& name, const std::vector<RunRecord>& runs, const std::filesystem::path& dir) {
  createDirectories(dir);
  std::set<std::string> scenarios, sets;
  std::map<std::pair<std::string, std::string>, Outcome> worst;
  for (const RunRecord& r : runs) {
    scenarios.insert(r.scenario);
    sets.insert(r.fault_set);
    auto [it, fresh] = worst.try_emplace({r.fault_set, r.scenario}, outcomeOf(r));
    if (!fresh && severity(outcomeOf(r)) > severity(it->second)) it->second = outcomeOf(r);
  }
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>hilbench campaign " << xmlEscape(name) << "</title><style>"
    << "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
    << "th{background:#eee}td.k{text-align:left}</style></head><body>\n<h1>Campaign " << xmlEscape(name) << "</h1>\n<p>" << runs.size()
    << " runs.</p>\n<h2>Outcomes per fault</h2>\n<pre>" << xmlEscape(campaignSummary(runs)) << "</pre>\n";
  h << "<h2>Worst outcome per fault set and scenario</h2>\n<table><tr><th>fault set</th>";
  for (const std::string& s : scenarios) h << "<th>" << xmlEscape(s) << "</th>";
  h << "</tr>\n";
  for (const std::string& f : sets) {
    h << "<tr><td class=\"k\">" << xmlEscape(f) << "</td>";
    for (const std::string& s : scenarios) {
      const auto it = worst.find({f, s});
      if (it == worst.end()) h << "<td></td>";
      else h << "<td style=\"background:" << colour(it->second) << "\">" << toString(it->second) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n<h2>Worst runs</h2>\n<ol>\n";
  std::vector<const RunRecord*> sorted;
  for (const RunRecord& r : runs) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const RunRecord* a, const RunRecord* b) { return severity(outcomeOf(*a)) > severity(outcomeOf(*b)); });
  for (std::size_t i = 0; i < sorted.size() && i < 20 && severity(outcomeOf(*sorted[i])) > 0; ++i) {
    const RunRecord& r = *sorted[i];
    const std::string png = std::filesystem::relative(std::filesystem::path(r.report_dir) / "trajectory.png", dir).string();
    h << "<li><b>" << xmlEscape(r.outcome) << "</b> " << xmlEscape(r.id) << ": " << xmlEscape(r.reason) << "<br><a href=\"" << xmlEscape(png) << "\"><img src=\""
      << xmlEscape(png) << "\" width=\"320\"></a></li>\n";
  }
  h << "</ol></body></html>\n";
  std::ofstream out(dir / "index.html");
  out << h.str();
  if (!out.flush()) throw std::runtime_error((dir / "index.html").string() + ": cannot write");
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
