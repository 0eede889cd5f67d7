#include "engine/cli/table_printer.h"

#include <algorithm>
#include <ostream>

namespace studyrun::cli {

namespace {
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

TableStream::TableStream(std::ostream& out, std::vector<std::string> header, bool csv, size_t lookahead)
    : out_(out), header_(std::move(header)), csv_(csv), lookahead_(lookahead) {
  if (csv_) PrintLine(header_);
}

void TableStream::PrintLine(const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) {
    if (csv_) {
      out_ << (i ? "," : "") << CsvField(cells[i]);
      continue;
    }
    out_ << (i ? "  " : "") << cells[i];
    if (i + 1 < cells.size() && i < width_.size() && width_[i] > cells[i].size())
      out_ << std::string(width_[i] - cells[i].size(), ' ');
  }
  out_ << "\n";
}

void TableStream::Flush() {
  width_.assign(header_.size(), 0);
  for (size_t i = 0; i < header_.size(); ++i) width_[i] = header_[i].size();
  for (const auto& r : held_)
    for (size_t i = 0; i < r.size() && i < width_.size(); ++i) width_[i] = std::max(width_[i], r[i].size());
  PrintLine(header_);
  std::vector<std::string> rule;
  for (size_t w : width_) rule.push_back(std::string(w, '-'));
  PrintLine(rule);
  for (const auto& r : held_) PrintLine(r);
  held_.clear();
  held_.shrink_to_fit();
  sized_ = true;
}

void TableStream::Add(std::vector<std::string> row) {
  if (csv_ || sized_) {
    PrintLine(row);
    return;
  }
  held_.push_back(std::move(row));
  if (held_.size() >= lookahead_) Flush();
}

void TableStream::Finish() {
  if (!csv_ && !sized_) Flush();
  out_.flush();
}

void PrintTable(std::ostream& out, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                bool csv) {
  TableStream table(out, header, csv, rows.size() + 1);
  for (const auto& r : rows) table.Add(r);
  table.Finish();
}

}  // namespace studyrun::cli
