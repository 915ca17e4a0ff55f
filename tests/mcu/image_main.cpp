// The Cortex-M4F test image (docs/porting-mcu.md): the core on the MPS2 AN386 board under
// qemu-system-arm, checked against the host's double x86-64 goldens (goldens.h) to the
// tolerances of tolerances.h, then the instructions of one whole node cycle measured on the
// board's counter (run with -icount shift=0: 1 ns of virtual time per instruction). It is also
// the example main of a board: the three things a board provides are
//   a clock        Mps2Clock below (the FPGAIO counter, node::Clock),
//   frames in/out  the node's on_frame() and a node::FrameSink (rig.h's CycleSink),
//   rule storage   the FCL text as a constant in flash (rule_text.h), loaded from that buffer.
// Prints the first failures and one summary line; exits 0 when everything passed.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "cases.h"
#include "console.h"
#include "goldens.h"
#include "heap_guard.h"
#include "mps2_counter.h"
#include "scenarios.h"
#include "stack_paint.h"
#include "tolerances.h"

namespace stiffis::mcu_test {
namespace {

constexpr std::size_t kKinds = 7;  // the enumerators of Kind
constexpr int kPrintedFailures = 10;
constexpr std::uint32_t kMeasuredCalls = 256;
// The counter's 25 MHz at 1 GHz of virtual time (-icount shift=0): instructions per tick.
constexpr std::uint32_t kInstructionsPerTick = 1'000'000'000 / mcu::kCounterHz;
// Calibration: this many iterations of a two-instruction loop, measured like a cycle.
constexpr std::uint32_t kCalibrationIterations = 1'000'000;

class Mps2Clock final : public node::Clock {
 public:
  std::int64_t now_ns() override { return mcu::counter_ns(); }
};

// Compares each observation with the next golden; keeps the worst error of each kind.
class Checker final : public Observer {
 public:
  explicit Checker(const GoldenStream& goldens) : goldens_(goldens) {}

  void observe(Kind kind, const char* what, std::size_t index, double value) override {
    const std::size_t n = next_++;
    if (n >= goldens_.count) {
      fail(what, index, "more observations than goldens (stale goldens.h)");
      return;
    }
    if (goldens_.kinds[n] != kind) {
      fail(what, index, "kind differs from the golden's (stale goldens.h)");
      return;
    }
    const double want = goldens_.values[n];
    const double error = error_of(kind, value, want);
    const auto k = static_cast<std::size_t>(kind);
    if (!(error <= worst_[k])) worst_[k] = error;  // NaN sticks: it fails below
    if (kind == Kind::kWireLsb && value != want) ++wire_differences_;
    if (!(error <= tolerance(kind))) {
      char got_text[24];
      char want_text[24];
      char error_text[24];
      if (failures_ < kPrintedFailures) {
        print_format("FAIL %s[%u] (%s): got %s, golden %s, error %s", what,
                     static_cast<unsigned>(index), to_string(kind), format_number(value, got_text),
                     format_number(want, want_text), format_number(error, error_text));
      }
      ++failures_;
    }
  }
  void fail(const char* what, std::size_t index, const char* why) {
    if (failures_ < kPrintedFailures)
      print_format("FAIL %s[%u]: %s", what, static_cast<unsigned>(index), why);
    ++failures_;
  }
  [[nodiscard]] bool complete() const { return next_ == goldens_.count; }
  [[nodiscard]] int failures() const { return failures_; }
  [[nodiscard]] std::size_t observations() const { return next_; }
  [[nodiscard]] double worst(Kind kind) const { return worst_[static_cast<std::size_t>(kind)]; }
  [[nodiscard]] std::uint32_t wire_differences() const { return wire_differences_; }

 private:
  const GoldenStream& goldens_;
  std::size_t next_ = 0;
  int failures_ = 0;
  std::array<double, kKinds> worst_{};
  std::uint32_t wire_differences_ = 0;
};

// Ticks of `iterations` passes of a loop of exactly two instructions (subs, bne).
std::uint32_t ticks_of_known_loop(std::uint32_t iterations) {
  const std::uint32_t start = mcu::counter_ticks();
  asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(iterations)::"cc");
  return mcu::counter_ticks() - start;
}

// Ticks between two back-to-back counter reads: the measurement's own cost, subtracted.
std::uint32_t ticks_of_nothing() {
  const std::uint32_t start = mcu::counter_ticks();
  return mcu::counter_ticks() - start;
}

// Instructions per call of `work(i)`, for i in [0, kMeasuredCalls): the loop as one interval,
// minus its twin, the same loop calling `twin(i)` (which builds the same arguments and does
// nothing with them), also one interval. Each interval is read to one tick (40 instructions), so
// the difference per call is within 80 / kMeasuredCalls instructions, whatever the counter's
// phase.
template <class Work, class Twin>
double instructions_per_call(Work work, Twin twin) {
  const std::uint32_t start = mcu::counter_ticks();
  for (std::uint32_t i = 0; i < kMeasuredCalls; ++i) work(i);
  const std::uint32_t work_ticks = mcu::counter_ticks() - start;
  const std::uint32_t twin_start = mcu::counter_ticks();
  for (std::uint32_t i = 0; i < kMeasuredCalls; ++i) twin(i);
  const std::uint32_t twin_ticks = mcu::counter_ticks() - twin_start;
  return static_cast<double>(work_ticks - twin_ticks) * kInstructionsPerTick / kMeasuredCalls;
}

// Takes what a measured call would get and does nothing with it (noinline, so that the
// arguments are built as for a real call).
[[gnu::noinline]] void discard(const void* argument) {
  asm volatile("" ::"r"(argument) : "memory");
}

struct Costs {
  double cycle = 0;          // one whole node cycle, building its JOINTS frames not counted
  double kernel = 0;         // one stiffness::compute of posture 3
  double engine = 0;         // one fuzzy::evaluate of posture 3's inputs
  bool all_answered = true;  // every measured cycle sent its three frames
};

// Whole node cycles on posture 3, counters continuing the node's sequence; then the kernel and
// the engine alone on the same posture, for the split of the cycle's cost.
Costs measure(Rig& rig, std::uint8_t first_sequence) {
  Costs costs;
  NodeRig& node = *rig.node;
  const auto frames = [&](std::uint32_t i) {
    return measured_cycle_frames(static_cast<std::uint8_t>(first_sequence + i));
  };
  costs.cycle = instructions_per_call(
      [&](std::uint32_t i) {
        node.run_cycle(frames(i));
        costs.all_answered =
            costs.all_answered && node.sink.frames().size() == CycleSink::kCapacity;
      },
      [&](std::uint32_t i) {
        discard(frames(i).data());
        costs.all_answered =
            costs.all_answered && node.sink.frames().size() == CycleSink::kCapacity;
      });
  const kinematics::JointVector q = measured_posture();
  costs.kernel = instructions_per_call(
      [&](std::uint32_t) {
        (void)stiffness::compute(rig.model.kernel, rig.kernel, q, rig.kernel_output);
      },
      [&](std::uint32_t) { discard(&q); });
  const stiffness::Output& answer = rig.kernel_output;
  const std::array<fuzzy::Scalar, 3> inputs = {
      static_cast<fuzzy::Scalar>(answer.working_stiffness_n_per_mm),
      static_cast<fuzzy::Scalar>(answer.deflection_mm), static_cast<fuzzy::Scalar>(0.05)};
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> outputs{};
  costs.engine = instructions_per_call(
      [&](std::uint32_t) {
        (void)fuzzy::evaluate(rig.rules.rules.system, rig.rules.fuzzy, inputs, outputs);
      },
      [&](std::uint32_t) { discard(inputs.data()); });
  return costs;
}

Rig rig;  // .bss: the scenarios' whole working memory

}  // namespace
}  // namespace stiffis::mcu_test

int main() {
  using namespace stiffis;
  using namespace stiffis::mcu_test;
  print_format("mcu: Cortex-M4F image, %s core, %u golden observations",
               kFloatImage ? "float" : "double", static_cast<unsigned>(kGoldens.count));
  Mps2Clock clock;
  Checker checker(kGoldens);
  // The heap guard itself: a request through a pointer the compiler cannot see through must
  // be refused and counted, or "no heap" below would prove nothing.
  void* (*volatile allocate)(std::size_t) = std::malloc;
  if (allocate(16) != nullptr || mcu::heap_requests() != 1)
    checker.fail("heap guard", 0, "malloc was not refused and counted");
  const std::uint32_t guard_requests = mcu::heap_requests();
  const bool ran = run_scenarios(rig, clock, checker);
  if (!ran) checker.fail("scenarios", 0, "a step could not run (rules or model refused)");
  if (ran && !checker.complete()) checker.fail("goldens", 0, "fewer observations than goldens");
  const fuzzy::Range range = rig.rules.rules.system.outputs[0].range;
  if (ran && static_cast<double>(range.max - range.min) !=
                 static_cast<double>(static_cast<fuzzy::Scalar>(32.61) -
                                     static_cast<fuzzy::Scalar>(0.0361)))
    checker.fail("stability range", 0, "not the [0.0361, 32.61] tolerances.h assumes");

  char text[24];
  char bound[24];
  for (Kind kind : {Kind::kStiffness, Kind::kDeformation, Kind::kCondition, Kind::kStability,
                    Kind::kDecoded, Kind::kWireLsb, Kind::kExact}) {
    print_format("mcu: worst %s %s (tolerance %s)", to_string(kind),
                 format_number(checker.worst(kind), text), format_number(tolerance(kind), bound));
  }
  print_format("mcu: wire: %u of %u quantized RESULT/INDICES fields differ from the double build's",
               static_cast<unsigned>(checker.wire_differences()),
               static_cast<unsigned>(kPostureCount * 6));

  // The method: a loop of known length measured as the cycles are.
  const std::uint32_t known = 2 * kCalibrationIterations;
  const std::uint32_t measured =
      (ticks_of_known_loop(kCalibrationIterations) - ticks_of_nothing()) * kInstructionsPerTick;
  const std::uint32_t off = measured > known ? measured - known : known - measured;
  print_format("mcu: calibration: a loop of %lu instructions measured as %lu",
               static_cast<unsigned long>(known), static_cast<unsigned long>(measured));
  if (off > known / 1000)
    checker.fail("calibration", 0, "not 1 instruction per ns: -icount shift=0?");

  // The stack so far (start-up: loading, the model's preparation, every check), then painted
  // again so that the measured cycles' own peak is seen alone.
  const std::size_t checks_stack = mcu::stack_high_water_bytes();
  std::size_t cycle_stack = 0;
  if (ran) {
    mcu::paint_stack();
    const Costs costs = measure(rig, static_cast<std::uint8_t>(kPostureCount + 1));
    cycle_stack = mcu::stack_high_water_bytes();
    if (!costs.all_answered) checker.fail("measured cycle", 0, "did not send its three frames");
    print_format(
        "mcu: cycle_instructions %s (%u whole node cycles: 3 JOINTS in, RESULT, "
        "INDICES, STATUS out)",
        format_number(costs.cycle, text), static_cast<unsigned>(kMeasuredCalls));
    print_format("mcu: kernel_instructions %s", format_number(costs.kernel, text));
    print_format("mcu: engine_instructions %s", format_number(costs.engine, text));
  }
  // What a board's node keeps in RAM, structure by structure (the report's memory table).
  print_format("mcu: sizeof cycle::Model %u", static_cast<unsigned>(sizeof(cycle::Model)));
  print_format("mcu: sizeof cycle::PreparedRules %u (fuzzy::System %u + fuzzy::Workspace %u)",
               static_cast<unsigned>(sizeof(cycle::PreparedRules)),
               static_cast<unsigned>(sizeof(fuzzy::System)),
               static_cast<unsigned>(sizeof(fuzzy::Workspace)));
  print_format(
      "mcu: sizeof node::ReceiveCycle %u (cycle::Workspace %u + 3 x "
      "cycle::LatencyHistogram %u)",
      static_cast<unsigned>(sizeof(node::ReceiveCycle)),
      static_cast<unsigned>(sizeof(cycle::Workspace)),
      static_cast<unsigned>(sizeof(cycle::LatencyHistogram)));
  print_format("mcu: sizeof node::Supervisor %u", static_cast<unsigned>(sizeof(node::Supervisor)));
  const std::uint32_t heap = mcu::heap_requests() - guard_requests;
  print_format("mcu: heap_requests %lu", static_cast<unsigned long>(heap));
  if (heap != 0)
    checker.fail("heap", 0, "the core asked for heap memory");  // readme-tests: cortex-m4f-image 0
  const std::size_t stack = checks_stack > cycle_stack ? checks_stack : cycle_stack;
  print_format("mcu: stack_high_water_bytes %u of %u (start-up and checks %u, a node cycle %u)",
               static_cast<unsigned>(stack), static_cast<unsigned>(mcu::stack_size_bytes()),
               static_cast<unsigned>(checks_stack), static_cast<unsigned>(cycle_stack));
  // All of it used: the stack may have run on into .bss, and every result above is suspect.
  if (stack >= mcu::stack_size_bytes()) checker.fail("stack", 0, "the whole stack was used");

  if (checker.failures() != 0) {
    print_format("mcu: FAIL: %d failures in %u observations", checker.failures(),
                 static_cast<unsigned>(checker.observations()));
    return 1;
  }
  print_format("mcu: PASS: %u observations within tolerance, no heap",
               static_cast<unsigned>(checker.observations()));
  return 0;
}
