// hilbench: the bench's command line.
//   hilbench run SCENARIO.yaml [--out DIR] [--seed N] [--firmware reference|exec:CMD] [--link URL]
//                              [--duration "60 s"] [--quiet] [--json]
//   hilbench check SCENARIO.yaml     parse and validate only
// Exit status: 0 pass, 1 a check failed (the firmware hanging or crashing included), 2 bad input
// or usage, 3 an internal or infrastructure error.

#include <unistd.h>

#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/report.hpp"
#include "bench/run.hpp"
#include "bench/scenario.hpp"
#include "bench/yaml_reader.hpp"
#include "common/error.hpp"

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

struct RunArgs {
  std::string scenario, out, firmware, link, duration;
  std::uint64_t seed = 0;
  bool seed_given = false, quiet = false, json = false;
};

Scenario load(const RunArgs& a) {
  Scenario s = loadScenario(a.scenario);
  if (a.seed_given) s.seed = s.loop.seed = a.seed;
  if (!a.firmware.empty()) {
    const std::string link = s.firmware.link;
    s.firmware = parseFirmwareSpec(a.firmware);
    s.firmware.link = link;
  }
  if (!a.link.empty()) s.firmware.link = a.link;
  if (!a.duration.empty() && !parseDuration(a.duration, s.duration))
    throw hil::ConfigError("--duration", "expected a duration with its unit, e.g. '60 s'");
  s.validate();
  return s;
}

int run(const RunArgs& a) {
  const Scenario s = load(a);
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path("out") / safeName(s.name) : std::filesystem::path(a.out);
  RunOptions opt;
  opt.out = out;
  opt.progress = !a.quiet && !a.json && ::isatty(2);
  opt.interrupted = &g_interrupted;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const RunResult r = runScenario(s, opt);
  writeReports(s, r, out);
  if (a.json) std::cout << reportJson(s, r);
  else if (!a.quiet) std::cout << verdictTable(s, r) << "reports in " << out.string() << "/ (report.json, junit.xml, frames.log, trajectory.png)\n";
  return exitStatus(r.verdict);
}

int check(const std::string& path) {
  const Scenario s = loadScenario(path);
  std::printf("%s: ok — %zu balls listed + %d scattered, %.0f s, seed %llu, firmware %s\n", s.name.c_str(),
              s.loop.plant.balls.size(), s.loop.plant.scatter.count, s.duration.toSeconds(),
              static_cast<unsigned long long>(s.seed),
              s.firmware.kind == FirmwareSpec::Kind::Reference ? "reference (in-process)" : s.firmware.command.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hilbench: hardware-in-the-loop bench for the ball-collecting robot"};
  app.set_version_flag("--version", "hilbench 0.1.0");
  app.require_subcommand(1);
  RunArgs a;
  CLI::App* r = app.add_subcommand("run", "run a scenario against a firmware and check it");
  r->add_option("scenario", a.scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  r->add_option("--out", a.out, "directory for the reports (default out/NAME)");
  r->add_option("--seed", a.seed, "override the scenario's seed")->each([&](const std::string&) { a.seed_given = true; });
  r->add_option("--firmware", a.firmware, "reference, or exec:'PROGRAM ARGS' ({link} becomes the link URL)");
  r->add_option("--link", a.link, "for exec firmware: unix (default) or socketcan://IFACE");
  r->add_option("--duration", a.duration, "override the simulated duration, e.g. '60 s'");
  r->add_flag("-q,--quiet", a.quiet, "no progress and no table; the exit status says it");
  r->add_flag("--json", a.json, "print report.json to stdout");
  std::string to_check;
  CLI::App* c = app.add_subcommand("check", "parse and validate a scenario");
  c->add_option("scenario", to_check, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    if (c->parsed()) return check(to_check);
    return run(a);
  } catch (const hil::ConfigError& e) {
    std::fprintf(stderr, "hilbench: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hilbench: internal error: %s\n", e.what());
    return 3;
  }
}
