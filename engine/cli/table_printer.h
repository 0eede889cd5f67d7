#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace studyrun::cli {

/// Prints rows as an aligned text table (header, rule, rows) or as CSV (RFC 4180 quoting).
void PrintTable(std::ostream& out, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                bool csv);

}  // namespace studyrun::cli
