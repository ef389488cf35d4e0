// The naming and type rules of codegen.hpp, and the model every generator reads.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "firmware_iface/codegen.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif::codegen {
namespace {

bool isUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool isLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }
char upper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }

// A word starts at an upper-case letter after a lower-case letter or a digit ("leftRpm",
// "Can2Rx"), and at the last capital of an acronym followed by a lower-case letter ("ULeft").
bool startsWord(std::string_view s, std::size_t i) {
  if (i == 0 || !isUpper(s[i])) return false;
  if (isLower(s[i - 1]) || isDigit(s[i - 1])) return true;
  return isUpper(s[i - 1]) && i + 1 < s.size() && isLower(s[i + 1]);
}

}  // namespace

std::vector<std::string> words(std::string_view name) {
  std::vector<std::string> out;
  std::string w;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!isAlnum(name[i]) || startsWord(name, i)) {
      if (!w.empty()) out.push_back(std::move(w));
      w.clear();
    }
    if (isAlnum(name[i])) w += name[i];
  }
  if (!w.empty()) out.push_back(std::move(w));
  return out;
}

std::string camelCase(std::string_view name) {
  std::string out;
  for (const std::string& w : words(name)) {
    out += upper(w[0]);
    for (std::size_t i = 1; i < w.size(); ++i) out += lower(w[i]);
  }
  return out;
}

std::string snakeCase(std::string_view name) {
  std::string out;
  for (const std::string& w : words(name)) {
    if (!out.empty()) out += '_';
    for (char c : w) out += lower(c);
  }
  return out;
}

std::string upperSnakeCase(std::string_view name) {
  std::string out = snakeCase(name);
  std::transform(out.begin(), out.end(), out.begin(), upper);
  return out;
}

bool isKeyword(std::string_view name) {
  static const std::set<std::string_view> kKeywords = {
      "_Bool", "_Complex", "_Imaginary", "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor",
      "bool", "break", "case", "catch", "char", "char16_t", "char32_t", "char8_t", "class", "co_await",
      "co_return", "co_yield", "compl", "concept", "const", "const_cast", "consteval", "constexpr", "constinit",
      "continue", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit",
      "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable",
      "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private",
      "protected", "public", "register", "reinterpret_cast", "requires", "restrict", "return", "short", "signed",
      "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local",
      "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void",
      "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return kKeywords.count(name) != 0;
}

std::string notKeyword(std::string name) { return isKeyword(name) ? name + "_" : name; }

IntType smallestInt(int bits, bool is_signed) {
  for (int b : {8, 16, 32}) if (bits <= b) return {b, is_signed};
  return {64, is_signed};
}

Usage usage(const Model& model) {
  Usage u;
  for (const MessageModel& m : model.messages)
    for (const Field& f : m.fields) {
      (f.signal->order == ByteOrder::Motorola ? u.motorola : u.intel) = true;
      u.get_signed = u.get_signed || (f.signal->is_signed && f.kind != FieldKind::Float32);
      u.scaled = u.scaled || f.kind == FieldKind::Scaled;
      u.float32 = u.float32 || f.kind == FieldKind::Float32;
    }
  return u;
}

std::string helperText(const Model& model, const HelperTexts& t) {
  const Usage u = usage(model);
  std::string out = t.mask;
  if (u.intel) out += t.word_le;
  if (u.motorola) out += t.word_be;
  out += t.bits;
  if (u.get_signed) out += t.get_signed;
  if (u.scaled) out += t.to_raw;
  if (u.float32) out += t.float_bits;
  return out;
}

bool MessageModel::multiplexed() const {
  for (const Field& f : fields) if (f.mux >= 0) return true;
  return false;
}

std::vector<const Field*> MessageModel::packOrder() const {
  std::vector<const Field*> order;
  for (const Field& f : fields) if (f.isMultiplexor()) order.push_back(&f);
  for (const Field& f : fields) if (!f.isMultiplexor()) order.push_back(&f);
  return order;
}

bool isScaled(const Signal& s) { return s.factor != 1.0 || s.offset != 0.0; }

FieldConstants constantsOf(const Field& f) {
  const Signal& s = *f.signal;
  FieldConstants c;
  c.factor = f.kind == FieldKind::Scaled || f.kind == FieldKind::Raw || (f.kind == FieldKind::Float32 && isScaled(s));
  c.offset = c.factor && s.offset != 0.0;
  const bool ranged = s.minimum < s.maximum && f.kind != FieldKind::Bool && f.kind != FieldKind::Enum;
  c.float_range = ranged && f.kind != FieldKind::Integer;
  c.int_range = ranged && f.kind == FieldKind::Integer && (s.minimum > rawMin(s) || s.maximum < rawMax(s)) &&
                s.minimum >= rawMin(s) && s.maximum <= rawMax(s) && s.maximum < 9.2e18;  // fits int64 too
  return c;
}

// ---- building the model ---------------------------------------------------------------------

namespace {

class Builder {
 public:
  explicit Builder(std::string source) : source_(std::move(source)) {}
  MessageModel message(const Dbc& dbc, const Message& m) const;

 private:
  [[noreturn]] void fail(int line, const std::string& what, const std::string& why) const {
    throw DbcError(source_, line, 1, what + ": " + why);
  }
  Field field(const Message& m, const Signal& s) const;
  FieldKind kindOf(const Message& m, const Signal& s) const;
  void multiplex(const Message& m, MessageModel& mm) const;
  void checkNames(const MessageModel& mm) const;
  void checkFloat(const Message& m, const Signal& s, double v, const char* what) const;

  std::string source_;
};

std::string signalName(const Message& m, const Signal& s) { return "signal " + m.name + "." + s.name; }

FieldKind Builder::kindOf(const Message& m, const Signal& s) const {
  if (s.type == ValueType::Float64)
    fail(s.line, signalName(m, s), "IEEE double signals are not supported: the generated code is single precision only");
  if (s.type == ValueType::Float32) return FieldKind::Float32;
  if (!s.values.empty()) return FieldKind::Enum;
  if (!isScaled(s)) return s.length == 1 && !s.is_signed ? FieldKind::Bool : FieldKind::Integer;
  return s.length <= 24 ? FieldKind::Scaled : FieldKind::Raw;
}

void Builder::checkFloat(const Message& m, const Signal& s, double v, const char* what) const {
  const float f = static_cast<float>(v);
  if (std::isfinite(f) && (v == 0.0 || f != 0.0f)) return;
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  fail(s.line, signalName(m, s), std::string(what) + " " + b + " does not fit single precision");
}

Field Builder::field(const Message& m, const Signal& s) const {
  Field f;
  f.signal = &s;
  f.kind = kindOf(m, s);
  f.camel = camelCase(s.name);
  f.name = notKeyword(snakeCase(s.name) + (f.kind == FieldKind::Raw ? "_raw" : ""));
  f.raw_type = smallestInt(s.length, s.is_signed);
  if (f.name.empty() || f.camel.empty()) fail(s.line, signalName(m, s), "its name has no letters or digits to name a field");
  if (f.kind == FieldKind::Enum) f.values = enumValues(m, s, source_);
  if (f.kind == FieldKind::Scaled || f.kind == FieldKind::Raw || f.kind == FieldKind::Float32) {
    checkFloat(m, s, s.factor, "factor");
    checkFloat(m, s, s.offset == 0.0 ? 1.0 : s.offset, "offset");
  }
  if (s.order == ByteOrder::Intel) {
    f.shift = s.start_bit;
  } else {  // big-endian sequence index of the LSB, counted from the MSB of byte 0
    const int msb = (s.start_bit / 8) * 8 + (7 - s.start_bit % 8);
    f.shift = 63 - (msb + s.length - 1);
  }
  return f;
}

void Builder::multiplex(const Message& m, MessageModel& mm) const {
  const Signal* mux = m.multiplexor();
  if (mux == nullptr) return;
  const int index = m.signalIndex(mux->name);
  const Field& mf = mm.fields[static_cast<std::size_t>(index)];
  if ((mf.kind != FieldKind::Integer && mf.kind != FieldKind::Enum && mf.kind != FieldKind::Bool) ||
      mux->is_signed || mux->factor != 1.0 || mux->offset != 0.0)
    fail(mux->line, signalName(m, *mux), "a multiplexor must be an unsigned integer signal with factor 1 and offset 0");
  for (Field& f : mm.fields)
    if (f.signal->mux_value) {
      f.mux = index;
      f.mux_value = *f.signal->mux_value;
    }
}

void Builder::checkNames(const MessageModel& mm) const {
  std::map<std::string, const Signal*> seen;
  for (const Field& f : mm.fields) {
    const auto [it, fresh] = seen.emplace(f.name, f.signal);
    if (!fresh)
      fail(f.signal->line, signalName(*mm.message, *f.signal),
           "its field name " + f.name + " is also that of signal " + it->second->name);
  }
}

MessageModel Builder::message(const Dbc& dbc, const Message& m) const {
  if (m.dlc > 8)
    fail(m.line, "message " + m.name, "CAN FD messages (" + std::to_string(m.dlc) +
                                          " bytes) are not supported: the generated code packs classic frames of up to 8 bytes");
  MessageModel mm;
  mm.message = &m;
  mm.camel = camelCase(m.name);
  mm.snake = snakeCase(m.name);
  mm.cycle_ms = dbc.cycleTimeMs(m);
  for (const Signal& s : m.signals) mm.fields.push_back(field(m, s));
  for (Field& f : mm.fields)  // a nested type may not take its enclosing struct's name
    if (f.camel == mm.camel) f.camel += "Value";
  multiplex(m, mm);
  checkNames(mm);
  return mm;
}

}  // namespace

std::vector<EnumValue> enumValues(const Message& m, const Signal& s, const std::string& source) {
  const double lo = rawMin(s), hi = rawMax(s);
  std::map<std::string, int> uses;
  for (const auto& [raw, text] : s.values) ++uses[camelCase(text)];
  std::vector<EnumValue> out;
  for (const auto& [raw, text] : s.values) {
    if (static_cast<double>(raw) < lo || static_cast<double>(raw) > hi)
      throw DbcError(source, s.line, 1, signalName(m, s) + ": value " + std::to_string(raw) + " (\"" + text +
                                            "\") does not fit its " + std::to_string(s.length) + " bits");
    std::string name = camelCase(text);
    // Repeated descriptions ("Reserved") and ones without letters get the raw value appended.
    if (name.empty()) name = "Value";
    if (uses[camelCase(text)] > 1 || name == "Value") {
      const std::string digits = std::to_string(raw);
      name += digits[0] == '-' ? "Minus" + digits.substr(1) : digits;
    }
    if (isDigit(name[0])) name = "V" + name;
    out.push_back({name, raw, text});
  }
  return out;
}

Model buildModel(const Dbc& dbc, const std::string& source) {
  const Builder b(source);
  Model model;
  model.source = baseName(source);
  std::map<std::string, const Message*> names;
  for (const Message& m : dbc.messages) {
    model.messages.push_back(b.message(dbc, m));
    const auto [it, fresh] = names.emplace(model.messages.back().camel, &m);
    if (!fresh)
      throw DbcError(source, m.line, 1, "message " + m.name + ": its generated name " + it->first +
                                            " is also that of message " + it->second->name);
  }
  return model;
}

// ---- text helpers ---------------------------------------------------------------------------

std::string floatLiteral(double v) {
  const float f = static_cast<float>(v);
  // The shortest decimal that reads back as f, without an exponent for whole numbers up to 1e9.
  const int whole = f != 0.0f && std::fabs(f) >= 1.0f && std::fabs(f) < 1e9f
                        ? static_cast<int>(std::floor(std::log10(std::fabs(static_cast<double>(f))))) + 1
                        : 1;
  char b[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", std::max(digits, whole), static_cast<double>(f));
    if (std::strtof(b, nullptr) == f) break;
  }
  std::string s = b;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::string offsetTerm(double offset) {
  if (offset == 0.0) return "";
  return offset < 0.0 ? " - " + floatLiteral(-offset) : " + " + floatLiteral(offset);
}

std::string intLiteral(std::int64_t v) {
  if (v == INT64_MIN) return "(-9223372036854775807 - 1)";
  return std::to_string(v);
}

std::string hexLiteral(std::uint64_t v, int digits) {
  char b[24];
  std::snprintf(b, sizeof b, "0x%0*llX", digits, static_cast<unsigned long long>(v));
  return b;
}

// No line breaks, no "*/", no backslash (one ending a // comment would continue it onto the
// next line) and no "??" (C99 trigraphs).
std::string commentText(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == '\\') c = '/';
    if ((c == '/' && !out.empty() && out.back() == '*') || (c == '?' && !out.empty() && out.back() == '?')) out += ' ';
    out += c;
  }
  return out;
}

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

double rawMin(const Signal& s) { return s.is_signed ? -std::ldexp(1.0, s.length - 1) : 0.0; }
double rawMax(const Signal& s) { return std::ldexp(1.0, s.is_signed ? s.length - 1 : s.length) - 1.0; }

}  // namespace hil::fwif::codegen
