// The DBC corpus (tests/firmware_iface/dbc/): one small file per CANdb++ convention or tolerated
// irregularity, each stating what reading it must give in "// expect-…:" comment lines:
//   expect-warning: LINE:COLUMN TOLERANCE      every warning, in order, and no others
//   expect-frame: MESSAGE HEX SIG=VALUE …      decoded values ("-": not selected; "dropped": gone)
//   expect-id: MESSAGE 0xID std|ext            expect-cycle: MESSAGE MS
//   expect-comment: MESSAGE[.SIGNAL] TEXT      expect-value: MESSAGE.SIGNAL RAW TEXT
//   expect-nodes: NODE …                       expect-table: TABLE RAW TEXT
// Every file also: fails with --strict exactly when it has warnings, and `format` writes a DBC
// that parses back to the same catalogue, without warnings but for names that start with a digit
// and signals that run past their message's end (format keeps both as they decode).
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "common/text_file.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/dbc_writer.hpp"
#include "firmware_iface/signal_codec.hpp"

namespace hil::fwif {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(HIL_SOURCE_DIR) / "tests/firmware_iface/dbc"))
    if (e.path().extension() == ".dbc") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string slurp(const fs::path& p) { return readTextFile(p).value_or(""); }

// The "// expect-KIND: rest" lines of a file, in order.
std::vector<std::pair<std::string, std::string>> expectations(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("// expect-", 0) != 0) continue;
    const auto colon = line.find(": ");
    out.emplace_back(line.substr(10, colon - 10), line.substr(colon + 2));
  }
  return out;
}

CanFrame frameOf(const Message& m, const std::string& hex) {
  CanFrame f;
  f.id = m.id;
  f.extended = m.extended;
  f.len = static_cast<std::uint8_t>(hex.size() / 2);
  f.fd = f.len > 8;
  for (std::size_t i = 0; i < f.len; ++i) f.data[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
  return f;
}

void checkFrame(const Dbc& dbc, const std::string& spec) {
  std::istringstream in(spec);
  std::string name, hex;
  in >> name >> hex;
  const Message* m = dbc.find(name);
  ASSERT_NE(m, nullptr) << name;
  const CanFrame f = frameOf(*m, hex);
  ASSERT_EQ(f.len, m->dlc) << spec;
  const SignalCodec codec(*m);
  std::vector<double> decoded(m->signals.size());
  codec.decode(f, decoded);
  for (std::string item; in >> item;) {
    const auto eq = item.find('=');
    const std::string sig = item.substr(0, eq), want = item.substr(eq + 1);
    const int i = m->signalIndex(sig);
    if (want == "dropped") {
      EXPECT_LT(i, 0) << spec << ": " << sig << " should be dropped";
      continue;
    }
    ASSERT_GE(i, 0) << spec << ": no signal " << sig;
    const double got = decoded[static_cast<std::size_t>(i)];
    const double one = codec.physical(f, static_cast<std::size_t>(i));
    EXPECT_TRUE(std::isnan(got) ? std::isnan(one) : got == one) << spec << ": decode and physical differ";
    if (want == "-") {
      EXPECT_TRUE(std::isnan(got)) << spec << ": " << sig << " = " << got << ", expected not selected";
    } else {
      EXPECT_NEAR(got, std::stod(want), 1e-9 * std::max(1.0, std::abs(std::stod(want)))) << spec << ": " << sig;
    }
  }
}

const Signal* signalNamed(const Dbc& dbc, const std::string& dotted) {
  const auto dot = dotted.find('.');
  const Message* m = dbc.find(dotted.substr(0, dot));
  if (m == nullptr || dot == std::string::npos) return nullptr;
  const int i = m->signalIndex(dotted.substr(dot + 1));
  return i < 0 ? nullptr : &m->signals[static_cast<std::size_t>(i)];
}

void checkComment(const Dbc& dbc, const std::string& spec) {
  const auto space = spec.find(' ');
  const std::string target = spec.substr(0, space), text = spec.substr(space + 1);
  if (target.find('.') == std::string::npos) {
    ASSERT_NE(dbc.find(target), nullptr) << spec;
    EXPECT_EQ(dbc.find(target)->comment, text);
  } else {
    ASSERT_NE(signalNamed(dbc, target), nullptr) << spec;
    EXPECT_EQ(signalNamed(dbc, target)->comment, text);
  }
}

void checkOne(const Dbc& dbc, const std::string& kind, const std::string& spec) {
  std::istringstream in(spec);
  std::string a, b, c;
  if (kind == "frame") return checkFrame(dbc, spec);
  if (kind == "comment") return checkComment(dbc, spec);
  in >> a >> b;
  std::getline(in >> std::ws, c);
  if (kind == "id") {
    ASSERT_NE(dbc.find(a), nullptr) << spec;
    EXPECT_EQ(dbc.find(a)->id, std::stoul(b, nullptr, 16)) << spec;
    EXPECT_EQ(dbc.find(a)->extended, c == "ext") << spec;
  } else if (kind == "cycle") {
    ASSERT_NE(dbc.find(a), nullptr) << spec;
    EXPECT_EQ(dbc.cycleTimeMs(*dbc.find(a)), std::stoi(b)) << spec;
  } else if (kind == "value") {
    ASSERT_NE(signalNamed(dbc, a), nullptr) << spec;
    EXPECT_EQ(signalNamed(dbc, a)->values.at(std::stoll(b)), c) << spec;
  } else if (kind == "table") {
    EXPECT_EQ(dbc.value_tables.at(a).at(std::stoll(b)), c) << spec;
  } else if (kind == "nodes") {
    std::vector<std::string> nodes{a};
    for (std::istringstream rest(b + " " + c); rest >> a;) nodes.push_back(a);
    EXPECT_EQ(dbc.nodes, nodes);
  } else if (kind != "warning") {
    ADD_FAILURE() << "unknown expectation expect-" << kind;
  }
}

// The catalogue without what depends on where and how it was written.
Dbc comparable(Dbc d) {
  d.file.clear();
  d.warnings.clear();
  for (Message& m : d.messages) {
    m.line = 0;
    for (Signal& s : m.signals) s.line = 0;
  }
  return d;
}

TEST(DbcCorpus, EveryFileReadsAsItsExpectationsSay) {
  const auto files = corpus();
  ASSERT_GE(files.size(), 15u);
  for (const fs::path& p : files) {
    SCOPED_TRACE(p.filename().string());
    const std::string text = slurp(p);
    const Dbc dbc = parseDbc(text, p.filename().string());
    std::vector<std::string> want, got;
    for (const auto& [kind, spec] : expectations(text)) {
      if (kind == "warning") want.push_back(spec);
      checkOne(dbc, kind, spec);
    }
    for (const DbcWarning& w : dbc.warnings)
      got.push_back(std::to_string(w.line) + ":" + std::to_string(w.column) + " " + w.tolerance);
    EXPECT_EQ(got, want);
  }
}

TEST(DbcCorpus, StrictRefusesExactlyTheFilesWithWarningsAtAWarningsPlace) {
  for (const fs::path& p : corpus()) {
    SCOPED_TRACE(p.filename().string());
    const std::string text = slurp(p);
    const Dbc lenient = parseDbc(text, "f.dbc");
    if (lenient.warnings.empty()) {
      EXPECT_NO_THROW(parseDbc(text, "f.dbc", DbcOptions{true}));
      continue;
    }
    try {
      parseDbc(text, "f.dbc", DbcOptions{true});
      ADD_FAILURE() << "accepted with --strict";
    } catch (const DbcError& e) {
      bool at_a_warning = false;
      for (const DbcWarning& w : lenient.warnings) at_a_warning |= w.line == e.line() && w.column == e.column();
      EXPECT_TRUE(at_a_warning) << e.what();
      EXPECT_NE(std::string(e.what()).find("--strict"), std::string::npos) << e.what();
    }
  }
}

TEST(DbcCorpus, FormatParsesBackToTheSameCatalogue) {
  for (const fs::path& p : corpus()) {
    SCOPED_TRACE(p.filename().string());
    const Dbc dbc = parseDbc(slurp(p), p.filename().string());
    const std::string canonical = writeDbc(dbc);
    const Dbc back = parseDbc(canonical, "formatted.dbc");
    // Canonical output is regular, but for what format must keep to decode the same: the names and
    // the signals that run past their message's end.
    for (const DbcWarning& w : back.warnings)
      EXPECT_TRUE(w.tolerance == "name-starts-with-digit" || w.tolerance == "signal-past-end") << describe(back, w);
    EXPECT_TRUE(comparable(back) == comparable(dbc)) << canonical;
    EXPECT_EQ(writeDbc(back), canonical) << "format is not a fixed point";
  }
}

}  // namespace
}  // namespace hil::fwif
