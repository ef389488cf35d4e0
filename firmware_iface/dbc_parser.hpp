#pragma once
// DBC reader. Accepts the Vector DBC format as CANdb++ and cantools write it: messages and
// signals, comments, attribute definitions/defaults/values, value tables and descriptions,
// signal value types, simple and extended multiplexing, CANdb++ long names. Sections it does not
// model (environment variables, signal groups, relations, categories, filters, …) are read and
// skipped whole. Lenient by default: the irregularities years of hand edits leave (docs/dbc.md
// lists each) are read one stated way and recorded as warnings in Dbc::warnings, with
// file:line:column; DbcOptions::strict turns them into errors. A malformed file is rejected with
// file:line:column and a reason.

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

struct DbcOptions {
  bool strict = false;  // every tolerated irregularity is an error
};

Dbc parseDbc(std::string_view text, const std::string& file_name = "<dbc>", const DbcOptions& options = {});
Dbc loadDbc(const std::filesystem::path& path, const DbcOptions& options = {});
// "file:line:column: reason [tolerance]", as hil_dbc check prints a warning.
std::string describe(const Dbc& dbc, const DbcWarning& w);

}  // namespace hil::fwif
