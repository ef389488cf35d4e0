// `hil_dbc generate --lang bench`: the bench's group table (bench_signals.hpp) and its typed
// views, from a DBC whose messages are the groups. Bench names come from attributes, so that
// the user-facing vocabulary of signal maps stays put while the DBC's own names may differ:
//   HilGroup (BO_)  the group's name; default: the snake_case of the message name
//   HilSignal (SG_) the signal's name within its group; default: the snake_case of the signal
//   HilUnit (SG_)   the bench's unit where it differs from the DBC's (set, even to "", or absent)
// A group's direction is its sender's: the bench node's messages go to the firmware.
#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "firmware_iface/codegen.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif::codegen {
namespace {

struct BenchSignalModel {
  const Signal* signal = nullptr;
  std::string name;    // within the group: "left_rpm"
  std::string member;  // its view member: the name, or name_ for a keyword
  std::string unit;
  bool is_bool = false;
  std::string enum_type;  // CamelCase of the name, for a value table
  IntType enum_int;
  std::vector<EnumValue> values;
};

struct GroupModel {
  const Message* message = nullptr;
  std::string enumerator;  // CamelCase of the message name: Group::WheelCmd, views::WheelCmd
  std::string name;        // "wheel_cmd"
  bool to_firmware = false;
  std::vector<BenchSignalModel> signals;
};

bool isBenchName(const std::string& s) {
  if (s.empty() || s[0] < 'a' || s[0] > 'z') return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

class BenchModeller {
 public:
  BenchModeller(const Dbc& dbc, std::string source, std::string bench_node)
      : dbc_(dbc), source_(std::move(source)), bench_node_(std::move(bench_node)) {}
  std::vector<GroupModel> groups() const;

 private:
  [[noreturn]] void fail(int line, const std::string& why) const { throw DbcError(source_, line, 1, why); }
  // The attribute's string when it is set on the object, else nullptr.
  const std::string* attribute(const std::map<std::string, AttributeValue>& attrs, const std::string& name,
                               int line) const;
  std::string benchName(const std::map<std::string, AttributeValue>& attrs, const std::string& attr,
                        const std::string& dbc_name, const std::string& what, int line) const;
  GroupModel group(const Message& m) const;
  BenchSignalModel signal(const Message& m, const Signal& s) const;

  const Dbc& dbc_;
  std::string source_, bench_node_;
};

const std::string* BenchModeller::attribute(const std::map<std::string, AttributeValue>& attrs,
                                            const std::string& name, int line) const {
  const auto it = attrs.find(name);
  if (it == attrs.end()) return nullptr;
  const auto* s = std::get_if<std::string>(&it->second);
  if (s == nullptr) fail(line, "attribute " + name + " must be a STRING");
  return s;
}

std::string BenchModeller::benchName(const std::map<std::string, AttributeValue>& attrs, const std::string& attr,
                                     const std::string& dbc_name, const std::string& what, int line) const {
  const std::string* set = attribute(attrs, attr, line);
  const std::string name = set != nullptr && !set->empty() ? *set : snakeCase(dbc_name);
  if (!isBenchName(name))
    fail(line, what + ": bench name \"" + name + "\" (" + attr + ") must be lower-case letters, digits and '_'");
  return name;
}

BenchSignalModel BenchModeller::signal(const Message& m, const Signal& s) const {
  BenchSignalModel b;
  b.signal = &s;
  b.name = benchName(s.attributes, "HilSignal", s.name, "signal " + m.name + "." + s.name, s.line);
  b.member = notKeyword(b.name);
  const std::string* unit = attribute(s.attributes, "HilUnit", s.line);
  b.unit = unit != nullptr ? *unit : s.unit;
  const bool integer = s.type == ValueType::Integer;
  b.is_bool = integer && s.values.empty() && s.length == 1 && !s.is_signed && !isScaled(s);
  if (integer && !s.values.empty()) {
    b.enum_type = camelCase(b.name);
    if (b.enum_type == camelCase(m.name)) b.enum_type += "Value";
    b.enum_int = smallestInt(s.length, s.is_signed);
    b.values = enumValues(m, s, source_);
  }
  return b;
}

GroupModel BenchModeller::group(const Message& m) const {
  GroupModel g;
  g.message = &m;
  g.enumerator = camelCase(m.name);
  g.name = benchName(m.attributes, "HilGroup", m.name, "message " + m.name, m.line);
  g.to_firmware = m.sender == bench_node_;
  std::set<std::string> names;
  for (const Signal& s : m.signals) {
    g.signals.push_back(signal(m, s));
    if (!names.insert(g.signals.back().name).second)
      fail(s.line, "signal " + m.name + "." + s.name + ": bench signal " + g.name + "." + g.signals.back().name +
                       " is already another signal of the group");
  }
  return g;
}

std::vector<GroupModel> BenchModeller::groups() const {
  if (dbc_.messages.size() > 255) fail(1, "more than 255 messages: the bench's Group enum is 8 bits");
  std::vector<GroupModel> out;
  std::map<std::string, const Message*> names, enumerators;
  for (const Message& m : dbc_.messages) {
    out.push_back(group(m));
    const GroupModel& g = out.back();
    if (const auto [it, fresh] = names.emplace(g.name, &m); !fresh)
      fail(m.line, "message " + m.name + ": group name " + g.name + " is also that of message " + it->second->name);
    if (const auto [it, fresh] = enumerators.emplace(g.enumerator, &m); !fresh)
      fail(m.line, "message " + m.name + ": Group::" + g.enumerator + " is also that of message " + it->second->name);
  }
  return out;
}

// ---- the text -------------------------------------------------------------------------------

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

class BenchWriter {
 public:
  BenchWriter(std::vector<GroupModel> groups, std::string source, std::string name)
      : groups_(std::move(groups)), source_(std::move(source)), name_(std::move(name)) {}
  std::string header();
  std::string views();
  std::string source();

 private:
  void line(const std::string& s) { out_ += s + "\n"; }
  void generatedBy() { line("// Generated by `hil_dbc generate --lang bench` from " + source_ + ": do not edit; edit the DBC."); }
  void table();
  void view(const GroupModel& g);
  void viewFunctions(const GroupModel& g);
  static std::string memberType(const BenchSignalModel& s);

  std::vector<GroupModel> groups_;
  std::string source_, name_;
  std::string out_;
};

std::string direction(const GroupModel& g) { return g.to_firmware ? "bench → firmware" : "firmware → bench"; }

std::string BenchWriter::header() {
  out_.clear();
  line("#pragma once");
  generatedBy();
  line("// The bench's signal groups, one per message, in the DBC's order: see bench_signals.hpp.");
  line("");
  line("#include <cstddef>");
  line("#include <cstdint>");
  line("");
  line("namespace hil::fwif {");
  line("");
  line("enum class Group : std::uint8_t {");
  for (const GroupModel& g : groups_)
    line("  " + g.enumerator + ",  // " + g.name + ": " + g.message->name + ", " + direction(g));
  line("};");
  std::size_t widest = 0;
  for (const GroupModel& g : groups_) widest = std::max(widest, g.signals.size());
  line("inline constexpr std::size_t kGroupCount = " + std::to_string(groups_.size()) + ";");
  line("inline constexpr std::size_t kMaxGroupSignals = " + std::to_string(widest) + ";  // signals of the largest group");
  line("");
  line("}  // namespace hil::fwif");
  return out_;
}

std::string BenchWriter::memberType(const BenchSignalModel& s) {
  if (s.is_bool) return "bool";
  return s.enum_type.empty() ? "double" : s.enum_type;
}

void BenchWriter::view(const GroupModel& g) {
  line("");
  line("// " + g.name + " (" + g.message->name + ", " + direction(g) + ")");
  line("struct " + g.enumerator + " {");
  for (const BenchSignalModel& s : g.signals) {
    if (s.enum_type.empty()) continue;
    line("  enum class " + s.enum_type + " : " + std::string(s.enum_int.is_signed ? "std::int" : "std::uint") +
         std::to_string(s.enum_int.bits) + "_t {");
    for (const EnumValue& v : s.values) line("    " + v.name + " = " + intLiteral(v.raw) + ",");
    line("  };");
  }
  line("  static constexpr Group kGroup = Group::" + g.enumerator + ";");
  for (const BenchSignalModel& s : g.signals) {
    const std::string init = s.is_bool ? " = false" : s.enum_type.empty() ? " = 0.0" : "{}";
    line("  " + memberType(s) + " " + s.member + init + ";" + (s.unit.empty() ? "" : "  // " + commentText(s.unit)));
  }
  line("");
  line("  static " + g.enumerator + " from(const GroupValues& values);");
  line("  GroupValues values() const;");
  line("};");
}

std::string BenchWriter::views() {
  out_.clear();
  line("#pragma once");
  generatedBy();
  line("// Typed views of the bench's groups: a group's values by name, numbers as double in the bench's");
  line("// units (a signal map may rescale them), 1-bit signals as bool, value tables as enums. from()");
  line("// reads GroupValues, converting NaN and out-of-range values safely (view_conversions.hpp);");
  line("// values() writes them back, NaN in the slots the group does not have.");
  line("");
  line("#include <cstdint>");
  line("");
  line("#include \"firmware_iface/bench_signals.hpp\"");
  line("");
  line("namespace hil::fwif::views {");
  for (const GroupModel& g : groups_) view(g);
  line("");
  line("}  // namespace hil::fwif::views");
  return out_;
}

void BenchWriter::table() {
  for (const GroupModel& g : groups_) {
    if (g.signals.empty()) continue;
    line("constexpr BenchSignal k" + g.enumerator + "Signals[] = {");
    for (const BenchSignalModel& s : g.signals)
      line("    {" + quoted(g.name + "." + s.name) + ", " + quoted(s.unit) + ", " + quoted(s.signal->name) + "},");
    line("};");
  }
  line("");
  line("constexpr GroupInfo kGroups[kGroupCount] = {");
  for (const GroupModel& g : groups_)
    line("    {Group::" + g.enumerator + ", " + quoted(g.name) + ", Direction::" +
         (g.to_firmware ? "ToFirmware" : "FromFirmware") + ", " + quoted(g.message->name) + ", " +
         (g.signals.empty() ? "{}" : "k" + g.enumerator + "Signals") + "},");
  line("};");
}

void BenchWriter::viewFunctions(const GroupModel& g) {
  const std::string& t = g.enumerator;
  const bool any = !g.signals.empty();
  line("");
  line(t + " " + t + "::from(const GroupValues& " + (any ? "values" : "/*values*/") + ") {");
  line("  " + t + " g;");
  for (std::size_t i = 0; i < g.signals.size(); ++i) {
    const BenchSignalModel& s = g.signals[i];
    const std::string v = "values[" + std::to_string(i) + "]";
    const std::string x =
        s.is_bool ? "detail::toBool(" + v + ")" : s.enum_type.empty() ? v : "detail::toEnum<" + s.enum_type + ">(" + v + ")";
    line("  g." + s.member + " = " + x + ";");
  }
  line("  return g;");
  line("}");
  line("");
  line("GroupValues " + t + "::values() const {");
  line("  GroupValues v = detail::absentValues();");
  for (std::size_t i = 0; i < g.signals.size(); ++i) {
    const BenchSignalModel& s = g.signals[i];
    const std::string x = s.is_bool || !s.enum_type.empty() ? "detail::toDouble(" + s.member + ")" : s.member;
    line("  v[" + std::to_string(i) + "] = " + x + ";");
  }
  line("  return v;");
  line("}");
}

std::string BenchWriter::source() {
  out_.clear();
  generatedBy();
  line("#include \"firmware_iface/bench_signals.hpp\"");
  line("#include \"firmware_iface/" + name_ + "_views.hpp\"");
  line("#include \"firmware_iface/view_conversions.hpp\"");
  line("");
  line("namespace hil::fwif {");
  line("namespace {");
  line("");
  table();
  line("");
  line("}  // namespace");
  line("");
  line("std::span<const GroupInfo> groups() { return kGroups; }");
  line("");
  line("namespace views {");
  for (const GroupModel& g : groups_) viewFunctions(g);
  line("");
  line("}  // namespace views");
  line("}  // namespace hil::fwif");
  return out_;
}

}  // namespace

std::vector<GeneratedFile> generateBench(const Dbc& dbc, const std::string& source, const BenchOptions& options) {
  BenchWriter w(BenchModeller(dbc, source, options.bench_node).groups(), baseName(source), options.name);
  return {{options.name + ".hpp", w.header()},
          {options.name + "_views.hpp", w.views()},
          {options.name + ".cpp", w.source()}};
}

}  // namespace hil::fwif::codegen
