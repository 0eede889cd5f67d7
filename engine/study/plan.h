#pragma once
// The plan of a study: its ordered list of cases. Case i is computed on demand
// (mixed radix over the sweep axes), so a plan of millions of cases costs no
// memory. Order: the sample's points vary slowest, then the zip axes, then the grid axes in file order
// with the last one fastest. Each case has a content hash over every model
// parameter, every analysis setting and the model version, so re-planning the
// same file gives the same cases, and a changed file only adds new ones.
#include <string>
#include <vector>

#include "engine/common/sha256.h"
#include "engine/study/study.h"

namespace studyrun::study {

/// Hex digits kept of a case's SHA-256: 128 bits, ample against collisions.
inline constexpr size_t kHashHexDigits = 32;

class Plan {
 public:
  /// Validates every case (per-case rules such as a swept contact location
  /// beyond a swept length); throws InputError with file:line:col of the keys.
  /// The plan evaluates no physics: what needs a case's model before a run
  /// (the transient's limits, warnings) is run::Preflight's.
  explicit Plan(const Study& study);

  size_t size() const { return size_; }
  /// Full, normalised values of case i (keys of the other rotor type unset),
  /// with the values of its swept settings.
  model::CaseValues Case(size_t i) const;
  /// The same into `values`, reusing its storage (the hot paths: hashing, evaluating).
  void CaseInto(size_t i, model::CaseValues& values) const;
  /// Content hash of a case's values (kHashHexDigits hex digits).
  std::string Hash(const model::CaseValues& values) const;
  /// The axes that vary across the plan: the grid's in file order, then the zip's, then the sample's.
  const std::vector<const SweepAxis*>& swept() const { return swept_; }
  const Study& study() const { return study_; }
  /// Where a parameter's value in the cases comes from, for a diagnostic: its
  /// sweep axis, its key, the group or the model section that lacks it.
  SourceMark MarkOf(size_t parameter) const;
  /// " (case 3: rotor.modes=7 ...)": the case and its swept values, empty for
  /// a plan of one case (the tail of a per-case diagnostic).
  std::string CaseContext(size_t i, const model::CaseValues& values) const;

 private:
  model::CaseValues RawCase(size_t i) const;
  /// The study's base values (no axis applied).
  model::CaseValues Base() const { return {study_.base, study_.base_settings}; }
  /// Writes the swept values of case i into `values` (which holds the base).
  void AssignAxes(size_t i, model::CaseValues& values) const;
  /// The model's rules broken by a case, and what its analyses cannot hold.
  std::vector<model::ParameterIssue> CaseIssues(const model::ParameterSet& values) const;
  bool AllCasesValid() const;
  void Validate();
  /// Refuses a study whose analyses need what its model lacks.
  void CheckAnalysisNeeds() const;
  void CheckMasslessStatorDamping() const;

  const Study& study_;
  size_t size_ = 1;
  size_t grid_size_ = 1;
  std::vector<const SweepAxis*> swept_;
  std::string analyses_digest_;
  Sha256 prefix_;  // SHA-256 state after the digest: every case hash starts from it  // SHA-256 of the model version and analysis settings (part of every hash)
};

}  // namespace studyrun::study
