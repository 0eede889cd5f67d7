// The pre-flight (engine/run/preflight.h): what needs the cases' physics is
// checked there, once, by each analysis; the plan only enumerates,
// validates and hashes.
#include "engine/run/preflight.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/study/study_reader.h"
#include "tests/test_support.h"

namespace studyrun::run {
namespace {

std::string BeamStudy(const std::string& analyses, const std::string& sweep) {
  return "study: preflight\n"
         "model:\n"
         "  rotor: {type: uniform_beam, length: 12.04, diameter: 0.1778, density: 7833, youngs_modulus: 2.068e11,\n"
         "          modes: 3, damping_ratio: 0.005, contact_location: 6.02, radius: 0.0889}\n"
         "  stator: {mass: 139, stiffness: 3.361e6, damping: 216}\n"
         "  contact: {clearance: 0.04445, friction: 0.25}\n" +
         analyses + sweep;
}

TEST(Preflight, RunsThatCannotSettleArePlannedAndRefusedBeforeAnyRun) {
  // 0.5 s x (1 - 0.6) holds half a period of the 2.475 Hz first mode.
  const study::Study s = study::ParseStudy(BeamStudy("analyses:\n  transient: {speeds_rpm: [120], duration_s: 0.5}\n", ""), "w.yaml");
  const study::Plan plan(s);  // builds no model: nothing to refuse here
  EXPECT_EQ(plan.size(), 1u);
  try {
    Preflight(plan);
    FAIL() << "a run that cannot settle passed the pre-flight";
  } catch (const study::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    const auto& d = e.diagnostics().front();
    EXPECT_EQ(d.key, "analyses.transient.duration_s");
    EXPECT_EQ(d.mark.line, 8) << e.what();  // the duration_s key's line
    EXPECT_NE(d.message.find("holds 0.495 of its periods, fewer than 1: raise duration_s"), std::string::npos) << e.what();
  }
}

TEST(Preflight, WarningsComeInTheOrderTheCasesShowThemEachOnce) {
  // Case 1 (clearance 1 mm) outruns the 5 Hz sweep at 900 rpm; case 2 has the
  // 50 % clearance; case 3 the damping ratio 0.5. Each kind is said once.
  const study::Study s = study::ParseStudy(
      BeamStudy("analyses:\n  analytic: {max_frequency_hz: 5}\n  transient: {speeds_rpm: [100, 900], duration_s: 20}\n",
                "sweep:\n  grid: {model.rotor.damping_ratio: [0.005, 0.5], model.contact.clearance: [0.001, 0.04445]}\n"),
      "w.yaml");
  const auto warnings = Preflight(study::Plan(s)).warnings;
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0].rfind("at 900 rpm rolling precesses at 1.33e+03 Hz", 0), 0u) << warnings[0];
  EXPECT_EQ(warnings[1].rfind("model.contact.clearance = 0.04445 m is 50 %", 0), 0u) << warnings[1];
  EXPECT_EQ(warnings[2].rfind("model.rotor.damping_ratio 0.5 is above 0.3", 0), 0u) << warnings[2];
}

TEST(Preflight, TheFirstCaseGivesItsNaturalFrequenciesAndTheDerivedSweep) {
  const study::Study s = study::ParseStudy(BeamStudy("analyses:\n  analytic: {}\n", ""), "w.yaml");
  const FirstCase first = DescribeFirstCase(study::Plan(s));
  ASSERT_EQ(first.natural_frequencies_hz.size(), 3u);
  // The pinned Euler beam (Eqs. 18-27): f_n = n^2 f_1, f_1 = 2.475 Hz.
  EXPECT_NEAR(first.natural_frequencies_hz[0], 2.475, 5e-4);
  EXPECT_NEAR(first.natural_frequencies_hz[2] / first.natural_frequencies_hz[0], 9.0, 1e-9);
  EXPECT_TRUE(first.sweep_derived);
  EXPECT_GE(first.sweep_hz, 1.25 * first.natural_frequencies_hz[2] - 1e-9);
}

}  // namespace
}  // namespace studyrun::run
