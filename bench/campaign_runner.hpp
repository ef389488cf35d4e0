#pragma once
// The campaign executor: expands a campaign (or one shard of it), validates every run's
// scenario before starting any, skips the runs its database already has, and runs the rest as
// worker processes — `hilbench run` on a scenario written for the run (the base scenario, the
// seed, the fault set) — up to `jobs` at a time, recording each finished run in one transaction.
// A worker is its own process, so a firmware that takes its bench down takes only that run.

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <string>

#include "bench/campaign_db.hpp"
#include "fault_injection/campaign.hpp"

namespace hil::bench {

struct CampaignOptions {
  std::filesystem::path out;       // run folders go to out/runs/...
  std::filesystem::path db;        // the SQLite database
  int jobs = 1;
  int shard_k = 1, shard_n = 1;
  std::string hilbench;            // this program, to start the workers with
  std::string firmware;            // overrides the scenarios' firmware ("" keeps them)
  // On stderr, with counts per verdict and an ETA: a bar redrawn in place (a terminal), or a
  // line at most every 10 s (a CI log), or nothing.
  enum class Progress : std::uint8_t { None, Bar, Lines } progress = Progress::None;
  const volatile std::sig_atomic_t* interrupted = nullptr;
};

struct CampaignProgress {
  int total = 0;     // runs in this shard
  int skipped = 0;   // already in the database
  int ran = 0;       // run now
  bool interrupted = false;
};

// Throws ConfigError before any run when a run's scenario is invalid.
CampaignProgress runCampaign(const faults::CampaignSpec& spec, const CampaignOptions& options);

// The scenario text a run executes.
std::string runScenarioText(const faults::RunSpec& run);
// "gnss.dropout" (+-joined for several faults; "none" for the golden run).
std::string faultKind(const faults::RunSpec& run);

}  // namespace hil::bench
