#include "bench/campaign_page.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/campaign_report.hpp"
#include "bench/report.hpp"
#include "common/text_file.hpp"

namespace hil::bench {
namespace {

const char* colour(Outcome o) {
  static const char* kColours[kOutcomes] = {"#b7e1a1", "#f3e59a", "#f5b26b", "#e8685a", "#b28dd6", "#8a6bbd", "#999999"};
  return kColours[static_cast<int>(o)];
}

// A run id as a file name in the page's folder.
std::string fileName(std::string id) {
  for (char& c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '_';
  return id;
}

// The failed checks' first evidence lines in a run's report.json; empty when it has none or
// cannot be read (a run that crashed before writing it).
std::string firstEvidence(const std::filesystem::path& report) {
  const std::optional<std::string> text = readTextFile(report);
  if (!text) return "";
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object() || !j.contains("checks") || !j["checks"].is_array()) return "";
  std::string out;
  for (const nlohmann::json& c : j["checks"]) {
    if (c.value("status", "") != "failed") continue;
    const nlohmann::json& ev = c.value("evidence", nlohmann::json::array());
    out += (out.empty() ? "" : "; ") + c.value("name", std::string("?"));
    for (std::size_t i = 0; i < ev.size() && i < 2; ++i) {
      char at[32];
      std::snprintf(at, sizeof at, "%.3f s", ev[i].value("t_s", 0.0));
      out += std::string(i ? ", " : ": ") + at + " " + ev[i].value("what", std::string());
    }
  }
  return out;
}

std::string link(const std::filesystem::path& target, const std::filesystem::path& from, const char* text) {
  if (!std::filesystem::exists(target)) return "";
  return " <a href=\"" + xmlEscape(std::filesystem::relative(target, from).string()) + "\">" + text + "</a>";
}

}  // namespace

bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      const std::string x = a.substr(i, ie - i), y = b.substr(j, je - j);
      const std::string xs = x.substr(std::min(x.find_first_not_of('0'), x.size() - 1)), ys = y.substr(std::min(y.find_first_not_of('0'), y.size() - 1));
      if (xs.size() != ys.size()) return xs.size() < ys.size();
      if (xs != ys) return xs < ys;
      i = ie, j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string outcomeWhy(const RunRecord& r, const RunRecord* golden, double tolerance) {
  const Outcome o = outcomeOf(r);
  if (o == Outcome::Masked) return golden == nullptr ? "the golden run" : "as the golden run, within " + std::to_string(int(tolerance * 100)) + " %";
  if (o == Outcome::Degraded && golden != nullptr) {
    std::string out;
    for (const std::string& d : degradations(r.summary, golden->summary, tolerance)) out += (out.empty() ? "" : "; ") + d;
    return out.empty() ? r.reason : out;
  }
  const std::string evidence = firstEvidence(std::filesystem::path(r.report_dir) / "report.json");
  return evidence.empty() ? r.reason : r.reason + " — " + evidence;
}

void writeCampaignHtml(const std::string& name, const std::vector<RunRecord>& runs, double tolerance, const std::filesystem::path& dir) {
  createDirectories(dir / "runs");
  std::set<std::string> scenarios;
  std::set<std::string, decltype(&naturalLess)> sets(&naturalLess);
  std::map<std::pair<std::string, std::string>, Outcome> worst;
  std::map<std::pair<std::string, std::uint64_t>, const RunRecord*> golden;
  for (const RunRecord& r : runs) {
    scenarios.insert(r.scenario);
    sets.insert(r.fault_set);
    auto [it, fresh] = worst.try_emplace({r.fault_set, r.scenario}, outcomeOf(r));
    if (!fresh && severity(outcomeOf(r)) > severity(it->second)) it->second = outcomeOf(r);
    if (r.fault_set == "none") golden[{r.scenario, r.seed}] = &r;
  }
  const auto goldenOf = [&](const RunRecord& r) {
    const auto it = golden.find({r.scenario, r.seed});
    return it == golden.end() || it->second == &r ? nullptr : it->second;
  };
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>hilbench campaign " << xmlEscape(name) << "</title><style>"
    << "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
    << "th{background:#eee}td.k{text-align:left}td.why{text-align:left;max-width:60em}</style></head><body>\n<h1>Campaign "
    << xmlEscape(name) << "</h1>\n<p>" << runs.size() << " runs; a run is judged against the golden run of its scenario and seed, "
    << "its metrics within " << int(tolerance * 100) << " % of the golden run's.</p>\n<h2>Outcomes per fault</h2>\n<pre>"
    << xmlEscape(campaignSummary(runs)) << "</pre>\n";
  h << "<h2 id=\"heatmap\">Worst outcome per fault set and scenario</h2>\n<table><tr><th>fault set</th>";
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
  std::vector<const RunRecord*> sorted;
  for (const RunRecord& r : runs)
    if (outcomeOf(r) != Outcome::Masked) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const RunRecord* a, const RunRecord* b) { return severity(outcomeOf(*a)) > severity(outcomeOf(*b)); });
  h << "</table>\n<h2 id=\"runs\">Runs not masked, worst first</h2>\n<table><tr><th>outcome</th><th>run</th><th>why</th><th>files</th></tr>\n";
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const RunRecord& r = *sorted[i];
    const std::filesystem::path run_dir(r.report_dir);
    const std::string file = fileName(r.id);
    std::string files;
    if (std::filesystem::exists(run_dir / "report.json")) {  // copied: the page stands alone
      std::filesystem::copy_file(run_dir / "report.json", dir / "runs" / (file + ".json"), std::filesystem::copy_options::overwrite_existing);
      files += " <a href=\"runs/" + xmlEscape(file) + ".json\">report.json</a>";
    }
    files += link(run_dir / "signals.csv", dir, "signals.csv") + link(run_dir / "frames.log", dir, "frames.log");
    h << "<tr id=\"" << xmlEscape(file) << "\"><td style=\"background:" << colour(outcomeOf(r)) << "\">" << xmlEscape(r.outcome)
      << "</td><td class=\"k\">" << xmlEscape(r.id) << "</td><td class=\"why\">" << xmlEscape(outcomeWhy(r, goldenOf(r), tolerance))
      << "</td><td class=\"k\">" << files << "</td></tr>\n";
  }
  h << "</table>\n<h2>The worst runs</h2>\n";
  for (std::size_t i = 0; i < sorted.size() && i < 20 && severity(outcomeOf(*sorted[i])) > 0; ++i) {
    const RunRecord& r = *sorted[i];
    const std::filesystem::path png = std::filesystem::path(r.report_dir) / "trajectory.png";
    if (!std::filesystem::exists(png)) continue;
    const std::string copy = "runs/" + fileName(r.id) + ".png";
    std::filesystem::copy_file(png, dir / copy, std::filesystem::copy_options::overwrite_existing);
    h << "<figure style=\"display:inline-block\"><a href=\"" << xmlEscape(copy) << "\"><img src=\"" << xmlEscape(copy)
      << "\" width=\"480\" alt=\"" << xmlEscape(r.id) << "\"></a><figcaption><b>" << xmlEscape(r.outcome) << "</b> " << xmlEscape(r.id)
      << "</figcaption></figure>\n";
  }
  h << "</body></html>\n";
  writeTextFile(dir / "index.html", h.str());
}

}  // namespace hil::bench
