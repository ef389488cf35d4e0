// Parse time of a large DBC: a synthetic catalogue of ~500 KB (written by writeDbc: messages with
// comments, value descriptions, attributes, multiplexing), or the file named by HIL_DBC_BENCH_FILE.
// Run: build/perf/hil_perf_dbc (see BENCHMARKS.md).

#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>

#include "common/text_file.hpp"
#include "firmware_iface/dbc_parser.hpp"
#include "firmware_iface/dbc_writer.hpp"

namespace {

using namespace hil::fwif;

Signal makeSignal(int m, int k) {
  Signal s;
  s.name = "Signal_" + std::to_string(m) + "_" + std::to_string(k) + "_MeasuredValue";
  s.start_bit = 8 * k;
  s.length = 8;
  s.order = k % 2 ? ByteOrder::Motorola : ByteOrder::Intel;
  if (s.order == ByteOrder::Motorola) s.start_bit += 7;
  s.factor = 0.25;
  s.offset = -40;
  s.minimum = -40;
  s.maximum = 23.75;
  s.unit = "degC";
  s.receivers = {"Gateway", "Logger"};
  s.comment = "Measured by sensor " + std::to_string(k) + " of unit " + std::to_string(m);
  if (k == 0) s.is_multiplexor = true;
  if (k == 7) s.mux_value = m % 4;
  if (k == 1) s.values = {{0, "Off"}, {1, "Init"}, {2, "Run"}, {3, "Fault"}};
  s.attributes["GenSigStartValue"] = std::int64_t{0};
  return s;
}

// About 2 KB per message: 250 messages of 8 signals make ~500 KB.
std::string syntheticDbc(int messages) {
  Dbc dbc;
  dbc.version = "synthetic";
  dbc.nodes = {"Gateway", "Logger", "Engine"};
  dbc.attribute_defs.push_back({"GenMsgCycleTime", AttributeDef::Object::Message, AttributeDef::Kind::Int, 0, 65535, {}, std::int64_t{100}});
  dbc.attribute_defs.push_back({"GenSigStartValue", AttributeDef::Object::Signal, AttributeDef::Kind::Int, 0, 65535, {}, {}});
  for (int m = 0; m < messages; ++m) {
    Message msg;
    msg.id = static_cast<std::uint32_t>(0x100 + m) | (m % 2 ? 0x18000000u : 0u);
    msg.extended = m % 2 != 0;
    msg.name = "Message_" + std::to_string(m);
    msg.dlc = 8;
    msg.sender = "Engine";
    msg.comment = "Status frame " + std::to_string(m);
    msg.attributes["GenMsgCycleTime"] = std::int64_t{10 * (1 + m % 10)};
    for (int k = 0; k < 8; ++k) msg.signals.push_back(makeSignal(m, k));
    dbc.messages.push_back(std::move(msg));
  }
  return writeDbc(dbc);
}

std::string benchText() {
  if (const char* path = std::getenv("HIL_DBC_BENCH_FILE")) {
    return hil::readTextFile(path).value_or("");
  }
  return syntheticDbc(250);
}

void BM_ParseDbc(benchmark::State& state) {
  const std::string text = benchText();
  std::size_t messages = 0;
  for (auto _ : state) {
    const Dbc dbc = parseDbc(text, "bench.dbc");
    messages = dbc.messages.size();
    benchmark::DoNotOptimize(messages);
  }
  state.counters["kB"] = static_cast<double>(text.size()) / 1000.0;
  state.counters["messages"] = static_cast<double>(messages);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseDbc)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
