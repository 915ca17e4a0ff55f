#pragma once
// A TextSink wrapper for the writers: remembers the first overflow and the bytes written, so a
// writer can emit unconditionally and check once. Internal to stiffis::text.

#include <cstddef>
#include <string_view>

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/sink.h>
#include <stiffis/ruleformat/text.h>
#include <stiffis/text/number.h>

namespace stiffis::ruleformat::detail {

class WriterOutput {
 public:
  explicit WriterOutput(TextSink& sink) : sink_(sink) {}
  void put(std::string_view text) {
    if (failed_) return;
    if (!sink_.put(text)) {
      failed_ = true;
      return;
    }
    written_ += text.size();
  }
  void put(const fuzzy::Name& name) { put(name.view()); }
  void number(fuzzy::Scalar value) {
    char buffer[kMaxScalarChars + 1];
    put(format_scalar(value, buffer));
  }
  void integer(unsigned value) {
    char buffer[12];
    std::size_t n = 0;
    char reversed[12];
    do {
      reversed[n++] = static_cast<char>('0' + value % 10);
      value /= 10;
    } while (value != 0);
    for (std::size_t i = 0; i < n; ++i) buffer[i] = reversed[n - 1 - i];
    put({buffer, n});
  }
  /// False (and `error` filled) if any put() did not fit.
  bool finish(fuzzy::Diagnostic& error) const {
    if (!failed_) return true;
    error.set({}, "output does not fit: the sink refused more text after %zu bytes", written_);
    return false;
  }

 private:
  TextSink& sink_;
  std::size_t written_ = 0;
  bool failed_ = false;
};

}  // namespace stiffis::ruleformat::detail
