#pragma once
// studyrun sensitivity DB --output COLUMN [--by VIEW] [--speed RPM] [--study NAME]: first-order
// and total Sobol indices of one output over the axes of the study's Saltelli
// design (sweep.sample with method: saltelli), printed as a table and written
// to the database's `sensitivity` table.
#include <optional>
#include <string>

namespace studyrun::cli {

struct SensitivityArguments {
  std::string database;
  std::string output;        ///< a column, or VIEW.COLUMN (whip.onset_rpm)
  std::string by;            ///< the view the column is read from ("" = whip, analytic, then cases)
  std::optional<double> speed_rpm;  ///< for a transient column: the speed whose runs are read
  std::string study;         ///< the study whose design is read ("" = the latest run's)
};

int Sensitivity(const SensitivityArguments& args);

}  // namespace studyrun::cli
