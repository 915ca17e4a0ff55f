#pragma once
// What the node tests answer with: the UR5e preset and the shipped rule file, bound as the
// shipped firmware config binds them (set up once per test: heap allowed, start-up), and the
// JOINTS frames of a posture.

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <stiffis/canproto/messages.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/ruleformat/fcl.h>
#include "fakes.h"

namespace stiffis::node::fake {

/// Posture 3 of the study (rad).
inline constexpr std::array<double, 6> kPosture = {-0.06, 0.675, 0.213, 0.852, 0.447, -0.092};

/// The three JOINTS frames of posture `q` (rad) with counter `seq`.
inline std::array<canproto::Frame, 3> joints_frames(const std::array<double, 6>& q,
                                                    std::uint8_t seq,
                                                    const canproto::ProtocolConfig& protocol = {}) {
  std::uint8_t encode_flags = 0;
  const std::array<canproto::Frame, 3> frames = encode_joints(q, seq, protocol, encode_flags);
  EXPECT_EQ(encode_flags, 0);
  return frames;
}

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
