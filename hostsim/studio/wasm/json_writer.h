#pragma once
// A small JSON text builder for the studio core's C ABI: numbers as %.17g, so that a double
// read back by JSON.parse is the same double (17 significant digits round-trip every binary64),
// and NaN or infinity as null (JSON has neither). Keys and strings are escaped; no pretty
// printing. Host code (the studio's WebAssembly module): appends to a std::string. Not
// re-entrant per object; cost linear in the text written.

#include <span>
#include <string>
#include <string_view>

namespace stiffis::studio {

/// Appends JSON values to a string. Commas between members and elements are inserted
/// automatically; the caller keeps objects and arrays balanced.
class JsonWriter {
 public:
  JsonWriter& begin_object();                ///< `{`
  JsonWriter& end_object();                  ///< `}`
  JsonWriter& begin_array();                 ///< `[`
  JsonWriter& end_array();                   ///< `]`
  JsonWriter& key(std::string_view name);    ///< `"name":`, before a member's value
  JsonWriter& value(double number);          ///< %.17g, null when not finite
  JsonWriter& value(long long number);       ///< an integer
  JsonWriter& value(bool flag);              ///< true / false
  JsonWriter& value(std::string_view text);  ///< an escaped string
  /// An escaped string (without it, a literal would pick value(bool)).
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& null();  ///< null
  /// An array of the numbers, each as value(double).
  JsonWriter& numbers(std::span<const double> values);

  /// The text so far.
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  void separate();
  std::string text_;
  bool need_comma_ = false;
};

}  // namespace stiffis::studio
