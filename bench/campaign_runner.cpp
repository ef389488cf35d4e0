#include "bench/campaign_runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "bench/firmware_process.hpp"
#include "bench/run_report.hpp"
#include "bench/scenario.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"

namespace hil::bench {
namespace {

using namespace std::chrono_literals;

std::string folderOf(const std::string& id) {
  std::string f = id;
  for (char& c : f)
    if (c == '/') c = '~';
  return f;
}

struct Worker {
  faults::RunSpec spec;
  std::filesystem::path dir;
  std::unique_ptr<ChildProcess> process;
  std::chrono::steady_clock::time_point started;
};

RunRecord record(const Worker& w, int status) {
  RunRecord r;
  r.id = w.spec.id;
  r.scenario = w.spec.scenario_name;
  r.fault_set = w.spec.fault_set;
  r.faults_yaml = w.spec.faults_yaml;
  r.fault_kind = faultKind(w.spec);
  r.seed = w.spec.seed;
  r.report_dir = w.dir.string();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w.started).count();
  try {
    const ReportedRun rep = readReport(w.dir / "report.json");
    r.summary = rep.summary;
    r.reason = rep.reason;
    r.firmware = rep.firmware;
    r.firmware_hash = rep.firmware_hash;
    r.sim_s = rep.sim_s;
  } catch (const ReportError& e) {  // no report (the worker itself died) or an unreadable one
    r.summary.verdict = Verdict::Error;
    r.reason = std::filesystem::exists(w.dir / "report.json")
                   ? e.what()
                   : "the bench worker exited with status " + std::to_string(status) + " and no report";
  }
  return r;
}

// Progress on stderr: a bar redrawn in place on a terminal; in a CI log, a line at most every
// 10 s of wall time and one when the last run is in.
struct Bar {
  CampaignOptions::Progress style;
  int total;
  std::map<std::string, int> counts;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(), last_line{};
  int last_done = -1;
  void show(int done, int ran) {
    if (style == CampaignOptions::Progress::None) return;
    const auto now = std::chrono::steady_clock::now();
    const double el = std::chrono::duration<double>(now - start).count();
    const double eta = ran > 0 ? el / ran * (total - done) : 0.0;
    std::string tally;
    for (const auto& [k, v] : counts) tally += "  " + k + " " + std::to_string(v);
    if (style == CampaignOptions::Progress::Bar) {
      const int width = 24, fill = total > 0 ? width * done / total : width;
      std::fprintf(stderr, "\r[%.*s%.*s] %d/%d%s  ETA %.0f s   ", fill, "########################", width - fill,
                   "........................", done, total, tally.c_str(), eta);
      return;
    }
    if (done == last_done || (now - last_line < std::chrono::seconds(10) && done < total)) return;
    std::fprintf(stderr, "campaign: %d/%d runs%s  (%.0f s, ETA %.0f s)\n", done, total, tally.c_str(), el, eta);
    last_line = now;
    last_done = done;
  }
};

}  // namespace

std::string faultKind(const faults::RunSpec& run) {
  if (run.golden()) return "none";
  std::string kind;
  for (const YAML::Node& f : YAML::Load(run.faults_yaml))
    kind += (kind.empty() ? "" : "+") + f["target"].as<std::string>("?") + "." + f["mode"].as<std::string>("?");
  return kind;
}

std::string runScenarioText(const faults::RunSpec& run) {
  YAML::Node n;
  n["extends"] = std::filesystem::absolute(run.scenario).string();
  n["name"] = run.scenario_name;
  n["seed"] = run.seed;
  n["faults"] = run.golden() ? YAML::Node(YAML::NodeType::Sequence) : YAML::Load(run.faults_yaml);
  YAML::Emitter e;
  e << n;
  return std::string("# written by hilbench campaign for ") + run.id + "\n" + e.c_str() + "\n";
}

namespace {

// Holds `<out>/.campaign.lock` (flock) for the campaign's life: a second campaign on the same
// folder would interleave its runs' reports with this one's.
class OutLock {
 public:
  explicit OutLock(const std::filesystem::path& out) {
    const std::string path = (out / ".campaign.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw ConfigError("--out", out.string() + ": cannot create " + path);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw ConfigError("--out", out.string() + ": another campaign is running in this folder (it holds " + path + ")");
    }
  }
  ~OutLock() { ::close(fd_); }
  OutLock(const OutLock&) = delete;
  OutLock& operator=(const OutLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

CampaignProgress runCampaign(const faults::CampaignSpec& spec, const CampaignOptions& opt) {
  const std::vector<faults::RunSpec> runs = faults::shard(faults::expand(spec), opt.shard_k, opt.shard_n);
  for (const faults::RunSpec& r : runs)  // every run's scenario must load before any runs
    parseScenario(runScenarioText(r), spec.file + " (" + r.id + ")", std::filesystem::absolute(r.scenario).parent_path());
  createDirectories(opt.out / "runs");
  const OutLock lock(opt.out);
  CampaignDb db(opt.db);
  db.setMeta("campaign", spec.name);
  db.setMeta("tolerance", std::to_string(spec.tolerance));
  const std::set<std::string> done = db.finishedIds();
  CampaignProgress p;
  p.total = static_cast<int>(runs.size());
  std::vector<faults::RunSpec> todo;
  for (const faults::RunSpec& r : runs) {
    if (done.count(r.id)) ++p.skipped;
    else todo.push_back(r);
  }
  Bar bar{opt.progress, p.total, {}};
  std::vector<Worker> workers;
  std::size_t next = 0;
  const auto interrupted = [&] { return opt.interrupted != nullptr && *opt.interrupted != 0; };
  while ((next < todo.size() && !interrupted()) || !workers.empty()) {
    while (workers.size() < static_cast<std::size_t>(std::max(1, opt.jobs)) && next < todo.size() && !interrupted()) {
      Worker w{todo[next++], opt.out / "runs" / folderOf(todo[next - 1].id), nullptr, std::chrono::steady_clock::now()};
      std::filesystem::remove_all(w.dir);  // a run killed before: start it clean
      createDirectories(w.dir);
      std::ofstream(w.dir / "scenario.yaml") << runScenarioText(w.spec);
      std::vector<std::string> argv = {opt.hilbench, "run", (w.dir / "scenario.yaml").string(), "--quiet", "--out", w.dir.string(),
                                       "--exit-with-parent"};
      if (!opt.firmware.empty()) argv.insert(argv.end(), {"--firmware", opt.firmware});
      w.process = std::make_unique<ChildProcess>(argv, (w.dir / "bench.stderr.log").string());
      workers.push_back(std::move(w));
    }
    bool finished_one = false;
    for (std::size_t i = 0; i < workers.size();) {
      const int status = workers[i].process->wait(0ms);
      if (status < 0) {
        ++i;
        continue;
      }
      const RunRecord r = record(workers[i], status);
      db.insert(r);
      ++p.ran;
      ++bar.counts[std::string(toString(r.summary.verdict))];
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(i));
      finished_one = true;
    }
    if (interrupted() && !workers.empty()) {
      p.interrupted = true;
      workers.clear();  // their destructors stop them; unfinished runs are not recorded
    }
    bar.show(p.skipped + p.ran, p.ran);
    if (!finished_one) std::this_thread::sleep_for(5ms);
  }
  if (opt.progress == CampaignOptions::Progress::Bar) std::fprintf(stderr, "\r\033[K");
  p.interrupted = p.interrupted || interrupted();
  db.classifyAll(spec.tolerance);
  return p;
}

}  // namespace hil::bench
