#include "common/config_doc.hpp"

#include <cstdio>

#include "common/units.hpp"

namespace hil::config {
namespace {

std::string fallbackText(const KeyDoc& r) {
  if (r.fallback.empty() || !r.literal) return r.fallback;
  return "`" + r.fallback + "`";
}

std::string listText(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
  return "[" + s + "]";
}

// Whether `key` lies under the table `prefix` ("" holds everything).
bool under(const std::string& key, const std::string& prefix) {
  return prefix.empty() || (key.size() > prefix.size() + 1 && key.compare(0, prefix.size(), prefix) == 0 &&
                            key[prefix.size()] == '.');
}

// The table a row goes to: the longest prefix it lies under.
const std::string* tableOf(const KeyDoc& row, std::span<const std::string> tables) {
  const std::string* best = nullptr;
  for (const std::string& t : tables)
    if (under(row.key, t) && (best == nullptr || t.size() > best->size())) best = &t;
  return best;
}

std::string heading(const std::vector<KeyDoc>& rows, const std::string& table) {
  if (table.empty()) return "#### The top level\n";
  const std::string key = table.ends_with("[]") ? table.substr(0, table.size() - 2) : table;
  for (const KeyDoc& r : rows)
    if (r.key == key) return "#### `" + table + "`: " + r.doc + "\n";
  return "#### `" + table + "`\n";
}

}  // namespace

KeyDoc& DocArchive::row(const char* key, std::string_view unit, std::string fallback, std::string_view doc) {
  return rows_->emplace_back(KeyDoc{path(key), std::string(unit), std::move(fallback), std::string(doc)});
}

bool DocArchive::field(const char* key, const double& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, numberText(v), doc);
}

bool DocArchive::field(const char* key, const int& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, std::to_string(v), doc);
}

bool DocArchive::field(const char* key, const std::uint32_t& v, std::string_view unit, std::string_view doc) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%X", v);
  return add(key, unit, hex, doc);
}

bool DocArchive::field(const char* key, const std::uint64_t& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, std::to_string(v), doc);
}

bool DocArchive::field(const char* key, const bool& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, v ? "true" : "false", doc);
}

bool DocArchive::field(const char* key, const std::string& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, v, doc);
}

bool DocArchive::field(const char* key, const SimTime& v, std::string_view unit, std::string_view doc) {
  if (v == SimTime::max()) {
    row(key, unit, "none", doc).literal = false;
    return false;
  }
  return add(key, unit, durationText(v), doc);
}

bool DocArchive::field(const char* key, const std::chrono::milliseconds& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, durationText(SimTime::ms(v.count())), doc);
}

bool DocArchive::field(const char* key, const Eigen::Vector2d& v, std::string_view unit, std::string_view doc) {
  return add(key, unit, listText({numberText(v.x()), numberText(v.y())}), doc);
}

bool DocArchive::field(const char* key, const std::vector<std::string>& v, std::string_view unit, std::string_view doc) {
  if (v.empty()) {
    row(key, unit, "none", doc).literal = false;
    return false;
  }
  return add(key, unit, listText(v), doc);
}

bool DocArchive::field(const char* key, const std::vector<std::uint64_t>& v, std::string_view unit, std::string_view doc) {
  std::vector<std::string> items;
  for (const std::uint64_t i : v) items.push_back(std::to_string(i));
  return field(key, items, unit, doc);
}

bool DocArchive::degrees(const char* key, const double& radians, std::string_view doc) {
  return add(key, "deg", numberText(radToDeg(radians)), doc);
}

bool DocArchive::pair(const char* key, const double& x, const double& y, std::string_view unit, std::string_view doc) {
  return add(key, unit, listText({numberText(x), numberText(y)}), doc);
}

void DocArchive::required(const char* key) {
  for (KeyDoc& r : *rows_)
    if (r.key == path(key)) {
      r.fallback = "required";
      r.literal = false;
    }
}

std::string numberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string durationText(SimTime t) {
  const std::int64_t us = t.count();
  if (us % 1'000'000 == 0) return std::to_string(us / 1'000'000) + " s";
  if (us % 1'000 == 0) return std::to_string(us / 1'000) + " ms";
  return std::to_string(us) + " us";
}

std::string markdownTables(const std::vector<KeyDoc>& rows, std::span<const std::string> tables) {
  std::string out;
  for (const std::string& table : tables) {
    out += (out.empty() ? "" : "\n") + heading(rows, table) + "\n| key | default | unit | meaning |\n|---|---|---|---|\n";
    for (const KeyDoc& r : rows) {
      if (tableOf(r, tables) != &table) continue;
      const std::string key = "`" + (table.empty() ? r.key : r.key.substr(table.size() + 1)) + "`";
      out += "| " + (r.section ? "**" + key + "**" : key) + " | " + fallbackText(r) + " | " + r.unit + " | " + r.doc + " |\n";
    }
  }
  return out;
}

}  // namespace hil::config
