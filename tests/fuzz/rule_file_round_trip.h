#pragma once
// Shared body of the rule-file fuzz targets: any bytes through the reader of `format`; whatever
// loads must write, reload to an equal System and write the same text again (the writer is a
// fixed point). .fis may refuse to write a System it cannot express (documented refusals, with a
// message); FCL must always write. Every refusal must say why, at a location inside the input
// (location_within_input.h). Any violation aborts, which libFuzzer reports.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string_view>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/rule_writer.h>
#include "location_within_input.h"

namespace stiffis::fuzz {

inline int rule_file_round_trip(ruleformat::RuleFormat format, const std::uint8_t* data,
                                std::size_t size) {
  static auto system = std::make_unique<fuzzy::System>();
  static auto again = std::make_unique<fuzzy::System>();
  static std::array<char, 1 << 17> first_text;
  static std::array<char, 1 << 17> second_text;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzzy::Diagnostic error;
  if (!ruleformat::load(format, text, *system, error)) {
    if (error.length == 0) std::abort();  // every failure must say why
    if (!location_within_input(text, error.where)) std::abort();
    return 0;
  }
  ruleformat::BufferSink first(first_text);
  if (!ruleformat::write(format, *system, first, error)) {
    if (format == ruleformat::RuleFormat::kFcl || error.length == 0) std::abort();
    return 0;
  }
  if (!ruleformat::load(format, first.view(), *again, error)) std::abort();
  ruleformat::BufferSink second(second_text);
  if (!ruleformat::write(format, *again, second, error)) std::abort();
  if (first.view() != second.view()) std::abort();
  return 0;
}

}  // namespace stiffis::fuzz
