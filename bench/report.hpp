#pragma once
// The files a run leaves for people and CI: report.json (bench/run_report.hpp: verdict, every
// check with budget, summary, evidence and metrics, seed, scenario files and hash, firmware
// identity and hash, simulated and wall time, real-time factor), junit.xml (one testcase per
// check plus one for the firmware's liveness), and the terminal's verdict table.

#include <filesystem>
#include <string>

#include "bench/run.hpp"
#include "bench/scenario.hpp"

namespace hil::bench {

std::string junitXml(const Scenario& s, const RunResult& r);
std::string verdictTable(const Scenario& s, const RunResult& r);  // for the terminal
// Text for XML (and HTML) attributes and content: the five specials escaped, the control
// characters XML 1.0 forbids dropped.
std::string xmlEscape(const std::string& s);

// Writes report.json, junit.xml and trajectory.png into `dir`; throws std::runtime_error naming
// a file it cannot write.
void writeReports(const Scenario& s, const RunResult& r, const std::filesystem::path& dir);

}  // namespace hil::bench
