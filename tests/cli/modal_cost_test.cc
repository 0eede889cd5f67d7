// plan and run say what a large modal analysis will cost (issue 24): the full
// model solved at every speed, about 0.1 s per speed on a 45-element rotor.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_support.h"

namespace studyrun {
namespace {

std::string Study(int elements, const std::string& speeds) {
  return "study: modal-cost\nmodel:\n  rotor:\n    type: finite_element\n"
         "    material: {density: 7810, youngs_modulus: 2.11e11, shear_modulus: 8.12e10}\n"
         "    sections: [{length: 0.56, diameter: 0.01, elements: " + std::to_string(elements) + "}]\n"
         "    disks: [{location: 0.24, mass: 0.8, polar_inertia: 6.52e-4, diametral_inertia: 3.53e-4}]\n"
         "    bearings: [{location: 0.0, stiffness: 2.0e6, damping: 40}, {location: 0.56, stiffness: 2.0e6, damping: 40}]\n"
         "    modes: 4\n    gyroscopic: true\n    contact_location: 0.366\n    radius: 0.005\n"
         "  stator: {mass: 0.5, stiffness: 1.2e5, damping: 20}\n  contact: {clearance: 0.000376, friction: 0.3}\n"
         "analyses:\n  modal: {speeds_rpm: " + speeds + "}\n";
}

TEST(ModalCost, PlanSaysWhatAFineMeshOverManySpeedsCosts) {
  const std::string dir = testing::TempDir("modal-cost");
  testing::WriteFile(dir + "/many.yaml", Study(45, "{range: [0, 12000, 20]}"));  // 601 speeds
  auto r = testing::RunStudyrun("plan many.yaml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: analyses.modal: solving the full model at 601 speeds for 1 case may take up to"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fewer speeds_rpm or a coarser mesh"), std::string::npos) << r.output;
  // Twice the elements: about four times the cost (the square of the degrees of freedom).
  testing::WriteFile(dir + "/fine.yaml", Study(90, "{range: [0, 12000, 20]}"));
  const auto fine = testing::RunStudyrun("plan fine.yaml", dir);
  auto seconds = [](const std::string& text) {
    const auto at = text.find("may take up to ");
    return at == std::string::npos ? 0.0 : std::stod(text.substr(at + 15));
  };
  EXPECT_NEAR(seconds(fine.output) / seconds(r.output), 3.8, 0.4) << fine.output;
  // A few speeds on the same mesh: nothing to say.
  testing::WriteFile(dir + "/few.yaml", Study(45, "[0, 3000, 6000]"));
  r = testing::RunStudyrun("plan few.yaml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("analyses.modal: solving"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(ModalCost, StatusSaysItWhileCasesOfALargeModalStudyArePending) {
  const std::string dir = testing::TempDir("modal-cost-status");
  testing::WriteFile(dir + "/s.yaml", Study(45, "[0, 3000, 6000]"));
  ASSERT_EQ(testing::RunStudyrun("run s.yaml --db s.db --quiet", dir).exit_code, 0);
  auto r = testing::RunStudyrun("status s.db", dir);
  EXPECT_EQ(r.output.find("analyses.modal: solving"), std::string::npos) << r.output;  // small, and done
  // The database as a run of the 601-speed study leaves it before its case is stored (a minute and a half of
  // modal analysis, too long to wait for here): that study's text with its run, its case without a result.
  const std::string big = Study(45, "{range: [0, 12000, 20]}");
  testing::WriteFile(dir + "/big.yaml", big);
  ASSERT_EQ(testing::RunShell("sqlite3 s.db \"UPDATE runs SET study_text = CAST(readfile('big.yaml') AS TEXT); "
                              "DELETE FROM whirl_mode_rows; DELETE FROM rotor_mode_sets; DELETE FROM case_rotor_modes; DELETE FROM case_results\"", dir)
                .exit_code, 0);
  r = testing::RunStudyrun("status s.db", dir);
  EXPECT_NE(r.output.find("pending 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("note: analyses.modal: solving the full model at 601 speeds for 1 case"), std::string::npos)
      << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace studyrun
