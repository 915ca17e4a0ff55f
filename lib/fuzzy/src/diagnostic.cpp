#include <stiffis/fuzzy/diagnostic.h>

#include <cstdarg>
#include <cstdio>

namespace stiffis::fuzzy {

void Diagnostic::set(SourceLocation at, const char* format, ...) {
  where = at;
  std::va_list args;
  va_start(args, format);
  const int written = std::vsnprintf(text.data(), text.size(), format, args);
  va_end(args);
  if (written < 0) {
    text[0] = '\0';
    length = 0;
    return;
  }
  if (static_cast<std::size_t>(written) > kMaxMessage) {
    // vsnprintf kept the first kMaxMessage characters; mark the cut so nobody reads it as whole.
    text[kMaxMessage - 3] = '.';
    text[kMaxMessage - 2] = '.';
    text[kMaxMessage - 1] = '.';
    text[kMaxMessage] = '\0';
    length = static_cast<std::uint16_t>(kMaxMessage);
    return;
  }
  length = static_cast<std::uint16_t>(written);
}

}  // namespace stiffis::fuzzy
