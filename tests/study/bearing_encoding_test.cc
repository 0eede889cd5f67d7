// A bearing record's eight coefficients and its table rows enter a case's
// bytes (and so its hash) only when one is set: a record of the shorthand
// alone encodes as the three-field record of the releases before them.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/model.h"
#include "engine/study/case_encoding.h"

namespace studyrun::study {
namespace {

// Bytes of a case whose only set record list is rotor.bearings = `flat`.
std::string Bytes(const std::vector<double>& flat) {
  model::CaseValues c;
  c.model = model::DefaultParameters();
  c.model[model::ParameterIndex("rotor.bearings")] = flat;
  std::string bytes;
  EncodeCase(c, bytes);
  return bytes;
}

// One record of the current form: location, stiffness, damping, kxx, kxy,
// kyx, kyy, cxx, cxy, cyx, cyy, table_rows, speed_rpm, hold, pedestal_mass,
// pedestal_stiffness, pedestal_damping.
std::vector<double> Record(double z, double k, double c, double kxy = 0) {
  return {z, k, c, 0, kxy, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
}

TEST(BearingEncoding, ShorthandRecordsEncodeAsTheReleasedThreeFields) {
  ASSERT_EQ(model::ModelParameters()[model::ParameterIndex("rotor.bearings")].fields.size(), 17u);
  std::vector<double> wide = Record(0, 2e6, 40), narrow = {0, 2e6, 40, 0.56, 2e6, 0};
  const auto second = Record(0.56, 2e6, 0);
  wide.insert(wide.end(), second.begin(), second.end());
  // The released records' doubles appear as such in the bytes (PutDouble
  // writes little-endian, the machine's order here).
  const std::string bytes = Bytes(wide);
  EXPECT_NE(bytes.find(std::string(reinterpret_cast<const char*>(narrow.data()), narrow.size() * sizeof(double))),
            std::string::npos);
  EXPECT_EQ(bytes.find(static_cast<char>(0x82)), std::string::npos);  // no wider-records tag
}

TEST(BearingEncoding, ACrossTermOrATableRowChangesTheBytes) {
  const std::string plain = Bytes(Record(0, 2e6, 40));
  const std::string coupled = Bytes(Record(0, 2e6, 40, 1e5));
  EXPECT_NE(plain, coupled);
  EXPECT_NE(coupled.find(static_cast<char>(0x82)), std::string::npos);
  std::vector<double> row = Record(0, 2e6, 40);
  row[12] = 3000;  // a speed_rpm alone (a table's row) is a later field too
  EXPECT_NE(Bytes(row), plain);
  std::vector<double> pedestal = Record(0, 2e6, 40);
  pedestal[14] = 20;  // a pedestal's mass: a later field too
  EXPECT_NE(Bytes(pedestal), plain);
}

}  // namespace
}  // namespace studyrun::study
