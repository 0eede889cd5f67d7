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
#include "engine/store/result_reader.h"
#include "engine/store/result_store.h"
#include "engine/run/preflight.h"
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

bool Has(const std::vector<std::string>& xs, const std::string& x) {
  for (const auto& y : xs)
    if (y == x) return true;
  return false;
}

// The study whose design is read: --study, else the latest run's; `note`
// names it when the database holds others.
std::string ChooseStudy(store::ResultReader& reader, const std::string& path, const std::string& wanted, std::string& note) {
  const std::vector<std::string> studies = reader.StudiesByLatestRun();
  if (studies.empty()) throw std::invalid_argument(path + " holds no run");
  if (!wanted.empty()) {
    if (!Has(studies, wanted))
      throw std::invalid_argument(fmt::format("--study {}: {} holds no run of it; its studies: {}", wanted, path,
                                              fmt::join(studies, ", ")));
    return wanted;
  }
  if (studies.size() > 1)
    note = fmt::format("note: {} holds {} studies ({}); reading {}, the latest run's: --study NAME reads another\n", path,
                       studies.size(), fmt::join(studies, ", "), studies.front());
  return studies.front();
}

}  // namespace

int Sensitivity(const SensitivityArguments& args) {
  if (access(args.database.c_str(), R_OK) != 0) {
    std::cerr << "error: no database " << args.database << "\n";
    return kExitInvalidInput;
  }
  try {
    store::ResultReader{args.database};  // refuses a database that is not studyrun's before the lock creates anything
    // The writer's lock, as a run takes it: refused while a run writes this database.
    store::ResultStore writer(args.database);
    store::ResultReader reader(writer.db());
    // The design: the latest run's study, planned again (the same text gives the same cases).
    std::string note;
    const std::string study = ChooseStudy(reader, args.database, args.study, note);
    const auto run = reader.LatestStudy(study);
    if (!run) throw std::invalid_argument(args.database + " holds no run");
    const study::Study s = study::ParseStudy(run->text, run->file);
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
        if (Has(reader.ViewColumns(v), column)) {
          view = v;
          break;
        }
      if (view.empty())
        throw std::invalid_argument(fmt::format("no column {} in whip, analytic or cases: give --by VIEW (e.g. transient)", column));
    }
    const auto views = reader.CaseViews();
    if (!Has(views, view))
      throw std::invalid_argument(fmt::format("--by {}: not a view of case results; one of {}", view, fmt::join(views, ", ")));
    const auto columns = reader.ViewColumns(view);
    if (!Has(columns, column))
      throw std::invalid_argument(fmt::format("view {} has no column {}; its columns: {}", view, column, fmt::join(columns, ", ")));
    const bool per_speed = Has(columns, "speed_rpm");
    if (per_speed) {
      std::vector<std::string> speeds;
      bool stored = false;
      for (double speed : reader.Speeds(view)) {
        speeds.push_back(fmt::format("{:g}", speed));
        stored = stored || (args.speed_rpm && std::abs(speed - *args.speed_rpm) < 1e-9);
      }
      if (!args.speed_rpm || !stored)
        throw std::invalid_argument(fmt::format("view {} has a row per speed: give --speed RPM, one of {}", view,
                                                speeds.empty() ? std::string("(none stored)") : fmt::format("{}", fmt::join(speeds, ", "))));
    }
    store::CaseOutputColumn value(reader, view, column, per_speed ? args.speed_rpm : std::nullopt);
    const study::Plan plan(s);
    run::Preflight(plan);  // the study `run` accepts, refused as it would be
    std::vector<double> outputs(plan.size(), NAN);
    size_t missing = 0, absent = 0;
    model::CaseValues v;
    for (size_t k = 0; k < plan.size(); ++k) {
      plan.CaseInto(k, v);
      const auto read = value.Read(s.name, plan.Hash(v));
      if (read.text) throw std::invalid_argument(fmt::format("{}.{} holds text ('{}'), not a number", view, column, *read.text));
      if (read.several)
        throw std::invalid_argument(fmt::format("view {} has several rows per case{}: sensitivity needs one value per "
                                                "design point (a view such as whip, analytic or cases)",
                                                view, per_speed ? " at one speed" : ""));
      if (read.number) outputs[k] = *read.number;
      if (!std::isfinite(outputs[k])) ++missing;
      if (!read.has_case) ++absent;
    }
    if (absent > 0)
      throw std::invalid_argument(fmt::format("{} of {} design points have no case in {}: run the study into it first "
                                              "(studyrun run), with this studyrun",
                                              absent, plan.size(), args.database));
    const auto r = results::SobolIndices(outputs, s.sample.size());
    const std::string output = view + "." + column;
    std::vector<store::SensitivityRow> stored;
    // Base rows left out: a row needs the output at A, B and every AB_i.
    const size_t dropped = s.design->count - r.rows;
    for (size_t i = 0; i < r.indices.size(); ++i) stored.push_back({s.sample[i].Key(), r.indices[i], r.rows, dropped});
    writer.WriteSensitivity(output, stored, args.speed_rpm);
    std::cerr << note;
    std::vector<std::vector<std::string>> rows;
    for (size_t i = 0; i < r.indices.size(); ++i) {
      const auto& x = r.indices[i];
      rows.push_back({s.sample[i].Key(), fmt::format("{:.3f}", x.first), fmt::format("[{:.3f}, {:.3f}]", x.first_low, x.first_high),
                      fmt::format("{:.3f}", x.total), fmt::format("[{:.3f}, {:.3f}]", x.total_low, x.total_high)});
    }
    std::cout << fmt::format("{}: Sobol indices over {} base rows of {} (N = {}, d = {}){}\n", output, r.rows,
                             s.design->count, s.design->count, s.sample.size(),
                             missing ? fmt::format("; {} design points without a value left their rows out", missing) : "");
    if (dropped > 0) {
      // Leaving rows out conditions the indices on the part of the design
      // where the output exists: say so, and name an output defined everywhere.
      const bool whip_output = view == "whip" || view == "analytic";
      std::cerr << fmt::format(
          "note: {} of {} base rows dropped for {}: it is missing (NULL{}) at {} design point{} of theirs, so the indices "
          "describe only the rest of the design and are biased towards it. {}\n",
          dropped, s.design->count, output, whip_output ? ": no whip" : "", missing, missing == 1 ? "" : "s",
          whip_output ? "analytic.whip_found (1 with a whip, 0 without) is defined at every point: --output analytic.whip_found"
                      : "an output defined at every point (e.g. analytic.whip_found, 1 with a whip, 0 without) has no such bias");
    }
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
