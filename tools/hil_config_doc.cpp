// hil_config_doc: the key tables of docs/scenario.md, made from the describe() lists of the
// scenario's definition structs (common/config_archive.hpp), so that the doc follows the code.
//   hil_config_doc                  print the tables
//   hil_config_doc --check FILE     exit 1 when FILE's tables are not these (a ctest runs it)
//   hil_config_doc --write FILE     put these in FILE
// The tables sit in FILE between the two marker lines below.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/scenario.hpp"
#include "common/config_doc.hpp"
#include "common/text_file.hpp"

namespace {

constexpr const char* kBegin =
    "<!-- key tables: made by tools/hil_config_doc from the describe() lists; "
    "build/tools/hil_config_doc --write docs/scenario.md -->\n";
constexpr const char* kEnd = "<!-- end of the key tables -->\n";

std::string tables() {
  hil::bench::Scenario defaults;
  std::vector<hil::config::KeyDoc> rows;
  hil::config::DocArchive doc(rows);
  defaults.describe(doc);
  const std::string layout[] = {"", "plant", "plant.arena.obstacles[]", "sensors", "checks", "faults[]"};
  return hil::config::markdownTables(rows, layout);
}

// FILE's text with `block` between the markers; "" when FILE has no markers.
std::string withTables(const std::string& text, const std::string& block) {
  const auto begin = text.find(kBegin), end = text.find(kEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return "";
  const auto from = begin + std::string(kBegin).size();
  return text.substr(0, from) + block + text.substr(end);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_config_doc: docs/scenario.md's key tables from the describe() lists"};
  std::string check, write;
  app.add_option("--check", check, "exit 1 when this file's tables differ");
  app.add_option("--write", write, "write the tables into this file");
  CLI11_PARSE(app, argc, argv);
  const std::string block = tables();
  const std::string file = check.empty() ? write : check;
  if (file.empty()) {
    std::cout << block;
    return 0;
  }
  const std::string text = hil::readTextFile(file).value_or("");  // unreadable: no markers, said below
  const std::string updated = withTables(text, block);
  if (updated.empty()) {
    std::fprintf(stderr, "%s: no key-table markers\n", file.c_str());
    return 2;
  }
  if (!write.empty()) {
    std::ofstream(write) << updated;
    return 0;
  }
  if (updated == text) return 0;
  std::fprintf(stderr, "%s: its key tables differ from the describe() lists; run build/tools/hil_config_doc --write %s\n",
               file.c_str(), file.c_str());
  return 1;
}
