#pragma once
// A whole file as text, for readers that parse it at once (scenarios, campaigns, signal maps,
// DBCs, reports). nullopt when the file cannot be opened: each caller says what it expected the
// file to be, in its own error.

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace hil {

inline std::optional<std::string> readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace hil
