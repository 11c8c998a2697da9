#pragma once
// Sums of doubles whose result does not depend on the order of the terms.
// Each term t is split into a multiple of 2^-20 (the integer hi) and its
// remainder in units of 2^-52 (the integer lo, rounded to nearest), and the
// two integers are added. Integer addition is associative, so the partial
// sums of any number of threads or MPI ranks add up to the same bits in any
// order, which a sum of doubles does not. The price: each term is rounded
// to a multiple of 2^-52 (an absolute error below 1.2e-16), and a term must
// lie in |t| < 2^30 (inRange); a pair holds at least 2^31 terms.
//
// Every operation below is exact or a rounding to an integer, and a product
// by a power of two is exact, so a compiler that fuses a multiply and an add
// (FMA) gives the same bits as one that does not.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace clogsim::exact {

inline constexpr double kHiUnit = 1048576.0;           ///< 2^20: hi units per unit of the value
inline constexpr double kLoUnit = 4503599627370496.0;  ///< 2^52: lo units per unit of the value
inline constexpr double kTermLimit = 1073741824.0;     ///< 2^30: the largest |term|

/// x rounded to the nearest integer (ties to even) by one addition, for |x| < 2^51.
inline std::int64_t roundToInteger(double x) {
  const double d = x + 6755399441055744.0;  // 1.5 2^52: the integer lands in the low bits
  return std::bit_cast<std::int64_t>(d) - 0x4338000000000000LL;
}

/// Whether t can be added (false for NaN too).
inline bool inRange(double t) { return std::fabs(t) < kTermLimit; }

/// Adds t to the sum held in acc[0] (hi) and acc[1] (lo). Requires inRange(t).
inline void add(std::int64_t* acc, double t) {
  const std::int64_t hi = roundToInteger(t * kHiUnit);
  const double rest = t - static_cast<double>(hi) * (1.0 / kHiUnit);  // exact, |rest| <= 2^-21
  acc[0] += hi;
  acc[1] += roundToInteger(rest * kLoUnit);
}

/// Adds n integers (the pairs of exact sums) element-wise over every process
/// that holds a share of them, leaving the result on each (an MPI
/// all-reduce; the colloid MD takes one when the near solvent is shared).
using SumReduction = std::function<void(std::int64_t* values, std::size_t n)>;

/// The sum held in acc[0], acc[1] as a double.
inline double value(const std::int64_t* acc) {
  return static_cast<double>(acc[0]) * (1.0 / kHiUnit) + static_cast<double>(acc[1]) * (1.0 / kLoUnit);
}

}  // namespace clogsim::exact
