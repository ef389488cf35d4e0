#pragma once
// A campaign's results in SQLite: one row per finished run (its spec, verdict, failed checks,
// metrics, firmware, durations and outcome). Each run is written in one transaction, so a
// campaign killed mid-way has every finished run recorded exactly once and nothing half-written;
// the runs it was doing are simply absent and are redone. Opens in the sqlite3 shell as is.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/outcome.hpp"

struct sqlite3;

namespace hil::bench {

struct RunRecord {
  std::string id;             // "<scenario>/<fault set>/seed<k>"
  std::string scenario, fault_set, faults_yaml, fault_kind;  // fault_kind: "gnss.dropout" ("none" for golden)
  std::uint64_t seed = 0;
  RunSummary summary;
  std::string reason, firmware, firmware_hash, report_dir;
  double wall_s = 0.0, sim_s = 0.0;
  std::string outcome;        // filled once the golden run of the same scenario and seed is known
};

class CampaignDb {
 public:
  // Opens or creates; throws ConfigError naming the file when it is no database or a damaged one
  // (SQLite's quick_check) or cannot be opened (a missing folder, no permission).
  explicit CampaignDb(const std::filesystem::path& path);
  ~CampaignDb();
  CampaignDb(const CampaignDb&) = delete;
  CampaignDb& operator=(const CampaignDb&) = delete;

  // Runs `body`'s writes as one transaction (all or none, however the process ends); inside a
  // transaction already open, as part of it. A throw from `body` rolls it back.
  void transaction(const std::function<void()>& body);
  std::set<std::string> finishedIds() const;
  void insert(const RunRecord& r);                        // one transaction (replaces a row with the same id)
  std::vector<RunRecord> all() const;                     // ordered by id
  // Recomputes every row's outcome against its golden run (one transaction).
  void classifyAll(double tolerance);
  void setMeta(const std::string& key, const std::string& value);
  std::string meta(const std::string& key) const;

 private:
  void exec(const char* sql) const;
  void checkIntegrity() const;  // throws ConfigError naming the file when SQLite finds it damaged
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace hil::bench
