#pragma once
// A campaign: a grid of scenarios × fault sets × seeds, expanded deterministically into run specs
// with stable IDs ("scenario/fault_set/seedN"). Fault sets are listed (`fault_sets:`) or generated
// from a matrix of targets × modes × start points × durations (`fault_matrix:`); every
// (scenario, seed) also gets the fault-free golden run ("none") its outcomes are judged against.
// `sample: N` keeps a seeded random N of the faulty runs. Shard K of N takes every run whose
// position in the expansion is K-1 modulo N.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hil::faults {

struct FaultSetSpec {
  std::string name;
  std::string faults_yaml;  // a YAML list of fault maps, as in a scenario's `faults:`
};

struct RunSpec {
  std::string id;            // stable: "<scenario>/<fault set>/seed<k>"
  std::filesystem::path scenario;
  std::string scenario_name;
  std::string fault_set;     // "none" for the golden run
  std::string faults_yaml;   // empty for the golden run
  std::uint64_t seed = 1;
  bool golden() const { return faults_yaml.empty(); }
};

struct CampaignSpec {
  std::string name;
  std::string file;
  std::vector<std::filesystem::path> scenarios;  // resolved against the campaign file's folder
  std::vector<std::uint64_t> seeds{1};
  std::vector<FaultSetSpec> fault_sets;
  int sample = 0;               // 0: the whole grid
  std::uint64_t sample_seed = 1;
  double tolerance = 0.10;      // a metric this much worse than golden makes a run "degraded"
};

// Throws ConfigError "file:line:column: key: reason".
CampaignSpec loadCampaign(const std::filesystem::path& path);
CampaignSpec parseCampaign(const std::string& yaml, const std::string& file, const std::filesystem::path& dir);

// The runs of the campaign, golden runs included, in a fixed order.
std::vector<RunSpec> expand(const CampaignSpec& c);
// Shard k (1-based) of n.
std::vector<RunSpec> shard(const std::vector<RunSpec>& runs, int k, int n);

}  // namespace hil::faults
