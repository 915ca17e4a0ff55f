#pragma once
// Tokens of IEC 61131-7 FCL. Comments `(* *)`, `/* */` and `//` (jFuzzyLogic) are skipped;
// keywords are ordinary identifiers compared case-insensitively by the parser. Internal to
// ruleformat (not installed as API). No heap: tokens are views into the caller's text.

#include <cstdint>
#include <string_view>

#include <stiffis/fuzzy/diagnostic.h>
#include "echo.h"

namespace stiffis::ruleformat::fcl_detail {

enum class TokenKind : std::uint8_t {
  kIdentifier,  ///< [A-Za-z_][A-Za-z0-9_]*
  kNumber,      ///< [+-]digits[.digits][e[+-]digits] or [+-].digits...
  kAssign,      ///< :=
  kColon,       ///< :
  kSemicolon,   ///< ;
  kLeftParen,   ///< (
  kRightParen,  ///< )
  kComma,       ///< ,
  kDotDot,      ///< ..
  kEnd,         ///< end of text
  kError,       ///< lexical error; the lexer's Diagnostic says what
};

struct Token {
  TokenKind kind = TokenKind::kEnd;  ///< what it is
  std::string_view text;             ///< its characters in the source
  fuzzy::SourceLocation where{};     ///< its first character
};

/// Splits FCL text into tokens, one at a time.
class Lexer {
 public:
  /// `text` must outlive the lexer; lexical errors are written to `error`.
  Lexer(std::string_view text, fuzzy::Diagnostic& error) : text_(text), error_(error) {}
  /// The next token (kEnd forever once the text is consumed; kError after a lexical error).
  Token next();

 private:
  [[nodiscard]] char peek(std::size_t ahead = 0) const;
  void step();
  bool skip_space_and_comments();  // false after an unterminated comment (error_ filled)
  [[nodiscard]] fuzzy::SourceLocation here() const { return {line_, column_}; }

  std::string_view text_;
  fuzzy::Diagnostic& error_;
  std::size_t position_ = 0;
  std::uint32_t line_ = 1;
  std::uint32_t column_ = 1;
  bool failed_ = false;
};

/// Human-readable description of a token for messages: 'text' (see echo()), or "end of file".
void describe(const Token& token, Echo& buffer);

}  // namespace stiffis::ruleformat::fcl_detail
