// Units survive a conversion: FCL -> .fis -> FCL keeps every variable's unit where `stiffis
// surface` reads it (hostsim/cli/plot/units.cpp, the real reader), and a unit that could not be
// read back whole is refused, not written cut.
#include "plot/units.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <string>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/rule_writer.h>
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using test::make_system;
using test::read_source_file;

std::string write_text(RuleFormat format, const fuzzy::System& system, const VariableUnits& units) {
  static std::array<char, 1 << 16> buffer;
  BufferSink sink(buffer);
  fuzzy::Diagnostic error;
  EXPECT_TRUE(write(format, system, sink, error, units)) << error.message();
  return std::string(sink.view());
}

// The units surface finds in `text`, by variable index, as VariableUnits over `storage`.
VariableUnits units_in(const std::string& text, const fuzzy::System& system,
                       std::map<std::string, std::string>& storage) {
  storage = cli::plot::units_from_comments(text, system);
  VariableUnits units;
  for (std::uint8_t i = 0; i < system.input_count; ++i) {
    units.inputs[i] = storage[cli::plot::lower(system.inputs[i].name.view())];
  }
  for (std::uint8_t o = 0; o < system.output_count; ++o) {
    units.outputs[o] = storage[cli::plot::lower(system.outputs[o].name.view())];
  }
  return units;
}

TEST(UnitsOnConversion, FclToFisToFclKeepsEveryUnitWhereSurfaceReadsIt) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability.fcl"), *s, error));
  ASSERT_GE(s->input_count, 2);
  VariableUnits given;
  given.inputs[0] = "N/mm";
  given.inputs[1] = "Hz";  // one input left without a unit when there are three
  given.outputs[0] = "1 (class)";
  const std::string fcl = write_text(RuleFormat::kFcl, *s, given);
  std::map<std::string, std::string> storage;
  const VariableUnits from_fcl = units_in(fcl, *s, storage);
  for (std::size_t i = 0; i < given.inputs.size(); ++i)
    EXPECT_EQ(from_fcl.inputs[i], given.inputs[i]);
  EXPECT_EQ(from_fcl.outputs[0], given.outputs[0]);

  // FCL -> .fis: the units ride along as comment lines the .fis reader skips.
  auto loaded = make_system();
  ASSERT_TRUE(load_fcl(fcl, *loaded, error)) << error.message();
  const std::string fis = write_text(RuleFormat::kFis, *loaded, from_fcl);
  EXPECT_NE(fis.find("\n% unit " + std::string(s->inputs[0].name.view()) + ": N/mm\n"),
            std::string::npos)
      << fis;
  std::map<std::string, std::string> fis_storage;
  auto from_fis_system = make_system();
  ASSERT_TRUE(load_fis(fis, *from_fis_system, error)) << error.message();
  const VariableUnits from_fis = units_in(fis, *from_fis_system, fis_storage);
  for (std::size_t i = 0; i < given.inputs.size(); ++i)
    EXPECT_EQ(from_fis.inputs[i], given.inputs[i]);
  EXPECT_EQ(from_fis.outputs[0], given.outputs[0]);

  // .fis -> FCL: the same FCL text again, units included (the rule block's name aside: .fis
  // has no place for it).
  std::string expected = fcl;
  const std::string block = "RULEBLOCK " + std::string(s->blocks[0].name.view()) + "\n";
  expected.replace(expected.find(block), block.size(), "RULEBLOCK\n");
  EXPECT_EQ(write_text(RuleFormat::kFcl, *from_fis_system, from_fis), expected);
}

TEST(UnitsOnConversion, AUnitThatCouldNotBeReadBackIsRefusedWithItsVariable) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability.fcl"), *s, error));
  std::array<char, 1 << 16> buffer;
  for (const char* bad : {"N;mm", "N,mm", "a *) b", "a */ b", "N\nmm", " N", "N ",
                          "a_unit_longer_than_thirty_two_chars"}) {
    VariableUnits units;
    units.outputs[0] = bad;
    for (const RuleFormat format : {RuleFormat::kFcl, RuleFormat::kFis}) {
      BufferSink sink(buffer);
      EXPECT_FALSE(write(format, *s, sink, error, units)) << bad;
      EXPECT_EQ(sink.view().size(), 0u) << bad;
      EXPECT_NE(error.message().find("cannot be written"), std::string_view::npos)
          << error.message();
    }
  }
}

}  // namespace
}  // namespace stiffis::ruleformat
