#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {
namespace {

char ascii_lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

}  // namespace

bool Name::assign(std::string_view s) {
  if (s.size() > kMaxNameLength) return false;
  text.fill('\0');
  for (std::size_t i = 0; i < s.size(); ++i) text[i] = s[i];
  length = static_cast<std::uint8_t>(s.size());
  return true;
}

bool Name::equals(std::string_view s) const {
  if (s.size() != length) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (ascii_lower(text[i]) != ascii_lower(s[i])) return false;
  }
  return true;
}

}  // namespace stiffis::fuzzy
