#pragma once
// A CAN database (DBC) in memory: messages, signals (either byte order, signed or unsigned,
// scaled, ranged, multiplexed — simple or extended (SG_MUL_VAL_) —, integer or IEEE float), value
// tables, comments, attributes, and the warnings the reader raised about what it tolerated.
// Load one with parseDbc() (dbc_parser.hpp); pack and unpack frames with SignalCodec; write one
// back with writeDbc() (dbc_writer.hpp).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hil::fwif {

enum class ByteOrder : std::uint8_t { Intel, Motorola };  // @1 little-endian, @0 big-endian
enum class ValueType : std::uint8_t { Integer, Float32, Float64 };  // SIG_VALTYPE_ 0, 1, 2

using AttributeValue = std::variant<std::int64_t, double, std::string>;

// A range of a multiplexor's raw value that selects a signal (SG_MUL_VAL_ "lo-hi"), inclusive.
struct MuxRange {
  std::int64_t lo = 0, hi = 0;
  bool operator==(const MuxRange&) const = default;
};

struct Signal {
  std::string name;
  int start_bit = 0;  // Intel: least significant bit; Motorola: most significant (DBC numbering)
  int length = 1;     // bits
  ByteOrder order = ByteOrder::Intel;
  bool is_signed = false;
  ValueType type = ValueType::Integer;
  double factor = 1.0;
  double offset = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  std::string unit;
  std::vector<std::string> receivers;
  bool is_multiplexor = false;            // "M", or "m<N>M" (a multiplexed multiplexor)
  std::optional<std::int64_t> mux_value;  // "m<N>": present only when the multiplexor equals N
  // Extended multiplexing (SG_MUL_VAL_): the multiplexor that selects this signal and the raw
  // values that do. Empty: the message's "M" selects it, at mux_value only.
  std::string mux_switch;
  std::vector<MuxRange> mux_ranges;
  std::map<std::int64_t, std::string> values;  // VAL_ descriptions
  std::string comment;
  std::map<std::string, AttributeValue> attributes;
  int line = 0;  // where it was defined, for error messages

  bool operator==(const Signal&) const = default;
};

struct Message {
  std::uint32_t id = 0;  // without the extended flag
  bool extended = false;
  std::string name;
  int dlc = 0;  // bytes
  std::string sender;
  std::vector<Signal> signals;
  std::string comment;
  std::map<std::string, AttributeValue> attributes;
  int line = 0;

  bool operator==(const Message&) const = default;
  int signalIndex(const std::string& name) const;  // -1 when absent
  const Signal* multiplexor() const;  // the top-level "M" signal, nullptr when none
};

struct AttributeDef {
  enum class Object : std::uint8_t { Network, Node, Message, Signal, EnvVar };
  enum class Kind : std::uint8_t { Int, Hex, Float, String, Enum };
  std::string name;
  Object object = Object::Network;
  Kind kind = Kind::Int;
  double minimum = 0.0, maximum = 0.0;
  std::vector<std::string> enum_values;
  std::optional<AttributeValue> default_value;

  bool operator==(const AttributeDef&) const = default;
};

// An irregularity the reader tolerated (docs/dbc.md lists each by its `tolerance` name).
struct DbcWarning {
  int line = 0, column = 0;  // 1-based, in the file read
  std::string tolerance;     // e.g. "node-list-continued"
  std::string reason;        // what was found and which reading was taken

  bool operator==(const DbcWarning&) const = default;
};

struct Dbc {
  std::string file;  // the name it was read under, for messages
  std::string version;
  std::vector<std::string> nodes;
  std::vector<Message> messages;
  std::map<std::string, std::map<std::int64_t, std::string>> value_tables;
  std::vector<AttributeDef> attribute_defs;
  std::map<std::string, AttributeValue> attributes;  // network attributes
  std::map<std::string, std::string> node_comments;
  std::string comment;
  std::vector<DbcWarning> warnings;  // in file order; empty for a regular file

  bool operator==(const Dbc&) const = default;

  const Message* find(std::uint32_t id, bool extended) const;
  const Message* find(const std::string& name) const;
  const AttributeDef* attributeDef(const std::string& name) const;
  // A message attribute, falling back to the definition's default; nullopt when neither exists.
  std::optional<AttributeValue> attribute(const Message& m, const std::string& name) const;
  // GenMsgCycleTime in ms, 0 when the message is not periodic.
  int cycleTimeMs(const Message& m) const;
};

}  // namespace hil::fwif
