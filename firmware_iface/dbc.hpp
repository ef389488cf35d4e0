#pragma once
// A CAN database (DBC) in memory: messages, signals (either byte order, signed or unsigned,
// scaled, ranged, multiplexed, integer or IEEE float), value tables, comments and attributes.
// Load one with parseDbc() (dbc_parser.hpp); pack and unpack frames with SignalCodec.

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
  bool is_multiplexor = false;            // "M"
  std::optional<std::int64_t> mux_value;  // "m<N>": present only when the multiplexor equals N
  std::map<std::int64_t, std::string> values;  // VAL_ descriptions
  std::string comment;
  std::map<std::string, AttributeValue> attributes;
  int line = 0;  // where it was defined, for error messages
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

  int signalIndex(const std::string& name) const;  // -1 when absent
  const Signal* multiplexor() const;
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
};

struct Dbc {
  std::string version;
  std::vector<std::string> nodes;
  std::vector<Message> messages;
  std::map<std::string, std::map<std::int64_t, std::string>> value_tables;
  std::vector<AttributeDef> attribute_defs;
  std::map<std::string, AttributeValue> attributes;  // network attributes
  std::map<std::string, std::string> node_comments;
  std::string comment;

  const Message* find(std::uint32_t id, bool extended) const;
  const Message* find(const std::string& name) const;
  const AttributeDef* attributeDef(const std::string& name) const;
  // A message attribute, falling back to the definition's default; nullopt when neither exists.
  std::optional<AttributeValue> attribute(const Message& m, const std::string& name) const;
  // GenMsgCycleTime in ms, 0 when the message is not periodic.
  int cycleTimeMs(const Message& m) const;
};

}  // namespace hil::fwif
