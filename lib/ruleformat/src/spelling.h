#pragma once
// The words a rule format uses for one enum, in one table per enum and format, which the
// format's reader and writer both use. Looking a word up by value (never by the enum's position)
// means that reordering an enum or adding a dialect's alias cannot make a writer print the wrong
// word or a reader accept a word the writer does not round-trip. Internal to ruleformat.

#include <stiffis/ruleformat/text.h>

#include <array>
#include <cstddef>
#include <string_view>

namespace stiffis::ruleformat::detail {

/// One enum value and its words in one format.
template <class Enum>
struct Spelling {
  Enum value;
  std::string_view written;  ///< the word the writer prints; the reader accepts it too
  std::string_view alias{};  ///< another dialect's word the reader also accepts, or empty
};

/// The entry whose written word or alias is `word` (case-insensitive), or nullptr.
/// O(N) comparisons; no heap; re-entrant.
template <class Enum, std::size_t N>
[[nodiscard]] const Spelling<Enum>* find_spelling(const std::array<Spelling<Enum>, N>& table,
                                                  std::string_view word) {
  for (const Spelling<Enum>& s : table) {
    if (iequals(word, s.written) || (!s.alias.empty() && iequals(word, s.alias))) return &s;
  }
  return nullptr;
}

/// The word the writer prints for `value`, or an empty view when the format has none.
/// O(N); no heap; re-entrant.
template <class Enum, std::size_t N>
[[nodiscard]] constexpr std::string_view written_spelling(
    const std::array<Spelling<Enum>, N>& table, Enum value) {
  for (const Spelling<Enum>& s : table) {
    if (s.value == value) return s.written;
  }
  return {};
}

/// A named membership-function shape: how many numbers it takes and where each goes in
/// MembershipFunction::params. Singletons and point lists have syntax of their own.
struct ShapeSpelling {
  const char* name;
  fuzzy::MembershipKind kind;
  std::uint8_t arity;
  std::array<std::uint8_t, 4> to_param;  ///< raw parameter i goes to params[to_param[i]]
  const char* parameters;                ///< their names, for messages
  bool written = true;                   ///< the one spelling of `kind` the writer prints
};

/// The shape the writer prints for `kind`, or nullptr when the table has none. O(N).
template <std::size_t N>
[[nodiscard]] constexpr const ShapeSpelling* written_shape(
    const std::array<ShapeSpelling, N>& table, fuzzy::MembershipKind kind) {
  for (const ShapeSpelling& s : table) {
    if (s.kind == kind && s.written) return &s;
  }
  return nullptr;
}

/// A piece of a message built without heap: NUL-terminated, cut (never overrun) at its size,
/// which holds every list of this module's tables.
struct WordList {
  std::array<char, 160> text{};
  std::size_t length = 0;
  [[nodiscard]] const char* c_str() const { return text.data(); }
  void append(std::string_view s) {
    for (const char ch : s) {
      if (length + 1 >= text.size()) return;
      text[length++] = ch;
    }
  }
};

enum class Aliases : bool { kLeaveOut, kList };

/// The accepted words of a table as a message lists them: "MIN, PROD or BDIF", optionally each
/// in `quote` characters, with the aliases after their written word and another word than "or"
/// before the last. O(N); no heap.
template <class Enum, std::size_t N>
[[nodiscard]] WordList word_list(const std::array<Spelling<Enum>, N>& table, Aliases aliases,
                                 std::string_view quote = {}, std::string_view last = " or ") {
  std::array<std::string_view, 2 * N> words{};
  std::size_t count = 0;
  for (const Spelling<Enum>& s : table) {
    words[count++] = s.written;
    if (aliases == Aliases::kList && !s.alias.empty()) words[count++] = s.alias;
  }
  WordList list;
  for (std::size_t i = 0; i < count; ++i) {
    if (i != 0) list.append(i + 1 == count ? last : ", ");
    list.append(quote);
    list.append(words[i]);
    list.append(quote);
  }
  return list;
}

}  // namespace stiffis::ruleformat::detail
