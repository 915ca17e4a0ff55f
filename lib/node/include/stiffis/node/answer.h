#pragma once
// The node's answer on the wire: a cycle::Result (engineering units) mapped to the protocol's
// RESULT, INDICES and STATUS messages. Quantization itself is canproto's (canproto::encode);
// this is only the mapping of fields, states and classes, so that the firmware and the host
// simulator build bit-identical frames from the same Result.
//
//   node::ResultFrames frames;
//   std::uint8_t flags = 0;
//   if (node::answer_sample(model, rules, ws, sample, force_n, damping, protocol, result, frames,
//                           flags) == cycle::CycleStatus::kPublished) ...send frames...
//
// Cost: the mapping functions are O(1), two encodes (a CRC each); answer_sample adds one
// cycle::process. Memory: no heap; caller-owned outputs. Errors: values outside a field's range
// saturate and are reported as canproto::EncodeFlag bits, never refused. Re-entrancy: pure
// functions of their arguments (answer_sample: one cycle::Workspace per thread).

#include <cstdint>

#include <stiffis/canproto/frame.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/stability_class.h>
#include <stiffis/node/sample_assembler.h>

namespace stiffis::node {

/// The wire's STATUS state of a cycle state (the wire adds kStaleInput, which only the
/// supervision knows).
[[nodiscard]] canproto::State to_wire(cycle::State state);

/// The wire's STATUS stability class of a cycle class.
[[nodiscard]] canproto::StabilityClass to_wire(cycle::StabilityClass stability_class);

/// The STATUS flag bits one answer raises (canproto::kFlagInputClamped when an input was
/// clamped; 0 otherwise).
[[nodiscard]] std::uint8_t status_flags(const cycle::Result& result);

/// The two per-sample frames, sealed with the sample's sequence.
struct ResultFrames {
  canproto::Frame result{};   ///< RESULT (output base + 0)
  canproto::Frame indices{};  ///< INDICES (output base + 2)
};

/// Quantize `result` into RESULT and INDICES frames carrying `sequence` (the answered sample's
/// counter). Returns the canproto::EncodeFlag bits of both encodings ORed (kEncodeClamped: a
/// value was outside its field's range and saturated).
[[nodiscard]] std::uint8_t encode_answer(const cycle::Result& result, std::uint8_t sequence,
                                         const canproto::ProtocolConfig& protocol,
                                         ResultFrames& frames);

/// What the receive cycle computes for one complete `sample` with the latched force (N) and
/// damping ratio: cycle::process over its joints and, when that says kPublished, the RESULT
/// and INDICES frames (`encode_flags`: encode_answer's return; 0 when nothing was encoded).
/// The host simulator calls this too, so that its expected answer is the node's own.
[[nodiscard]] cycle::CycleStatus answer_sample(
    const cycle::Model& model, cycle::PreparedRules& rules, cycle::Workspace& ws,
    const JointSample& sample, const std::array<Scalar, 3>& force_n, Scalar damping_ratio,
    const canproto::ProtocolConfig& protocol, cycle::Result& result, ResultFrames& frames,
    std::uint8_t& encode_flags);
/// The same with a plain RuleSet (the engine is reset inside when the rules changed: see
/// cycle::process).
[[nodiscard]] cycle::CycleStatus answer_sample(
    const cycle::Model& model, const cycle::RuleSet& rules, cycle::Workspace& ws,
    const JointSample& sample, const std::array<Scalar, 3>& force_n, Scalar damping_ratio,
    const canproto::ProtocolConfig& protocol, cycle::Result& result, ResultFrames& frames,
    std::uint8_t& encode_flags);

/// The STATUS message for `result` (of the sample with counter `sequence`) as seen at a
/// supervision tick; the supervision adds kStaleInput, the flags accumulated since the previous
/// STATUS and the compute time.
[[nodiscard]] canproto::StatusMessage status_for(const cycle::Result& result,
                                                 std::uint8_t sequence);

}  // namespace stiffis::node
