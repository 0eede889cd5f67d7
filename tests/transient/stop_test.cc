// The integrator's stop flag (Ctrl-C): a run stops within a fraction of a
// second of the flag, whatever its length, is marked interrupted, and an
// unset flag changes no number.
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

using Clock = std::chrono::steady_clock;

TEST(TransientStop, AFlagSetDuringALongRunStopsItWithinASecond) {
  // 400 s of the 7-mode simple shaft: some 20 s of integration.
  const auto m = testing::StiffContact(testing::SimpleShaft(7, 6.02));
  const auto config = testing::TransientSettings(400);
  std::atomic<bool> stop{false};
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const auto start = Clock::now();
  const auto r = SimulateRun(m, config, 360, &stop);
  const auto set_at = start + std::chrono::milliseconds(200);
  setter.join();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - set_at).count(), 1.0) << "a generous bound (loaded machine)";
  EXPECT_TRUE(r.interrupted);
  EXPECT_TRUE(r.failed);
  EXPECT_GT(r.steps, 0);
  EXPECT_NE(r.error.find("interrupted at t = "), std::string::npos) << r.error;
}

TEST(TransientStop, AFlagSetBeforeTheRunStartsIntegratesNothing) {
  std::atomic<bool> stop{true};
  const auto r = SimulateRun(testing::SimpleShaft(1, 6.02), testing::TransientSettings(10), 180, &stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.steps, 0);
}

TEST(TransientStop, AnUnsetFlagChangesNoNumber) {
  const auto m = testing::StiffContact(testing::SimpleShaft(3, 6.02));
  const auto config = testing::TransientSettings(4);
  std::atomic<bool> stop{false};
  const auto with = SimulateRun(m, config, 300, &stop);
  const auto without = SimulateRun(m, config, 300);
  ASSERT_FALSE(with.failed) << with.error;
  EXPECT_FALSE(with.interrupted);
  EXPECT_EQ(with.steps, without.steps);
  EXPECT_EQ(with.precession_hz, without.precession_hz);
  EXPECT_EQ(with.mean_eccentricity, without.mean_eccentricity);
  EXPECT_EQ(with.regime, without.regime);
}

}  // namespace
}  // namespace studyrun::transient
