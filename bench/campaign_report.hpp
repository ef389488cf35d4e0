#pragma once
// What people read of a campaign: the terminal summary (outcome counts per fault target × mode),
// junit.xml (one testcase per run; failed, unsafe, hang, crash and error fail), and the
// comparison of two campaigns' databases — the regression gate between two firmware versions.
// Its HTML page is bench/campaign_page.hpp.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/campaign_db.hpp"

namespace hil::bench {

// A recorded run's outcome; one the database does not name (none yet) counts as an error.
Outcome outcomeOf(const RunRecord& r);
std::string campaignSummary(const std::vector<RunRecord>& runs);
std::string campaignJunit(const std::string& name, const std::vector<RunRecord>& runs);

struct Comparison {
  std::vector<std::string> regressions, improvements;  // one line per run, with the outcomes or metrics
  int compared = 0, only_in_a = 0, only_in_b = 0;
};
// B against A (A: the reference, e.g. the released firmware).
Comparison compareCampaigns(const std::vector<RunRecord>& a, const std::vector<RunRecord>& b, double tolerance);

}  // namespace hil::bench
