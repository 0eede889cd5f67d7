#pragma once
// Full spectrum of a complex (x + j y) signal: forward (positive) and backward
// (negative) frequencies kept apart, as rotordynamicists plot it.
#include <complex>
#include <vector>

namespace studyrun::transient {

struct FullSpectrumPeaks {
  double forward_hz = 0;   ///< strongest positive-frequency line (0 if none)
  double backward_hz = 0;  ///< strongest negative-frequency line, negative (0 if none)
  double forward_amplitude = 0, backward_amplitude = 0;
  /// The stronger of the two, signed.
  double dominant_hz() const { return forward_amplitude >= backward_amplitude ? forward_hz : backward_hz; }
};

/// In-place radix-2 FFT; x.size() must be a power of two.
void Fft(std::vector<std::complex<double>>& x);

/// Peaks of the Hann-windowed full spectrum of uniformly sampled z (DC bin
/// excluded, peak refined by parabolic interpolation of the log magnitude).
FullSpectrumPeaks FindFullSpectrumPeaks(std::vector<std::complex<double>> z, double sample_rate_hz);

}  // namespace studyrun::transient
