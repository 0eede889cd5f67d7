#pragma once
// Space-filling designs for sweep.sample (contract section "Sampling designs
// and adaptive refinement"): points in the unit cube [0, 1)^d, deterministic
// for a seed, then mapped onto each axis's range (linear or log scale).
//   sobol            Boost.Random's Sobol sequence (Joe-Kuo directions), with a
//                    digital shift (an XOR per dimension) drawn from the seed
//                    (seed 0: the sequence as published, zero point skipped).
//                    Raising count keeps the earlier points.
//   halton           radical inverses in the first d primes, with a random
//                    (Cranley-Patterson) shift from the seed; prefix-stable too.
//   latin_hypercube  one point in each of the count strata of every axis, the
//                    strata paired by independent permutations (McKay 1979).
//   random           independent uniform points (mt19937_64).
//   saltelli         Saltelli's (2010) design for Sobol indices: with base
//                    count N, matrices A and B from a 2d-dimensional Sobol
//                    sequence (always digitally shifted, so that no point
//                    repeats), then AB_i (A with column i from B): N (d + 2)
//                    points, in the order A, B, AB_1 ... AB_d.
#include <cstdint>
#include <string_view>
#include <vector>

namespace studyrun::study {

enum class SampleMethod { kSobol, kHalton, kLatinHypercube, kRandom, kSaltelli };

/// The method's word in a study file ("sobol", ...); nullptr-free.
const char* ToString(SampleMethod m);
/// The method named by `word`, or false.
bool ParseSampleMethod(std::string_view word, SampleMethod& out);

/// Most axes of one design (Boost's Sobol table is far larger; a study with
/// more axes than this is not a parameter study any more).
inline constexpr size_t kMaxSampleAxes = 64;

/// Most points of one design: they are drawn when the study is read and held
/// in memory (a value per point and axis; about 850 bytes each while read).
inline constexpr size_t kMaxSamplePoints = 250'000;

/// The design's points in [0, 1)^dims, row-major: point k's coordinate j at
/// [k * dims + j]. `count` is the number of points (for saltelli: the base N,
/// and the result has N (dims + 2) points).
std::vector<double> UnitDesign(SampleMethod method, size_t count, size_t dims, uint64_t seed);

/// Points the design holds for a count (saltelli: N (dims + 2)).
size_t DesignPoints(SampleMethod method, size_t count, size_t dims);

/// u in [0, 1) onto [low, high]: linear, or geometric (log scale, low > 0).
double MapToRange(double u, double low, double high, bool log_scale);

/// The L2-star discrepancy of points in [0, 1)^dims (Warnock's formula), a
/// measure of uniformity: lower is more even.
double L2StarDiscrepancy(const std::vector<double>& points, size_t dims);

}  // namespace studyrun::study
