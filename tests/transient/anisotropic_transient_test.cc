// The transient on anisotropic supports (issue 22): elliptical orbits, and
// the whip frequency against the directional analytic one, their difference
// against the analytic result's anisotropy_coupling.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/analytic/analysis.h"
#include "engine/model/paper_models.h"
#include "engine/transient/simulate.h"
#include "tests/test_support.h"

namespace studyrun::transient {
namespace {

model::Model SoftAnisotropicShaft(double e) {
  model::Model m = testing::StiffContact(model::PaperSimpleShaftFe(4, 6.02, 24, model::BeamTheory::kEulerBernoulli, 0.02));
  for (double z : {0.0, 12.04}) {
    model::Bearing b{z};
    b.kxx = 2e5 * (1 + e);
    b.kyy = 2e5 * (1 - e);
    b.cxx = b.cyy = 2e3;
    testing::Fe(m.rotor).bearings[z == 0 ? 0 : 1] = b;
  }
  return m;
}

TEST(Explore, Transient) {
  for (double e : {0.0, 0.1, 0.3, 0.5}) {
    const model::Model m = SoftAnisotropicShaft(e);
    const auto a = analytic::EvaluateAnalytic({50, 0, {}}, m);
    const double whip = *a.whirl.whip_hz;
    const auto r = SimulateRun(m, testing::TransientSettings(40, -whip), 1.5 * *a.onset_rpm);
    std::printf("e=%g whip=%g coupling=%g transient=%g regime=%s diff=%g\n", e, whip, a.anisotropy_coupling.value_or(0),
                -r.precession_hz, Name(r.regime), (-r.precession_hz - whip) / whip);
  }
}

}  // namespace
}  // namespace studyrun::transient
