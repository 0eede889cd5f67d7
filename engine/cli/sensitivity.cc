#include "engine/cli/sensitivity.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/cli/commands.h"
#include "engine/cli/table_printer.h"
#include "engine/results/sensitivity.h"
#include "engine/store/result_store.h"
#include "engine/store/schema.h"
#include "engine/store/sqlite.h"
#include "engine/study/plan.h"
#include "engine/study/study_reader.h"

namespace studyrun::cli {

namespace {

bool Identifier(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::vector<std::string> Columns(store::Database& db, const std::string& view) {
  std::vector<std::string> out;
  store::Statement s(db, "SELECT name FROM pragma_table_info(?)");
  s.Bind(1, std::string_view(view));
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

bool Has(const std::vector<std::string>& xs, const std::string& x) {
  for (const auto& y : xs)
    if (y == x) return true;
  return false;
}

}  // namespace

int Sensitivity(const SensitivityArguments& args) {
  if (access(args.database.c_str(), R_OK) != 0) {
    std::cerr << "error: no database " << args.database << "\n";
    return kExitInvalidInput;
  }
  try {
    {
      store::Database check(args.database, store::Database::Mode::kReadOnly);
      store::CheckStudyrunDatabase(check, /*allow_empty=*/false);
    }
    // The writer's lock, as a run takes it: refused while a run writes this database.
    store::ResultStore writer(args.database);
    store::Database& db = writer.db();
    // The design: the latest run's study, planned again (the same text gives the same cases).
    store::Statement run(db, "SELECT study_text, coalesce(study_file, '') FROM runs ORDER BY run_id DESC LIMIT 1");
    if (!run.Step()) throw std::invalid_argument(args.database + " holds no run");
    const study::Study s = study::ParseStudy(run.Text(0), run.Text(1));
    if (!s.design || s.design->method != study::SampleMethod::kSaltelli)
      throw std::invalid_argument("sensitivity needs a study whose sweep.sample has method: saltelli (its A, B and AB_i points)");
    if (!s.grid.empty() || !s.zip.empty())
      throw std::invalid_argument("sensitivity reads a Saltelli design alone: the study also has grid or zip axes");
    // The output column and its view.
    std::string view = args.by, column = args.output;
    if (const auto dot = column.find('.'); dot != std::string::npos) {
      view = column.substr(0, dot);
      column = column.substr(dot + 1);
    }
    if (!Identifier(column) || (!view.empty() && !Identifier(view)))
      throw std::invalid_argument(fmt::format("--output {}: not a column name", args.output));
    if (view.empty()) {
      for (const char* v : {"whip", "analytic", "cases"})
        if (Has(Columns(db, v), column)) {
          view = v;
          break;
        }
      if (view.empty())
        throw std::invalid_argument(fmt::format("no column {} in whip, analytic or cases: give --by VIEW (e.g. transient)", column));
    }
    const auto columns = Columns(db, view);
    if (columns.empty()) throw std::invalid_argument(fmt::format("no view {}", view));
    if (!Has(columns, column)) throw std::invalid_argument(fmt::format("view {} has no column {}", view, column));
    const bool per_speed = Has(columns, "speed_rpm");
    if (per_speed) {
      std::vector<std::string> speeds;
      bool stored = false;
      store::Statement list(db, fmt::format("SELECT DISTINCT speed_rpm FROM {} ORDER BY speed_rpm", view));
      while (list.Step()) {
        speeds.push_back(fmt::format("{:g}", list.Double(0)));
        stored = stored || (args.speed_rpm && std::abs(list.Double(0) - *args.speed_rpm) < 1e-9);
      }
      if (!args.speed_rpm || !stored)
        throw std::invalid_argument(fmt::format("view {} has a row per speed: give --speed RPM, one of {}", view,
                                                speeds.empty() ? std::string("(none stored)") : fmt::format("{}", fmt::join(speeds, ", "))));
    }
    std::string sql = fmt::format("SELECT v.{} FROM {} v JOIN study_cases c ON c.case_id = v.case_id "
                                  "WHERE c.study = ? AND c.hash = ?{}",
                                  column, view, per_speed ? " AND abs(v.speed_rpm - ?) < 1e-9" : "");
    store::Statement value(db, sql);
    const study::Plan plan(s);
    std::vector<double> outputs(plan.size(), NAN);
    size_t missing = 0, absent = 0;
    store::Statement known(db, "SELECT 1 FROM study_cases WHERE study = ? AND hash = ?");
    model::CaseValues v;
    for (size_t k = 0; k < plan.size(); ++k) {
      plan.CaseInto(k, v);
      const std::string hash = plan.Hash(v);
      value.Reset();
      value.Bind(1, std::string_view(s.name)).Bind(2, std::string_view(hash));
      if (per_speed) value.Bind(3, *args.speed_rpm);
      if (value.Step() && value.ColumnKind(0) != store::Statement::Kind::kNull) outputs[k] = value.Double(0);
      if (!std::isfinite(outputs[k])) ++missing;
      known.Reset();
      known.Bind(1, std::string_view(s.name)).Bind(2, std::string_view(hash));
      if (!known.Step()) ++absent;
    }
    if (absent > 0)
      throw std::invalid_argument(fmt::format("{} of {} design points have no case in {}: run the study into it first "
                                              "(studyrun run), with this studyrun",
                                              absent, plan.size(), args.database));
    const auto r = results::SobolIndices(outputs, s.sample.size());
    const std::string output = view + "." + column;
    {
      store::Transaction txn(db);
      store::Statement drop(db, "DELETE FROM sensitivity WHERE output = ?");
      drop.Bind(1, std::string_view(output)).Run();
      store::Statement put(db,
                           "INSERT INTO sensitivity (output, parameter, first_order, first_low, first_high, total, "
                           "total_low, total_high, rows, speed_rpm) VALUES (?,?,?,?,?,?,?,?,?,?)");
      for (size_t i = 0; i < r.indices.size(); ++i) {
        const auto& x = r.indices[i];
        put.Reset();
        put.Bind(1, std::string_view(output)).Bind(2, std::string_view(s.sample[i].Key()));
        put.Bind(3, x.first).Bind(4, x.first_low).Bind(5, x.first_high).Bind(6, x.total).Bind(7, x.total_low);
        put.Bind(8, x.total_high).Bind(9, static_cast<int64_t>(r.rows));
        if (args.speed_rpm)
          put.Bind(10, *args.speed_rpm);
        else
          put.BindNull(10);
        put.Run();
      }
      txn.Commit();
    }
    std::vector<std::vector<std::string>> rows;
    for (size_t i = 0; i < r.indices.size(); ++i) {
      const auto& x = r.indices[i];
      rows.push_back({s.sample[i].Key(), fmt::format("{:.3f}", x.first), fmt::format("[{:.3f}, {:.3f}]", x.first_low, x.first_high),
                      fmt::format("{:.3f}", x.total), fmt::format("[{:.3f}, {:.3f}]", x.total_low, x.total_high)});
    }
    std::cout << fmt::format("{}: Sobol indices over {} base rows of {} (N = {}, d = {}){}\n", output, r.rows,
                             s.design->count, s.design->count, s.sample.size(),
                             missing ? fmt::format("; {} design points without a value left their rows out", missing) : "");
    PrintTable(std::cout, {"parameter", "first_order", "95% CI", "total", "95% CI"}, rows, false);
    std::cout << fmt::format("written to the sensitivity table of {}\n", args.database);
    return kExitOk;
  } catch (const study::InputError& e) {
    std::cerr << "error: " << e.what();
    return kExitInvalidInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitEnvironment;
  }
}

}  // namespace studyrun::cli
