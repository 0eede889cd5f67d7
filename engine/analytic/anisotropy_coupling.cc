#include "engine/analytic/anisotropy_coupling.h"

#include <algorithm>
#include <cmath>

#include "engine/common/units.h"

namespace studyrun::analytic {

double GapEllipticity(const Receptance& s, double omega) {
  return std::abs(s.BackwardCoupling(omega)) / std::abs(s.Backward(omega));
}

std::optional<double> AnisotropyCoupling(const Receptance& s, const WhirlAnalysis& whirl, double max_frequency_hz) {
  if (!s.Anisotropic()) return std::nullopt;
  // 64 intervals per band (edges included), 512 over a sweep without one.
  double largest = 0;
  auto sample = [&](double low_hz, double high_hz, int intervals, bool with_low) {
    for (int i = with_low ? 0 : 1; i <= intervals; ++i) {
      const double hz = low_hz + (high_hz - low_hz) * i / intervals;
      const double e = GapEllipticity(s, HzToRadS(hz));
      if (std::isfinite(e)) largest = std::max(largest, e);
    }
  };
  if (whirl.bands.empty())
    sample(0, max_frequency_hz, 512, false);
  else
    for (const auto& band : whirl.bands) sample(band.low_hz, band.high_hz, 64, true);
  return largest;
}

}  // namespace studyrun::analytic
