#include "common/yaml_archive.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/units.hpp"

namespace hil::config {

struct YamlArchive::Node {
  YAML::Node yaml;
};

namespace {

Location locationOf(const YAML::Mark& m, const std::string& file) {
  if (m.line < 0) return Location{file};
  return Location{file, m.line + 1, m.column + 1};
}

std::string joined(std::span<const std::string_view> names) {
  std::string list;
  for (const std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  return list;
}

}  // namespace

Location Marks::find(const std::string& key_path) const {
  for (std::string k = key_path; !k.empty();) {
    if (const auto it = at_.find(k); it != at_.end()) return it->second;
    const auto cut = k.find_last_of(".[");
    k = cut == std::string::npos ? "" : k.substr(0, cut);
  }
  return {};
}

YamlArchive::YamlArchive(std::shared_ptr<const Node> node, std::string path, std::shared_ptr<const std::string> file,
                         std::shared_ptr<Marks> marks)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)), marks_(std::move(marks)) {}

YamlArchive YamlArchive::parse(const std::string& text, const std::string& file, std::shared_ptr<Marks> marks) {
  try {
    return YamlArchive(std::make_shared<const Node>(Node{YAML::Load(text)}), "", std::make_shared<const std::string>(file),
                       std::move(marks));
  } catch (const YAML::Exception& e) {
    throw ConfigError(locationOf(e.mark, file), "", e.msg);
  }
}

std::string YamlArchive::path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

Location YamlArchive::location() const { return locationOf(node_->yaml.Mark(), *file_); }

Location YamlArchive::location(const char* key) const {
  const YAML::Node& n = node_->yaml;  // const: a missing key reads as undefined instead of being created
  if (n.IsMap() && n[key].IsDefined()) return locationOf(n[key].Mark(), *file_);
  return location();
}

void YamlArchive::fail(const std::string& why) const {
  throw ConfigError(location(), path_.empty() ? "(top level)" : path_, why);
}

void YamlArchive::fail(const char* key, const std::string& why) const { throw ConfigError(location(key), path(key), why); }

bool YamlArchive::has(const char* key) const {
  const YAML::Node& n = node_->yaml;
  return n.IsMap() && n[key].IsDefined() && !n[key].IsNull();
}

YamlArchive YamlArchive::at(const char* key) const {
  mark(key);
  const YAML::Node& n = node_->yaml;
  const bool given = n.IsMap() && n[key].IsDefined();
  const YAML::Node v = given ? n[key] : YAML::Node(YAML::NodeType::Undefined);  // absent: a section with no keys
  return YamlArchive(std::make_shared<const Node>(Node{v}), path(key), file_, marks_);
}

void YamlArchive::mark(const char* key) const {
  if (marks_ && has(key)) marks_->set(path(key), location(key));
}

bool YamlArchive::isMap() const { return node_->yaml.IsMap(); }
bool YamlArchive::isList() const { return node_->yaml.IsSequence(); }

std::string YamlArchive::scalar(std::string_view expected) const {
  if (!node_->yaml.IsScalar()) fail("expected " + std::string(expected));
  return node_->yaml.Scalar();
}

std::vector<YamlArchive> YamlArchive::items() const {
  const YAML::Node& n = node_->yaml;
  if (!n.IsSequence()) fail("expected a list");
  std::vector<YamlArchive> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(YamlArchive(std::make_shared<const Node>(Node{n[i]}), path_ + "[" + std::to_string(i) + "]", file_, marks_));
    if (marks_) marks_->set(out.back().path(), out.back().location());
  }
  return out;
}

std::vector<YamlEntry> YamlArchive::entries() const {
  const YAML::Node& n = node_->yaml;
  std::vector<YamlEntry> out;
  if (!n.IsDefined() || n.IsNull()) return out;  // an empty section
  if (!n.IsMap()) fail("expected a map of keys");
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const Location key_at = locationOf(kv.first.Mark(), *file_);
    if (!kv.first.IsScalar()) throw ConfigError(key_at, path_.empty() ? "(key)" : path_, "keys must be plain names");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) throw ConfigError(key_at, path(k.c_str()), "given twice (only one would count)");
    out.push_back({k, key_at, YamlArchive(std::make_shared<const Node>(Node{kv.second}), path(k.c_str()), file_, marks_)});
  }
  return out;
}

std::string YamlArchive::flow() const {
  YAML::Emitter e;
  e << YAML::Flow << node_->yaml;
  return e.c_str();
}

void YamlArchive::checkKeys(const std::vector<std::string>& known) const {
  for (const YamlEntry& e : entries()) {
    bool ok = false;
    for (const std::string& k : known) ok = ok || k == e.key;
    if (ok) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(e.key_at, e.value.path(), "unknown key (expected one of: " + list + ")");
  }
}

void YamlArchive::required(const char* key) const {
  if (!node_->yaml.IsDefined()) return;  // an absent section requires nothing
  if (!has(key)) fail(key, "missing: this key is required");
}

template <class T>
T YamlArchive::value(std::string_view expected) const {
  const std::string text = scalar(expected);
  try {
    return node_->yaml.as<T>();
  } catch (const YAML::BadConversion&) {
    fail("expected " + std::string(expected) + ", got '" + text + "'");
  }
}

template <class T>
bool YamlArchive::read(const char* key, T& out, std::string_view expected) const {
  if (!has(key)) return false;
  out = at(key).value<T>(expected);
  return true;
}

bool YamlArchive::field(const char* key, double& v, std::string_view, std::string_view) {
  double x = v;
  if (!read(key, x, "a number")) return false;
  if (!std::isfinite(x)) fail(key, "must be finite");
  v = x;
  return true;
}

bool YamlArchive::field(const char* key, int& v, std::string_view, std::string_view) { return read(key, v, "an integer"); }

bool YamlArchive::field(const char* key, std::uint32_t& v, std::string_view, std::string_view) {
  return read(key, v, "a non-negative integer");
}

bool YamlArchive::field(const char* key, std::uint64_t& v, std::string_view, std::string_view) {
  return read(key, v, "a non-negative integer");
}

bool YamlArchive::field(const char* key, bool& v, std::string_view, std::string_view) { return read(key, v, "true or false"); }

bool YamlArchive::field(const char* key, std::string& v, std::string_view, std::string_view) { return read(key, v, "a string"); }

bool YamlArchive::field(const char* key, SimTime& v, std::string_view, std::string_view) {
  std::string text;
  if (!read(key, text, "a duration such as '100 ms'")) return false;
  if (!parseDuration(text, v)) fail(key, "expected a duration with its unit (us, ms, s, min), e.g. '100 ms'; got '" + text + "'");
  return true;
}

bool YamlArchive::field(const char* key, std::chrono::milliseconds& v, std::string_view unit, std::string_view doc) {
  SimTime t = SimTime::ms(v.count());
  if (!field(key, t, unit, doc)) return false;
  v = std::chrono::milliseconds(t.count() / 1000);  // whole milliseconds, truncated
  return true;
}

namespace {

// [x, y] of two finite numbers, or the reason it is not.
std::string point(const YAML::Node& n, Eigen::Vector2d& out) {
  if (!n.IsSequence() || n.size() != 2) return "expected [x, y]";
  try {
    out = {n[0].as<double>(), n[1].as<double>()};
  } catch (const YAML::BadConversion&) {
    return "expected two numbers [x, y]";
  }
  return out.allFinite() ? "" : "must be finite";
}

}  // namespace

bool YamlArchive::field(const char* key, Eigen::Vector2d& v, std::string_view, std::string_view) {
  if (!has(key)) return false;
  const YamlArchive n = at(key);
  Eigen::Vector2d p;
  if (const std::string why = point(n.node_->yaml, p); !why.empty()) n.fail(why);
  v = p;
  return true;
}

bool YamlArchive::field(const char* key, std::vector<Eigen::Vector2d>& v, std::string_view, std::string_view) {
  if (!has(key)) return false;
  const YamlArchive list = at(key);
  if (!list.isList()) list.fail("expected a list of [x, y]");
  std::vector<Eigen::Vector2d> out;
  for (const YamlArchive& item : list.items()) {
    if (const std::string why = point(item.node_->yaml, out.emplace_back()); !why.empty()) item.fail(why);
  }
  v = std::move(out);
  return true;
}

bool YamlArchive::field(const char* key, std::vector<std::string>& v, std::string_view, std::string_view) {
  if (!has(key)) return false;
  std::vector<std::string> out;
  for (const YamlArchive& item : at(key).items()) out.push_back(item.scalar("a list of values"));
  v = std::move(out);
  return true;
}

bool YamlArchive::field(const char* key, std::vector<std::uint64_t>& v, std::string_view, std::string_view) {
  if (!has(key)) return false;
  std::vector<std::uint64_t> out;
  for (const YamlArchive& item : at(key).items()) out.push_back(item.value<std::uint64_t>("a non-negative integer"));
  v = std::move(out);
  return true;
}

bool YamlArchive::degrees(const char* key, double& radians, std::string_view doc) {
  // Absent, the value makes the same round trip through degrees: runs stay bit for bit as they were.
  double deg = radToDeg(radians);
  const bool given = field(key, deg, "deg", doc);
  radians = degToRad(deg);
  return given;
}

bool YamlArchive::pair(const char* key, double& x, double& y, std::string_view unit, std::string_view doc) {
  Eigen::Vector2d v{x, y};
  if (!field(key, v, unit, doc)) return false;
  x = v.x();
  y = v.y();
  return true;
}

std::size_t YamlArchive::nameIndex(const char* key, std::span<const std::string_view> names) {
  std::string text;
  field(key, text, "", "");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == text) return i;
  fail(key, "unknown value '" + text + "' (expected one of: " + joined(names) + ")");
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

}  // namespace hil::config
