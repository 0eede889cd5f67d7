#pragma once
// The constants and unit conversions written once: the SI inside, Hz and rpm
// at the edges (study files and SQL columns).
namespace studyrun {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2 * kPi;
/// rpm -> rad/s.
inline constexpr double kRpmToRadS = kTwoPi / 60;

inline constexpr double RadSToHz(double rad_s) { return rad_s / kTwoPi; }
inline constexpr double HzToRadS(double hz) { return kTwoPi * hz; }
inline constexpr double RpmToRadS(double rpm) { return rpm * kRpmToRadS; }
inline constexpr double RadSToRpm(double rad_s) { return rad_s / kRpmToRadS; }

}  // namespace studyrun
