#include "firmware_iface/dbc_writer.hpp"

#include <charconv>
#include <cstdint>

namespace hil::fwif {
namespace {

std::string num(double v) {  // the shortest text that reads back as exactly v
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string rawId(const Message& m) { return std::to_string(m.id | (m.extended ? 0x80000000u : 0u)); }

std::string value(const AttributeValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) {
    std::string t = num(*d);  // keep it a float on the way back: "7" would read as an integer
    return t.find_first_of(".eE") == std::string::npos ? t + ".0" : t;
  }
  return quoted(std::get<std::string>(v));
}

std::string muxIndicator(const Signal& s) {
  if (!s.mux_value) return s.is_multiplexor ? " M" : "";
  return " m" + std::to_string(*s.mux_value) + (s.is_multiplexor ? "M" : "");
}

void writeSignal(std::string& out, const Signal& s) {
  out += " SG_ " + s.name + muxIndicator(s) + " : " + std::to_string(s.start_bit) + "|" + std::to_string(s.length) +
         (s.order == ByteOrder::Intel ? "@1" : "@0") + (s.is_signed ? "-" : "+") + " (" + num(s.factor) + "," +
         num(s.offset) + ") [" + num(s.minimum) + "|" + num(s.maximum) + "] " + quoted(s.unit);
  for (std::size_t i = 0; i < s.receivers.size(); ++i) out += (i ? "," : " ") + s.receivers[i];
  out += "\n";
}

void writeValues(std::string& out, const std::string& head, const std::map<std::int64_t, std::string>& values) {
  out += head;
  for (const auto& [v, text] : values) out += " " + std::to_string(v) + " " + quoted(text);
  out += " ;\n";
}

const char* objectKeyword(AttributeDef::Object o) {
  switch (o) {
    case AttributeDef::Object::Node: return "BU_ ";
    case AttributeDef::Object::Message: return "BO_ ";
    case AttributeDef::Object::Signal: return "SG_ ";
    case AttributeDef::Object::EnvVar: return "EV_ ";
    default: return "";
  }
}

void writeAttributeDef(std::string& out, const AttributeDef& d) {
  out += "BA_DEF_ " + std::string(objectKeyword(d.object)) + quoted(d.name);
  switch (d.kind) {
    case AttributeDef::Kind::Int: out += " INT " + num(d.minimum) + " " + num(d.maximum); break;
    case AttributeDef::Kind::Hex: out += " HEX " + num(d.minimum) + " " + num(d.maximum); break;
    case AttributeDef::Kind::Float: out += " FLOAT " + num(d.minimum) + " " + num(d.maximum); break;
    case AttributeDef::Kind::String: out += " STRING"; break;
    case AttributeDef::Kind::Enum:
      out += " ENUM";
      for (std::size_t i = 0; i < d.enum_values.size(); ++i) out += (i ? "," : " ") + quoted(d.enum_values[i]);
      break;
  }
  out += ";\n";
}

void writeDefault(std::string& out, const AttributeDef& d) {
  if (!d.default_value) return;
  const auto* index = std::get_if<std::int64_t>(&*d.default_value);
  const bool by_name = d.kind == AttributeDef::Kind::Enum && index && *index >= 0 &&
                       *index < static_cast<std::int64_t>(d.enum_values.size());
  out += "BA_DEF_DEF_ " + quoted(d.name) + " " +
         (by_name ? quoted(d.enum_values[static_cast<std::size_t>(*index)]) : value(*d.default_value)) + ";\n";
}

void writeHeader(std::string& out, const Dbc& dbc) {
  out += "VERSION " + quoted(dbc.version) + "\n\nNS_ :\n\nBS_:\n\nBU_:";
  for (const std::string& n : dbc.nodes) out += " " + n;
  out += "\n\n";
  for (const auto& [name, values] : dbc.value_tables) writeValues(out, "VAL_TABLE_ " + name, values);
  out += "\n";
}

void writeComments(std::string& out, const Dbc& dbc) {
  if (!dbc.comment.empty()) out += "CM_ " + quoted(dbc.comment) + ";\n";
  for (const auto& [node, text] : dbc.node_comments) out += "CM_ BU_ " + node + " " + quoted(text) + ";\n";
  for (const Message& m : dbc.messages) {
    if (!m.comment.empty()) out += "CM_ BO_ " + rawId(m) + " " + quoted(m.comment) + ";\n";
    for (const Signal& s : m.signals)
      if (!s.comment.empty()) out += "CM_ SG_ " + rawId(m) + " " + s.name + " " + quoted(s.comment) + ";\n";
  }
}

void writeAttributes(std::string& out, const Dbc& dbc) {
  for (const AttributeDef& d : dbc.attribute_defs) writeAttributeDef(out, d);
  for (const AttributeDef& d : dbc.attribute_defs) writeDefault(out, d);
  for (const auto& [name, v] : dbc.attributes) out += "BA_ " + quoted(name) + " " + value(v) + ";\n";
  for (const Message& m : dbc.messages) {
    for (const auto& [name, v] : m.attributes) out += "BA_ " + quoted(name) + " BO_ " + rawId(m) + " " + value(v) + ";\n";
    for (const Signal& s : m.signals)
      for (const auto& [name, v] : s.attributes)
        out += "BA_ " + quoted(name) + " SG_ " + rawId(m) + " " + s.name + " " + value(v) + ";\n";
  }
}

void writeSignalDetails(std::string& out, const Dbc& dbc) {
  for (const Message& m : dbc.messages)
    for (const Signal& s : m.signals)
      if (!s.values.empty()) writeValues(out, "VAL_ " + rawId(m) + " " + s.name, s.values);
  for (const Message& m : dbc.messages)
    for (const Signal& s : m.signals)
      if (s.type != ValueType::Integer)
        out += "SIG_VALTYPE_ " + rawId(m) + " " + s.name + " : " + (s.type == ValueType::Float32 ? "1" : "2") + ";\n";
  for (const Message& m : dbc.messages)
    for (const Signal& s : m.signals) {
      if (s.mux_switch.empty()) continue;
      out += "SG_MUL_VAL_ " + rawId(m) + " " + s.name + " " + s.mux_switch;
      for (std::size_t i = 0; i < s.mux_ranges.size(); ++i)
        out += (i ? ", " : " ") + std::to_string(s.mux_ranges[i].lo) + "-" + std::to_string(s.mux_ranges[i].hi);
      out += ";\n";
    }
}

}  // namespace

std::string writeDbc(const Dbc& dbc) {
  std::string out;
  writeHeader(out, dbc);
  for (const Message& m : dbc.messages) {
    out += "BO_ " + rawId(m) + " " + m.name + ": " + std::to_string(m.dlc) + " " + m.sender + "\n";
    for (const Signal& s : m.signals) writeSignal(out, s);
    out += "\n";
  }
  writeComments(out, dbc);
  writeAttributes(out, dbc);
  writeSignalDetails(out, dbc);
  return out;
}

}  // namespace hil::fwif
