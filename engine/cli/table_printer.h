#pragma once
#include <iosfwd>
#include <string>
#include <vector>

namespace studyrun::cli {

/// Prints rows as an aligned text table (header, rule, rows) or as CSV (RFC 4180 quoting).
void PrintTable(std::ostream& out, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                bool csv);

/// The same output, streamed: CSV rows go out as they come; a text table
/// holds its first `lookahead` rows to size the columns, then prints as it
/// goes (a later, wider cell widens only its own line). Memory stays flat
/// however many rows a query returns.
class TableStream {
 public:
  TableStream(std::ostream& out, std::vector<std::string> header, bool csv, size_t lookahead = 1000);
  void Add(std::vector<std::string> row);
  void Finish();

 private:
  void PrintLine(const std::vector<std::string>& cells);
  void Flush();

  std::ostream& out_;
  std::vector<std::string> header_;
  bool csv_;
  size_t lookahead_;
  std::vector<std::vector<std::string>> held_;
  std::vector<size_t> width_;
  bool sized_ = false;
};

}  // namespace studyrun::cli
