// An integrator's program, built outside stiffis against its installed package or its source
// tree: the shipped rule file loaded from a buffer, one of the study's postures through the
// stiffness kernel and the fuzzy engine, the answer checked against the README's demo table.
// Exit status 0 when the answer matches.
#include <stiffis/fuzzy/engine.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/stiffness/kernel.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace {

using namespace stiffis;

// The study's posture 3, degrees (README: "posture 3 ... 1474.2 N/mm 0.0339 mm 16.195"); the
// firmware's default damping ratio (firmware/stiffis.conf).
constexpr double kPosture3Deg[6] = {-3.47, 38.67, 12.19, 48.79, 25.62, -5.29};
constexpr double kDampingRatio = 0.05;
// The table prints 1, 4 and 3 decimals: a match within half the last printed digit.
// readme-tests: consumer 1474.2 0.05
constexpr double kStiffnessNPerMm = 1474.2, kStiffnessTolerance = 0.05;
// readme-tests: consumer 0.0339 5e-5
constexpr double kDeformationMm = 0.0339, kDeformationTolerance = 0.00005;
// readme-tests: consumer 16.195 5e-4
constexpr double kStability = 16.195, kStabilityTolerance = 0.0005;

bool read_file(const char* path, std::vector<char>& text) {
  std::FILE* file = std::fopen(path, "rb");
  if (file == nullptr) return false;
  char chunk[4096];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0)
    text.insert(text.end(), chunk, chunk + got);
  const bool ok = std::ferror(file) == 0;
  std::fclose(file);
  return ok;
}

bool near(const char* what, double got, double want, double tolerance) {
  const bool ok = std::fabs(got - want) <= tolerance;
  std::printf("%-11s %.6f (want %.6f +/- %g)%s\n", what, got, want, tolerance,
              ok ? "" : "  MISMATCH");
  return ok;
}

// Large: static storage, as fcl.h asks.
fuzzy::System g_system;
fuzzy::Workspace g_engine;

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: posture_check RULES.fcl\n");
    return 2;
  }
  std::vector<char> text;
  if (!read_file(argv[1], text)) {
    std::fprintf(stderr, "posture_check: cannot read %s\n", argv[1]);
    return 1;
  }
  fuzzy::Diagnostic error;
  if (!ruleformat::load_fcl({text.data(), text.size()}, g_system, error)) {
    std::fprintf(stderr, "%s:%u: %.*s\n", argv[1], static_cast<unsigned>(error.where.line),
                 static_cast<int>(error.message().size()), error.message().data());
    return 1;
  }

  stiffness::Model model;
  const stiffness::ModelStatus prepared =
      stiffness::prepare_model(*kinematics::find_ur_preset("ur5e"), stiffness::Settings{}, model);
  if (prepared.robot.error != kinematics::ModelError::kNone || !prepared.settings_valid) {
    std::fprintf(stderr, "posture_check: ur5e preset refused\n");
    return 1;
  }
  stiffness::Workspace kernel;
  stiffness::Output out;
  kinematics::JointVector q_rad;
  for (int j = 0; j < 6; ++j) q_rad[j] = kPosture3Deg[j] * std::numbers::pi / 180.0;
  if (stiffness::compute(model, kernel, q_rad, out) != stiffness::Status::kOk) {
    std::fprintf(stderr, "posture_check: kernel did not accept posture 3\n");
    return 1;
  }

  const int stiffness_in = g_system.find_input("stiffness");
  const int deformation_in = g_system.find_input("deformation");
  const int damping_in = g_system.find_input("damping");
  const int stability_out = g_system.find_output("stability");
  if (g_system.input_count != 3 || stiffness_in < 0 || deformation_in < 0 || damping_in < 0 ||
      stability_out < 0) {
    std::fprintf(stderr, "posture_check: %s is not the stability rule set\n", argv[1]);
    return 1;
  }
  fuzzy::Scalar inputs[3];
  inputs[stiffness_in] = out.working_stiffness_n_per_mm;
  inputs[deformation_in] = out.deflection_mm;
  inputs[damping_in] = kDampingRatio;
  fuzzy::Scalar outputs[fuzzy::kMaxOutputs];
  fuzzy::reset(g_system, g_engine);
  if (fuzzy::evaluate(g_system, g_engine, inputs, outputs) != fuzzy::EvalStatus::kOk) {
    std::fprintf(stderr, "posture_check: the engine refused the inputs\n");
    return 1;
  }

  bool ok =
      near("stiffness", out.working_stiffness_n_per_mm, kStiffnessNPerMm, kStiffnessTolerance);
  ok = near("deformation", out.deflection_mm, kDeformationMm, kDeformationTolerance) && ok;
  ok = near("stability", outputs[stability_out], kStability, kStabilityTolerance) && ok;
  std::printf("%s\n", ok ? "posture 3: as the README's table" : "posture 3: WRONG ANSWER");
  return ok ? 0 : 1;
}
