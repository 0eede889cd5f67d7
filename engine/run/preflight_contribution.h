#pragma once
// One analysis's part of the pre-flight (preflight.h): it sees the cases in
// plan order, each with its model built once for all contributions, and adds
// refusals and warnings.
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/model/modal_rotor.h"
#include "engine/model/model.h"
#include "engine/study/diagnostics.h"
#include "engine/study/plan.h"

namespace studyrun::run::preflight {

/// Case i of the plan; its model and modal rotor are built on first use.
class CaseView {
 public:
  CaseView(const study::Plan& plan, size_t index, const model::CaseValues& values)
      : plan_(plan), index_(index), values_(values) {}
  size_t index() const { return index_; }
  /// Its model parameters.
  const model::ParameterSet& values() const { return values_.model; }
  /// Its model parameters and swept settings.
  const model::CaseValues& case_values() const { return values_; }
  const model::Model& built() const;
  const model::ModalRotor& rotor() const;

 private:
  const study::Plan& plan_;
  size_t index_;
  const model::CaseValues& values_;
  mutable std::optional<model::Model> built_;
  mutable std::optional<model::ModalRotor> rotor_;
};

/// What the contributions find: refusals, and warnings said once per kind.
class Findings {
 public:
  void Refuse(study::Diagnostic d, const std::string& kind) {
    if (seen_.insert(kind).second) refusals_.push_back(std::move(d));
  }
  void Warn(const std::string& kind, std::string text) {
    if (said_.insert(kind).second) warnings_.push_back(std::move(text));
  }
  std::vector<study::Diagnostic>& refusals() { return refusals_; }
  std::vector<std::string>& warnings() { return warnings_; }

 private:
  std::vector<study::Diagnostic> refusals_;
  std::vector<std::string> warnings_;
  std::set<std::string> seen_, said_;
};

class Contribution {
 public:
  virtual ~Contribution() = default;
  /// How many leading cases it looks at (the plan's size: all).
  virtual size_t Cases(const study::Plan& plan) const = 0;
  virtual void Look(const study::Plan& plan, const CaseView& c, Findings& f) = 0;
  /// After the last case: what sums over the cases.
  virtual void Finish(const study::Plan&, Findings&) {}
};

/// The contributions of a study, in the order their warnings are said.
std::unique_ptr<Contribution> ModelPlausibility();
std::unique_ptr<Contribution> AnalyticCoverage();
std::unique_ptr<Contribution> TransientLimits();
std::unique_ptr<Contribution> ModalCost();
std::unique_ptr<Contribution> UnbalanceLocations();
std::unique_ptr<Contribution> AnisotropicSupports();
/// Refuses the analyses that read one contact for a model with several.
std::unique_ptr<Contribution> OneContactAnalyses();

}  // namespace studyrun::run::preflight
