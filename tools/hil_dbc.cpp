// hil_dbc: look at catalogues and frame logs.
//   hil_dbc check FILE.dbc [--strict] parse, list what was tolerated, summarise, print the bus load
//   hil_dbc format FILE.dbc           the file as a canonical DBC on stdout (hil_dbc_format.cpp)
//   hil_dbc sample FILE.dbc           random frames of every message, decoded, as JSON lines
//   hil_dbc decode LOG [--dbc FILE]   a candump log with every frame's signals decoded
//   hil_dbc synth --out DIR           sample frames of robot.dbc in every log format, plus their
//                                     decoded values as JSON lines (for cross-checks with other tools)
//   hil_dbc generate FILE.dbc --lang cpp|c|bench --out DIR
//                                     code for the catalogue (firmware_iface/codegen.hpp): C++ or C99
//                                     pack/parse for firmware, or the bench's group table; files are
//                                     rewritten only when their text changes (no needless rebuilds)
// Exit status: 0 ok, 1 a file could not be written, 2 bad input or usage (with --strict: any
// tolerated irregularity).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/error.hpp"
#include "common/random.hpp"
#include "firmware_iface/bus_load.hpp"
#include "firmware_iface/codegen.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/frame_log.hpp"
#include "firmware_iface/robot_dbc.hpp"
#include "firmware_iface/signal_codec.hpp"
#include "tools/hil_dbc_format.hpp"

namespace {

using namespace hil::fwif;
using hil::tools::formatDbc;
using hil::tools::printWarnings;
using hil::tools::sampleDbc;

hil::fwif::Dbc loadOrBuiltIn(const std::string& path) {
  return path.empty() ? parseDbc(robotDbcText(), "robot.dbc") : loadDbc(path);
}

int check(const std::string& path, bool strict) {
  const Dbc dbc = loadDbc(path, DbcOptions{strict});
  printWarnings(dbc);
  std::size_t signals = 0;
  for (const Message& m : dbc.messages) signals += m.signals.size();
  std::printf("%s: %zu messages, %zu signals, %zu nodes\n", path.c_str(), dbc.messages.size(), signals,
              dbc.nodes.size());
  try {
    const BusLoad load = nominalBusLoad(dbc, 1e6);
    std::printf("nominal bus load at 1 Mbit/s (worst-case stuffing): %.2f %%\n", 100.0 * load.fraction);
  } catch (const std::invalid_argument& e) {
    std::printf("bus load: %s\n", e.what());
  }
  return 0;
}

void printSignals(const Message& m, const CanFrame& f) {
  const SignalCodec codec(m);
  std::printf("  %s:", m.name.c_str());
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    const double v = codec.physical(f, i);
    if (std::isnan(v)) continue;
    const Signal& s = m.signals[i];
    std::printf(" %s=%.10g%s%s", s.name.c_str(), v, s.unit.empty() ? "" : " ", s.unit.c_str());
    if (const auto it = s.values.find(codec.raw(f, i)); it != s.values.end()) std::printf(" (%s)", it->second.c_str());
  }
  std::printf("\n");
}

int decode(const std::string& log, const std::string& dbc_path) {
  const Dbc dbc = loadOrBuiltIn(dbc_path);
  for (const LoggedFrame& lf : readCandumpLog(log)) {
    std::printf("(%s) %s %s\n", lf.time.str().c_str(), lf.channel.c_str(), toCandump(lf.frame).c_str());
    const Message* m = dbc.find(lf.frame.id, lf.frame.extended);
    if (m == nullptr) std::printf("  (not in the catalogue)\n");
    else if (lf.frame.len != m->dlc) std::printf("  %s: wrong length %d (the catalogue says %d)\n", m->name.c_str(), lf.frame.len, m->dlc);
    else printSignals(*m, lf.frame);
  }
  return 0;
}

std::string hex(const CanFrame& f) {
  std::string s;
  char b[3];
  for (std::size_t i = 0; i < f.len; ++i) std::snprintf(b, sizeof b, "%02X", f.data[i]), s += b;
  return s;
}

// A frame of a kind robot.dbc has none of: 29-bit, CAN FD (with and without bit-rate switch),
// remote request; random identifier and payload.
CanFrame otherFrame(int i, hil::Rng& rng) {
  CanFrame f;
  switch ((i / 5) % 4) {
    case 0: f.extended = true; break;
    case 1: f.fd = true; f.brs = true; break;
    case 2: f.fd = true; f.extended = true; break;
    default: f.rtr = true; break;
  }
  f.id = static_cast<std::uint32_t>(rng.below(f.extended ? 0x20000000u : 0x800u));
  f.len = f.fd ? fdLengthFor(rng.below(65)) : static_cast<std::uint8_t>(rng.below(9));
  if (!f.rtr)
    for (std::size_t k = 0; k < f.len; ++k) f.data[k] = static_cast<std::uint8_t>(rng.below(256));
  return f;
}

int synth(const std::string& dir, int count, std::uint64_t seed) {
  const Dbc dbc = parseDbc(robotDbcText(), "robot.dbc");
  std::filesystem::create_directories(dir);
  constexpr std::int64_t kStartUs = 1'700'000'000'000'000;  // the wall time of simulated 0 (2023-11-14 22:13:20 UTC)
  FrameLog log({dir + "/frames.log", dir + "/frames.wall.log", dir + "/frames.pcapng", dir + "/frames.asc", kStartUs});
  std::FILE* json = std::fopen((dir + "/frames.jsonl").c_str(), "w");
  if (json == nullptr) throw std::runtime_error(dir + "/frames.jsonl: cannot create");
  hil::Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    // Mostly catalogue frames; every fifth a frame of a kind robot.dbc lacks (29-bit, FD, remote).
    const Message* m = i % 5 == 4 ? nullptr : &dbc.messages[rng.below(dbc.messages.size())];
    CanFrame f;
    std::vector<double> values;
    if (m != nullptr) {
      for (const Signal& s : m->signals) values.push_back(rng.uniform(s.minimum, s.maximum));
      SignalCodec(*m).encode(values, f);
    } else {
      f = otherFrame(i, rng);
    }
    const Direction dir_of = m == nullptr || m->sender == "Bench" ? Direction::ToFirmware : Direction::FromFirmware;
    const hil::SimTime t = hil::SimTime::us(1000 * i + 17);
    log.write(t, (kStartUs + t.count()) * 1000, dir_of, f);
    std::fprintf(json,
                 "{\"t_us\":%lld,\"channel\":\"%s\",\"id\":%u,\"extended\":%s,\"fd\":%s,\"brs\":%s,\"rtr\":%s,"
                 "\"len\":%u,\"data\":\"%s\",\"message\":\"%s\",\"signals\":{",
                 static_cast<long long>(t.count()), std::string(channelName(dir_of)).c_str(), f.id, f.extended ? "true" : "false",
                 f.fd ? "true" : "false", f.brs ? "true" : "false", f.rtr ? "true" : "false", f.len,
                 f.rtr ? "" : hex(f).c_str(), m ? m->name.c_str() : "");
    if (m != nullptr) {
      const SignalCodec codec(*m);
      for (std::size_t k = 0; k < m->signals.size(); ++k)
        std::fprintf(json, "%s\"%s\":%.17g", k ? "," : "", m->signals[k].name.c_str(), codec.physical(f, k));
    }
    std::fprintf(json, "}}\n");
  }
  if (!log.flush()) throw std::runtime_error(dir + ": writing the logs failed");
  std::fclose(json);
  std::printf("%d frames in %s/frames.{log,wall.log,pcapng,asc,jsonl}\n", count, dir.c_str());
  return 0;
}

struct GenerateArgs {
  std::string dbc, lang, out, name, ns = "msg", include_prefix, frame_header = "firmware/core/frame.hpp", prefix;
};

// False (and a message) when the file cannot be written; an unchanged file is left alone.
bool writeIfChanged(const std::filesystem::path& path, const std::string& text) {
  if (std::FILE* in = std::fopen(path.c_str(), "rb")) {
    std::string old;
    char b[4096];
    for (std::size_t n; (n = std::fread(b, 1, sizeof b, in)) > 0;) old.append(b, n);
    std::fclose(in);
    if (old == text) return true;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  bool ok = f != nullptr && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (f != nullptr) ok = std::fclose(f) == 0 && ok;
  if (!ok) std::fprintf(stderr, "hil_dbc: %s: cannot write\n", path.c_str());
  return ok;
}

std::vector<codegen::GeneratedFile> generated(const GenerateArgs& a, const Dbc& dbc) {
  if (a.lang == "cpp") {
    codegen::CppOptions o;
    o.name = a.name.empty() ? codegen::snakeCase(std::filesystem::path(a.dbc).stem().string()) + "_messages" : a.name;
    o.ns = a.ns;
    o.include_prefix = a.include_prefix;
    o.frame_header = a.frame_header;
    return codegen::generateCpp(dbc, a.dbc, o);
  }
  if (a.lang == "c") {
    const std::string prefix = a.prefix.empty() ? codegen::snakeCase(std::filesystem::path(a.dbc).stem().string()) : a.prefix;
    return codegen::generateC(dbc, a.dbc, {prefix, a.name});
  }
  codegen::BenchOptions o;
  if (!a.name.empty()) o.name = a.name;
  return codegen::generateBench(dbc, a.dbc, o);
}

int generate(const GenerateArgs& a) {
  const Dbc dbc = loadDbc(a.dbc);
  const std::vector<codegen::GeneratedFile> files = generated(a, dbc);
  std::filesystem::create_directories(a.out);
  bool ok = true;
  for (const codegen::GeneratedFile& f : files) ok = writeIfChanged(std::filesystem::path(a.out) / f.name, f.text) && ok;
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hil_dbc: DBC catalogues and frame logs"};
  app.require_subcommand(1);
  std::string file, dbc, out;
  int count = 200;
  std::uint64_t seed = 1;
  bool strict = false;
  auto* c = app.add_subcommand("check", "parse a DBC, list what was tolerated, summarise it, print its bus load");
  c->add_option("file", file, "DBC file")->required();
  c->add_flag("--strict", strict, "tolerate nothing: every irregularity is an error");
  auto* fmt = app.add_subcommand("format", "write FILE as a canonical DBC on stdout");
  fmt->add_option("file", file, "DBC file")->required();
  auto* smp = app.add_subcommand("sample", "random frames of every message of FILE, decoded, as JSON lines");
  smp->add_option("file", file, "DBC file")->required();
  smp->add_option("--count", count, "frames per message")->check(CLI::Range(1, 100000))->capture_default_str();
  smp->add_option("--seed", seed, "seed")->capture_default_str();
  auto* d = app.add_subcommand("decode", "print a candump log with decoded signals");
  d->add_option("log", file, "candump log")->required();
  d->add_option("--dbc", dbc, "catalogue (default: the built-in robot.dbc)");
  auto* s = app.add_subcommand("synth", "write sample frames of robot.dbc in every log format");
  s->add_option("--out", out, "output directory")->required();
  s->add_option("--count", count, "frames")->check(CLI::Range(1, 1000000))->capture_default_str();
  s->add_option("--seed", seed, "seed")->capture_default_str();
  GenerateArgs gen;
  auto* g = app.add_subcommand("generate", "write C++, C or the bench's tables for a DBC (firmware_iface/codegen.hpp)");
  g->add_option("file", gen.dbc, "DBC file")->required();
  g->add_option("--lang", gen.lang, "cpp: C++ for firmware/core-style firmware; c: C99; bench: the bench's group table")
      ->required()->check(CLI::IsMember({"cpp", "c", "bench"}));
  g->add_option("--out", gen.out, "output directory")->required();
  g->add_option("--name", gen.name, "file name without extension (cpp: STEM_messages, c: the prefix, bench: bench_groups)");
  g->add_option("--namespace", gen.ns, "cpp: namespace of the generated code")->capture_default_str();
  g->add_option("--include-prefix", gen.include_prefix, "cpp: directory the .cpp names its header by (firmware/core)");
  g->add_option("--frame-header", gen.frame_header, "cpp: the header defining fw::Frame")->capture_default_str();
  g->add_option("--prefix", gen.prefix, "c: prefix of every name (default: the DBC file's stem)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (c->parsed()) return check(file, strict);
    if (fmt->parsed()) return formatDbc(file);
    if (smp->parsed()) return sampleDbc(file, count, seed);
    if (d->parsed()) return decode(file, dbc);
    if (g->parsed()) return generate(gen);
    return synth(out, count, seed);
  } catch (const std::exception& e) {  // DbcError, ConfigError, I/O: all bad input here
    std::fprintf(stderr, "hil_dbc: %s\n", e.what());
    return 2;
  }
}
