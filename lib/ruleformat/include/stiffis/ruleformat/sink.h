#pragma once
// Where the writers put their text: a small sink interface, so that the library never allocates.
// BufferSink fills a caller-provided char array; a host tool may implement TextSink over a FILE*.
// Contract: no heap; a sink is used by one thread at a time (it holds the caller's state), put()
// costs what the caller's function costs (BufferSink: a copy of the text).

#include <cstddef>
#include <span>
#include <string_view>

namespace stiffis::ruleformat {

/// Receives text in pieces. put() returns false when the text does not fit (the writer then stops
/// and reports the overflow as an error; nothing is silently cut). A function pointer plus a
/// context rather than a virtual interface: the core is built without RTTI and its callers are
/// not, and a vtable shared between the two breaks UBSan's vptr check.
class TextSink {
 public:
  /// Appends `text` to whatever `context` is; false if it cannot be taken whole.
  using PutFunction = bool (*)(void* context, std::string_view text);
  TextSink(PutFunction put_function, void* context) : put_(put_function), context_(context) {}
  /// Append `text`; false if it cannot be taken whole.
  bool put(std::string_view text) { return put_(context_, text); }

 private:
  PutFunction put_;
  void* context_;
};

/// A TextSink over a caller-owned buffer. Always NUL-terminates (capacity is size - 1 chars).
class BufferSink final : public TextSink {
 public:
  /// `buffer` must outlive the sink; its size includes room for the NUL. Not copyable (the
  /// TextSink part points at this object).
  explicit BufferSink(std::span<char> buffer);
  BufferSink(const BufferSink&) = delete;
  BufferSink& operator=(const BufferSink&) = delete;
  /// The text written so far.
  [[nodiscard]] std::string_view view() const { return {buffer_.data(), length_}; }
  /// Characters the buffer can hold (excluding the NUL).
  [[nodiscard]] std::size_t capacity() const { return buffer_.empty() ? 0 : buffer_.size() - 1; }
  /// True once a put() did not fit.
  [[nodiscard]] bool overflowed() const { return overflowed_; }

 private:
  static bool append(void* self, std::string_view text);
  std::span<char> buffer_;
  std::size_t length_ = 0;
  bool overflowed_ = false;
};

}  // namespace stiffis::ruleformat
