#pragma once
// Errors, in three tiers: a caller's misuse or a bad definition throws ConfigError at the
// boundary; internal invariants assert; run-time I/O returns a status (never throws).

#include <sstream>
#include <stdexcept>
#include <string>

namespace hil {

// A definition value that cannot work. `key` is the dotted path of the offending field as it is
// spelled in scenario files ("plant.chassis.wheel_radius"), so a file parser can add file:line.
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string key, const std::string& reason)
      : std::invalid_argument(key + ": " + reason), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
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
