#include "bench/campaign_db.hpp"

#include <sqlite3.h>

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/error.hpp"

namespace hil::bench {
namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  id TEXT PRIMARY KEY, scenario TEXT NOT NULL, fault_set TEXT NOT NULL, fault_kind TEXT NOT NULL,
  faults TEXT NOT NULL, seed INTEGER NOT NULL, verdict TEXT NOT NULL, reason TEXT NOT NULL,
  failed_checks TEXT NOT NULL, metrics TEXT NOT NULL, firmware TEXT NOT NULL, firmware_hash TEXT NOT NULL,
  wall_s REAL NOT NULL, sim_s REAL NOT NULL, outcome TEXT NOT NULL DEFAULT '', report_dir TEXT NOT NULL);
INSERT OR IGNORE INTO meta VALUES ('schema', 'hilbench.campaign/1');
)";

// A prepared statement, finalised on scope exit.
struct Stmt {
  sqlite3_stmt* s = nullptr;
  Stmt(sqlite3* db, const char* sql) {
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(s); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  void text(int i, const std::string& v) { sqlite3_bind_text(s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT); }
  std::string col(int i) const {
    const auto* t = sqlite3_column_text(s, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
};

// The next row of `q`: true for a row, false at the end; a corrupt file is an error, never
// "no more rows" (a regression gate over an empty read would pass).
bool nextRow(const Stmt& q, sqlite3* db, const std::string& path) {
  const int rc = sqlite3_step(q.s);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  throw ConfigError(path, std::string("cannot read: ") + sqlite3_errmsg(db));
}

}  // namespace

CampaignDb::CampaignDb(const std::filesystem::path& path) : path_(path.string()) {
  if (sqlite3_open(path_.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw ConfigError(path_, "cannot open the database: " + why);  // a missing folder, no permission
  }
  sqlite3_busy_timeout(db_, 10000);  // ms: another process writing the same file waits, never spins forever
  try {
    checkIntegrity();
    exec(kSchema);
  } catch (const ConfigError&) {
    sqlite3_close(db_);
    throw;
  } catch (const std::runtime_error& e) {  // "file is not a database", a schema that cannot be made
    sqlite3_close(db_);
    throw ConfigError(path_, e.what());
  }
}

// A damaged file is reported, never read as a shorter one nor rebuilt over.
void CampaignDb::checkIntegrity() const {
  Stmt q(db_, "PRAGMA quick_check");  // integrity_check less the index cross-checks: O(pages)
  std::string problems;
  while (sqlite3_step(q.s) == SQLITE_ROW)
    if (const std::string line = q.col(0); line != "ok") problems += (problems.empty() ? "" : "; ") + line;
  if (!problems.empty()) throw ConfigError(path_, "the database is corrupted (quick_check: " + problems.substr(0, 300) + ")");
}

CampaignDb::~CampaignDb() { sqlite3_close(db_); }

void CampaignDb::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "error";
    sqlite3_free(err);
    throw std::runtime_error(path_ + ": " + why);
  }
}

std::set<std::string> CampaignDb::finishedIds() const {
  std::set<std::string> out;
  Stmt q(db_, "SELECT id FROM runs");
  while (nextRow(q, db_, path_)) out.insert(q.col(0));
  return out;
}

void CampaignDb::transaction(const std::function<void()>& body) {
  if (sqlite3_get_autocommit(db_) == 0) return body();  // inside one already: it commits with that one
  exec("BEGIN IMMEDIATE");
  try {
    body();
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
  exec("COMMIT");
}

void CampaignDb::insert(const RunRecord& r) {
  transaction([&] {
    Stmt q(db_, "INSERT OR REPLACE INTO runs VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    q.text(1, r.id);
    q.text(2, r.scenario);
    q.text(3, r.fault_set);
    q.text(4, r.fault_kind);
    q.text(5, r.faults_yaml);
    sqlite3_bind_int64(q.s, 6, static_cast<sqlite3_int64>(r.seed));
    q.text(7, std::string(toString(r.summary.verdict)));
    q.text(8, r.reason);
    q.text(9, nlohmann::json(r.summary.failed_checks).dump());
    q.text(10, nlohmann::json(r.summary.metrics).dump());
    q.text(11, r.firmware);
    q.text(12, r.firmware_hash);
    sqlite3_bind_double(q.s, 13, r.wall_s);
    sqlite3_bind_double(q.s, 14, r.sim_s);
    q.text(15, r.outcome);
    q.text(16, r.report_dir);
    if (sqlite3_step(q.s) != SQLITE_DONE) throw std::runtime_error(path_ + ": " + sqlite3_errmsg(db_));
  });
}

std::vector<RunRecord> CampaignDb::all() const {
  std::vector<RunRecord> out;
  Stmt q(db_, "SELECT id, scenario, fault_set, fault_kind, faults, seed, verdict, reason, failed_checks, metrics, firmware, "
              "firmware_hash, wall_s, sim_s, outcome, report_dir FROM runs ORDER BY id");
  while (nextRow(q, db_, path_)) {
    RunRecord r;
    r.id = q.col(0);
    r.scenario = q.col(1);
    r.fault_set = q.col(2);
    r.fault_kind = q.col(3);
    r.faults_yaml = q.col(4);
    r.seed = static_cast<std::uint64_t>(sqlite3_column_int64(q.s, 5));
    const std::optional<Verdict> verdict = verdictNamed(q.col(6));
    if (!verdict) throw std::runtime_error(path_ + ": run " + r.id + ": unknown verdict '" + q.col(6) + "'");
    r.summary.verdict = *verdict;
    r.reason = q.col(7);
    r.summary.failed_checks = nlohmann::json::parse(q.col(8)).get<std::vector<std::string>>();
    r.summary.metrics = nlohmann::json::parse(q.col(9)).get<std::map<std::string, double>>();
    r.firmware = q.col(10);
    r.firmware_hash = q.col(11);
    r.wall_s = sqlite3_column_double(q.s, 12);
    r.sim_s = sqlite3_column_double(q.s, 13);
    r.outcome = q.col(14);
    r.report_dir = q.col(15);
    out.push_back(std::move(r));
  }
  return out;
}

void CampaignDb::classifyAll(double tolerance) {
  const std::vector<RunRecord> runs = all();
  std::map<std::pair<std::string, std::uint64_t>, const RunRecord*> golden;
  for (const RunRecord& r : runs)
    if (r.fault_set == "none") golden[{r.scenario, r.seed}] = &r;
  transaction([&] {
    Stmt q(db_, "UPDATE runs SET outcome = ? WHERE id = ?");
    for (const RunRecord& r : runs) {
      const auto g = golden.find({r.scenario, r.seed});
      const bool known = g != golden.end();
      const std::string outcome = known || r.fault_set == "none"
                                      ? std::string(toString(classify(r.summary, known ? &g->second->summary : nullptr, tolerance)))
                                      : "";
      q.text(1, outcome);
      q.text(2, r.id);
      if (sqlite3_step(q.s) != SQLITE_DONE) throw std::runtime_error(path_ + ": " + sqlite3_errmsg(db_));
      sqlite3_reset(q.s);
    }
  });
}

void CampaignDb::setMeta(const std::string& key, const std::string& value) {
  Stmt q(db_, "INSERT OR REPLACE INTO meta VALUES (?, ?)");
  q.text(1, key);
  q.text(2, value);
  if (sqlite3_step(q.s) != SQLITE_DONE) throw std::runtime_error(path_ + ": " + sqlite3_errmsg(db_));
}

std::string CampaignDb::meta(const std::string& key) const {
  Stmt q(db_, "SELECT value FROM meta WHERE key = ?");
  q.text(1, key);
  return nextRow(q, db_, path_) ? q.col(0) : "";
}

}  // namespace hil::bench
