// libFuzzer target: any bytes through load_fcl(); whatever loads must write, reload to an equal
// System and write the same text again (the writer is a fixed point). No crash, leak or UB.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>

#include "ruleformat/fcl.h"
#include "ruleformat/fis.h"

namespace {

std::array<char, 1 << 17> first_text;
std::array<char, 1 << 17> second_text;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stiffis;
  static auto system = std::make_unique<fuzzy::System>();
  static auto again = std::make_unique<fuzzy::System>();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzzy::Diagnostic error;
  if (!ruleformat::load_fcl(text, *system, error)) {
    if (error.length == 0) std::abort();  // every failure must say why
    return 0;
  }
  ruleformat::BufferSink first(first_text);
  if (!ruleformat::write_fcl(*system, first, error)) {
    // .fis cannot express every System (documented refusals); FCL must always write.
    if (std::string_view("fcl") == "fcl" || error.length == 0) std::abort();
    return 0;
  }
  if (!ruleformat::load_fcl(first.view(), *again, error)) std::abort();
  ruleformat::BufferSink second(second_text);
  if (!ruleformat::write_fcl(*again, second, error)) std::abort();
  if (first.view() != second.view()) std::abort();
  return 0;
}
