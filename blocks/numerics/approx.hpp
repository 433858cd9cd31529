// Floating-point numerics behind the schematics' wired coefficient sets and
// their float references: polynomial fitting (Chebyshev interpolation, Remez
// minimax), error measurement, the thesis's Table 3.1 (piecewise arccos), and
// the coefficient sets of 1/sqrt(2+z) (docs/THESIS.md §3.1) and h(r) (§3.2).
//
// Set-up code, not a hot path: everything is double (long double inside the
// solvers) and std::function is used for the fitted function.
//
// Conventions
//  - A polynomial is its power-basis coefficients a0..ad in the variable of
//    the interval itself (value = a0 + a1·x + … + ad·x^d), the form the
//    hardware evaluates. No shifting or scaling of x is implied.
//  - Relative error is |p(x) − f(x)| / |f(x)|. Where f(x) = 0 it is reported
//    as +infinity (unless p(x) = 0 exactly there too, when it is 0). arccos
//    vanishes at x = 1, so any arccos polynomial measured on an interval
//    containing 1 reports max_rel = +inf unless it is exactly 0 at 1.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hwsim::approx {

using Func = std::function<double(double)>;

/// What a minimax fit minimises: max |p − f|, or max |p − f| / |f|.
enum class ErrorKind : unsigned char { absolute, relative };

/// Horner evaluation of a0 + a1·x + … (empty → 0).
double eval_poly(const std::vector<double>& a, double x);

/// The n Chebyshev nodes (zeros of T_n) mapped to [lo, hi], in increasing order.
std::vector<double> chebyshev_nodes(double lo, double hi, int n);

/// Interpolates f at the d+1 Chebyshev nodes of [lo, hi]; returns a0..ad.
/// Throws std::invalid_argument unless 0 ≤ d ≤ 4 and lo < hi.
std::vector<double> chebyshev_fit(const Func& f, double lo, double hi, int d);

/// The outcome of a Remez exchange.
struct MinimaxResult {
  std::vector<double> a;         ///< a0..ad, power basis in x
  double levelled_error = 0;     ///< |E| of the last reference system solved
  double max_error = 0;          ///< max weighted |error| of `a` on the search grid
  std::vector<double> reference; ///< the last d+2 alternation points
  int iterations = 0;            ///< Remez iterations run in all (over every start)
  bool converged = false;        ///< (max − min)/max of the reference extrema ≤ 1e−9
};

/// Remez exchange for the minimax polynomial of degree d (0..4) on [lo, hi].
/// Starts from the Chebyshev alternation points (and keeps the Chebyshev
/// interpolant as a candidate), searches extrema on a dense grid (20001
/// uniform points plus 20001 end-clustered ones, plus the reference; each
/// extremum refined by a golden-section search), multi-point exchange, at
/// most 100 iterations per start. If a start does not converge (e.g. a
/// symmetric reference forcing E = 0 for an even f), two asymmetric starts
/// follow. Always returns the best candidate seen (smallest max error on the
/// grid), so a failure to converge degrades to the Chebyshev fit at worst.
/// ErrorKind::relative requires f ≠ 0 on the whole grid: otherwise throws
/// std::domain_error (no polynomial bounds relative error at a zero of f
/// unless it vanishes there — fit ErrorKind::absolute instead).
MinimaxResult remez(const Func& f, double lo, double hi, int d, ErrorKind kind);

/// remez(...).a
std::vector<double> minimax_fit(const Func& f, double lo, double hi, int d, ErrorKind kind);

/// Maximum errors of p against f and where they occur.
struct ErrorStats {
  double max_abs = 0; ///< max |p − f|
  double at_abs = 0;  ///< x of max_abs
  double max_rel = 0; ///< max |p − f| / |f|; +inf where f = 0 and p ≠ 0
  double at_rel = 0;  ///< x of max_rel
};

/// Errors of `poly` against f on `samples` (≥ 2) uniformly spaced points of
/// [lo, hi], both end points included (the last point is exactly hi).
ErrorStats measure(const Func& f, const std::vector<double>& poly, double lo, double hi, int samples = 100001);

// --- Table 3.1: piecewise-quadratic arccos (docs/THESIS.md §4.2.3) -------------------

/// One row of Table 3.1 exactly as printed: interval and three values in print order.
struct Table31Row {
  double lo, hi;
  double v1, v2, v3;
};

/// The five rows of Table 3.1 as printed.
std::vector<Table31Row> table31_printed();

/// One assignment of the printed values to a0, a1, a2 of a0 + a1·x + a2·x².
struct Table31Order {
  std::array<int, 3> perm{}; ///< a0 = v[perm[0]], a1 = v[perm[1]], a2 = v[perm[2]] (v indexed 0..2)
  std::vector<double> a;     ///< a0, a1, a2
  ErrorStats err;            ///< against std::acos on the row's interval
  std::string label() const; ///< e.g. "a0=v1 a1=v2 a2=v3"
};

struct Table31Analysis {
  Table31Row row;
  std::array<Table31Order, 6> orders;        ///< all six permutations, lexicographic
  int best = 0;                              ///< index into orders: smallest max_abs
  double fitted_abs = 0;                     ///< max abs error of the minimax-absolute quadratic on the interval
  std::vector<double> chebyshev;             ///< the Chebyshev-node interpolant (the thesis's method), a0..a2
  ErrorStats chebyshev_err;                  ///< its errors, unrounded
  bool printed_is_rounded_chebyshev = false; ///< best order == chebyshev rounded to 1e−3, all three
  bool exceeds_claim = false;                ///< best order's max_rel > 0.2 % (the thesis's claim)
  /// Best order's max_abs > (1 + Λ)·fitted_abs + 5e−4·(1 + hi + hi²): worse than
  /// any Chebyshev-node interpolant can be (Lebesgue constant Λ = 5/3 for 3
  /// nodes) plus the worst cost of rounding each coefficient to 1e−3.
  bool not_a_fit = false;
  std::string note; ///< human-readable verdict
};

/// For each printed row: all six orders measured, the best picked, flags set.
std::vector<Table31Analysis> analyse_table31();

// --- Named coefficient sets --------------------------------------------------

/// A coefficient set with its interval, provenance and measured errors.
struct CoeffSet {
  std::string name;
  double lo = 0, hi = 0;
  std::vector<double> a;             ///< a0..ad
  std::string source;                ///< "thesis (printed)", "minimax abs", "minimax rel",
                                     ///< "minimax abs, rounded to 1e-3", ...
  ErrorStats err;                    ///< measured on [lo, hi] (measure() defaults)
  std::optional<double> claimed_abs; ///< the thesis's claim, where it makes one
  std::optional<double> claimed_rel; ///< as a fraction (0.0012 = 0.12 %)
};

/// Properly fitted arccos quadratics, one per Table 3.1 interval: minimax
/// relative on the four intervals where arccos > 0, minimax absolute on
/// [0.96, 1] (arccos(1) = 0: every polynomial has sup relative error ≥ 100 %
/// there — +inf unless p(1) = 0, and → 1 as x → 1 if p(1) = 0, because
/// arccos x ~ sqrt(2(1 − x)) falls faster than any polynomial vanishing at 1).
std::vector<CoeffSet> fitted_arccos_rows();

/// 1/sqrt(2 + z) on [√2, 2].
double inv_sqrt_2pz(double z);
/// h(r) = 1/sqrt(2(1 + r)) on [0, 1].
double h_of_r(double r);

/// Sets of one function, named by degree d:
///   "chebyshev-d"       Chebyshev-node interpolant (the thesis's method), unrounded
///   "chebyshev-d-r3"    the same rounded to 1e−3 (= the thesis's printed sets)
///   "minimax-abs-d"     Remez, minimax absolute error
///   "minimax-rel-d"     Remez, minimax relative error
///   "minimax-abs-d-r3"  minimax-abs-d rounded to 1e−3
///   "best-abs-d-r3"     the smallest max abs error on the 1e−3 lattice within
///                       ±3 steps of each rounded minimax-abs coefficient
/// claimed_abs / claimed_rel carry the thesis's claim for its polynomial of
/// the same degree, on every set of that degree.

/// 1/sqrt(2+z) on [√2, 2]: "thesis-1" = −0.07z + 0.64 and "thesis-2" =
/// 0.014z² − 0.119z + 0.681 (printed), then the sets above for d = 1, 2.
std::vector<CoeffSet> inv_sqrt_sets();

/// h(r) on [0, 1]: "thesis-3" = −0.059r³ + 0.193r² − 0.341r + 0.707
/// (printed; the second-order one is illegible), then the sets above for
/// d = 2, 3.
std::vector<CoeffSet> h_sets();

/// Finds a set by name; throws std::out_of_range if absent.
const CoeffSet& find_set(const std::vector<CoeffSet>& sets, const std::string& name);

} // namespace hwsim::approx
