#include <stiffis/ruleformat/sink.h>

namespace stiffis::ruleformat {

BufferSink::BufferSink(std::span<char> buffer)
    : TextSink(&BufferSink::append, this), buffer_(buffer) {
  if (!buffer_.empty()) buffer_[0] = '\0';
}

bool BufferSink::append(void* self, std::string_view text) {
  BufferSink& sink = *static_cast<BufferSink*>(self);
  if (sink.overflowed_ || text.size() > sink.capacity() - sink.length_) {
    sink.overflowed_ = true;
    return false;
  }
  for (const char c : text) sink.buffer_[sink.length_++] = c;
  sink.buffer_[sink.length_] = '\0';
  return true;
}

}  // namespace stiffis::ruleformat
