#pragma once
// The MCU test image's checks, as one fixed sequence of observations (observer.h), run alike
// on the host (double: the goldens) and on the Cortex-M4F (the image):
//   1. the shipped FCL loaded from the buffer (rule_text.h) and bound as the firmware binds it;
//   2. the kernel on the study's five postures;
//   3. the engine on the five postures' kernel answers and on 200 fixed inputs (cases.h);
//   4. the CAN codec: one frame of every message, encoded and decoded back;
//   5. the sample assembler on a sequence with every case of its rules it counts;
//   6. the whole node cycle per posture: three JOINTS frames in, RESULT, INDICES and STATUS
//      out (the study's postures quantised to the wire).
//
// Cost: about 220 engine evaluations and 15 kernel calls. Memory: no heap; the Rig is the
// caller's. Errors: a step that cannot go on (rules refused, model refused) is observed as a
// failed exact value and ends the run early; the observer's comparison then fails.

#include "observer.h"
#include "rig.h"

namespace stiffis::mcu_test {

/// Run every check into `observer`, with the node on `clock` (its times make no observation:
/// STATUS's compute-time bytes are not compared). Returns false when a step could not run.
bool run_scenarios(Rig& rig, node::Clock& clock, Observer& observer);

/// The frames of the node cycle the image measures: posture 3's JOINTS with counter `sequence`.
[[nodiscard]] std::array<canproto::Frame, 3> measured_cycle_frames(std::uint8_t sequence);

/// Posture 3 as the kernel takes it (rad).
[[nodiscard]] kinematics::JointVector measured_posture();

}  // namespace stiffis::mcu_test
