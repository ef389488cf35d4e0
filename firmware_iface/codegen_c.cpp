// `hil_dbc generate --lang c`: a C99 header and source for a user's own firmware, one struct
// and a pack/unpack pair per message, #defines for ids, lengths, cycle times and value tables.
// The same types and rounding as the C++ generator (codegen.hpp); no double anywhere.
#include <stdexcept>
#include <string>

#include "firmware_iface/codegen.hpp"

namespace hil::fwif::codegen {
namespace {

std::string intType(IntType t) { return std::string(t.is_signed ? "int" : "uint") + std::to_string(t.bits) + "_t"; }

std::string fieldType(const Field& f) {
  switch (f.kind) {
    case FieldKind::Bool: return "bool";
    case FieldKind::Scaled:
    case FieldKind::Float32: return "float";
    default: return intType(f.raw_type);  // value tables: the raw value, with #defines
  }
}

std::string parenthesised(const std::string& literal) { return literal[0] == '-' ? "(" + literal + ")" : literal; }

class CWriter {
 public:
  CWriter(const Model& model, const COptions& o) : model_(model), prefix_(o.prefix), upper_(upperSnakeCase(o.prefix)) {}
  std::string header(const std::string& guard);
  std::string source(const std::string& header_name);

 private:
  std::string type(const MessageModel& m) const { return prefix_ + "_" + m.snake + "_t"; }
  std::string macro(const MessageModel& m) const { return upper_ + "_" + upperSnakeCase(m.message->name); }
  void define(const std::string& name, const std::string& value, const std::string& note = "") {
    line("#define " + name + " " + value + (note.empty() ? "" : "  /* " + commentText(note) + " */"));
  }
  void defines(const MessageModel& m);
  void fieldDefines(const MessageModel& m, const Field& f);
  void structure(const MessageModel& m);
  void prototypes(const MessageModel& m);
  void xMacros();
  void helpers();
  void pack(const MessageModel& m);
  void unpack(const MessageModel& m);
  std::string packValue(const Field& f) const;
  std::string unpackValue(const Field& f) const;
  void line(const std::string& s) { out_ += s + "\n"; }

  const Model& model_;
  std::string prefix_, upper_;
  std::string out_;
};

void CWriter::fieldDefines(const MessageModel& m, const Field& f) {
  const Signal& s = *f.signal;
  const std::string p = macro(m) + "_" + upperSnakeCase(s.name);
  const FieldConstants c = constantsOf(f);
  if (c.factor) define(p + "_FACTOR", parenthesised(floatLiteral(s.factor)));
  if (c.offset) define(p + "_OFFSET", parenthesised(floatLiteral(s.offset)));
  if (c.float_range) {
    define(p + "_MIN", parenthesised(floatLiteral(s.minimum)), s.unit);
    define(p + "_MAX", parenthesised(floatLiteral(s.maximum)), s.unit);
  }
  if (c.int_range) {
    define(p + "_MIN", parenthesised(intLiteral(static_cast<std::int64_t>(s.minimum))), s.unit);
    define(p + "_MAX", parenthesised(intLiteral(static_cast<std::int64_t>(s.maximum))), s.unit);
  }
  for (const EnumValue& v : f.values) define(p + "_" + upperSnakeCase(v.name), parenthesised(intLiteral(v.raw)), v.description);
}

void CWriter::defines(const MessageModel& m) {
  const Message& msg = *m.message;
  const std::string p = macro(m);
  line("");
  line("/* " + msg.name + ", sent by " + msg.sender + (msg.comment.empty() ? "." : ": " + commentText(msg.comment)) + " */");
  define(p + "_FRAME_ID", hexLiteral(msg.id, msg.extended ? 8 : 3) + "u");
  define(p + "_IS_EXTENDED", msg.extended ? "1" : "0");
  define(p + "_LENGTH", std::to_string(msg.dlc) + "u");
  define(p + "_CYCLE_TIME_MS", std::to_string(m.cycle_ms) + "u", m.cycle_ms == 0 ? "not periodic" : "");
  for (const Field& f : m.fields) fieldDefines(m, f);
}

void CWriter::structure(const MessageModel& m) {
  line("");
  line("typedef struct " + type(m) + " {");
  if (m.fields.empty()) line("  uint8_t unused; /* the message has no signals */");
  for (const Field& f : m.fields) {
    const Signal& s = *f.signal;
    std::string note = s.unit.empty() ? "" : s.unit + "; ";
    if (f.kind == FieldKind::Raw) note += "raw steps of the factor; ";
    if (f.kind == FieldKind::Enum) note += macro(m) + "_" + upperSnakeCase(s.name) + "_*; ";
    if (f.mux >= 0)
      note += "only when " + m.fields[static_cast<std::size_t>(f.mux)].name + " == " + std::to_string(f.mux_value) + "; ";
    line("  " + fieldType(f) + " " + f.name + "; /* " + commentText(note + s.name + (s.comment.empty() ? "" : ": " + s.comment)) + " */");
  }
  line("} " + type(m) + ";");
}

void CWriter::prototypes(const MessageModel& m) {
  const std::string n = prefix_ + "_" + m.snake;
  line("/* Writes " + macro(m) + "_LENGTH bytes; returns that length, or " + upper_ + "_ERROR_SIZE when size is smaller. */");
  line("int " + n + "_pack(uint8_t *dst, size_t size, const " + type(m) + " *src);");
  line("/* Reads a payload of at least " + macro(m) + "_LENGTH bytes; returns " + upper_ + "_OK or " + upper_ + "_ERROR_SIZE. */");
  line("int " + n + "_unpack(" + type(m) + " *dst, const uint8_t *src, size_t size);");
}

void CWriter::xMacros() {
  for (const MessageModel& m : model_.messages) {
    line("");
    line("/* X(struct type, field, \"DBC signal name\") for each signal of " + m.message->name + ", in the DBC's order. */");
    line("#define " + macro(m) + "_SIGNALS(X)" + (m.fields.empty() ? "" : " \\"));
    for (std::size_t i = 0; i < m.fields.size(); ++i)
      line("  X(" + type(m) + ", " + m.fields[i].name + ", \"" + m.fields[i].signal->name + "\")" +
           (i + 1 < m.fields.size() ? " \\" : ""));
  }
  line("");
  line("/* X(name, NAME) for each message: name_t, name_pack, name_unpack, NAME_FRAME_ID, NAME_SIGNALS... */");
  line("#define " + upper_ + "_MESSAGES(X)" + (model_.messages.empty() ? "" : " \\"));
  for (std::size_t i = 0; i < model_.messages.size(); ++i) {
    const MessageModel& m = model_.messages[i];
    line("  X(" + prefix_ + "_" + m.snake + ", " + macro(m) + ")" + (i + 1 < model_.messages.size() ? " \\" : ""));
  }
}

std::string CWriter::header(const std::string& guard) {
  out_.clear();
  line("/* Generated by `hil_dbc generate --lang c` from " + model_.source + ": do not edit; edit the DBC.");
  line(" * One struct per message, its signals as typed fields in the DBC's units: floats where the DBC");
  line(" * scales a signal, integers otherwise, value tables as #defines of the raw values. _pack() rounds");
  line(" * to the signal's resolution and saturates at its range (NaN: the lowest value); _unpack() reads");
  line(" * the payload. C99, single precision only, no heap. */");
  line("#ifndef " + guard);
  line("#define " + guard);
  line("");
  line("#include <stdbool.h>");
  line("#include <stddef.h>");
  line("#include <stdint.h>");
  line("");
  line("#ifdef __cplusplus");
  line("extern \"C\" {");
  line("#endif");
  line("");
  define(upper_ + "_OK", "0");
  define(upper_ + "_ERROR_SIZE", "(-1)", "the buffer is shorter than the message");
  for (const MessageModel& m : model_.messages) {
    defines(m);
    structure(m);
    prototypes(m);
  }
  xMacros();
  line("");
  line("#ifdef __cplusplus");
  line("}");
  line("#endif");
  line("");
  line("#endif");
  return out_;
}

// ---- the source -----------------------------------------------------------------------------

// The generated source's helpers (helperText() picks those some message needs).
constexpr const char* kMask = R"(static uint64_t mask_of(unsigned length) { return length >= 64u ? ~(uint64_t)0 : ((uint64_t)1 << length) - 1u; }

/* The payload as one 64-bit word: little-endian for Intel signals, big-endian (byte 0 the
 * most significant) for Motorola ones. */
)";
constexpr const char* kWordLe = R"(static uint64_t word_le(const uint8_t *d, size_t length) {
  uint64_t w = 0;
  size_t i;
  for (i = 0; i < length; ++i) w |= (uint64_t)d[i] << (8u * i);
  return w;
}
)";
constexpr const char* kWordBe = R"(static uint64_t word_be(const uint8_t *d, size_t length) {
  uint64_t w = 0;
  size_t i;
  for (i = 0; i < length; ++i) w |= (uint64_t)d[i] << (56u - 8u * i);
  return w;
}
)";
constexpr const char* kBits = R"(static void word_store(uint8_t *d, size_t length, uint64_t le, uint64_t be) {
  size_t i;
  for (i = 0; i < length; ++i) d[i] = (uint8_t)((le >> (8u * i)) | (be >> (56u - 8u * i)));
}
static void bits_put(uint64_t *word, unsigned shift, unsigned length, uint64_t raw) {
  *word |= (raw & mask_of(length)) << shift;
}
static uint64_t bits_get(uint64_t word, unsigned shift, unsigned length) { return (word >> shift) & mask_of(length); }
)";
constexpr const char* kGetSigned = R"(static int64_t bits_get_signed(uint64_t word, unsigned shift, unsigned length) {
  const uint64_t raw = bits_get(word, shift, length);
  const uint64_t sign = (uint64_t)1 << (length - 1u);
  if (length >= 64u) return (int64_t)raw;
  return (int64_t)(raw ^ sign) - (int64_t)sign;
}
)";
constexpr const char* kToRaw = R"(/* Rounds (value - offset) / factor to the nearest step and saturates at the field's raw range
 * [lo, hi]; NaN gives lo. Single precision: fields of up to 24 bits are exact floats. */
static int32_t to_raw(float value, float factor, float offset, float lo, float hi) {
  float raw = nearbyintf((value - offset) / factor);
  if (!(raw >= lo)) raw = lo;
  if (raw > hi) raw = hi;
  return (int32_t)raw;
}
)";
constexpr const char* kFloatBits = R"(static uint32_t float_bits(float v) {
  uint32_t b;
  memcpy(&b, &v, sizeof b);
  return b;
}
static float bits_float(uint64_t raw) {
  const uint32_t b = (uint32_t)raw;
  float v;
  memcpy(&v, &b, sizeof v);
  return v;
}
)";

void CWriter::helpers() {
  out_ += helperText(model_, {kMask, kWordLe, kWordBe, kBits, kGetSigned, kToRaw, kFloatBits});
}

std::string word(const Field& f) { return f.signal->order == ByteOrder::Motorola ? "be" : "le"; }
std::string at(const Field& f) { return std::to_string(f.shift) + "u, " + std::to_string(f.signal->length) + "u"; }

std::string CWriter::packValue(const Field& f) const {
  const Signal& s = *f.signal;
  const std::string v = "src->" + f.name;
  switch (f.kind) {
    case FieldKind::Bool: return "(uint64_t)(" + v + " ? 1u : 0u)";
    case FieldKind::Scaled:
      return "(uint64_t)to_raw(" + v + ", " + floatLiteral(s.factor) + ", " + floatLiteral(s.offset) + ", " +
             floatLiteral(rawMin(s)) + ", " + floatLiteral(rawMax(s)) + ")";
    case FieldKind::Float32:
      if (!isScaled(s)) return "float_bits(" + v + ")";
      return "float_bits((" + v + " - " + floatLiteral(s.offset) + ") / " + floatLiteral(s.factor) + ")";
    default: return "(uint64_t)" + v;
  }
}

std::string CWriter::unpackValue(const Field& f) const {
  const Signal& s = *f.signal;
  const std::string get = "bits_get(" + word(f) + ", " + at(f) + ")";
  const std::string raw = s.is_signed ? "bits_get_signed(" + word(f) + ", " + at(f) + ")" : get;
  const std::string scale = " * " + floatLiteral(s.factor) + offsetTerm(s.offset);
  switch (f.kind) {
    case FieldKind::Bool: return raw + " != 0u";
    case FieldKind::Scaled: return std::string("(float)(") + (s.is_signed ? "int32_t" : "uint32_t") + ")" + raw + scale;
    case FieldKind::Float32: return "bits_float(" + get + ")" + (isScaled(s) ? scale : "");
    default: return "(" + intType(f.raw_type) + ")" + raw;
  }
}

std::string muxGuard(const Field& f) { return f.mux < 0 ? "" : "if (mux == " + std::to_string(f.mux_value) + "u) "; }

void CWriter::pack(const MessageModel& m) {
  const std::string p = macro(m);
  line("");
  line("int " + prefix_ + "_" + m.snake + "_pack(uint8_t *dst, size_t size, const " + type(m) + " *src) {");
  line("  uint64_t le = 0, be = 0;");
  line("  if (size < " + p + "_LENGTH) return " + upper_ + "_ERROR_SIZE;");
  if (m.fields.empty()) line("  (void)src;");
  for (const Field* f : m.packOrder()) {
    line("  " + muxGuard(*f) + "bits_put(&" + word(*f) + ", " + at(*f) + ", " + packValue(*f) + ");");
    if (f->isMultiplexor() && m.multiplexed()) line("  const uint64_t mux = bits_get(" + word(*f) + ", " + at(*f) + ");");
  }
  line("  word_store(dst, " + p + "_LENGTH, le, be);");
  line("  return (int)" + p + "_LENGTH;");
  line("}");
}

void CWriter::unpack(const MessageModel& m) {
  const std::string p = macro(m);
  bool le = false, be = false;
  for (const Field& f : m.fields) (f.signal->order == ByteOrder::Motorola ? be : le) = true;
  line("");
  line("int " + prefix_ + "_" + m.snake + "_unpack(" + type(m) + " *dst, const uint8_t *src, size_t size) {");
  if (le) line("  uint64_t le;");
  if (be) line("  uint64_t be;");
  line("  if (size < " + p + "_LENGTH) return " + upper_ + "_ERROR_SIZE;");
  if (m.fields.empty()) line("  (void)dst;");
  if (m.fields.empty()) line("  (void)src;");
  if (le) line("  le = word_le(src, " + p + "_LENGTH);");
  if (be) line("  be = word_be(src, " + p + "_LENGTH);");
  for (const Field* f : m.packOrder()) {
    line("  " + muxGuard(*f) + "dst->" + f->name + " = " + unpackValue(*f) + ";");
    if (f->isMultiplexor() && m.multiplexed()) line("  const uint64_t mux = bits_get(" + word(*f) + ", " + at(*f) + ");");
  }
  line("  return " + upper_ + "_OK;");
  line("}");
}

std::string CWriter::source(const std::string& header_name) {
  out_.clear();
  line("/* Generated by `hil_dbc generate --lang c` from " + model_.source + ": do not edit; edit the DBC. */");
  line("#include \"" + header_name + "\"");
  line("");
  if (usage(model_).scaled) line("#include <math.h>");
  if (usage(model_).float32) line("#include <string.h>");
  line("");
  helpers();
  for (const MessageModel& m : model_.messages) {
    pack(m);
    unpack(m);
  }
  return out_;
}

}  // namespace

std::vector<GeneratedFile> generateC(const Dbc& dbc, const std::string& source, const COptions& options) {
  const Model model = buildModel(dbc, source);
  if (options.prefix.empty() || snakeCase(options.prefix) != options.prefix)
    throw std::invalid_argument("C prefix '" + options.prefix + "' must be a lower-case identifier (e.g. robot)");
  const std::string name = options.name.empty() ? options.prefix : options.name;
  CWriter w(model, options);
  return {{name + ".h", w.header(upperSnakeCase(name) + "_H")}, {name + ".c", w.source(name + ".h")}};
}

}  // namespace hil::fwif::codegen
