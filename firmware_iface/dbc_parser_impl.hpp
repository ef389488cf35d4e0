#pragma once
// The DBC reader's parser, shared by its source files (dbc_parser.cpp: statements, messages and
// signals; dbc_parser_sections.cpp: comments, attributes, value tables, value types, extended
// multiplexing; dbc_parser_checks.cpp: whole-file checks). Internal to the reader.

#include <map>
#include <set>
#include <string>
#include <string_view>

#include "firmware_iface/dbc_lexer.hpp"
#include "firmware_iface/dbc_parser.hpp"

namespace hil::fwif::detail {

constexpr std::uint32_t kExtendedFlag = 0x80000000u;
// CANdb++ parks signals that belong to no message here; like cantools, the reader drops it.
constexpr std::uint32_t kIndependentSignals = 0xC0000000u;

bool isDbcKeyword(std::string_view word);  // a word that starts a DBC statement

class Parser {
 public:
  Parser(std::string_view text, std::string file, const DbcOptions& options)
      : lex_(text), file_(std::move(file)), options_(options) {}
  Dbc run();

 private:
  [[noreturn]] void fail(const Token& at, const std::string& reason) const;
  [[noreturn]] void fail(int line, int column, const std::string& reason) const;
  // A tolerated irregularity: a warning, or with options.strict an error.
  void tolerate(int line, int column, const char* tolerance, const std::string& reason);
  void tolerate(const Token& at, const char* tolerance, const std::string& reason) {
    tolerate(at.line, at.column, tolerance, reason);
  }
  Token next();
  const Token& peek();
  Token expectPunct(char c);
  Token expect(Token::Kind kind, const char* what);
  Token name(const char* what);  // an identifier; one starting with a digit is tolerated
  void checkName(const Token& t, const char* what);
  bool peekPunct(char c);
  void endStatement(const Token& kw);  // the ';', or a tolerated missing one
  static std::string show(const Token& t);
  double number(const Token& t) const;
  std::int64_t integer(const Token& t) const;
  double readNumber(const char* what) { return number(expect(Token::Kind::Number, what)); }
  std::int64_t readInteger(const char* what) { return integer(expect(Token::Kind::Number, what)); }

  void parseStatement(const Token& kw);
  void parseNodes(const Token& kw);
  void parseMessage(const Token& kw);
  void parseSignal(const Token& kw);
  void parseMultiplexIndicator(Signal& s);
  void parseComment(const Token& kw);
  void parseAttributeDef(const Token& kw);
  void parseAttributeDefault(const Token& kw);
  void parseAttribute(const Token& kw);
  AttributeValue readAttributeValue(const AttributeDef* def, const Token& name, bool& keep);
  void parseValueDescriptions(const Token& kw);
  void parseValueTable(const Token& kw);
  std::map<std::int64_t, std::string> readValueList();
  void parseSignalValueType(const Token& kw);
  void parseExtendedMultiplexing(const Token& kw);
  void skipStatement(const Token& kw);
  void skipRest(const Token& kw);  // the rest of a statement whose target was not found
  void skipIndented(int line);
  void skipUnknown(const Token& kw);

  // The message a statement names by its id as written; nullptr (with a warning) when none.
  Message* messageById(const Token& at, std::int64_t raw_id, const char* what);
  Signal* signalOf(Message& m, const Token& at, const char* what);
  Signal* readSignalRef(const char* what, Message*& m);  // "<id> <signal>"
  std::uint32_t normaliseId(const Token& at, std::int64_t raw, bool& extended);

  void applyLongNames();
  void validate();
  void validateSignal(Message& m, Signal& s, bool& drop);
  void validateMultiplexing(const Message& m) const;

  DbcLexer lex_;
  std::string file_;
  DbcOptions options_;
  Dbc dbc_;
  Message* current_ = nullptr;  // the BO_ whose SG_ lines are being read
  bool skipping_ = false;       // inside VECTOR__INDEPENDENT_SIG_MSG
  std::map<std::uint32_t, std::size_t> by_raw_id_;  // message index by the id as written
  std::set<std::uint32_t> independent_ids_;          // ids VECTOR__INDEPENDENT_SIG_MSG was written with
};

}  // namespace hil::fwif::detail
