#pragma once
// DBC reader. Accepts the Vector DBC format as CANdb++ and cantools write it: messages and
// signals, comments, attribute definitions/defaults/values, value tables and descriptions,
// signal value types, simple multiplexing. Sections it does not model (environment variables,
// signal groups, relations, extended multiplexing, …) are read and skipped whole. A malformed
// file is rejected with file:line:column and a reason.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "firmware_iface/dbc.hpp"

namespace hil::fwif {

class DbcError : public std::runtime_error {
 public:
  DbcError(const std::string& file, int line, int column, const std::string& reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_, column_;
  std::string reason_;
};

Dbc parseDbc(std::string_view text, const std::string& file_name = "<dbc>");
Dbc loadDbc(const std::filesystem::path& path);

}  // namespace hil::fwif
