#include "ruleformat/sink.h"

namespace stiffis::ruleformat {

BufferSink::BufferSink(std::span<char> buffer) : buffer_(buffer) {
  if (!buffer_.empty()) buffer_[0] = '\0';
}

bool BufferSink::put(std::string_view text) {
  if (overflowed_ || text.size() > capacity() - length_) {
    overflowed_ = true;
    return false;
  }
  for (const char c : text) buffer_[length_++] = c;
  buffer_[length_] = '\0';
  return true;
}

}  // namespace stiffis::ruleformat
