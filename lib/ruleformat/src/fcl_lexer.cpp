#include "fcl_lexer.h"

#include <cstdio>

#include <stiffis/ruleformat/text.h>
#include "echo.h"

namespace stiffis::ruleformat::fcl_detail {
namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_ident_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
bool is_ident_char(char c) {
  return is_ident_start(c) || is_digit(c);
}

}  // namespace

char Lexer::peek(std::size_t ahead) const {
  const std::size_t at = position_ + ahead;
  return at < text_.size() ? text_[at] : '\0';
}

void Lexer::step() {
  if (position_ >= text_.size()) return;
  if (text_[position_] == '\n') {
    ++line_;
    column_ = 1;
  } else {
    ++column_;
  }
  ++position_;
}

bool Lexer::skip_space_and_comments() {
  while (position_ < text_.size()) {
    const char c = peek();
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
      step();
    } else if (c == '/' && peek(1) == '/') {
      // A lone CR ends a line too (CR-only files), or `//` would swallow the rest of the file.
      while (position_ < text_.size() && peek() != '\n' && peek() != '\r') step();
    } else if ((c == '(' && peek(1) == '*') || (c == '/' && peek(1) == '*')) {
      const char closer = c == '(' ? ')' : '/';
      const fuzzy::SourceLocation opened = here();
      step();
      step();
      bool closed = false;
      while (position_ < text_.size()) {
        if (peek() == '*' && peek(1) == closer) {
          step();
          step();
          closed = true;
          break;
        }
        step();
      }
      if (!closed) {
        error_.set(opened, "unterminated comment: '%c*' is never closed by '*%c'", c, closer);
        return false;
      }
    } else {
      return true;
    }
  }
  return true;
}

Token Lexer::next() {
  Token token;
  if (failed_) {
    token.kind = TokenKind::kError;
    return token;
  }
  if (!skip_space_and_comments()) {
    failed_ = true;
    token.kind = TokenKind::kError;
    return token;
  }
  token.where = here();
  const std::size_t start = position_;
  if (position_ >= text_.size()) {
    token.kind = TokenKind::kEnd;
    return token;
  }
  const char c = peek();
  auto finish = [&](TokenKind kind) {
    token.kind = kind;
    token.text = slice(text_, start, position_ - start);
    return token;
  };
  if (is_ident_start(c)) {
    while (is_ident_char(peek())) step();
    return finish(TokenKind::kIdentifier);
  }
  const bool signed_number =
      (c == '-' || c == '+') && (is_digit(peek(1)) || (peek(1) == '.' && is_digit(peek(2))));
  if (is_digit(c) || signed_number || (c == '.' && is_digit(peek(1)))) {
    if (signed_number) step();
    while (is_digit(peek())) step();
    if (peek() == '.' && is_digit(peek(1))) {
      step();
      while (is_digit(peek())) step();
    } else if (peek() == '.' && peek(1) != '.' && !is_ident_start(peek(1))) {
      step();  // "1." is a number; "1..2" is a range
    }
    if ((peek() == 'e' || peek() == 'E') &&
        (is_digit(peek(1)) || ((peek(1) == '-' || peek(1) == '+') && is_digit(peek(2))))) {
      step();
      if (peek() == '-' || peek() == '+') step();
      while (is_digit(peek())) step();
    }
    if (is_ident_char(peek()) || (peek() == '.' && peek(1) != '.')) {
      while (is_ident_char(peek()) || (peek() == '.' && peek(1) != '.')) step();
      error_.set(token.where, "malformed number '%s'",
                 echo(slice(text_, start, position_ - start)).c_str());
      failed_ = true;
      token.kind = TokenKind::kError;
      return token;
    }
    return finish(TokenKind::kNumber);
  }
  step();
  switch (c) {
    case ':':
      if (peek() == '=') {
        step();
        return finish(TokenKind::kAssign);
      }
      return finish(TokenKind::kColon);
    case ';':
      return finish(TokenKind::kSemicolon);
    case '(':
      return finish(TokenKind::kLeftParen);
    case ')':
      return finish(TokenKind::kRightParen);
    case ',':
      return finish(TokenKind::kComma);
    case '.':
      if (peek() == '.') {
        step();
        return finish(TokenKind::kDotDot);
      }
      break;
    default:
      break;
  }
  if (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) {
    error_.set(token.where, "unexpected character '%c'", c);
  } else {
    error_.set(token.where, "unexpected byte 0x%02x",
               static_cast<unsigned>(static_cast<unsigned char>(c)));
  }
  failed_ = true;
  token.kind = TokenKind::kError;
  return token;
}

void describe(const Token& token, Echo& buffer) {
  if (token.kind == TokenKind::kEnd) {
    std::snprintf(buffer.text.data(), buffer.text.size(), "end of file");
  } else {
    const Echo quoted = echo(token.text);  // Echo keeps room for the two quotes
    std::size_t n = 0;
    buffer.text[n++] = '\'';
    for (const char* c = quoted.c_str(); *c != '\0'; ++c) buffer.text[n++] = *c;
    buffer.text[n++] = '\'';
    buffer.text[n] = '\0';
  }
}

}  // namespace stiffis::ruleformat::fcl_detail
