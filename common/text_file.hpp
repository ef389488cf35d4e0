#pragma once
// A whole file as text, for readers that parse it at once (scenarios, campaigns, signal maps,
// DBCs, reports). nullopt when the file cannot be opened: each caller says what it expected the
// file to be, in its own error. Written whole or not at all: a reader never finds half a report.
// Folders for output are made here too, with the same kind of error.

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "common/error.hpp"

namespace hil {

inline std::optional<std::string> readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `path` through "<path>.part", renamed over `path` once complete: a killed
// process or a full disk leaves the old file (or none), never a truncated one. Throws
// ConfigError naming the file and why (the temporary file is removed).
inline void writeTextFile(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path part = path.string() + ".part";
  bool ok = false;
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    ok = out && out.write(text.data(), static_cast<std::streamsize>(text.size())) && out.flush();
  }
  std::error_code ec;
  if (ok) std::filesystem::rename(part, path, ec);
  if (ok && !ec) return;
  const std::string why = ok ? ec.message() : "cannot write (a full disk, or no permission)";
  std::filesystem::remove(part, ec);
  throw ConfigError(path.string(), why);
}

// Creates `dir` and its parents; throws ConfigError naming the folder and why (a read-only or
// full file system is the user's to mend, not an internal error).
inline void createDirectories(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError(dir.string(), "cannot create the folder: " + ec.message());
}

}  // namespace hil
