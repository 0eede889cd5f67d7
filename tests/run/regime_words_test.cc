// A transient run in the analytic model's words (run/regime_words.h): the
// bouncing whip of issue 23 is backward_whip, on both cases the issue gives.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/run/regime_words.h"

namespace studyrun::run {
namespace {

transient::TransientRunResult PartialRub(double precession_hz, double backward_line_hz, double slip, double contact) {
  transient::TransientRunResult t;
  t.regime = transient::Regime::kPartialRub;
  t.precession_hz = precession_hz;
  t.spectrum_backward_hz = backward_line_hz;
  t.slip_ratio = slip;
  t.contact_fraction = contact;
  return t;
}

TEST(RegimeWords, ABouncingWhipAtTheCoupledFrequencyIsBackwardWhip) {
  // The FE compressor at b = 0.42: -180.4 Hz, slip 0.67, contact fraction
  // 0.81, against an analytic whip of 176.6 Hz (pinned frequency above it).
  EXPECT_EQ(ObservedRegime(PartialRub(-180.4, -180.7, 0.67, 0.81), 183.0), "backward_whip");
  // Bartha's stiff-contact run: mean precession off by the bounces, the
  // dominant backward line at 620 Hz, pinned 651 Hz, contact fraction 0.17.
  EXPECT_EQ(ObservedRegime(PartialRub(-560.0, -620.0, 0.95, 0.17), 651.0), "backward_whip");
}

TEST(RegimeWords, AnyOtherPartialRubStaysPartialRub) {
  EXPECT_EQ(ObservedRegime(PartialRub(-90.0, -90.0, 0.8, 0.5), 183.0), "partial_rub");    // not the coupled frequency
  EXPECT_EQ(ObservedRegime(PartialRub(180.4, 180.4, 0.8, 0.5), 183.0), "partial_rub");    // forward
  EXPECT_EQ(ObservedRegime(PartialRub(-180.4, -180.4, 0.01, 0.5), 183.0), "partial_rub"); // rolling, not slipping
  EXPECT_EQ(ObservedRegime(PartialRub(-180.4, -180.4, 0.8, 0.05), 183.0), "partial_rub"); // a touch now and then
  EXPECT_EQ(ObservedRegime(PartialRub(-180.4, -180.4, 0.8, 0.5), std::nullopt), "partial_rub");  // no coupled frequency known
  // The band's edges: 10 % of the pinned frequency.
  EXPECT_EQ(ObservedRegime(PartialRub(-0.899 * 200, -0.899 * 200, 0.8, 0.5), 200.0), "partial_rub");
  EXPECT_EQ(ObservedRegime(PartialRub(-0.901 * 200, -0.5 * 200, 0.8, 0.5), 200.0), "backward_whip");
}

TEST(RegimeWords, AFullContactRunKeepsItsRegime) {
  for (auto r : {transient::Regime::kNoContact, transient::Regime::kForwardRub, transient::Regime::kBackwardWhirl,
                 transient::Regime::kBackwardWhip, transient::Regime::kFailed}) {
    transient::TransientRunResult t = PartialRub(-180.4, -180.4, 0.8, 1.0);
    t.regime = r;
    EXPECT_EQ(ObservedRegime(t, 183.0), transient::Name(r));
  }
}

}  // namespace
}  // namespace studyrun::run
