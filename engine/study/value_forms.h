#pragma once
// The list forms accepted wherever a list of numbers is: [a, b, c],
// {linspace: [start, stop, count]}, {logspace: [start, stop, count]}
// (geometric from start to stop) and {range: [start, stop, step]} (stop
// included when reached). Each throws std::invalid_argument naming the rule.
#include <vector>

namespace studyrun::study {

std::vector<double> Linspace(double start, double stop, double count);
std::vector<double> Logspace(double start, double stop, double count);
std::vector<double> Range(double start, double stop, double step);

/// Upper bound on the values one form may produce (a typo guard).
inline constexpr double kMaxFormValues = 10'000'000;

}  // namespace studyrun::study
