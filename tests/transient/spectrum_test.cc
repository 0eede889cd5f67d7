// The full spectrum of the relative motion: forward and backward lines apart.
#include "engine/transient/spectrum.h"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

namespace studyrun::transient {
namespace {

TEST(Spectrum, SeparatesForwardAndBackwardLines) {
  const double rate = 200, f_back = 7.765, f_fwd = 3.1;
  std::vector<std::complex<double>> z(4096);
  for (size_t i = 0; i < z.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    z[i] = 2.0 * std::polar(1.0, -2 * M_PI * f_back * t) + 0.5 * std::polar(1.0, 2 * M_PI * f_fwd * t);
  }
  const auto p = FindFullSpectrumPeaks(z, rate);
  EXPECT_NEAR(p.backward_hz, -f_back, 0.2 * rate / 4096);
  EXPECT_NEAR(p.forward_hz, f_fwd, 0.2 * rate / 4096);
  EXPECT_DOUBLE_EQ(p.dominant_hz(), p.backward_hz);
}

}  // namespace
}  // namespace studyrun::transient
