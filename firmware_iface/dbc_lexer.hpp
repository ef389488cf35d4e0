#pragma once
// Tokens of a DBC file, with their line and column (1-based). Internal to the DBC parser. A word
// that starts with a digit and goes on with letters ("2ndGear") is an identifier.

#include <string>
#include <string_view>

namespace hil::fwif::detail {

// The characters of a DBC identifier: a letter or '_' first, then letters, digits or '_'.
bool identStart(char c);
bool identChar(char c);

struct Token {
  enum class Kind { Ident, Number, String, Punct, End, Error };
  Kind kind = Kind::End;
  std::string text;  // identifier, number as written, string without quotes, punctuation, or an error
  int line = 1;
  int column = 1;
};

class DbcLexer {
 public:
  explicit DbcLexer(std::string_view text) : s_(text) {}
  const Token& peek();
  Token next();

 private:
  Token scan();
  void skipSpaceAndComments();
  char at(std::size_t i) const { return i < s_.size() ? s_[i] : '\0'; }
  void advance();

  std::string_view s_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
  bool peeked_ = false;
  Token ahead_;
};

}  // namespace hil::fwif::detail
