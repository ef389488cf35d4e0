// DBC reader, part 2: the statements that annotate messages and signals — comments (CM_),
// attribute definitions, defaults and values (BA_DEF_, BA_DEF_DEF_, BA_), value descriptions and
// tables (VAL_, VAL_TABLE_), value types (SIG_VALTYPE_) and extended multiplexing (SG_MUL_VAL_).
// A statement naming a message or signal the file lacks is dropped with a warning.
#include "firmware_iface/dbc_parser_impl.hpp"

namespace hil::fwif::detail {

Message* Parser::messageById(const Token& at, std::int64_t raw, const char* what) {
  const auto id = static_cast<std::uint32_t>(raw);
  if (auto it = by_raw_id_.find(id); it != by_raw_id_.end()) return &dbc_.messages[it->second];
  if (independent_ids_.count(id) != 0 || id == kIndependentSignals) return nullptr;  // the dropped pseudo-message: silently
  const std::uint32_t low = id & 0x1FFFFFFFu;  // written another way than its BO_: read it the same way
  const bool extended = (id & kExtendedFlag) != 0 || low > 0x7FFu;
  for (Message& m : dbc_.messages)
    if (m.id == low && m.extended == extended) return &m;
  tolerate(at, "unknown-message", std::string(what) + " names message id " + at.text +
                                      ", which the file does not define; the statement is dropped");
  return nullptr;
}

Signal* Parser::signalOf(Message& m, const Token& at, const char* what) {
  const int i = m.signalIndex(at.text);
  if (i >= 0) return &m.signals[static_cast<std::size_t>(i)];
  tolerate(at, "unknown-signal", std::string(what) + " names signal " + at.text + ", which message " + m.name +
                                     " does not have; the statement is dropped");
  return nullptr;
}

// "<message id> <signal>": the signal, or nullptr (with a warning) when the file lacks either.
Signal* Parser::readSignalRef(const char* what, Message*& m) {
  const Token id = expect(Token::Kind::Number, "a message id");
  m = messageById(id, integer(id), what);
  return m != nullptr ? signalOf(*m, expect(Token::Kind::Ident, "a signal name"), what) : nullptr;
}

void Parser::parseComment(const Token& kw) {
  const Token what = next();
  std::string* into = nullptr;
  if (what.kind == Token::Kind::String) {
    dbc_.comment = what.text;
    endStatement(kw);
    return;
  }
  if (what.text == "BU_") {
    into = &dbc_.node_comments[name("a node name").text];
  } else if (what.text == "BO_" || what.text == "SG_" || what.kind == Token::Kind::Number) {
    const Token id = what.kind == Token::Kind::Number ? what : expect(Token::Kind::Number, "a message id");
    const bool signal = what.text == "SG_" || (what.kind == Token::Kind::Number && peek().kind == Token::Kind::Ident);
    if (what.kind == Token::Kind::Number)
      tolerate(what, "comment-without-object", std::string("CM_ without BO_ or SG_ before the id; read as a ") +
                                                   (signal ? "signal" : "message") + " comment");
    Message* m = messageById(id, integer(id), "CM_");
    if (m != nullptr && what.text == "SG_" && peek().kind == Token::Kind::String)
      tolerate(peek(), "comment-without-signal", "CM_ SG_ without a signal name; read as message " + m->name + "'s comment");
    if (m != nullptr && (!signal || peek().kind == Token::Kind::String)) into = &m->comment;
    if (m != nullptr && signal && into == nullptr) {
      Signal* s = signalOf(*m, expect(Token::Kind::Ident, "a signal name"), "CM_");
      if (s != nullptr) into = &s->comment;
    }
    if (into == nullptr) return skipRest(kw);
  } else if (what.text == "EV_") {
    expect(Token::Kind::Ident, "an environment variable");
    expect(Token::Kind::String, "the comment");
    return endStatement(kw);
  } else {
    fail(what, "expected a comment string or BU_, BO_, SG_, EV_, found " + show(what));
  }
  *into = expect(Token::Kind::String, "the comment").text;
  endStatement(kw);
}

void Parser::parseAttributeDef(const Token& kw) {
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
  endStatement(kw);
  for (AttributeDef& earlier : dbc_.attribute_defs)
    if (earlier.name == d.name) {  // a file merged by hand (found by fuzzing)
      tolerate(kw, "attribute-defined-twice", "BA_DEF_ \"" + d.name + "\" again; this definition replaces the earlier one");
      earlier = std::move(d);
      return;
    }
  dbc_.attribute_defs.push_back(std::move(d));
}

// An enum attribute's value is its index; a default names the value as a string. `keep` turns
// false for a value that names no enum value (CANdb++ writes "" for "no default").
AttributeValue Parser::readAttributeValue(const AttributeDef* def, const Token& name, bool& keep) {
  const Token v = next();
  const bool is_enum = def != nullptr && def->kind == AttributeDef::Kind::Enum;
  if (v.kind == Token::Kind::String) {
    if (!is_enum) return v.text;
    for (std::size_t i = 0; i < def->enum_values.size(); ++i)
      if (def->enum_values[i] == v.text) return static_cast<std::int64_t>(i);
    keep = false;
    if (v.text.empty())
      tolerate(v, "enum-value-empty", "\"\" for enum attribute " + name.text + ", which has no such value; read as unset");
    else
      tolerate(v, "enum-value-unknown", "\"" + v.text + "\" is not a value of enum attribute " + name.text + "; dropped");
    return std::int64_t{0};
  }
  if (v.kind != Token::Kind::Number) fail(v, "expected an attribute value, found " + show(v));
  if (def != nullptr && def->kind == AttributeDef::Kind::Float) return number(v);
  if (v.text.find_first_of(".eE") != std::string::npos && v.text.find_first_of("xX") == std::string::npos)
    return number(v);
  const std::int64_t i = integer(v);
  if (is_enum && (i < 0 || i >= static_cast<std::int64_t>(def->enum_values.size()))) {
    keep = false;
    tolerate(v, "enum-value-unknown", "enum attribute " + name.text + " has no value " + v.text + "; dropped");
  }
  return i;
}

void Parser::parseAttributeDefault(const Token& kw) {
  const Token attr = expect(Token::Kind::String, "the attribute name");
  AttributeDef* def = nullptr;
  for (AttributeDef& d : dbc_.attribute_defs)
    if (d.name == attr.text) def = &d;
  bool keep = def != nullptr;
  if (def == nullptr)
    tolerate(attr, "attribute-undefined", "default for undefined attribute \"" + attr.text + "\"; dropped");
  AttributeValue v = readAttributeValue(def, attr, keep);
  if (keep) def->default_value = std::move(v);
  endStatement(kw);
}

void Parser::parseAttribute(const Token& kw) {
  const Token attr = expect(Token::Kind::String, "the attribute name");
  const AttributeDef* def = dbc_.attributeDef(attr.text);
  if (def == nullptr)
    tolerate(attr, "attribute-undefined", "value for undefined attribute \"" + attr.text + "\"; kept as written");
  std::map<std::string, AttributeValue>* target = &dbc_.attributes;
  if (peek().kind == Token::Kind::Ident) {
    const Token obj = next();
    if (obj.text == "BO_" || obj.text == "SG_") {
      const Token id = expect(Token::Kind::Number, "a message id");
      Message* m = messageById(id, integer(id), "BA_");
      Signal* s = m != nullptr && obj.text == "SG_" ? signalOf(*m, expect(Token::Kind::Ident, "a signal name"), "BA_") : nullptr;
      if (m == nullptr || (obj.text == "SG_" && s == nullptr)) return skipRest(kw);
      target = s != nullptr ? &s->attributes : &m->attributes;
    } else if (obj.text == "BU_" || obj.text == "EV_") {
      expect(Token::Kind::Ident, "a name");
      target = nullptr;  // node and environment attributes are not modelled
    } else {
      fail(obj, "expected BU_, BO_, SG_ or EV_, found '" + obj.text + "'");
    }
  }
  bool keep = true;
  AttributeValue v = readAttributeValue(def, attr, keep);
  if (target != nullptr && keep) (*target)[attr.text] = std::move(v);
  endStatement(kw);
}

void Parser::parseValueDescriptions(const Token& kw) {
  const Token first = next();
  std::map<std::int64_t, std::string>* into = nullptr;
  if (first.kind == Token::Kind::Number) {
    Message* m = messageById(first, integer(first), "VAL_");
    Signal* s = m != nullptr ? signalOf(*m, expect(Token::Kind::Ident, "a signal name"), "VAL_") : nullptr;
    if (s == nullptr) return skipRest(kw);
    into = &s->values;
  } else if (first.kind != Token::Kind::Ident) {
    fail(first, "expected a message id or an environment variable, found " + show(first));
  }
  std::map<std::int64_t, std::string> values = readValueList();
  endStatement(kw);
  if (into != nullptr) *into = std::move(values);
}

// "<raw> "<description>" …" up to the statement's end.
std::map<std::int64_t, std::string> Parser::readValueList() {
  std::map<std::int64_t, std::string> values;
  while (peek().kind == Token::Kind::Number) {
    const std::int64_t v = readInteger("a value");
    values[v] = expect(Token::Kind::String, "its description").text;
  }
  return values;
}

void Parser::parseValueTable(const Token& kw) {
  const std::string table_name = name("a value table name").text;
  dbc_.value_tables[table_name] = readValueList();
  endStatement(kw);
}

void Parser::parseSignalValueType(const Token& kw) {
  Message* m = nullptr;
  Signal* s = readSignalRef("SIG_VALTYPE_", m);
  if (s == nullptr) return skipRest(kw);
  if (peekPunct(':')) next();
  const Token t = expect(Token::Kind::Number, "the value type (0, 1 or 2)");
  const std::int64_t v = integer(t);
  if (v < 0 || v > 2) fail(t, "signal value type must be 0 (integer), 1 (float) or 2 (double)");
  s->type = v == 0 ? ValueType::Integer : v == 1 ? ValueType::Float32 : ValueType::Float64;
  endStatement(kw);
}

// SG_MUL_VAL_ <id> <signal> <multiplexor> <lo>-<hi>[, <lo>-<hi>]… ;  The lexer reads "3-5" as the
// numbers 3 and -5.
void Parser::parseExtendedMultiplexing(const Token& kw) {
  Message* m = nullptr;
  Signal* s = readSignalRef("SG_MUL_VAL_", m);
  if (s == nullptr) return skipRest(kw);
  const Token sw = expect(Token::Kind::Ident, "the multiplexor's name");
  if (signalOf(*m, sw, "SG_MUL_VAL_") == nullptr) return skipRest(kw);
  s->mux_switch = sw.text;
  s->mux_ranges.clear();
  while (peek().kind == Token::Kind::Number) {
    MuxRange r;
    r.lo = readInteger("the range's low end");
    if (peekPunct('-')) next();
    const Token hi = expect(Token::Kind::Number, "the range's high end");
    r.hi = hi.text[0] == '-' ? -integer(hi) : integer(hi);
    if (r.hi < r.lo) fail(hi, "multiplexor range " + std::to_string(r.lo) + "-" + std::to_string(r.hi) + " is empty");
    s->mux_ranges.push_back(r);
    if (peekPunct(',')) next();
  }
  if (s->mux_ranges.empty()) fail(peek(), "SG_MUL_VAL_ without a value range");
  endStatement(kw);
}

}  // namespace hil::fwif::detail
