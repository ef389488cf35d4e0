#include "bench/yaml_reader.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/units.hpp"

namespace hil::bench {

YAML::Node YamlMap::get(const char* key) const {
  const YAML::Node& n = node_;  // const: a missing key reads as undefined instead of being created
  if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return n[key];
}

YamlMap::YamlMap(const YAML::Node& node, std::string path, std::shared_ptr<const std::string> file, std::shared_ptr<Marks> marks)
    : node_(node.IsDefined() ? node : YAML::Node()), path_(std::move(path)), file_(std::move(file)), marks_(std::move(marks)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    fail(node_, path_.empty() ? "(top level)" : path_, "expected a map of keys");
}

std::string YamlMap::path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

void YamlMap::fail(const YAML::Node& at, const std::string& key_path, const std::string& why) const {
  const YAML::Mark m = at.Mark();
  const std::string where = m.line >= 0 ? ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) : "";
  throw ConfigError(*file_ + where + ": " + key_path, why);
}

void YamlMap::fail(const char* key, const std::string& why) const {
  fail(get(key).IsDefined() ? get(key) : node_, path(key), why);
}

void YamlMap::allow(std::initializer_list<const char*> known) const {
  if (!node_.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail(kv.first, path_.empty() ? "(key)" : path_, "keys must be plain names");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) fail(kv.first, path(k.c_str()), "given twice (only one would count)");
    bool ok = false;
    for (const char* n : known) ok = ok || k == n;
    if (ok) continue;
    std::string list;
    for (const char* n : known) list += std::string(list.empty() ? "" : ", ") + n;
    fail(kv.first, path(k.c_str()), "unknown key (expected one of: " + list + ")");
  }
}

template <typename T>
T YamlMap::scalar(const char* key, const char* expected) const {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) fail(n, path(key), std::string("expected ") + expected);
  try {
    return n.as<T>();
  } catch (const YAML::BadConversion&) {
    fail(n, path(key), std::string("expected ") + expected + ", got '" + n.Scalar() + "'");
  }
}

void YamlMap::read(const char* key, double& out) const {
  if (!has(key)) return;
  mark(key);
  const double v = scalar<double>(key, "a number");
  if (!std::isfinite(v)) fail(key, "must be finite");
  out = v;
}

void YamlMap::read(const char* key, int& out) const {
  mark(key);
  if (has(key)) out = scalar<int>(key, "an integer");
}

void YamlMap::read(const char* key, std::uint64_t& out) const {
  if (has(key)) out = scalar<std::uint64_t>(key, "a non-negative integer");
}

void YamlMap::read(const char* key, bool& out) const {
  if (has(key)) out = scalar<bool>(key, "true or false");
}

void YamlMap::read(const char* key, std::string& out) const {
  if (has(key)) out = scalar<std::string>(key, "a string");
}

void YamlMap::read(const char* key, SimTime& out) const {
  if (!has(key)) return;
  mark(key);
  const std::string text = scalar<std::string>(key, "a duration such as '100 ms'");
  if (!parseDuration(text, out)) fail(key, "expected a duration with its unit (us, ms, s, min), e.g. '100 ms'; got '" + text + "'");
}

void YamlMap::read(const char* key, Eigen::Vector2d& out) const {
  if (!has(key)) return;
  mark(key);
  const YAML::Node n = get(key);
  if (!n.IsSequence() || n.size() != 2) fail(n, path(key), "expected [x, y]");
  try {
    out = {n[0].as<double>(), n[1].as<double>()};
  } catch (const YAML::BadConversion&) {
    fail(n, path(key), "expected two numbers [x, y]");
  }
  if (!out.allFinite()) fail(n, path(key), "must be finite");
}

void YamlMap::readDegrees(const char* key, double& radians) const {
  double deg = radToDeg(radians);
  read(key, deg);
  radians = degToRad(deg);
}

void YamlMap::mark(const char* key) const {
  if (!marks_ || !has(key)) return;
  const YAML::Mark m = get(key).Mark();
  (*marks_)[path(key)] = *file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string locate(const YamlMap::Marks& marks, const std::string& key_path) {
  for (std::string k = key_path; !k.empty();) {
    if (const auto it = marks.find(k); it != marks.end()) return it->second;
    const auto cut = k.find_last_of(".[");
    k = cut == std::string::npos ? "" : k.substr(0, cut);
  }
  return "";
}

YamlMap YamlMap::child(const char* key) const {
  mark(key);
  return YamlMap(get(key), path(key), file_, marks_);
}

std::vector<YamlMap> YamlMap::maps(const char* key) const {
  std::vector<YamlMap> out;
  if (!has(key)) return out;
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(n, path(key), "expected a list");
  mark(key);
  for (std::size_t i = 0; i < n.size(); ++i) out.emplace_back(n[i], path(key) + "[" + std::to_string(i) + "]", file_, marks_);
  return out;
}

std::vector<Eigen::Vector2d> YamlMap::points(const char* key) const {
  std::vector<Eigen::Vector2d> out;
  if (!has(key)) return out;
  mark(key);
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(n, path(key), "expected a list of [x, y]");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    const std::string at = path(key) + "[" + std::to_string(i) + "]";
    if (!p.IsSequence() || p.size() != 2) fail(p, at, "expected [x, y]");
    try {
      out.emplace_back(p[0].as<double>(), p[1].as<double>());
    } catch (const YAML::BadConversion&) {
      fail(p, at, "expected two numbers [x, y]");
    }
  }
  return out;
}

bool parseDuration(const std::string& text, SimTime& out) {
  std::istringstream in(text);
  double value = 0.0;
  std::string unit, rest;
  if (!(in >> value) || !(in >> unit) || (in >> rest) || !std::isfinite(value)) return false;
  double us = 0.0;
  if (unit == "us") us = value;
  else if (unit == "ms") us = value * 1e3;
  else if (unit == "s") us = value * 1e6;
  else if (unit == "min") us = value * 6e7;
  else return false;
  if (std::abs(us) > 9.0e15) return false;
  out = SimTime::us(static_cast<std::int64_t>(std::llround(us)));
  return true;
}

}  // namespace hil::bench
