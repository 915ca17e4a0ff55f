#include <stiffis/fuzzy/diagnostic.h>

#include <cstdarg>
#include <cstdio>

namespace stiffis::fuzzy {
namespace {

// The longest format whose marks set() can place; every format of the core is far shorter.
constexpr std::size_t kMaxFormat = 255;

void write(Diagnostic& d, const char* format, std::va_list args) {
  const int written = std::vsnprintf(d.text.data(), d.text.size(), format, args);
  d.cut = false;
  if (written < 0) {
    d.text[0] = '\0';
    d.length = 0;
    return;
  }
  if (static_cast<std::size_t>(written) > Diagnostic::kMaxMessage) {
    // vsnprintf kept the first kMaxMessage characters; mark the cut so nobody reads it as whole.
    d.text[Diagnostic::kMaxMessage - 3] = '.';
    d.text[Diagnostic::kMaxMessage - 2] = '.';
    d.text[Diagnostic::kMaxMessage - 1] = '.';
    d.text[Diagnostic::kMaxMessage] = '\0';
    d.length = static_cast<std::uint16_t>(Diagnostic::kMaxMessage);
    d.cut = true;
    return;
  }
  d.length = static_cast<std::uint16_t>(written);
}

}  // namespace

void Diagnostic::set(SourceLocation at, const char* format, ...) {
  where = at;
  number_count = 0;
  std::va_list args;
  va_start(args, format);
  write(*this, format, args);
  va_end(args);
}

void Diagnostic::set(SourceLocation at, std::initializer_list<MessageNumber> values,
                     const char* format, ...) {
  where = at;
  number_count = 0;
  std::va_list args;
  va_start(args, format);
  // A mark's place in the text is the printed length of the format before it: found by printing
  // that prefix, not by searching the text, where a quoted name could hold a '#' of its own.
  char prefix[kMaxFormat + 1];
  std::size_t f = 0;
  for (const MessageNumber& value : values) {
    if (number_count == kMaxNumbers) break;
    while (f < kMaxFormat && format[f] != '\0' && format[f] != kNumberMark) {
      prefix[f] = format[f];
      ++f;
    }
    if (f == kMaxFormat || format[f] != kNumberMark) break;  // fewer marks than values
    prefix[f] = '\0';
    std::va_list copy;
    va_copy(copy, args);
    const int before = std::vsnprintf(nullptr, 0, prefix, copy);
    va_end(copy);
    prefix[f] = format[f];
    ++f;
    // A mark past the kept text is lost with the cut; a renderer could not place it.
    if (before < 0 || static_cast<std::size_t>(before) >= kMaxMessage) break;
    numbers[number_count] = value;
    numbers[number_count].offset = static_cast<std::uint8_t>(before);
    ++number_count;
  }
  write(*this, format, args);
  va_end(args);
}

}  // namespace stiffis::fuzzy
