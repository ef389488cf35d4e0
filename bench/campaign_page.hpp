#pragma once
// A campaign's HTML page, self-contained when its folder is copied as a CI artifact: the outcome
// counts per fault; a heat map of the worst outcome per fault set × scenario, fault sets in
// numeric order ("@30s+2s" before "@30s+10s"); every run that is not masked with its outcome
// and why — the metrics outside the golden run's tolerance for a degraded run, the failed
// checks' first evidence lines (from its report.json) otherwise — and links to its report.json,
// signals.csv and frames.log; and the worst runs' trajectory pictures. The pictures and reports
// it shows are copied beside the page; the logs are linked where the campaign wrote them.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/campaign_db.hpp"

namespace hil::bench {

// Writes `dir`/index.html and `dir`/runs/; throws std::runtime_error when it cannot.
void writeCampaignHtml(const std::string& name, const std::vector<RunRecord>& runs, double tolerance, const std::filesystem::path& dir);

// "a2" before "a10": digit runs compared as numbers, the rest as text.
bool naturalLess(const std::string& a, const std::string& b);

// Why `r` has its outcome, in a line (see above); `golden`: its golden run, if recorded.
std::string outcomeWhy(const RunRecord& r, const RunRecord* golden, double tolerance);

}  // namespace hil::bench
