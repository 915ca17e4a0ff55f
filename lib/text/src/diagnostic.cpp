#include <stiffis/text/diagnostic.h>

#include <cinttypes>
#include <cstdio>

#include <stiffis/text/number.h>

namespace stiffis::text {

void render_numbers(fuzzy::Diagnostic& error) {
  using fuzzy::Diagnostic;
  if (error.number_count == 0) return;
  constexpr std::size_t kCut = Diagnostic::kMaxMessage - 3;  // characters kept before "..."
  // What set() kept of the message with marks: all of it, or what stands before its "...".
  const std::size_t kept = error.cut ? kCut : error.length;
  std::array<char, Diagnostic::kMaxMessage + 1> out{};
  std::size_t total = 0;  // characters of the whole rendered text, also past `out`
  const auto put = [&](char c) {
    if (total < Diagnostic::kMaxMessage) out[total] = c;
    ++total;
  };
  std::size_t next = 0;
  for (std::size_t i = 0; i < kept; ++i) {
    if (next < error.number_count && error.numbers[next].offset == i) {
      char number[kMaxNumberChars + 1];
      for (const char c : format_number(error.numbers[next], number)) put(c);
      ++next;
      continue;
    }
    put(error.text[i]);
  }
  // Each mark stands for at least one character, so a cut message still renders past kCut, and
  // its first kCut characters are those of the whole message: the cut falls where printf's did.
  if (error.cut || total > Diagnostic::kMaxMessage) {
    out[kCut] = '.';
    out[kCut + 1] = '.';
    out[kCut + 2] = '.';
    total = Diagnostic::kMaxMessage;
    error.cut = true;
  }
  out[total] = '\0';
  error.text = out;
  error.length = static_cast<std::uint16_t>(total);
  error.number_count = 0;
}

}  // namespace stiffis::text

namespace stiffis::ruleformat {

std::string_view format_diagnostic(std::string_view file_name, const fuzzy::Diagnostic& error,
                                   std::span<char> buffer) {
  if (buffer.empty()) return {};
  fuzzy::Diagnostic rendered = error;
  text::render_numbers(rendered);
  const std::string_view message = rendered.message();
  int written = 0;
  if (error.where.line != 0) {
    written =
        std::snprintf(buffer.data(), buffer.size(), "%.*s:%" PRIu32 ":%" PRIu32 ": error: %.*s",
                      static_cast<int>(file_name.size()), file_name.data(), error.where.line,
                      error.where.column, static_cast<int>(message.size()), message.data());
  } else {
    written = std::snprintf(buffer.data(), buffer.size(), "%.*s: error: %.*s",
                            static_cast<int>(file_name.size()), file_name.data(),
                            static_cast<int>(message.size()), message.data());
  }
  if (written < 0) {
    buffer[0] = '\0';
    return {buffer.data(), 0};
  }
  const std::size_t length = static_cast<std::size_t>(written) < buffer.size()
                                 ? static_cast<std::size_t>(written)
                                 : buffer.size() - 1;
  return {buffer.data(), length};
}

}  // namespace stiffis::ruleformat
