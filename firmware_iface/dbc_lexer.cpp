#include "firmware_iface/dbc_lexer.hpp"

#include <cctype>

namespace hil::fwif::detail {

void DbcLexer::advance() {
  if (at(pos_) == '\n') {
    ++line_;
    col_ = 1;
  } else {
    ++col_;
  }
  ++pos_;
}

void DbcLexer::skipSpaceAndComments() {
  for (;;) {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(at(pos_)))) advance();
    if (at(pos_) == '/' && at(pos_ + 1) == '/') {
      while (pos_ < s_.size() && at(pos_) != '\n') advance();
      continue;
    }
    return;
  }
}

const Token& DbcLexer::peek() {
  if (!peeked_) {
    ahead_ = scan();
    peeked_ = true;
  }
  return ahead_;
}

Token DbcLexer::next() {
  if (peeked_) {
    peeked_ = false;
    return ahead_;
  }
  return scan();
}

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
static bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

Token DbcLexer::scan() {
  skipSpaceAndComments();
  Token t;
  t.line = line_;
  t.column = col_;
  const char c = at(pos_);
  if (pos_ >= s_.size()) return t;
  if (identStart(c)) {
    t.kind = Token::Kind::Ident;
    while (identChar(at(pos_))) t.text += at(pos_), advance();
  } else if (digit(c) || ((c == '-' || c == '+' || c == '.') && (digit(at(pos_ + 1)) || at(pos_ + 1) == '.'))) {
    t.kind = Token::Kind::Number;
    t.text += c;
    advance();
    while (digit(at(pos_)) || at(pos_) == '.' || at(pos_) == 'e' || at(pos_) == 'E' ||
           ((at(pos_) == '-' || at(pos_) == '+') && (at(pos_ - 1) == 'e' || at(pos_ - 1) == 'E')))
      t.text += at(pos_), advance();
    if (at(pos_) == 'x' || at(pos_) == 'X') {  // hexadecimal, as some tools write attribute values
      t.text += at(pos_), advance();
      while (std::isxdigit(static_cast<unsigned char>(at(pos_)))) t.text += at(pos_), advance();
    }
    if (identChar(at(pos_)) && digit(c)) {  // a name that starts with a digit ("2ndGear"): the parser decides
      t.kind = Token::Kind::Ident;
      while (identChar(at(pos_))) t.text += at(pos_), advance();
    }
  } else if (c == '"') {
    t.kind = Token::Kind::String;
    advance();
    while (pos_ < s_.size() && at(pos_) != '"') {
      if (at(pos_) == '\\' && (at(pos_ + 1) == '"' || at(pos_ + 1) == '\\')) advance();
      t.text += at(pos_);
      advance();
    }
    if (pos_ >= s_.size()) {
      t.kind = Token::Kind::Error;  // reported at the string's opening quote
      t.text = "unterminated string";
      return t;
    }
    advance();
  } else {
    t.kind = Token::Kind::Punct;
    t.text = std::string(1, c);
    advance();
  }
  return t;
}

}  // namespace hil::fwif::detail
