#include "fault_injection/campaign.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/error.hpp"
#include "common/random.hpp"

namespace hil::faults {
namespace {

struct At {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& why) const {
    const YAML::Mark m = n.Mark();
    throw ConfigError(file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": " + key, why);
  }
};

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// "30 s" → "30s", "serve_start" → "serve_start": a compact, file-name-safe tag.
std::string tag(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

void allow(const At& at, const YAML::Node& m, const std::string& path, std::initializer_list<const char*> known) {
  if (!m.IsMap()) at.fail(m, path, "expected a map");
  std::set<std::string> seen;
  for (const auto& kv : m) {
    if (!kv.first.IsScalar()) at.fail(kv.first, path.empty() ? "(key)" : path, "keys must be plain names");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) at.fail(kv.first, path.empty() ? k : path + "." + k, "given twice");
    if (std::none_of(known.begin(), known.end(), [&](const char* n) { return k == n; }))
      at.fail(kv.first, path.empty() ? k : path + "." + k, "unknown key");
  }
}

std::vector<std::string> strings(const At& at, const YAML::Node& n, const std::string& key) {
  std::vector<std::string> out;
  if (!n.IsSequence()) at.fail(n, key, "expected a list");
  for (const auto& v : n) {
    if (!v.IsScalar()) at.fail(v, key, "expected a list of values");
    out.push_back(v.as<std::string>());
  }
  return out;
}

void matrix(const At& at, const YAML::Node& m, std::vector<FaultSetSpec>& out) {
  allow(at, m, "fault_matrix", {"targets", "modes", "at", "for", "magnitude"});
  for (const char* k : {"targets", "modes", "at", "for"})
    if (!m[k]) at.fail(m, std::string("fault_matrix.") + k, "missing");
  const auto targets = strings(at, m["targets"], "fault_matrix.targets");
  const auto modes = strings(at, m["modes"], "fault_matrix.modes");
  const auto starts = strings(at, m["at"], "fault_matrix.at");
  const auto lengths = strings(at, m["for"], "fault_matrix.for");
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
          if (m["magnitude"]) f["magnitude"] = m["magnitude"];
          YAML::Node list(YAML::NodeType::Sequence);
          list.push_back(f);
          out.push_back({target + "." + mode + "@" + tag(start) + "+" + tag(length), emit(list)});
        }
}

}  // namespace

CampaignSpec parseCampaign(const std::string& yaml, const std::string& file, const std::filesystem::path& dir) {
  const At at{file};
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), e.msg);
  }
  allow(at, root, "", {"name", "scenarios", "seeds", "fault_sets", "fault_matrix", "sample", "sample_seed", "tolerance"});
  CampaignSpec c;
  c.file = file;
  c.name = root["name"] ? root["name"].as<std::string>() : std::filesystem::path(file).stem().string();
  if (!root["scenarios"]) at.fail(root, "scenarios", "a campaign needs at least one scenario");
  for (const std::string& s : strings(at, root["scenarios"], "scenarios")) {
    const std::filesystem::path p = dir / s;
    if (!std::ifstream(p)) at.fail(root["scenarios"], "scenarios", "cannot read '" + p.string() + "'");
    c.scenarios.push_back(p);
  }
  try {
    if (const YAML::Node s = root["seeds"]) {
      c.seeds.clear();
      if (s.IsMap()) {
        allow(at, s, "seeds", {"first", "count"});
        const auto first = s["first"] ? s["first"].as<std::uint64_t>() : 1, count = s["count"].as<std::uint64_t>();
        if (count == 0 || count > 100000) at.fail(s, "seeds.count", "must be in [1, 100000]");
        for (std::uint64_t k = 0; k < count; ++k) c.seeds.push_back(first + k);
      } else {
        for (const auto& v : s) c.seeds.push_back(v.as<std::uint64_t>());
      }
      if (c.seeds.empty()) at.fail(s, "seeds", "no seed");
    }
    if (root["sample"]) c.sample = root["sample"].as<int>();
    if (root["sample_seed"]) c.sample_seed = root["sample_seed"].as<std::uint64_t>();
    if (root["tolerance"]) c.tolerance = root["tolerance"].as<double>();
  } catch (const YAML::BadConversion& e) {
    at.fail(root, "(campaign)", std::string("wrong type: ") + e.what());
  }
  if (c.sample < 0) at.fail(root["sample"], "sample", "must be >= 0");
  if (!(c.tolerance >= 0.0 && c.tolerance < 10.0)) at.fail(root["tolerance"], "tolerance", "must be in [0, 10)");
  if (const YAML::Node sets = root["fault_sets"]) {
    if (!sets.IsSequence()) at.fail(sets, "fault_sets", "expected a list");
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const std::string key = "fault_sets[" + std::to_string(i) + "]";
      allow(at, sets[i], key, {"name", "faults"});
      if (!sets[i]["name"] || !sets[i]["faults"] || !sets[i]["faults"].IsSequence())
        at.fail(sets[i], key, "needs a name and a list of faults");
      c.fault_sets.push_back({sets[i]["name"].as<std::string>(), emit(sets[i]["faults"])});
    }
  }
  if (const YAML::Node m = root["fault_matrix"]) matrix(at, m, c.fault_sets);
  for (std::size_t i = 0; i < c.fault_sets.size(); ++i) {
    if (c.fault_sets[i].name == "none") at.fail(root, "fault_sets", "'none' names the golden run; choose another name");
    for (std::size_t j = 0; j < i; ++j)
      if (c.fault_sets[i].name == c.fault_sets[j].name) at.fail(root, "fault_sets", "fault set '" + c.fault_sets[i].name + "' is named twice");
  }
  return c;
}

CampaignSpec loadCampaign(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), "cannot read the campaign file");
  std::stringstream s;
  s << in.rdbuf();
  return parseCampaign(s.str(), path.string(), path.parent_path());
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
