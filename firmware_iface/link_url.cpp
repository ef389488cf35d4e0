#include "firmware_iface/link_url.hpp"

#include <charconv>

#include "common/error.hpp"

namespace hil::fwif {

LinkUrl LinkUrl::parse(std::string_view url) {
  LinkUrl u;
  u.text = std::string(url);
  const auto sep = url.find("://");
  if (sep == std::string_view::npos || sep == 0) throw ConfigError("link", "'" + u.text + "' is not a link URL (scheme://target)");
  u.scheme = std::string(url.substr(0, sep));
  std::string_view rest = url.substr(sep + 3);
  const auto q = rest.find('?');
  u.target = std::string(rest.substr(0, q));
  if (u.target.empty()) throw ConfigError("link", "'" + u.text + "' names no target");
  if (q != std::string_view::npos) {
    std::string_view query = rest.substr(q + 1);
    while (!query.empty()) {
      const auto amp = query.find('&');
      const std::string_view kv = query.substr(0, amp);
      const auto eq = kv.find('=');
      const std::string key(kv.substr(0, eq));
      if (key.empty()) throw ConfigError("link", "'" + u.text + "' has an empty query key");
      u.query[key] = eq == std::string_view::npos ? "1" : std::string(kv.substr(eq + 1));
      query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    }
  }
  return u;
}

long LinkUrl::number(const std::string& key, long fallback, long min, long max) const {
  const auto it = query.find(key);
  if (it == query.end()) return fallback;
  long v = 0;
  const auto r = std::from_chars(it->second.data(), it->second.data() + it->second.size(), v);
  if (r.ec != std::errc() || r.ptr != it->second.data() + it->second.size() || v < min || v > max)
    throw ConfigError("link", "'" + text + "': " + key + "=" + it->second + " is not a number in [" +
                                  std::to_string(min) + ", " + std::to_string(max) + "]");
  return v;
}

void LinkUrl::allowOnly(std::initializer_list<const char*> allowed) const {
  for (const auto& [k, v] : query) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw ConfigError("link", "'" + text + "': unknown option '" + k + "'" +
                                    (list.empty() ? " (this link takes none)" : " (expected " + list + ")"));
    }
  }
}

}  // namespace hil::fwif
