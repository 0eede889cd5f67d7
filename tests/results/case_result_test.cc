// The one failure rule of a case, and the reason it gives.
#include "engine/results/case_result.h"

#include <gtest/gtest.h>

namespace studyrun::results {
namespace {

TEST(CaseResult, FailsWhenItOrAnyOfItsRunsFailedAndSaysWhy) {
  CaseResult r;
  EXPECT_FALSE(r.Failed());
  EXPECT_EQ(r.FailureReason(), "");
  r.transient.resize(3);
  r.transient[0].speed_rpm = 100;
  r.transient[1].speed_rpm = 180;
  r.transient[1].failed = true;
  r.transient[1].error = "the motion diverged";
  r.transient[2].speed_rpm = 360;
  r.transient[2].failed = true;
  r.transient[2].error = "later";
  EXPECT_TRUE(r.Failed());
  EXPECT_EQ(r.FailureReason(), "transient at 180 rpm: the motion diverged");  // the first failed run
  r.failed = true;
  r.error = "model.rotor.mass: is required";
  EXPECT_EQ(r.FailureReason(), "model.rotor.mass: is required");  // the case's own error first
}

}  // namespace
}  // namespace studyrun::results
