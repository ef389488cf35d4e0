#pragma once
// Link URLs: scheme://target?key=value&key=value. Bad URLs throw ConfigError naming the URL.

#include <map>
#include <string>
#include <string_view>

namespace hil::fwif {

struct LinkUrl {
  std::string text;    // as given
  std::string scheme;  // "unix", "socketcan", "slcan", "inproc"
  std::string target;  // path, interface or name
  std::map<std::string, std::string> query;

  static LinkUrl parse(std::string_view url);
  // A numeric query value, or `fallback` when absent; throws ConfigError when malformed.
  long number(const std::string& key, long fallback, long min, long max) const;
  bool flag(const std::string& key) const { return query.count(key) != 0 && query.at(key) != "0"; }
  // Throws ConfigError for a query key not in `allowed` (typos are errors, not ignored).
  void allowOnly(std::initializer_list<const char*> allowed) const;
};

}  // namespace hil::fwif
