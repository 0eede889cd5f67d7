// Several contacts on anisotropic supports: the transient's several-contact
// derivative carries the supports' forward-backward terms (a second contact
// out of reach gives the one-contact anisotropic run, not the isotropic one),
// and the analytic analysis, whose receptance matrix holds isotropic
// supports only, is refused at model.contacts.
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace studyrun {
namespace {

namespace fs = std::filesystem;

// A 1 m shaft on bearings 1e7 / 6e6 N/m (or their isotropic mean), rubbing at
// mid-span after a radial impact; `second`: a later contact, or nothing.
std::string Study(const std::string& name, bool anisotropic, const std::string& second, const std::string& analyses) {
  const std::string bearing = anisotropic ? "kxx: 1.0e7, kyy: 6.0e6, cxx: 500, cyy: 500" : "stiffness: 8.0e6, damping: 500";
  return fmt::format(R"(study: {0}
model:
  rotor:
    type: finite_element
    material: {{density: 7850, youngs_modulus: 2.0e11, poisson_ratio: 0.3}}
    sections: [{{length: 1.0, diameter: 0.05, elements: 10}}]
    bearings: [{{location: 0.0, {1}}}, {{location: 1.0, {1}}}]
    modes: 4
    damping_ratio: 0.01
  contacts:
    - {{location: 0.5, radius: 0.025, clearance: 2.0e-4, friction: 0.3, stator: {{mass: 2, stiffness: 1.0e6, damping: 50}}}}
{2}analyses:
{3})",
                     name, bearing, second, analyses);
}

const char* kFar = "    - {location: 0.8, radius: 0.025, clearance: 0.05, friction: 0.3, stator: {mass: 2, stiffness: 1.0e6, damping: 50}}\n";
const char* kTransient = "  transient:\n    speeds_rpm: [3000]\n    duration_s: 0.5\n    initial: {impact_velocity: 0.3}\n";

TEST(SeveralContactsAnisotropic, TheTransientHoldsTheSupportsAnisotropyAtEveryContactCount) {
  const std::string dir = testing::TempDir("contacts-aniso");
  auto peak = [&](const std::string& name, bool anisotropic, const std::string& second) {
    testing::WriteFile(dir + "/" + name + ".yaml", Study(name, anisotropic, second, kTransient));
    const auto r = testing::RunStudyrun("run " + name + ".yaml --quiet", dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return testing::QueryReal(dir + "/" + name + ".db", "SELECT peak_normal_force_n FROM transient");
  };
  const double one = peak("one", true, ""), two = peak("two", true, kFar), isotropic = peak("iso", false, "");
  EXPECT_NEAR(two / one, 1, 1e-9);                   // the second contact never touches
  EXPECT_GT(std::abs(isotropic / one - 1), 1e-4);    // and the supports' anisotropy is felt
  fs::remove_all(dir);
}

TEST(SeveralContactsAnisotropic, TheAnalyticAnalysisIsRefusedAtTheContacts) {
  const std::string dir = testing::TempDir("contacts-aniso-analytic");
  testing::WriteFile(dir + "/a.yaml", Study("a", true, kFar, "  analytic: {max_frequency_hz: 500}\n"));
  const auto r = testing::RunStudyrun("run a.yaml", dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("a.yaml:10:3: model.contacts: lists 2 contacts on anisotropic or cross-coupled supports"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/a.db"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
