#pragma once
// Errors, in three tiers: a caller's misuse or a bad definition throws ConfigError at the
// boundary; internal invariants assert; run-time I/O returns a status (never throws).

#include <sstream>
#include <stdexcept>
#include <string>

namespace hil {

// Where a value was written: "file:line:column" (line and column 1-based; 0 when unknown).
struct Location {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return !file.empty(); }
  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

// A definition value that cannot work. `key` is the dotted path of the offending field as it is
// spelled in scenario files ("plant.chassis.wheel_radius"); `where`, when known, the place in
// the file that set it. what() is "where: key: reason", leaving out the parts that are empty.
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string key, const std::string& reason) : ConfigError(Location{}, std::move(key), reason) {}
  ConfigError(Location where, std::string key, const std::string& reason)
      : std::invalid_argument(text(where, key, reason)), where_(std::move(where)), key_(std::move(key)), reason_(reason) {}

  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }
  const Location& where() const { return where_; }
  // The same error, at `where`.
  ConfigError at(Location where) const { return ConfigError(std::move(where), key_, reason_); }

 private:
  static std::string text(const Location& where, const std::string& key, const std::string& reason) {
    std::string s = where.str();
    for (const std::string* part : {&key, &reason})
      if (!part->empty()) s += (s.empty() ? "" : ": ") + *part;
    return s;
  }

  Location where_;
  std::string key_;
  std::string reason_;
};

// Collects the context of a validate() call: `check(cond, "field", "must be > 0", value)`.
class Validator {
 public:
  explicit Validator(std::string prefix) : prefix_(std::move(prefix)) {}

  template <typename T>
  void check(bool ok, const char* field, const char* rule, const T& value) const {
    if (ok) return;
    std::ostringstream s;
    s << rule << " (got " << value << ")";
    throw ConfigError(path(field), s.str());
  }
  void check(bool ok, const char* field, const char* rule) const {
    if (!ok) throw ConfigError(path(field), rule);
  }
  std::string path(const char* field) const { return prefix_.empty() ? field : prefix_ + "." + field; }

 private:
  std::string prefix_;
};

}  // namespace hil
