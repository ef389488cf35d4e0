// DBC reader, part 1: tokens, statement dispatch, nodes, messages and signals, entry points.
// Comments, attributes and value tables are in dbc_parser_sections.cpp, whole-file checks in
// dbc_parser_checks.cpp.
#include "firmware_iface/dbc_parser.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "common/text_file.hpp"
#include "firmware_iface/dbc_parser_impl.hpp"

namespace hil::fwif {

DbcError::DbcError(const std::string& file, int line, int column, const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + reason),
      file_(file), line_(line), column_(column), reason_(reason) {}

std::string describe(const Dbc& dbc, const DbcWarning& w) {
  return dbc.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column) + ": " + w.reason + " [" +
         w.tolerance + "]";
}

namespace detail {
namespace {

// Statements the model does not hold; read up to their ';' and dropped.
const std::set<std::string, std::less<>> kSkipped = {
    "BO_TX_BU_", "EV_", "ENVVAR_DATA_", "SGTYPE_", "SGTYPE_VAL_", "SIG_GROUP_", "SIG_TYPE_REF_",
    "BA_DEF_REL_", "BA_REL_", "BA_DEF_DEF_REL_", "BU_SG_REL_", "BU_EV_REL_", "BU_BO_REL_",
    "SIGTYPE_VALTYPE_", "CAT_DEF_", "CAT_", "FILTER", "BA_DEF_SGTYPE_", "BA_SGTYPE_", "EV_DATA_"};

const std::set<std::string, std::less<>> kModelled = {
    "VERSION", "NS_", "BS_", "BU_", "BO_", "SG_", "CM_", "BA_DEF_", "BA_DEF_DEF_", "BA_",
    "VAL_", "VAL_TABLE_", "SIG_VALTYPE_", "SG_MUL_VAL_"};

bool startsWithDigit(const std::string& s) { return !s.empty() && std::isdigit(static_cast<unsigned char>(s[0])); }

}  // namespace

bool isDbcKeyword(std::string_view word) { return kSkipped.count(word) != 0 || kModelled.count(word) != 0; }

void Parser::fail(const Token& at, const std::string& reason) const { fail(at.line, at.column, reason); }

void Parser::fail(int line, int column, const std::string& reason) const {
  throw DbcError(file_, line, column, reason);
}

void Parser::tolerate(int line, int column, const char* tolerance, const std::string& reason) {
  if (options_.strict) fail(line, column, reason + " [" + tolerance + "; an error with --strict]");
  dbc_.warnings.push_back(DbcWarning{line, column, tolerance, reason});
}

Token Parser::next() {
  Token t = lex_.next();
  if (t.kind == Token::Kind::Error) fail(t, t.text);
  return t;
}

const Token& Parser::peek() {
  const Token& t = lex_.peek();
  if (t.kind == Token::Kind::Error) fail(t, t.text);
  return t;
}

Token Parser::expectPunct(char c) {
  Token t = next();
  if (t.kind != Token::Kind::Punct || t.text[0] != c) fail(t, std::string("expected '") + c + "', found " + show(t));
  return t;
}

Token Parser::expect(Token::Kind kind, const char* what) {
  Token t = next();
  if (t.kind != kind) fail(t, std::string("expected ") + what + ", found " + show(t));
  return t;
}

Token Parser::name(const char* what) {
  Token t = expect(Token::Kind::Ident, what);
  checkName(t, what);
  return t;
}

void Parser::checkName(const Token& t, const char* what) {
  if (startsWithDigit(t.text))
    tolerate(t, "name-starts-with-digit", std::string(what) + " '" + t.text + "' starts with a digit; read as a name");
}

bool Parser::peekPunct(char c) {
  const Token& t = peek();
  return t.kind == Token::Kind::Punct && t.text[0] == c;
}

void Parser::endStatement(const Token& kw) {
  const Token& t = peek();
  if (t.kind == Token::Kind::Ident && t.line > kw.line && isDbcKeyword(t.text)) {
    tolerate(kw, "missing-semicolon", kw.text + " statement without its closing ';'; it ends where " + t.text +
                                          " starts, at " + std::to_string(t.line) + ":" + std::to_string(t.column));
    return;
  }
  if (t.kind == Token::Kind::End) {
    tolerate(kw, "missing-semicolon", kw.text + " statement without its closing ';'; it ends at the end of the file");
    return;
  }
  expectPunct(';');
}

std::string Parser::show(const Token& t) {
  switch (t.kind) {
    case Token::Kind::End: return "end of file";
    case Token::Kind::String: return "string \"" + t.text + "\"";
    default: return "'" + t.text + "'";
  }
}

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
  dbc_.file = file_;
  for (;;) {
    const Token kw = next();
    if (kw.kind == Token::Kind::End) break;
    if (kw.kind != Token::Kind::Ident) fail(kw, "expected a keyword, found " + show(kw));
    parseStatement(kw);
  }
  applyLongNames();
  validate();
  std::stable_sort(dbc_.warnings.begin(), dbc_.warnings.end(), [](const DbcWarning& a, const DbcWarning& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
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
    parseNodes(kw);
  } else if (k == "BO_") {
    parseMessage(kw);
  } else if (k == "SG_") {
    parseSignal(kw);
  } else if (k == "CM_") {
    parseComment(kw);
  } else if (k == "BA_DEF_") {
    parseAttributeDef(kw);
  } else if (k == "BA_DEF_DEF_") {
    parseAttributeDefault(kw);
  } else if (k == "BA_") {
    parseAttribute(kw);
  } else if (k == "VAL_") {
    parseValueDescriptions(kw);
  } else if (k == "VAL_TABLE_") {
    parseValueTable(kw);
  } else if (k == "SIG_VALTYPE_") {
    parseSignalValueType(kw);
  } else if (k == "SG_MUL_VAL_") {
    parseExtendedMultiplexing(kw);
  } else if (kSkipped.count(k) != 0) {
    skipStatement(kw);
  } else {
    skipUnknown(kw);
  }
}

// Node names after "BU_:", on its line or, as hand edits leave them, on the lines below.
void Parser::parseNodes(const Token& kw) {
  expectPunct(':');
  bool warned = false;
  while (peek().kind == Token::Kind::Ident && !isDbcKeyword(peek().text)) {
    if (peek().line != kw.line && !warned) {
      warned = true;
      tolerate(peek(), "node-list-continued", "node list of BU_ (line " + std::to_string(kw.line) +
                                                  ") continues on this line; read as more node names");
    }
    dbc_.nodes.push_back(name("a node name").text);
  }
}

// NS_ lists symbols on indented lines after "NS_ :".
void Parser::skipIndented(int line) {
  while (peek().kind != Token::Kind::End && (peek().line == line || peek().column > 1)) next();
}

void Parser::skipStatement(const Token& kw) {
  for (;;) {
    const Token& t = peek();
    if (t.kind == Token::Kind::End) {
      tolerate(kw, "missing-semicolon", kw.text + " statement without its closing ';'; it ends at the end of the file");
      return;
    }
    if (t.kind == Token::Kind::Ident && t.column == 1 && t.line > kw.line && isDbcKeyword(t.text)) {
      tolerate(kw, "missing-semicolon", kw.text + " statement without its closing ';'; it ends where " + t.text +
                                            " starts, at line " + std::to_string(t.line));
      return;
    }
    const Token n = next();
    if (n.kind == Token::Kind::Punct && n.text[0] == ';') return;
  }
}

void Parser::skipUnknown(const Token& kw) {
  tolerate(kw, "unknown-keyword", "unknown keyword '" + kw.text + "'; its statement is skipped");
  skipStatement(kw);
}

// A statement whose message or signal is not in the file: the rest of it is dropped.
void Parser::skipRest(const Token& kw) {
  while (peek().kind != Token::Kind::End && !peekPunct(';')) {
    if (peek().kind == Token::Kind::Ident && peek().line > kw.line && isDbcKeyword(peek().text)) break;
    next();
  }
  endStatement(kw);
}

std::uint32_t Parser::normaliseId(const Token& at, std::int64_t raw, bool& extended) {
  if (raw < 0 || raw > 0xFFFFFFFFLL) fail(at, "message id " + at.text + " out of range");
  const auto id = static_cast<std::uint32_t>(raw);
  extended = (id & kExtendedFlag) != 0;
  std::uint32_t low = id & 0x1FFFFFFFu;
  if ((id & 0x60000000u) != 0)
    tolerate(at, "id-high-bits", "message id " + at.text + " has bits 29-30 set; they are ignored: id " +
                                     std::to_string(low));
  if (!extended && low > 0x7FFu) {
    extended = true;
    tolerate(at, "id-beyond-11-bits", "message id " + at.text +
                                          " does not fit 11 bits and lacks the extended flag (bit 31); read as a "
                                          "29-bit extended identifier");
  }
  return low;
}

void Parser::parseMessage(const Token& kw) {
  Message m;
  m.line = kw.line;
  const Token id_tok = expect(Token::Kind::Number, "a message id");
  const std::int64_t raw = integer(id_tok);
  const Token name_tok = expect(Token::Kind::Ident, "a message name");
  // CANdb++ writes it with id 0xC0000000, older versions with 0x40000000: known by its name too.
  if (raw == kIndependentSignals || name_tok.text == "VECTOR__INDEPENDENT_SIG_MSG") {  // read it, keep nothing
    expectPunct(':');
    expect(Token::Kind::Number, "the message length");
    expect(Token::Kind::Ident, "the sending node");
    independent_ids_.insert(static_cast<std::uint32_t>(raw));
    skipping_ = true;
    return;
  }
  m.id = normaliseId(id_tok, raw, m.extended);
  m.name = name_tok.text;
  checkName(name_tok, "a message name");
  expectPunct(':');
  const Token dlc = expect(Token::Kind::Number, "the message length");
  m.dlc = static_cast<int>(integer(dlc));
  static const std::set<int> kLengths = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  if (kLengths.count(m.dlc) == 0) fail(dlc, "message length " + dlc.text + " is not a CAN or CAN FD length");
  m.sender = name("the sending node").text;
  if (dbc_.find(m.id, m.extended) != nullptr) fail(id_tok, "message id " + id_tok.text + " defined twice");
  by_raw_id_[static_cast<std::uint32_t>(raw)] = dbc_.messages.size();
  dbc_.messages.push_back(std::move(m));
  current_ = &dbc_.messages.back();
}

// After the signal name: "M", "mN" or "mNM" (extended multiplexing: a multiplexed multiplexor).
void Parser::parseMultiplexIndicator(Signal& s) {
  const Token mux = next();
  if (mux.text == "M" || mux.text == "m") {
    if (mux.text == "m")
      tolerate(mux, "multiplexor-lowercase", "multiplexer indicator 'm' without a value; read as 'M', the multiplexor");
    s.is_multiplexor = true;
    return;
  }
  if (mux.text.size() < 2 || mux.text[0] != 'm')
    fail(mux, "expected ':' or a multiplexer indicator, found '" + mux.text + "'");
  std::string digits = mux.text.substr(1);
  if (digits.back() == 'M') s.is_multiplexor = true, digits.pop_back();
  std::int64_t v = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (digits.empty() || r.ec != std::errc() || r.ptr != digits.data() + digits.size())
    fail(mux, "malformed multiplexer '" + mux.text + "'");
  s.mux_value = v;
}

void Parser::parseSignal(const Token& kw) {
  if (skipping_) {  // a signal of the independent-signals pseudo-message
    while (peek().kind != Token::Kind::End && peek().line == kw.line) next();
    return;
  }
  if (current_ == nullptr) fail(kw, "SG_ outside a BO_ message");
  Signal s;
  s.line = kw.line;
  const Token sig = name("a signal name");
  s.name = sig.text;
  if (peek().kind == Token::Kind::Ident) parseMultiplexIndicator(s);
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
    s.receivers.push_back(name("a receiving node").text);
    if (peekPunct(',')) next();
  }
  if (current_->signalIndex(s.name) >= 0) fail(sig, "signal " + s.name + " defined twice in " + current_->name);
  current_->signals.push_back(std::move(s));
}

}  // namespace detail

Dbc parseDbc(std::string_view text, const std::string& file_name, const DbcOptions& options) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  return detail::Parser(text, file_name, options).run();
}

Dbc loadDbc(const std::filesystem::path& path, const DbcOptions& options) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw DbcError(path.string(), 0, 0, "cannot open the file");
  return parseDbc(*text, path.string(), options);
}

}  // namespace hil::fwif
