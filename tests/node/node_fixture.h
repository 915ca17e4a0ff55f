#pragma once
// What the node tests answer with: the UR5e preset and the shipped rule file, bound as the
// shipped firmware config binds them. Set up once per test (heap allowed: start-up).

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/ruleformat/fcl.h>

namespace stiffis::node::fake {

struct NodeFixture {
  std::unique_ptr<cycle::Model> model = std::make_unique<cycle::Model>();
  std::unique_ptr<cycle::PreparedRules> rules = std::make_unique<cycle::PreparedRules>();

  NodeFixture() {
    cycle::Settings settings;
    settings.robot = *kinematics::find_ur_preset("ur5e");
    EXPECT_EQ(cycle::prepare(settings, *model), cycle::SetupError::kNone);
    std::ifstream in(std::string(STIFFIS_SOURCE_DIR) + "/rules/ur5e_stability.fcl");
    std::stringstream text;
    text << in.rdbuf();
    fuzzy::Diagnostic error;
    EXPECT_TRUE(ruleformat::load_fcl(text.str(), rules->rules.system, error)) << error.message();
    const cycle::Binding bindings[] = {{"stiffness", cycle::Quantity::kWorkingStiffness},
                                       {"deformation", cycle::Quantity::kDeformation},
                                       {"damping", cycle::Quantity::kDamping}};
    cycle::BindReport report;
    EXPECT_TRUE(cycle::bind_rules(bindings, "stability", rules->rules, report));
    rules->rules.generation = 1;
    cycle::prepare_rules(*rules);
  }
};

}  // namespace stiffis::node::fake
