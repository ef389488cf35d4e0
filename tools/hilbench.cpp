// hilbench: the bench's command line.
//   hilbench run SCENARIO.yaml [--out DIR] [--seed N] [--firmware reference|exec:CMD] [--link URL]
//                              [--duration "60 s"] [--quiet] [--json]
//   hilbench check SCENARIO.yaml     parse and validate only
//   hilbench check SCENARIO.yaml --log frames.log [--truth truth.bin] [--out DIR] [--quiet] [--json]
//                                    judge a recorded run again (its truth.bin beside the log, if there)
//   hilbench campaign CAMPAIGN.yaml [--jobs N] [--shard K/N] [--out DIR] [--db FILE] [--firmware …]
//   hilbench merge OUT.db SHARD.db…  combine shard databases
//   hilbench report DB [--html DIR] [--junit FILE]
//   hilbench compare A.db B.db       exit 1 when B regresses against A
// Exit status: 0 pass, 1 a check failed (the firmware hanging or crashing included), 2 bad input
// or usage, 3 an internal or infrastructure error, 4 inconclusive (real time: the bench was late).

#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench/campaign_page.hpp"
#include "bench/campaign_report.hpp"
#include "bench/campaign_runner.hpp"
#include "bench/recheck.hpp"
#include "bench/report.hpp"
#include "bench/run.hpp"
#include "bench/run_report.hpp"
#include "bench/scenario.hpp"
#include "bench/version.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"
#include "common/yaml_archive.hpp"

namespace {

using namespace hil::bench;

volatile std::sig_atomic_t g_interrupted = 0;  // set by the signal handler only

void onSignal(int) { g_interrupted = 1; }

// A scenario name as a directory name: nothing that climbs out of out/.
std::string safeName(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  return name.empty() || name == "." || name == ".." ? "scenario" : name;
}

// A value given on the command line is used or refused, never taken as "not given": an empty
// --out, --link or --firmware once ran with the defaults.
const CLI::Validator kNonEmpty([](const std::string& v) { return v.empty() ? std::string("expected a value, got ''") : std::string(); },
                               "", "non-empty");

// Digits only, within 64 bits: CLI11's own conversion wrapped an overflowing --seed to a valid one.
bool parseUnsigned(std::string_view text, std::uint64_t& out) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

// --firmware's text as a firmware, its error named by the option.
FirmwareSpec firmwareOption(const std::string& text) {
  try {
    return parseFirmwareSpec(text);
  } catch (const hil::ConfigError& e) {
    throw hil::ConfigError("--firmware", e.reason());
  }
}

// What report.json says about how a run was started: the command line, and when (UTC).
struct Invocation {
  std::string command, started_utc;
  void stamp(RunResult& r) const {
    r.command = command;
    r.started_utc = started_utc;
  }
};
Invocation g_invocation;

Invocation invocationOf(int argc, char** argv) {
  Invocation inv;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_of(" \t\"'\\$") == std::string::npos;
    inv.command += (i ? " " : "") + (plain ? a : "'" + a + "'");
  }
  char b[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &utc);
  inv.started_utc = b;
  return inv;
}

struct RunArgs {
  std::string scenario, out, firmware, link, duration, delivery, test_stall, seed, record = "csv";
  std::vector<std::string> logs;
  bool quiet = false, json = false, exit_with_parent = false, realtime = false;
};

struct CampaignArgs {
  std::string file, out, db, firmware, shard = "1/1";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false;
};

void catchSignals() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string selfPath() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "hilbench" : p.string();
}

int campaign(const CampaignArgs& a) {
  const hil::faults::CampaignSpec spec = hil::faults::loadCampaign(a.file);
  CampaignOptions opt;
  opt.out = a.out.empty() ? std::filesystem::path("out/campaigns") / safeName(spec.name) : std::filesystem::path(a.out);
  opt.db = a.db.empty() ? opt.out / "campaign.db" : std::filesystem::path(a.db);
  opt.jobs = a.jobs;
  const std::size_t slash = a.shard.find('/');
  std::uint64_t k = 0, n = 0;
  if (slash == std::string::npos || !parseUnsigned(std::string_view(a.shard).substr(0, slash), k) ||
      !parseUnsigned(std::string_view(a.shard).substr(slash + 1), n) || n > 1'000'000)
    throw hil::ConfigError("--shard", "expected K/N, e.g. 2/8, got '" + a.shard + "'");
  opt.shard_k = static_cast<int>(std::min<std::uint64_t>(k, n + 1));  // runCampaign refuses K outside 1..N
  opt.shard_n = static_cast<int>(n);
  if (!a.firmware.empty()) firmwareOption(a.firmware);  // refused before any run, not in every run
  opt.hilbench = selfPath();
  opt.firmware = a.firmware;
  opt.progress = a.quiet ? CampaignOptions::Progress::None : ::isatty(2) ? CampaignOptions::Progress::Bar : CampaignOptions::Progress::Lines;
  opt.interrupted = &g_interrupted;
  catchSignals();
  const CampaignProgress p = runCampaign(spec, opt);
  const CampaignDb db(opt.db);
  const std::vector<RunRecord> runs = db.all();
  hil::writeTextFile(opt.out / "junit.xml", campaignJunit(spec.name, runs));
  if (!a.quiet) {
    std::printf("%s: %d runs in shard %d/%d, %d already done, %d run now%s\n%s", spec.name.c_str(), p.total, opt.shard_k, opt.shard_n,
                p.skipped, p.ran, p.interrupted ? " (interrupted: run again to finish)" : "", campaignSummary(runs).c_str());
    std::printf("database %s, reports under %s/runs/\n", opt.db.string().c_str(), opt.out.string().c_str());
  }
  return p.interrupted ? 3 : 0;
}

// The tolerance a campaign's database was classified with (its meta table), else the default.
double toleranceOf(const CampaignDb& db, double otherwise = 0.10) {
  const std::string t = db.meta("tolerance");
  return t.empty() ? otherwise : std::stod(t);
}

int merge(const std::vector<std::string>& files) {
  if (files.size() < 2) throw hil::ConfigError("merge", "expected OUT.db and at least one shard database");
  for (std::size_t i = 1; i < files.size(); ++i)
    if (!std::filesystem::exists(files[i])) throw hil::ConfigError(files[i], "no such database");
  CampaignDb out(files[0]);
  out.transaction([&] {  // all of it or none: a merge killed mid-way leaves OUT.db as it was
    double tolerance = 0.10;
    for (std::size_t i = 1; i < files.size(); ++i) {
      const CampaignDb in(files[i]);
      for (const RunRecord& r : in.all()) out.insert(r);
      tolerance = toleranceOf(in, tolerance);
    }
    out.setMeta("tolerance", std::to_string(tolerance));
    out.classifyAll(tolerance);
  });
  std::printf("%s: %zu runs\n%s", files[0].c_str(), out.all().size(), campaignSummary(out.all()).c_str());
  return 0;
}

int report(const std::string& file, const std::string& html, const std::string& junit) {
  if (!std::filesystem::exists(file)) throw hil::ConfigError(file, "no such database");
  const CampaignDb db(file);
  const auto runs = db.all();
  const std::string name = db.meta("campaign");
  std::printf("%s", campaignSummary(runs).c_str());
  if (!html.empty()) {
    writeCampaignHtml(name, runs, toleranceOf(db), html);
    std::printf("wrote %s/index.html\n", html.c_str());
  }
  if (!junit.empty()) hil::writeTextFile(junit, campaignJunit(name, runs));
  return 0;
}

int compare(const std::string& a, const std::string& b) {
  for (const auto& f : {a, b})
    if (!std::filesystem::exists(f)) throw hil::ConfigError(f, "no such database");
  const CampaignDb da(a), dbb(b);
  const Comparison c = compareCampaigns(da.all(), dbb.all(), toleranceOf(da));
  if (c.compared == 0)  // a regression gate that compared nothing must not pass
    throw hil::ConfigError("compare", "no run of " + b + " is in " + a + " (" + std::to_string(c.only_in_a) + " runs only in " + a +
                                          ", " + std::to_string(c.only_in_b) + " only in " + b + "): nothing to compare");
  std::printf("%d runs compared (%d only in %s, %d only in %s): %zu regressions, %zu improvements\n", c.compared, c.only_in_a,
              a.c_str(), c.only_in_b, b.c_str(), c.regressions.size(), c.improvements.size());
  for (const std::string& r : c.regressions) std::printf("  worse  %s\n", r.c_str());
  for (const std::string& r : c.improvements) std::printf("  better %s\n", r.c_str());
  return c.regressions.empty() ? 0 : 1;
}

Scenario load(const RunArgs& a) {
  Scenario s = loadScenario(a.scenario);
  if (!a.seed.empty() && !parseUnsigned(a.seed, s.loop.seed))
    throw hil::ConfigError("--seed", "expected an integer from 0 to 18446744073709551615, got '" + a.seed + "'");
  if (!a.firmware.empty()) {
    const std::string link = s.firmware.link;
    s.firmware = firmwareOption(a.firmware);
    s.firmware.link = link;
  }
  if (!a.link.empty()) s.firmware.link = a.link;
  if (!a.duration.empty() && (!hil::config::parseDuration(a.duration, s.duration) || s.duration <= hil::SimTime::zero()))
    throw hil::ConfigError("--duration", "expected a duration over 0 with its unit, e.g. '60 s', up to 9e9 s; got '" + a.duration + "'");
  if (!a.delivery.empty()) {
    const auto names = hil::fwif::deliveryNames();
    const auto it = std::find(names.begin(), names.end(), a.delivery);
    if (it == names.end()) throw hil::ConfigError("--delivery", "expected declared, exact or latched, not '" + a.delivery + "'");
    s.loop.lockstep.delivery = static_cast<hil::fwif::Delivery>(it - names.begin());
  }
  if (a.realtime) s.loop.timing = hil::bench::Timing::Realtime;
  if (!a.test_stall.empty()) {  // "AT+FOR": the bench sleeps FOR at its stop for AT (a test of the lateness accounting)
    const std::size_t plus = a.test_stall.find('+');
    if (plus == std::string::npos || !hil::config::parseDuration(a.test_stall.substr(0, plus), s.loop.realtime.test_stall_at) ||
        !hil::config::parseDuration(a.test_stall.substr(plus + 1), s.loop.realtime.test_stall))
      throw hil::ConfigError("--test-bench-stall", "expected AT+FOR, e.g. '5 s+30 ms'");
  }
  s.validate();
  return s;
}

int run(const RunArgs& a) {
  const Scenario s = load(a);
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path("out") / safeName(s.name) : std::filesystem::path(a.out);
  RunOptions opt;
  opt.out = out;
  opt.record = *recordFormatsNamed(a.record);  // CLI11 checked the name
  for (const std::string& l : a.logs) {
    opt.logs.candump_wall = opt.logs.candump_wall || l == "candump-wall";
    opt.logs.pcapng = opt.logs.pcapng || l == "pcapng";
    opt.logs.asc = opt.logs.asc || l == "asc";
  }
  opt.progress = !a.quiet && !a.json && ::isatty(2);
  opt.interrupted = &g_interrupted;
  catchSignals();
  if (a.exit_with_parent) ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // a campaign worker ends with its campaign
  RunResult r = runScenario(s, opt);
  g_invocation.stamp(r);
  writeReports(s, r, out);
  if (a.json) std::cout << reportJson(s, r);
  else if (!a.quiet)
    std::cout << verdictTable(s, r) << "reports in " << out.string() << "/ (report.json, junit.xml, frames.log, truth.bin, trajectory.png"
              << (wantsCsv(opt.record) ? ", signals.csv" : "") << (wantsMcap(opt.record) ? ", run.mcap" : "")
              << (opt.logs.candump_wall ? ", frames.wall.log" : "") << (opt.logs.pcapng ? ", frames.pcapng" : "")
              << (opt.logs.asc ? ", frames.asc" : "") << ")\n";
  return exitStatus(r.verdict);
}

struct CheckArgs {
  std::string scenario, log, truth, out, record = "none";
  bool quiet = false, json = false;
};

// Judges a recorded run again, offline: the same report files and exit status as `run`.
int recheck(const CheckArgs& a) {
  const Scenario s = loadScenario(a.scenario);
  RecheckInput in{a.log, a.truth.empty() ? truthBeside(a.log) : std::filesystem::path(a.truth), *recordFormatsNamed(a.record)};
  if (in.record != RecordFormats::None && (a.out.empty() || in.truth.empty()))
    throw hil::ConfigError("--record", "needs --out and the run's truth.bin (the signals are the truth's)");
  RunResult r = recheckRun(s, in);
  g_invocation.stamp(r);
  if (!a.out.empty()) writeReports(s, r, a.out);
  if (a.json) std::cout << reportJson(s, r);
  else if (!a.quiet) std::cout << verdictTable(s, r) << (a.out.empty() ? "" : "reports in " + a.out + "/ (report.json, junit.xml, trajectory.png)\n");
  return exitStatus(r.verdict);
}

int check(const CheckArgs& a) {
  if (!a.log.empty()) return recheck(a);
  if (!a.truth.empty() || !a.out.empty() || a.record != "none")
    throw hil::ConfigError("check", "--truth, --out and --record go with --log (a recorded run to judge)");
  const std::string& path = a.scenario;
  const Scenario s = loadScenario(path);
  std::printf("%s: ok — %zu balls listed + %d scattered, %.0f s, seed %llu, firmware %s\n", s.name.c_str(),
              s.loop.plant.balls.size(), s.loop.plant.scatter.count, s.duration.toSeconds(),
              static_cast<unsigned long long>(s.loop.seed),
              s.firmware.kind == FirmwareSpec::Kind::Reference ? "reference (in-process)" : s.firmware.toText().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  g_invocation = invocationOf(argc, argv);
  CLI::App app{"hilbench: hardware-in-the-loop bench for the ball-collecting robot"};
  app.set_version_flag("--version", "hilbench " + std::string(kBenchVersion));
  app.require_subcommand(1);
  RunArgs a;
  CLI::App* r = app.add_subcommand("run", "run a scenario against a firmware and check it");
  r->add_option("scenario", a.scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  r->add_option("--out", a.out, "directory for the reports (default out/NAME)")->check(kNonEmpty);
  r->add_option("--seed", a.seed, "override the scenario's seed (0 to 2^64-1)")->check(kNonEmpty)->type_name("UINT");
  r->add_option("--firmware", a.firmware, "reference, or exec:'PROGRAM ARGS' ({link} becomes the link URL)")->check(kNonEmpty);
  r->add_option("--link", a.link, "exec firmware: unix (default) or socketcan://IFACE; qemu: cobs (default) or slcan")->check(kNonEmpty);
  r->add_option("--duration", a.duration, "override the simulated duration, e.g. '60 s'")->check(kNonEmpty)->type_name("DURATION");
  r->add_option("--delivery", a.delivery, "override lockstep.delivery: declared, exact or latched (docs/lockstep.md)")->check(kNonEmpty);
  r->add_option("--record", a.record, "signals over time beside the reports: csv (signals.csv, the default), mcap (run.mcap), all or none")
      ->check(CLI::IsMember({"none", "csv", "mcap", "all"}));
  r->add_option("--log", a.logs, "frame logs besides frames.log (candump): candump-wall, pcapng, asc, comma-separated")
      ->delimiter(',')
      ->check(CLI::IsMember({"candump", "candump-wall", "pcapng", "asc"}));
  r->add_flag("--realtime", a.realtime, "timing: realtime — wall-clock deadlines for a firmware on its own clock (a board)");
  r->add_option("--test-bench-stall", a.test_stall, "test-only: the bench sleeps FOR at AT in a realtime run ('5 s+30 ms')")->group("");
  r->add_flag("-q,--quiet", a.quiet, "no progress and no table; the exit status says it");
  r->add_flag("--json", a.json, "print report.json to stdout");
  r->add_flag("--exit-with-parent", a.exit_with_parent, "end when the parent process does (campaign workers)")->group("");
  CampaignArgs ca;
  CLI::App* cp = app.add_subcommand("campaign", "run a fault campaign: scenarios x fault sets x seeds, into SQLite");
  cp->add_option("campaign", ca.file, "campaign file (YAML)")->required()->check(CLI::ExistingFile);
  cp->add_option("-j,--jobs", ca.jobs, "parallel runs (default: the cores)")->check(CLI::Range(1, 256));
  cp->add_option("--shard", ca.shard, "run shard K of N")->check(kNonEmpty)->type_name("K/N");
  cp->add_option("--out", ca.out, "folder for the runs' reports (default out/campaigns/NAME)")->check(kNonEmpty);
  cp->add_option("--db", ca.db, "SQLite database (default OUT/campaign.db); an existing one is resumed")->check(kNonEmpty);
  cp->add_option("--firmware", ca.firmware, "override every scenario's firmware")->check(kNonEmpty);
  cp->add_flag("-q,--quiet", ca.quiet, "no progress and no summary");
  std::vector<std::string> merge_files;
  CLI::App* mg = app.add_subcommand("merge", "merge shard databases into one");
  mg->add_option("databases", merge_files, "OUT.db SHARD.db...")->required();
  std::string report_db, html, junit;
  CLI::App* rp = app.add_subcommand("report", "summarise a campaign database");
  rp->add_option("database", report_db, "campaign database")->required();
  rp->add_option("--html", html, "write a self-contained HTML page into this folder")->check(kNonEmpty);
  rp->add_option("--junit", junit, "write junit.xml here")->check(kNonEmpty);
  std::string cmp_a, cmp_b;
  CLI::App* cm = app.add_subcommand("compare", "compare two campaign databases (exit 1 on regressions)");
  cm->add_option("a", cmp_a, "reference database")->required();
  cm->add_option("b", cmp_b, "database under test")->required();
  CheckArgs ck;
  CLI::App* c = app.add_subcommand("check", "validate a scenario; with --log, judge a recorded run again by its checks");
  c->add_option("scenario,--scenario", ck.scenario, "scenario file (YAML): its checks and budgets")->required()->check(CLI::ExistingFile);
  c->add_option("--log", ck.log, "a frame log: a run's frames.log or a candump -l capture")->check(CLI::ExistingFile);
  c->add_option("--truth", ck.truth, "the run's truth.bin (default: beside the log, if there)")->check(CLI::ExistingFile);
  c->add_option("--out", ck.out, "write report.json, junit.xml and trajectory.png here")->check(kNonEmpty);
  c->add_option("--record", ck.record, "with --log and --out: signals.csv, run.mcap, all, as a run records them (default none)")
      ->check(CLI::IsMember({"none", "csv", "mcap", "all"}));
  c->add_flag("-q,--quiet", ck.quiet, "no table; the exit status says it");
  c->add_flag("--json", ck.json, "print report.json to stdout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help and --version exit 0; every usage error exits 2
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (c->parsed()) return check(ck);
    if (cp->parsed()) return campaign(ca);
    if (mg->parsed()) return merge(merge_files);
    if (rp->parsed()) return report(report_db, html, junit);
    if (cm->parsed()) return compare(cmp_a, cmp_b);
    return run(a);
  } catch (const hil::ConfigError& e) {
    std::fprintf(stderr, "hilbench: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hilbench: internal error: %s\n", e.what());
    return 3;
  }
}
