#include "fault_injection/campaign.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include <yaml-cpp/yaml.h>  // to write generated fault sets

#include "common/error.hpp"
#include "common/random.hpp"
#include "common/text_file.hpp"
#include "common/yaml_archive.hpp"

namespace hil::faults {
namespace {

// "30 s" → "30s", "serve_start" → "serve_start": a compact, file-name-safe tag.
std::string tag(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

struct SeedRange {
  std::uint64_t first = 1;
  std::uint64_t count = 0;

  template <class A>
  void describe(A& a) {
    a.field("first", first, "", "the first seed");
    a.field("count", count, "", "seeds counting up from it");
    a.required("count");
  }
};

struct FaultSetKeys {
  FaultSetSpec set;

  template <class A>
  void describe(A& a) {
    a.field("name", set.name, "", "the fault set's name in run IDs");
    a.required("name");
    a.custom("faults", "a list of faults, as in a scenario's faults:", [&](config::YamlArchive& v) {
      if (!v.isList()) v.fail("expected a list of faults");
      set.faults_yaml = v.flow();
    });
    a.required("faults");
  }
};

// fault_matrix: every target × mode × start × length.
struct FaultMatrix {
  std::vector<std::string> targets, modes, starts, lengths;
  std::string magnitude;
  bool with_magnitude = false;

  template <class A>
  void describe(A& a) {
    a.field("targets", targets, "", "fault targets");
    a.required("targets");
    a.field("modes", modes, "", "fault modes");
    a.required("modes");
    a.field("at", starts, "", "window starts: durations, or events (serve_start, …)");
    a.required("at");
    a.field("for", lengths, "", "window lengths");
    a.required("for");
    if (a.field("magnitude", magnitude, "", "every fault's")) with_magnitude = true;
  }
  void expand(std::vector<FaultSetSpec>& out) const;
};

void FaultMatrix::expand(std::vector<FaultSetSpec>& out) const {
  for (const std::string& target : targets)
    for (const std::string& mode : modes)
      for (const std::string& start : starts)
        for (const std::string& length : lengths) {
          YAML::Node f;
          f["target"] = target;
          f["mode"] = mode;
          // A start that is not a duration names an event: the window opens when it happens.
          if (start.find_first_of("0123456789") == 0) f["at"] = start;
          else f["on"] = start;
          f["for"] = length;
          if (with_magnitude) f["magnitude"] = magnitude;
          YAML::Node list(YAML::NodeType::Sequence);
          list.push_back(f);
          YAML::Emitter e;
          e << YAML::Flow << list;
          out.push_back({target + "." + mode + "@" + tag(start) + "+" + tag(length), e.c_str()});
        }
}

// The keys of a campaign file (docs/campaign.md).
struct CampaignKeys {
  CampaignSpec& spec;
  std::vector<std::string> scenarios;
  std::vector<FaultSetKeys> fault_sets;
  FaultMatrix matrix;

  template <class A>
  void describe(A& a) {
    a.field("name", spec.name, "", "default: the file's name");
    a.field("scenarios", scenarios, "", "scenario files, relative to this one");
    a.check(!scenarios.empty(), "scenarios", "a campaign needs at least one scenario");
    a.custom("seeds", "a list, or {first, count}", [&](config::YamlArchive& v) {
      if (v.isMap()) readSeedRange(v);
      else a.field("seeds", spec.seeds, "", "");
    });
    a.list("fault_sets", fault_sets, "fault sets, listed");
    a.section("fault_matrix", matrix, "fault sets, generated");
    a.field("sample", spec.sample, "", "N > 0: a seeded random N of the faulty runs");
    a.field("sample_seed", spec.sample_seed, "", "the sample's seed");
    a.field("tolerance", spec.tolerance, "", "a metric this much worse than golden: degraded");
  }
  void readSeedRange(config::YamlArchive& v) {
    SeedRange r;
    v.read(r);
    v.check(r.count >= 1 && r.count <= 100000, "count", "must be in [1, 100000]");
    spec.seeds.clear();
    for (std::uint64_t k = 0; k < r.count; ++k) spec.seeds.push_back(r.first + k);
  }
};

}  // namespace

CampaignSpec parseCampaign(const std::string& yaml, const std::string& file, const std::filesystem::path& dir) {
  config::YamlArchive root = config::YamlArchive::parse(yaml, file);
  CampaignSpec c;
  c.file = file;
  c.name = std::filesystem::path(file).stem().string();
  CampaignKeys keys{c, {}, {}, {}};
  root.read(keys);
  for (const std::string& s : keys.scenarios) {
    const std::filesystem::path p = dir / s;
    if (!std::ifstream(p)) root.fail("scenarios", "cannot read '" + p.string() + "'");
    c.scenarios.push_back(p);
  }
  root.check(!c.seeds.empty(), "seeds", "no seed");
  root.check(c.sample >= 0, "sample", "must be >= 0");
  root.check(c.tolerance >= 0.0 && c.tolerance < 10.0, "tolerance", "must be in [0, 10)");
  for (const FaultSetKeys& f : keys.fault_sets) c.fault_sets.push_back(f.set);
  keys.matrix.expand(c.fault_sets);
  for (std::size_t i = 0; i < c.fault_sets.size(); ++i) {
    if (c.fault_sets[i].name == "none") root.fail("fault_sets", "'none' names the golden run; choose another name");
    for (std::size_t j = 0; j < i; ++j)
      if (c.fault_sets[i].name == c.fault_sets[j].name)
        root.fail("fault_sets", "fault set '" + c.fault_sets[i].name + "' is named twice");
  }
  return c;
}

CampaignSpec loadCampaign(const std::filesystem::path& path) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw ConfigError(path.string(), "cannot read the campaign file");
  return parseCampaign(*text, path.string(), path.parent_path());
}

std::vector<RunSpec> expand(const CampaignSpec& c) {
  std::vector<RunSpec> golden, faulty;
  for (const std::filesystem::path& scenario : c.scenarios) {
    const std::string name = scenario.stem().string();
    for (const std::uint64_t seed : c.seeds) {
      golden.push_back({name + "/none/seed" + std::to_string(seed), scenario, name, "none", "", seed});
      for (const FaultSetSpec& f : c.fault_sets)
        faulty.push_back({name + "/" + f.name + "/seed" + std::to_string(seed), scenario, name, f.name, f.faults_yaml, seed});
    }
  }
  if (c.sample > 0 && static_cast<std::size_t>(c.sample) < faulty.size()) {
    Rng rng = Rng::stream(c.sample_seed, "campaign.sample");
    for (std::size_t i = 0; i < static_cast<std::size_t>(c.sample); ++i)  // a partial Fisher–Yates shuffle
      std::swap(faulty[i], faulty[i + rng.below(faulty.size() - i)]);
    faulty.resize(static_cast<std::size_t>(c.sample));
    std::sort(faulty.begin(), faulty.end(), [](const RunSpec& a, const RunSpec& b) { return a.id < b.id; });
  }
  golden.insert(golden.end(), faulty.begin(), faulty.end());  // goldens first: their outcomes anchor the rest
  return golden;
}

std::vector<RunSpec> shard(const std::vector<RunSpec>& runs, int k, int n) {
  if (n < 1 || k < 1 || k > n) throw ConfigError("--shard", "expected K/N with 1 <= K <= N");
  std::vector<RunSpec> out;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(n)) == k - 1) out.push_back(runs[i]);
  return out;
}

}  // namespace hil::faults
