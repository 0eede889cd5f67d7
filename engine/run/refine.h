#pragma once
// Adaptive refinement of regime boundaries along the transient speeds
// (sweep.refine, contract section "Sampling designs and adaptive
// refinement"). After the plan's cases are done, in rounds: wherever two
// neighbouring speeds of a case differ in regime and lie more than
// `tolerance` apart, one new speed goes between them (the analytic model's
// value for that boundary when it lies inside the bracket, the first band's
// lower edge or the whip onset; else the midpoint), until every boundary is
// bracketed within the tolerance or `max_runs` runs have been added.
//
// Each round is computed from the stored runs alone and stored before the
// next: a killed run resumes where it stopped, and since each bracket's next
// speed depends only on its own two ends, the final boundaries do not depend
// on where it was killed, nor on --jobs.
#include <atomic>
#include <cstddef>
#include <vector>

#include "engine/results/result_sink.h"
#include "engine/results/stored_results.h"
#include "engine/run/runner.h"
#include "engine/study/plan.h"

namespace studyrun::run {

struct RefineSummary {
  size_t rounds = 0;
  size_t runs = 0;               ///< runs added by this call (none for rounds a resumed call finds done)
  size_t boundaries = 0;         ///< regime changes between neighbouring speeds at the end
  size_t open = 0;               ///< of them, still wider than the tolerance
  bool budget_exhausted = false; ///< max_runs stopped it with boundaries open
  bool interrupted = false;
  size_t discarded = 0;          ///< runs of the round a signal cut short (not stored: they rerun on resume)
};

/// Refines every case of the plan (all of them registered and done): reads
/// the stored runs through `stored`, adds the new ones through `sink`.
RefineSummary RefineSpeeds(const study::Plan& plan, results::RefinementSink& sink, results::StoredResults& stored, int jobs,
                           const std::atomic<bool>* stop = nullptr);

/// Refinement along a real-valued model axis of the grid (sweep.refine.axis =
/// model.<path>), in rounds. Each round's new values are midpoints wherever
/// two neighbouring values on the axis, every other parameter equal, end in
/// different transient regimes at the same speed (without a transient
/// analysis: different analytic regimes, StoredResults::AnalyticRegime) and lie
/// more than the tolerance apart. A new value adds a case at every
/// combination of the other axes (a grid stays a grid), each with every
/// speed: values are taken in ascending order while the budget (runs, or
/// cases for an analytic study) allows. Each round runs the enlarged plan
/// with RunStudy, a resumable run like any other, after `options`' run of the
/// study's own plan. Every case of the final plan gets its refinements row,
/// and the sink records the boundaries along the axis.
RefineSummary RefineAxis(const study::Study& study, results::RefinementSink& sink, results::StoredResults& stored,
                         const RunOptions& options);

}  // namespace studyrun::run
