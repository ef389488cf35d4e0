#include "firmware_iface/dbc_parser.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "firmware_iface/dbc_lexer.hpp"

namespace hil::fwif {

using detail::DbcLexer;
using detail::Token;

DbcError::DbcError(const std::string& file, int line, int column, const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + reason),
      file_(file), line_(line), column_(column), reason_(reason) {}

namespace {

constexpr std::uint32_t kExtendedFlag = 0x80000000u;

// Statements the model does not hold; read up to their ';' and dropped.
const std::set<std::string, std::less<>> kSkipped = {
    "BO_TX_BU_", "EV_", "ENVVAR_DATA_", "SGTYPE_", "SGTYPE_VAL_", "SIG_GROUP_", "SIG_TYPE_REF_",
    "BA_DEF_REL_", "BA_REL_", "BA_DEF_DEF_REL_", "BU_SG_REL_", "BU_EV_REL_", "BU_BO_REL_",
    "SIGTYPE_VALTYPE_", "CAT_DEF_", "CAT_", "FILTER", "BA_DEF_SGTYPE_", "BA_SGTYPE_", "EV_DATA_"};

// CANdb++ parks signals that belong to no message here; like cantools, the reader drops it.
constexpr std::uint32_t kIndependentSignals = 0xC0000000u;

class Parser {
 public:
  Parser(std::string_view text, std::string file) : lex_(text), file_(std::move(file)) {}
  Dbc run();

 private:
  [[noreturn]] void fail(const Token& at, const std::string& reason) const {
    throw DbcError(file_, at.line, at.column, reason);
  }
  Token next() {
    Token t = lex_.next();
    if (t.kind == Token::Kind::Error) fail(t, t.text);
    return t;
  }
  const Token& peek() {
    const Token& t = lex_.peek();
    if (t.kind == Token::Kind::Error) fail(t, t.text);
    return t;
  }
  Token expectPunct(char c) {
    Token t = next();
    if (t.kind != Token::Kind::Punct || t.text[0] != c) fail(t, std::string("expected '") + c + "', found " + show(t));
    return t;
  }
  Token expect(Token::Kind kind, const char* what) {
    Token t = next();
    if (t.kind != kind) fail(t, std::string("expected ") + what + ", found " + show(t));
    return t;
  }
  bool peekPunct(char c) {
    const Token& t = peek();
    return t.kind == Token::Kind::Punct && t.text[0] == c;
  }
  static std::string show(const Token& t) {
    switch (t.kind) {
      case Token::Kind::End: return "end of file";
      case Token::Kind::String: return "string \"" + t.text + "\"";
      default: return "'" + t.text + "'";
    }
  }
  double number(const Token& t) const;
  std::int64_t integer(const Token& t) const;
  double readNumber(const char* what) { return number(expect(Token::Kind::Number, what)); }
  std::int64_t readInteger(const char* what) { return integer(expect(Token::Kind::Number, what)); }

  void parseStatement(const Token& kw);
  void parseMessage(const Token& kw);
  void parseSignal(const Token& kw);
  void parseComment();
  void parseAttributeDef(bool relation);
  void parseAttributeDefault();
  void parseAttribute();
  void parseValueDescriptions();
  void parseValueTable();
  void parseSignalValueType();
  void skipStatement(const Token& kw);
  void skipIndented(int line);
  AttributeValue readAttributeValue(const AttributeDef* def, const Token& name);
  Message& messageById(const Token& at, std::int64_t raw_id);
  Signal& signalOf(Message& m, const Token& at);
  void validate() const;
  void validateSignal(const Message& m, const Signal& s) const;

  DbcLexer lex_;
  std::string file_;
  Dbc dbc_;
  Message* current_ = nullptr;  // the BO_ whose SG_ lines are being read
  bool skipping_ = false;       // inside VECTOR__INDEPENDENT_SIG_MSG
};

double Parser::number(const Token& t) const {
  double v = 0.0;
  const char* b = t.text.data();
  const char* e = b + t.text.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) fail(t, "malformed number '" + t.text + "'");
  return v;
}

std::int64_t Parser::integer(const Token& t) const {
  std::int64_t v = 0;
  const char* b = t.text.data();
  const char* e = b + t.text.size();
  if (*b == '+') ++b;
  int base = 10;
  if (e - b > 2 && b[0] == '0' && (b[1] == 'x' || b[1] == 'X')) b += 2, base = 16;
  const auto r = std::from_chars(b, e, v, base);
  if (r.ec != std::errc() || r.ptr != e) fail(t, "expected an integer, found '" + t.text + "'");
  return v;
}

Dbc Parser::run() {
  for (;;) {
    const Token kw = next();
    if (kw.kind == Token::Kind::End) break;
    if (kw.kind != Token::Kind::Ident) fail(kw, "expected a keyword, found " + show(kw));
    parseStatement(kw);
  }
  validate();
  return std::move(dbc_);
}

void Parser::parseStatement(const Token& kw) {
  const std::string& k = kw.text;
  if (k != "SG_") current_ = nullptr, skipping_ = false;
  if (k == "VERSION") {
    dbc_.version = expect(Token::Kind::String, "a version string").text;
  } else if (k == "NS_") {
    expectPunct(':');
    skipIndented(kw.line);
  } else if (k == "BS_") {
    expectPunct(':');
    while (peek().kind != Token::Kind::End && peek().line == kw.line) next();  // optional baud rate
  } else if (k == "BU_") {
    expectPunct(':');
    while (peek().kind == Token::Kind::Ident && peek().line == kw.line) dbc_.nodes.push_back(next().text);
  } else if (k == "BO_") {
    parseMessage(kw);
  } else if (k == "SG_") {
    parseSignal(kw);
  } else if (k == "CM_") {
    parseComment();
  } else if (k == "BA_DEF_") {
    parseAttributeDef(false);
  } else if (k == "BA_DEF_DEF_") {
    parseAttributeDefault();
  } else if (k == "BA_") {
    parseAttribute();
  } else if (k == "VAL_") {
    parseValueDescriptions();
  } else if (k == "VAL_TABLE_") {
    parseValueTable();
  } else if (k == "SIG_VALTYPE_") {
    parseSignalValueType();
  } else if (k == "SG_MUL_VAL_") {
    fail(kw, "extended multiplexing (SG_MUL_VAL_) is not supported: its signals would decode wrongly");
  } else if (kSkipped.count(k) != 0) {
    skipStatement(kw);
  } else {
    fail(kw, "unknown keyword '" + k + "'");
  }
}

// NS_ lists symbols on indented lines after "NS_ :".
void Parser::skipIndented(int line) {
  while (peek().kind != Token::Kind::End && (peek().line == line || peek().column > 1)) next();
}

void Parser::skipStatement(const Token& kw) {
  for (;;) {
    const Token t = next();
    if (t.kind == Token::Kind::End) fail(kw, kw.text + " without its closing ';'");
    if (t.kind == Token::Kind::Punct && t.text[0] == ';') return;
  }
}

void Parser::parseMessage(const Token& kw) {
  Message m;
  m.line = kw.line;
  const Token id_tok = expect(Token::Kind::Number, "a message id");
  const std::int64_t raw = integer(id_tok);
  if (raw < 0 || raw > 0xFFFFFFFFLL) fail(id_tok, "message id out of range");
  if (static_cast<std::uint32_t>(raw) == kIndependentSignals) {  // read it, keep nothing
    expect(Token::Kind::Ident, "a message name");
    expectPunct(':');
    expect(Token::Kind::Number, "the message length");
    expect(Token::Kind::Ident, "the sending node");
    skipping_ = true;
    return;
  }
  m.extended = (static_cast<std::uint32_t>(raw) & kExtendedFlag) != 0;
  m.id = static_cast<std::uint32_t>(raw) & ~kExtendedFlag;
  if (m.id > (m.extended ? 0x1FFFFFFFu : 0x7FFu)) fail(id_tok, "message id does not fit an " +
                                                            std::string(m.extended ? "29" : "11") + "-bit identifier");
  m.name = expect(Token::Kind::Ident, "a message name").text;
  expectPunct(':');
  const Token dlc = expect(Token::Kind::Number, "the message length");
  m.dlc = static_cast<int>(integer(dlc));
  static const std::set<int> kLengths = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  if (kLengths.count(m.dlc) == 0) fail(dlc, "message length " + dlc.text + " is not a CAN or CAN FD length");
  m.sender = expect(Token::Kind::Ident, "the sending node").text;
  if (dbc_.find(m.id, m.extended) != nullptr) fail(id_tok, "message id " + id_tok.text + " defined twice");
  dbc_.messages.push_back(std::move(m));
  current_ = &dbc_.messages.back();
}

void Parser::parseSignal(const Token& kw) {
  if (skipping_) {  // a signal of the independent-signals pseudo-message
    while (peek().kind != Token::Kind::End && peek().line == kw.line) next();
    return;
  }
  if (current_ == nullptr) fail(kw, "SG_ outside a BO_ message");
  Signal s;
  s.line = kw.line;
  const Token name = expect(Token::Kind::Ident, "a signal name");
  s.name = name.text;
  if (peek().kind == Token::Kind::Ident) {  // multiplexing: M, mN or mNM
    const Token mux = next();
    if (mux.text == "M") {
      s.is_multiplexor = true;
    } else if (mux.text.size() >= 2 && mux.text[0] == 'm') {
      std::string digits = mux.text.substr(1);
      if (digits.back() == 'M') fail(mux, "extended multiplexing ('" + mux.text + "') is not supported");
      std::int64_t v = 0;
      const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
      if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) fail(mux, "malformed multiplexer '" + mux.text + "'");
      s.mux_value = v;
    } else {
      fail(mux, "expected ':' or a multiplexer indicator, found '" + mux.text + "'");
    }
  }
  expectPunct(':');
  s.start_bit = static_cast<int>(readInteger("the start bit"));
  expectPunct('|');
  s.length = static_cast<int>(readInteger("the signal length"));
  expectPunct('@');
  const Token order = expect(Token::Kind::Number, "the byte order (0 or 1)");
  if (order.text != "0" && order.text != "1") fail(order, "byte order must be 0 (Motorola) or 1 (Intel)");
  s.order = order.text == "1" ? ByteOrder::Intel : ByteOrder::Motorola;
  const Token sign = expect(Token::Kind::Punct, "'+' or '-'");
  if (sign.text != "+" && sign.text != "-") fail(sign, "expected '+' (unsigned) or '-' (signed)");
  s.is_signed = sign.text == "-";
  expectPunct('(');
  s.factor = readNumber("the factor");
  expectPunct(',');
  s.offset = readNumber("the offset");
  expectPunct(')');
  expectPunct('[');
  s.minimum = readNumber("the minimum");
  expectPunct('|');
  s.maximum = readNumber("the maximum");
  expectPunct(']');
  s.unit = expect(Token::Kind::String, "the unit string").text;
  while (peek().kind == Token::Kind::Ident && peek().line == kw.line) {
    s.receivers.push_back(next().text);
    if (peekPunct(',')) next();
  }
  if (current_->signalIndex(s.name) >= 0) fail(name, "signal " + s.name + " defined twice in " + current_->name);
  current_->signals.push_back(std::move(s));
}

Message& Parser::messageById(const Token& at, std::int64_t raw) {
  const auto id = static_cast<std::uint32_t>(raw);
  if (id == kIndependentSignals) fail(at, "refers to the dropped VECTOR__INDEPENDENT_SIG_MSG");
  for (Message& m : dbc_.messages)
    if (m.id == (id & ~kExtendedFlag) && m.extended == ((id & kExtendedFlag) != 0)) return m;
  fail(at, "no message with id " + at.text);
}

Signal& Parser::signalOf(Message& m, const Token& at) {
  const int i = m.signalIndex(at.text);
  if (i < 0) fail(at, "message " + m.name + " has no signal " + at.text);
  return m.signals[static_cast<std::size_t>(i)];
}

void Parser::parseComment() {
  const Token what = next();
  if (what.kind == Token::Kind::String) {
    dbc_.comment = what.text;
  } else if (what.text == "BU_") {
    const std::string node = expect(Token::Kind::Ident, "a node name").text;
    dbc_.node_comments[node] = expect(Token::Kind::String, "the comment").text;
  } else if (what.text == "BO_" || what.text == "SG_") {
    const Token id = expect(Token::Kind::Number, "a message id");
    Message& m = messageById(id, integer(id));
    if (what.text == "BO_") {
      m.comment = expect(Token::Kind::String, "the comment").text;
    } else {
      Signal& s = signalOf(m, expect(Token::Kind::Ident, "a signal name"));
      s.comment = expect(Token::Kind::String, "the comment").text;
    }
  } else if (what.text == "EV_") {
    expect(Token::Kind::Ident, "an environment variable");
    expect(Token::Kind::String, "the comment");
  } else {
    fail(what, "expected a comment string or BU_, BO_, SG_, EV_, found " + show(what));
  }
  expectPunct(';');
}

void Parser::parseAttributeDef(bool /*relation*/) {
  AttributeDef d;
  if (peek().kind == Token::Kind::Ident) {
    const Token obj = next();
    if (obj.text == "BU_") d.object = AttributeDef::Object::Node;
    else if (obj.text == "BO_") d.object = AttributeDef::Object::Message;
    else if (obj.text == "SG_") d.object = AttributeDef::Object::Signal;
    else if (obj.text == "EV_") d.object = AttributeDef::Object::EnvVar;
    else fail(obj, "expected BU_, BO_, SG_ or EV_, found '" + obj.text + "'");
  }
  d.name = expect(Token::Kind::String, "the attribute name").text;
  const Token kind = expect(Token::Kind::Ident, "the attribute type");
  if (kind.text == "INT" || kind.text == "HEX" || kind.text == "FLOAT") {
    d.kind = kind.text == "INT" ? AttributeDef::Kind::Int : kind.text == "HEX" ? AttributeDef::Kind::Hex
                                                                               : AttributeDef::Kind::Float;
    d.minimum = readNumber("the minimum");
    d.maximum = readNumber("the maximum");
  } else if (kind.text == "STRING") {
    d.kind = AttributeDef::Kind::String;
  } else if (kind.text == "ENUM") {
    d.kind = AttributeDef::Kind::Enum;
    d.enum_values.push_back(expect(Token::Kind::String, "an enum value").text);
    while (peekPunct(',')) {
      next();
      d.enum_values.push_back(expect(Token::Kind::String, "an enum value").text);
    }
  } else {
    fail(kind, "unknown attribute type '" + kind.text + "'");
  }
  expectPunct(';');
  dbc_.attribute_defs.push_back(std::move(d));
}

AttributeValue Parser::readAttributeValue(const AttributeDef* def, const Token& name) {
  const Token v = next();
  if (v.kind == Token::Kind::String) {
    if (def != nullptr && def->kind == AttributeDef::Kind::Enum) {  // defaults name the enum value
      for (std::size_t i = 0; i < def->enum_values.size(); ++i)
        if (def->enum_values[i] == v.text) return static_cast<std::int64_t>(i);
      fail(v, "\"" + v.text + "\" is not a value of enum attribute " + name.text);
    }
    return v.text;
  }
  if (v.kind != Token::Kind::Number) fail(v, "expected an attribute value, found " + show(v));
  if (def != nullptr && def->kind == AttributeDef::Kind::Float) return number(v);
  if (v.text.find_first_of(".eE") != std::string::npos && v.text.find_first_of("xX") == std::string::npos)
    return number(v);
  const std::int64_t i = integer(v);
  if (def != nullptr && def->kind == AttributeDef::Kind::Enum &&
      (i < 0 || i >= static_cast<std::int64_t>(def->enum_values.size())))
    fail(v, "enum attribute " + name.text + " has no value " + v.text);
  return i;
}

void Parser::parseAttributeDefault() {
  const Token name = expect(Token::Kind::String, "the attribute name");
  AttributeDef* def = nullptr;
  for (AttributeDef& d : dbc_.attribute_defs)
    if (d.name == name.text) def = &d;
  if (def == nullptr) fail(name, "default for undefined attribute \"" + name.text + "\"");
  def->default_value = readAttributeValue(def, name);
  expectPunct(';');
}

void Parser::parseAttribute() {
  const Token name = expect(Token::Kind::String, "the attribute name");
  const AttributeDef* def = dbc_.attributeDef(name.text);
  if (def == nullptr) fail(name, "value for undefined attribute \"" + name.text + "\"");
  std::map<std::string, AttributeValue>* target = &dbc_.attributes;
  if (peek().kind == Token::Kind::Ident) {
    const Token obj = next();
    if (obj.text == "BO_" || obj.text == "SG_") {
      const Token id = expect(Token::Kind::Number, "a message id");
      Message& m = messageById(id, integer(id));
      target = obj.text == "BO_" ? &m.attributes : &signalOf(m, expect(Token::Kind::Ident, "a signal name")).attributes;
    } else if (obj.text == "BU_" || obj.text == "EV_") {
      expect(Token::Kind::Ident, "a name");
      target = nullptr;  // node and environment attributes are not modelled
    } else {
      fail(obj, "expected BU_, BO_, SG_ or EV_, found '" + obj.text + "'");
    }
  }
  AttributeValue v = readAttributeValue(def, name);
  if (target != nullptr) (*target)[name.text] = std::move(v);
  expectPunct(';');
}

void Parser::parseValueDescriptions() {
  const Token first = next();
  std::map<std::int64_t, std::string>* into = nullptr;
  if (first.kind == Token::Kind::Number) {
    Message& m = messageById(first, integer(first));
    into = &signalOf(m, expect(Token::Kind::Ident, "a signal name")).values;
  } else if (first.kind != Token::Kind::Ident) {
    fail(first, "expected a message id or an environment variable, found " + show(first));
  }
  std::map<std::int64_t, std::string> values;
  while (!peekPunct(';')) {
    const std::int64_t v = readInteger("a value");
    values[v] = expect(Token::Kind::String, "its description").text;
  }
  next();
  if (into != nullptr) *into = std::move(values);
}

void Parser::parseValueTable() {
  const std::string name = expect(Token::Kind::Ident, "a value table name").text;
  auto& table = dbc_.value_tables[name];
  while (!peekPunct(';')) {
    const std::int64_t v = readInteger("a value");
    table[v] = expect(Token::Kind::String, "its description").text;
  }
  next();
}

void Parser::parseSignalValueType() {
  const Token id = expect(Token::Kind::Number, "a message id");
  Message& m = messageById(id, integer(id));
  Signal& s = signalOf(m, expect(Token::Kind::Ident, "a signal name"));
  if (peekPunct(':')) next();
  const Token t = expect(Token::Kind::Number, "the value type (0, 1 or 2)");
  const std::int64_t v = integer(t);
  if (v < 0 || v > 2) fail(t, "signal value type must be 0 (integer), 1 (float) or 2 (double)");
  s.type = v == 0 ? ValueType::Integer : v == 1 ? ValueType::Float32 : ValueType::Float64;
  expectPunct(';');
}

void Parser::validateSignal(const Message& m, const Signal& s) const {
  auto bad = [&](const std::string& why) {
    throw DbcError(file_, s.line, 1, "signal " + m.name + "." + s.name + ": " + why);
  };
  const int bits = 8 * m.dlc;
  if (s.length < 1 || s.length > 64) bad("length must be 1..64 bits");
  if (s.type == ValueType::Float32 && s.length != 32) bad("a float signal must be 32 bits long");
  if (s.type == ValueType::Float64 && s.length != 64) bad("a double signal must be 64 bits long");
  if (s.start_bit < 0 || s.start_bit >= bits) bad("start bit " + std::to_string(s.start_bit) + " outside the " +
                                                  std::to_string(m.dlc) + "-byte message");
  if (s.order == ByteOrder::Intel) {
    if (s.start_bit + s.length > bits) bad("runs past the end of the message");
  } else {
    // Motorola: counted from the MSB, down through the byte and on into the next byte's bit 7.
    const int msb = (s.start_bit / 8) * 8 + (7 - s.start_bit % 8);  // position in big-endian order
    if (msb + s.length > bits) bad("runs past the end of the message");
  }
  if (s.factor == 0.0) bad("factor must not be 0");
  if (s.mux_value && m.multiplexor() == nullptr) bad("multiplexed, but the message has no multiplexor");
}

void Parser::validate() const {
  for (const Message& m : dbc_.messages) {
    int multiplexors = 0;
    for (const Signal& s : m.signals) {
      validateSignal(m, s);
      multiplexors += s.is_multiplexor && !s.mux_value;
    }
    if (multiplexors > 1) throw DbcError(file_, m.line, 1, "message " + m.name + " has more than one multiplexor");
  }
}

}  // namespace

Dbc parseDbc(std::string_view text, const std::string& file_name) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  return Parser(text, file_name).run();
}

Dbc loadDbc(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DbcError(path.string(), 0, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseDbc(ss.str(), path.string());
}

}  // namespace hil::fwif
