// KernelTimeMapper: kernel receive timestamps (CLOCK_REALTIME) mapped to CLOCK_MONOTONIC with one
// offset. On the system's clocks: the mapping keeps timestamp differences exact and a re-check
// without a step keeps the offset. On scripted clocks (the only way to step CLOCK_REALTIME
// without privileges): a step either way is detected and the mapping re-calibrated, a change
// within kStepNs (an NTP slew) is not a step, a re-check comes at most every kRecheckNs, and an
// estimate from preempted reads is not adopted but retried.
#include <gtest/gtest.h>

#include <cstdint>

#include "allocation_counter.h"
#include "loop/kernel_time.h"

// readme-tests: kernel-timestamp-mapping
namespace stiffis::firmware {
namespace {

// The kernel timestamps' offset is measured once and kept: frames stamped a known interval apart
// map to exactly that interval (the assembler's spans equal the bus's), and re-checks without a
// clock step never move it. Tolerance of the absolute mapping: 50 ms, because a preempted test
// thread can sit between its own two reads for that long on a loaded CI machine.
TEST(KernelTimeMapper, KeepsKernelTimestampDifferencesExactAndTracksTheClock) {
  stiffis::test::AllocationScope scope;
  KernelTimeMapper mapper;
  mapper.calibrate();
  const std::int64_t stamp = realtime_ns();
  const std::int64_t mapped = mapper.to_monotonic(stamp);
  EXPECT_NEAR(static_cast<double>(mapped), static_cast<double>(monotonic_ns()), 50e6);
  EXPECT_EQ(mapper.to_monotonic(stamp + 987'654) - mapped, 987'654);
  const std::int64_t offset = mapper.offset_ns();
  for (int i = 0; i < 3; ++i) {
    mapper.recheck(monotonic_ns() + (i + 1) * KernelTimeMapper::kRecheckNs);
  }
  EXPECT_EQ(mapper.offset_ns(), offset);
  EXPECT_EQ(mapper.steps(), 0u);
  std::int64_t bracket_ns = -1;
  (void)realtime_offset_ns(4, bracket_ns);
  EXPECT_GE(bracket_ns, 0);
  EXPECT_EQ(scope.count(), 0u);
}

// Scripted clocks: every read advances the monotonic clock by read_ns (so one read pair brackets
// 2 * read_ns and the offset estimate is exact), and the realtime clock is the monotonic one
// plus an offset the test steps. Plain functions: ClockReaders holds function pointers.
struct Script {
  std::int64_t monotonic_ns = 5'000'000'000;
  std::int64_t offset_ns = 1'700'000'000'000'000'000;  // a realtime clock in 2023
  std::int64_t read_ns = 50;
};
Script script;

std::int64_t scripted_monotonic() {
  script.monotonic_ns += script.read_ns;
  return script.monotonic_ns;
}
std::int64_t scripted_realtime() {
  script.monotonic_ns += script.read_ns;
  return script.monotonic_ns + script.offset_ns;
}

class KernelTimeMapperScripted : public ::testing::Test {
 protected:
  KernelTimeMapperScripted() : mapper(ClockReaders{&scripted_monotonic, &scripted_realtime}) {
    script = Script{};
    mapper.calibrate();
  }
  // Lets `ns` pass on both clocks and re-checks (the receive loop calls recheck per wake-up).
  void advance_and_recheck(std::int64_t ns) {
    script.monotonic_ns += ns;
    mapper.recheck(script.monotonic_ns);
  }
  // Where a frame the kernel stamped now (on the scripted realtime clock) maps to, minus the
  // scripted monotonic now: 0 when the mapping is calibrated to the realtime clock in force.
  std::int64_t mapping_error_ns() const {
    return mapper.to_monotonic(script.monotonic_ns + script.offset_ns) - script.monotonic_ns;
  }
  KernelTimeMapper mapper;
};

TEST_F(KernelTimeMapperScripted, CalibrationMeasuresTheOffsetExactly) {
  EXPECT_EQ(mapper.offset_ns(), script.offset_ns);
  EXPECT_EQ(mapping_error_ns(), 0);
  EXPECT_EQ(mapper.steps(), 0u);
}

TEST_F(KernelTimeMapperScripted, NoStepIsReportedWithoutOneEvenWhenTheClockSlews) {
  stiffis::test::AllocationScope scope;
  const std::int64_t calibrated = mapper.offset_ns();
  // An hour of once-a-second re-checks with the realtime clock still.
  for (int i = 0; i < 3600; ++i) advance_and_recheck(KernelTimeMapper::kRecheckNs);
  EXPECT_EQ(mapper.steps(), 0u);
  EXPECT_EQ(mapper.offset_ns(), calibrated);
  // Slewed up to exactly kStepNs away from the calibration, both ways: within the threshold, so
  // the offset stays (frames are then mapped at most kStepNs off, never moved back and forth).
  for (const std::int64_t slew_ns : {KernelTimeMapper::kStepNs, -KernelTimeMapper::kStepNs}) {
    script.offset_ns = calibrated + slew_ns;
    advance_and_recheck(KernelTimeMapper::kRecheckNs);
    EXPECT_EQ(mapper.steps(), 0u) << slew_ns;
    EXPECT_EQ(mapper.offset_ns(), calibrated) << slew_ns;
  }
  EXPECT_EQ(scope.count(), 0u);
}

TEST_F(KernelTimeMapperScripted, AStepEitherWayIsDetectedAndTheMappingRecalibrated) {
  const std::int64_t calibrated = mapper.offset_ns();
  // One nanosecond beyond the threshold is a step.
  script.offset_ns = calibrated + KernelTimeMapper::kStepNs + 1;
  advance_and_recheck(KernelTimeMapper::kRecheckNs);
  EXPECT_EQ(mapper.steps(), 1u);
  EXPECT_EQ(mapper.offset_ns(), script.offset_ns);
  EXPECT_EQ(mapping_error_ns(), 0);
  // The realtime clock set back by an hour (a wrong RTC corrected at boot, say).
  script.offset_ns -= 3'600'000'000'000;
  advance_and_recheck(KernelTimeMapper::kRecheckNs);
  EXPECT_EQ(mapper.steps(), 2u);
  EXPECT_EQ(mapper.offset_ns(), script.offset_ns);
  EXPECT_EQ(mapping_error_ns(), 0);
  // And forward by a day; the re-calibrated offset then holds without further steps.
  script.offset_ns += 86'400'000'000'000;
  advance_and_recheck(KernelTimeMapper::kRecheckNs);
  for (int i = 0; i < 10; ++i) advance_and_recheck(KernelTimeMapper::kRecheckNs);
  EXPECT_EQ(mapper.steps(), 3u);
  EXPECT_EQ(mapper.offset_ns(), script.offset_ns);
  EXPECT_EQ(mapping_error_ns(), 0);
}

// Re-estimating costs 12 clock reads, so the loop's per-wake-up call does it at most once per
// kRecheckNs: a step is seen within one re-check period, not at the first wake-up after it.
TEST_F(KernelTimeMapperScripted, AStepIsSeenAtTheNextRecheckPeriod) {
  const std::int64_t calibrated = mapper.offset_ns();
  advance_and_recheck(KernelTimeMapper::kRecheckNs);  // the re-check just before the step
  script.offset_ns = calibrated + 2'000'000'000;
  advance_and_recheck(KernelTimeMapper::kRecheckNs / 2);
  EXPECT_EQ(mapper.steps(), 0u);
  EXPECT_EQ(mapper.offset_ns(), calibrated);
  advance_and_recheck(KernelTimeMapper::kRecheckNs / 2);
  EXPECT_EQ(mapper.steps(), 1u);
  EXPECT_EQ(mapping_error_ns(), 0);
}

// A thread preempted inside every read pair measures the offset no better than the preemption:
// such an estimate is not adopted (it could itself look like a step), and the next re-check
// period tries again.
TEST_F(KernelTimeMapperScripted, AnEstimateFromPreemptedReadsIsNotAdoptedButRetried) {
  const std::int64_t calibrated = mapper.offset_ns();
  script.offset_ns = calibrated + 500'000'000;
  script.read_ns = KernelTimeMapper::kMaxBracketNs;  // each pair brackets 2 * kMaxBracketNs
  advance_and_recheck(KernelTimeMapper::kRecheckNs);
  EXPECT_EQ(mapper.steps(), 0u);
  EXPECT_EQ(mapper.offset_ns(), calibrated);
  script.read_ns = 50;
  advance_and_recheck(KernelTimeMapper::kRecheckNs);
  EXPECT_EQ(mapper.steps(), 1u);
  EXPECT_EQ(mapper.offset_ns(), script.offset_ns);
  EXPECT_EQ(mapping_error_ns(), 0);
}

}  // namespace
}  // namespace stiffis::firmware
