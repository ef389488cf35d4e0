// DBC reader, part 3: what is checked once the whole file is read — CANdb++ long names applied,
// every signal inside its message (or tolerated, with the reading stated), multiplexing whole.
#include <algorithm>
#include <string>

#include "firmware_iface/dbc_parser_impl.hpp"

namespace hil::fwif::detail {
namespace {

const std::string* stringAttribute(const std::map<std::string, AttributeValue>& attrs, const char* name) {
  const auto it = attrs.find(name);
  return it == attrs.end() ? nullptr : std::get_if<std::string>(&it->second);
}

// Where the signal's bits lie in the payload's bit sequence: [first, last], counted like the
// codec (Intel: 8·byte + bit upwards; Motorola: 8·byte + (7 − bit), MSB first).
std::pair<int, int> bitSpan(const Signal& s) {
  if (s.order == ByteOrder::Intel) return {s.start_bit, s.start_bit + s.length - 1};
  const int msb = (s.start_bit / 8) * 8 + (7 - s.start_bit % 8);
  return {msb, msb + s.length - 1};
}

// A name as a BO_ or SG_ line can carry it (what the writer will write there): the lexer's identifier.
bool isDbcName(const std::string& n) { return !n.empty() && identStart(n[0]) && std::all_of(n.begin(), n.end(), identChar); }

}  // namespace

// CANdb++ cuts names at 32 characters in SG_ and BO_ lines and keeps the whole name in these
// attributes; like CANdb++ and cantools, the long name is the name. A long name that is no name
// (a blank in it: found by fuzzing, tests/fuzz/regressions/dbc) is an error, not a new name that
// no DBC line could hold.
void Parser::applyLongNames() {
  auto longName = [&](const std::map<std::string, AttributeValue>& attrs, const char* attr, int line,
                      const std::string& what) -> const std::string* {
    const std::string* n = stringAttribute(attrs, attr);
    if (n == nullptr || n->empty()) return nullptr;
    if (!isDbcName(*n)) fail(line, 1, what + ": its " + attr + " '" + *n + "' is not a name a DBC line can hold");
    return n;
  };
  for (Message& m : dbc_.messages) {
    if (const std::string* n = longName(m.attributes, "SystemMessageLongSymbol", m.line, "message " + m.name)) m.name = *n;
    std::map<std::string, std::string> renamed;
    for (Signal& s : m.signals)
      if (const std::string* n = longName(s.attributes, "SystemSignalLongSymbol", s.line, "signal " + m.name + "." + s.name))
        renamed[s.name] = *n, s.name = *n;
    for (Signal& s : m.signals)
      if (const auto it = renamed.find(s.mux_switch); it != renamed.end()) s.mux_switch = it->second;
  }
}

void Parser::validateSignal(Message& m, Signal& s, bool& drop) {
  auto bad = [&](const std::string& why) { fail(s.line, 1, "signal " + m.name + "." + s.name + ": " + why); };
  const int bits = 8 * m.dlc;
  if (s.length < 1 || s.length > 64) bad("length must be 1..64 bits");
  if (s.type == ValueType::Float32 && s.length != 32) bad("a float signal must be 32 bits long");
  if (s.type == ValueType::Float64 && s.length != 64) bad("a double signal must be 64 bits long");
  if (s.start_bit < 0) bad("negative start bit");
  if (s.factor == 0.0) bad("factor must not be 0");
  const auto [first, last] = bitSpan(s);
  if (first >= bits) {
    drop = true;
    tolerate(s.line, 1, "signal-past-end", "signal " + m.name + "." + s.name + " starts beyond the " +
                                               std::to_string(m.dlc) + "-byte message; dropped");
  } else if (last >= bits) {
    tolerate(s.line, 1, "signal-past-end",
             "signal " + m.name + "." + s.name + " runs past the end of the " + std::to_string(m.dlc) +
                 "-byte message; the length is taken as written: its " + std::to_string(last - bits + 1) +
                 " bits beyond it read as 0 and are not sent");
  }
}

void Parser::validateMultiplexing(const Message& m) const {
  int top = 0;
  bool plain_selected = false;
  for (const Signal& s : m.signals) {
    top += s.is_multiplexor && !s.mux_value && s.mux_switch.empty();
    plain_selected |= s.mux_value && s.mux_switch.empty();
  }
  if (top > 1 && plain_selected) fail(m.line, 1, "message " + m.name + " has more than one multiplexor");
  if (plain_selected && m.multiplexor() == nullptr)
    for (const Signal& s : m.signals)
      if (s.mux_value && s.mux_switch.empty())
        fail(s.line, 1, "signal " + m.name + "." + s.name + ": multiplexed, but the message has no multiplexor");
  for (const Signal& s : m.signals) {
    int hops = 0;  // follow the selectors up to the top: a cycle never gets there
    for (const Signal* at = &s; !at->mux_switch.empty(); ++hops) {
      const int index = m.signalIndex(at->mux_switch);
      if (index < 0) fail(at->line, 1, "signal " + m.name + "." + at->name + ": its multiplexor " + at->mux_switch + " was dropped");
      const Signal& sel = m.signals[static_cast<std::size_t>(index)];
      if (!sel.is_multiplexor)
        fail(at->line, 1, "signal " + m.name + "." + at->name + ": selected by " + sel.name + ", which is not a multiplexor");
      if (hops > static_cast<int>(m.signals.size()))
        fail(s.line, 1, "signal " + m.name + "." + s.name + ": its multiplexors select each other in a cycle");
      at = &sel;
    }
  }
}

void Parser::validate() {
  for (Message& m : dbc_.messages) {
    std::vector<Signal> kept;
    for (Signal& s : m.signals) {
      bool drop = false;
      validateSignal(m, s, drop);
      if (!drop) kept.push_back(std::move(s));
    }
    m.signals = std::move(kept);
    validateMultiplexing(m);
    // 0 is CANdb++'s "not cyclic" (the usual default); below 0 is no period at all.
    if (auto it = m.attributes.find("GenMsgCycleTime"); it != m.attributes.end())
      if (const auto* ms = std::get_if<std::int64_t>(&it->second); ms != nullptr && *ms < 0) {
        tolerate(m.line, 1, "cycle-time-negative", "message " + m.name + " has GenMsgCycleTime " + std::to_string(*ms) + " ms");
        m.attributes.erase(it);
      }
  }
}

}  // namespace hil::fwif::detail
