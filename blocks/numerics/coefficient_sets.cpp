// hwsim::approx — the thesis's coefficient sets (Table 3.1, 1/sqrt(2+z),
// h(r)) and the fits beside them.
//
// Numbers found (std::acos / exact f against the polynomial on 100001
// uniform points of the interval, ends included; "rel" = |p − f|/|f|):
//
// Table 3.1 (arccos x ≈ a0 + a1 x + a2 x²), all 6 orders tried per row.
// In every row the best order is the printed one, a0 = v1, a1 = v2, a2 = v3
// (the header's "A B C" is really "C B A"); every other order is off by
// ≥ 0.058 rad (rows 1–4) or ≥ 0.43 rad (row 5).
//   row  interval     best max abs (at x)     best max rel (at x)   verdict
//   1    [0, 0.5]     1.154e-3 (0.3818)       0.0981 % (0.3871)     meets 0.2 %
//   2    [0.5, 0.75]  1.057e-3 (0.6893)       0.1309 % (0.6931)     meets 0.2 %
//   3    [0.75, 0.9]  1.931e-3 (0.8649)       0.3698 % (0.8684)     exceeds 0.2 %
//   4    [0.9, 0.96]  1.196e-3 (0.96)         0.4215 % (0.96)       exceeds 0.2 %
//   5    [0.96, 1]    0.1740   (1)            inf (x = 1)           NOT A FIT
// Rows 1–4 are exactly the Chebyshev-node interpolants of arccos rounded to
// three decimals (unrounded: [1.57000, −0.971599, −0.143747],
// [1.43946, −0.446669, −0.677451], [0.454482, 2.15441, −2.39673],
// [−5.52945, 15.4701, −9.80623]; their own errors 1.066e-3/0.102 %,
// 6.60e-4/0.091 %, 1.071e-3/0.237 %, 6.81e-4/0.240 % — so rows 3 and 4 miss
// 0.2 % even before rounding). Row 5 is neither that interpolant
// ([−79.5715, 168.597, −88.9771], abs 0.0488) nor any other fit: it lies
// 0.086–0.094 above arccos on [0.96, 0.99] and 0.174 above at x = 1, 9× the
// minimax quadratic's 0.0191 — worse than any Chebyshev-node interpolant
// plus coefficient rounding could be ((1 + 5/3)·0.0191 + 1.5e-3 = 0.053).
//
// Fitted arccos quadratics (fitted_arccos_rows):
//   [0, 0.5]     minimax rel  [1.56967418, −0.966445134, −0.154023842]  abs 1.122e-3  rel 0.0714 %
//   [0.5, 0.75]  minimax rel  [1.42897092, −0.412448362, −0.704801683]  abs 6.51e-4   rel 0.0622 %
//   [0.75, 0.9]  minimax rel  [0.351904562, 2.40398816, −2.54792056]    abs 1.044e-3  rel 0.1444 %
//   [0.9, 0.96]  minimax rel  [−6.04446673, 16.5781329, −10.4018351]    abs 6.60e-4   rel 0.1464 %
//   [0.96, 1]    minimax abs  [−174.324613, 362.34646, −188.002728]     abs 0.01912   rel inf
// (minimax abs for comparison: 9.15e-4, 5.38e-4, 8.18e-4, 5.20e-4, 0.0191.)
// Choice on [0.96, 1]: arccos(1) = 0, so relative error is unbounded for any
// polynomial with p(1) ≠ 0, and for p(1) = 0 it tends to 100 % as x → 1
// (arccos x ~ sqrt(2(1 − x)) falls faster than (1 − x)·q(x)); no polynomial
// in x meets any relative bound there, so the fit is minimax absolute
// (equioscillating ±0.0191 rad, extremes at 0.96 and 1). The 0.2 % claim
// cannot hold on the last interval for any coefficients.
//
// 1/sqrt(2+z) on [√2, 2]              a0..ad                               max abs     max rel
//   thesis-1  (printed)               [0.64, −0.07]                        1.126e-3    0.2169 %
//   chebyshev-1 (unrounded)           [0.639805198, −0.070188476]          6.52e-4     0.1205 %
//   minimax-abs-1                     [0.640040939, −0.0703261419]         6.11e-4     0.1223 %
//   minimax-rel-1                     [0.639899761, −0.0702435354]         6.36e-4     0.1175 %
//   best-abs-1-r3 (1e-3 lattice)      [0.638, −0.069]                      8.53e-4     0.165 %
//   thesis-2  (printed)               [0.681, −0.119, 0.014]               1.000e-3    0.2000 %
//   chebyshev-2 (unrounded)           [0.680756224, −0.118810664, 0.0142209734]  2.158e-5  0.00399 %
//   minimax-abs-2                     [0.680849766, −0.118921801, 0.0142534991]  2.016e-5  0.00403 %
//   minimax-rel-2                     [0.680796345, −0.118858294, 0.0142349022]  2.096e-5  0.00387 %
//   best-abs-2-r3 (1e-3 lattice)      [0.68, −0.118, 0.014]                7.33e-5     0.0135 %
// Claims C1 (abs ≤ 5e-4, rel ≤ 0.12 %) and C2 (abs ≤ 2e-5, rel 0.004 %):
// the printed sets meet neither (C1: 2.3×/1.8× over; C2: 50× over — the
// rounding to 1e-3 costs everything). The printed sets are the Chebyshev
// interpolants rounded; the claims are those interpolants' unrounded errors
// to the claims' precision (0.1205 % ≈ 0.12 %, 2.16e-5 ≈ 2e-5, 0.0040 %),
// except C1's abs 5e-4, which no line reaches (minimax 6.11e-4 ≈
// (hi − lo)²/16·f''(mid)). No three-decimal set meets C1 or C2.
//
// h(r) = 1/sqrt(2(1+r)) on [0, 1]     a0..ad                               max abs     max rel
//   chebyshev-2 (unrounded)           [0.70456751, −0.30568726, 0.102505557]            2.539e-3  0.3591 %
//   minimax-abs-2                     [0.705190045, −0.310336969, 0.10706366]           1.917e-3  0.3833 %
//   minimax-rel-2                     [0.704852776, −0.307689846, 0.104430893]          2.254e-3  0.3188 %
//   best-abs-2-r3 (1e-3 lattice)      [0.705, −0.308, 0.104]                            2.107e-3  0.378 %
//   thesis-3  (printed)               [0.707, −0.341, 0.193, −0.059]                    6.15e-4   0.0932 %
//   chebyshev-3 (unrounded)           [0.706722245, −0.340910909, 0.192541206, −0.0585587787]  3.845e-4  0.0544 %
//   minimax-abs-3                     [0.706818541, −0.342553232, 0.196821775, −0.0613753244]  2.882e-4  0.0577 %
//   minimax-rel-3                     [0.706768073, −0.341655632, 0.194440137, −0.0597920803]  3.387e-4  0.0479 %
//   best-abs-3-r3 (1e-3 lattice)      [0.707, −0.343, 0.196, −0.06]                     4.06e-4   0.0667 %
// Claim C4 (deg 2: abs ≤ 0.002, rel ≤ 0.36 %; coefficients illegible): the
// Chebyshev interpolant has rel 0.359 % (matches) but abs 2.54e-3; minimax abs
// meets the abs claim (1.92e-3) but not rel (0.383 %), minimax rel the rel
// claim (0.319 %) but not abs (2.25e-3). Claim C5 (deg 3: abs ≤ 3.8e-4, rel ≤
// 0.054 %): the printed set misses both (6.15e-4, 0.093 %); it is the
// Chebyshev interpolant rounded, whose unrounded errors are the claim
// (3.845e-4, 0.0544 %); minimax-rel-3 meets both (3.39e-4, 0.048 %).
//
// Minimax by Remez (remez()): well-conditioned Chebyshev basis on the mapped
// interval, long double solve, extremum search on 40000 grid points plus the
// reference, multi-point exchange, golden-section refinement. All fits above
// converge in 2–4 iterations to a spread < 1e-9 of the extrema.

#include "blocks/numerics/approx.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace hwsim::approx {

namespace {
/// Rounded to three decimals, as the thesis prints its coefficients.
double round3(double v) { return std::round(v * 1000.0) / 1000.0; }
} // namespace

// --- Table 3.1 ---------------------------------------------------------------

namespace {
double acos_f(double x) { return std::acos(x); }
} // namespace

std::vector<Table31Row> table31_printed() {
  return {
      {0.0, 0.5, 1.57, -0.972, -0.144},   {0.5, 0.75, 1.439, -0.447, -0.677},    {0.75, 0.9, 0.454, 2.154, -2.397},
      {0.9, 0.96, -5.529, 15.47, -9.806}, {0.96, 1.0, -33.838, 74.547, -40.535},
  };
}

std::string Table31Order::label() const {
  return fmt::format("a0=v{} a1=v{} a2=v{}", perm[0] + 1, perm[1] + 1, perm[2] + 1);
}

std::vector<Table31Analysis> analyse_table31() {
  std::vector<Table31Analysis> out;
  for (const Table31Row& row : table31_printed()) {
    Table31Analysis an;
    an.row = row;
    const std::array<double, 3> v{row.v1, row.v2, row.v3};
    std::array<int, 3> p{0, 1, 2};
    int k = 0;
    do {
      Table31Order& o = an.orders[static_cast<std::size_t>(k)];
      o.perm = p;
      o.a = {v[static_cast<std::size_t>(p[0])], v[static_cast<std::size_t>(p[1])], v[static_cast<std::size_t>(p[2])]};
      o.err = measure(acos_f, o.a, row.lo, row.hi);
      if (o.err.max_abs < an.orders[static_cast<std::size_t>(an.best)].err.max_abs) an.best = k;
      ++k;
    } while (std::next_permutation(p.begin(), p.end()));
    const Table31Order& b = an.orders[static_cast<std::size_t>(an.best)];
    an.fitted_abs =
        measure(acos_f, minimax_fit(acos_f, row.lo, row.hi, 2, ErrorKind::absolute), row.lo, row.hi).max_abs;
    an.chebyshev = chebyshev_fit(acos_f, row.lo, row.hi, 2);
    an.chebyshev_err = measure(acos_f, an.chebyshev, row.lo, row.hi);
    an.printed_is_rounded_chebyshev = true;
    for (std::size_t i = 0; i < 3; ++i)
      if (std::fabs(b.a[i] - round3(an.chebyshev[i])) > 1e-9) an.printed_is_rounded_chebyshev = false;
    an.exceeds_claim = !(b.err.max_rel <= 0.002);
    constexpr double kLebesgue3 = 5.0 / 3.0;
    an.not_a_fit = b.err.max_abs > (1 + kLebesgue3) * an.fitted_abs + 5e-4 * (1 + row.hi + row.hi * row.hi);
    an.note = fmt::format("best {}: max abs {:.4g} at x={:.4g}, max rel {:.4g} % at x={:.4g} (minimax abs "
                          "quadratic: {:.3g}; Chebyshev interpolant: abs {:.4g}, rel {:.4g} %){}{}{}",
                          b.label(), b.err.max_abs, b.err.at_abs, 100 * b.err.max_rel, b.err.at_rel, an.fitted_abs,
                          an.chebyshev_err.max_abs, 100 * an.chebyshev_err.max_rel,
                          an.printed_is_rounded_chebyshev ? "; printed = Chebyshev interpolant rounded to 1e-3" : "",
                          an.exceeds_claim ? "; exceeds the claimed 0.2 %" : "",
                          an.not_a_fit ? "; NOT A FIT in any order" : "");
    out.push_back(std::move(an));
  }
  return out;
}

std::vector<CoeffSet> fitted_arccos_rows() {
  std::vector<CoeffSet> out;
  for (const Table31Row& row : table31_printed()) {
    // arccos > 0 on [lo, hi] unless hi = 1.
    const bool positive = std::acos(row.hi) > 0.0;
    const ErrorKind kind = positive ? ErrorKind::relative : ErrorKind::absolute;
    CoeffSet s;
    s.name = fmt::format("arccos [{}, {}]", row.lo, row.hi);
    s.lo = row.lo;
    s.hi = row.hi;
    s.a = minimax_fit(acos_f, row.lo, row.hi, 2, kind);
    s.source = positive ? "minimax rel" : "minimax abs";
    s.err = measure(acos_f, s.a, row.lo, row.hi);
    s.claimed_rel = 0.002;
    out.push_back(std::move(s));
  }
  return out;
}

// --- 1/sqrt(2+z) and h(r) ----------------------------------------------------

double inv_sqrt_2pz(double z) { return 1.0 / std::sqrt(2.0 + z); }
double h_of_r(double r) { return 1.0 / std::sqrt(2.0 * (1.0 + r)); }

namespace {

CoeffSet make_set(const Func& f, std::string name, double lo, double hi, std::vector<double> a, std::string source,
                  std::optional<double> cabs, std::optional<double> crel) {
  CoeffSet s;
  s.name = std::move(name);
  s.lo = lo;
  s.hi = hi;
  s.a = std::move(a);
  s.source = std::move(source);
  s.err = measure(f, s.a, lo, hi);
  s.claimed_abs = cabs;
  s.claimed_rel = crel;
  return s;
}

/// The best set on the 1e−3 lattice (max abs error, 2001 samples) within ±3
/// steps of each coefficient of `a` rounded.
std::vector<double> best_on_lattice(const Func& f, double lo, double hi, const std::vector<double>& a) {
  const int d = static_cast<int>(a.size()) - 1;
  std::vector<double> base = a, cand(a.size()), bestc;
  for (double& v : base) v = round3(v);
  double best = std::numeric_limits<double>::infinity();
  int combos = 1;
  for (int i = 0; i <= d; ++i) combos *= 7;
  for (int k = 0; k < combos; ++k) {
    int r = k;
    for (int i = 0; i <= d; ++i) {
      cand[static_cast<std::size_t>(i)] = round3(base[static_cast<std::size_t>(i)] + 0.001 * (r % 7 - 3));
      r /= 7;
    }
    const double m = measure(f, cand, lo, hi, 2001).max_abs;
    if (m < best) {
      best = m;
      bestc = cand;
    }
  }
  return bestc;
}

/// Sets of degree d: the Chebyshev interpolant (the thesis's method) and it
/// rounded to 1e−3, minimax abs and rel, minimax abs rounded to 1e−3, and the
/// best 1e−3-lattice set for abs error.
void add_fitted(std::vector<CoeffSet>& out, const Func& f, double lo, double hi, int d, std::optional<double> cabs,
                std::optional<double> crel) {
  const auto cheb = chebyshev_fit(f, lo, hi, d);
  const auto abs_fit = minimax_fit(f, lo, hi, d, ErrorKind::absolute);
  const auto rel_fit = minimax_fit(f, lo, hi, d, ErrorKind::relative);
  auto rounded = [](std::vector<double> a) {
    for (double& v : a) v = round3(v);
    return a;
  };
  out.push_back(make_set(f, fmt::format("chebyshev-{}", d), lo, hi, cheb, "chebyshev interpolation", cabs, crel));
  out.push_back(make_set(f, fmt::format("chebyshev-{}-r3", d), lo, hi, rounded(cheb),
                         "chebyshev interpolation, rounded to 1e-3", cabs, crel));
  out.push_back(make_set(f, fmt::format("minimax-abs-{}", d), lo, hi, abs_fit, "minimax abs", cabs, crel));
  out.push_back(make_set(f, fmt::format("minimax-rel-{}", d), lo, hi, rel_fit, "minimax rel", cabs, crel));
  out.push_back(make_set(f, fmt::format("minimax-abs-{}-r3", d), lo, hi, rounded(abs_fit),
                         "minimax abs, rounded to 1e-3", cabs, crel));
  out.push_back(make_set(f, fmt::format("best-abs-{}-r3", d), lo, hi, best_on_lattice(f, lo, hi, abs_fit),
                         "best abs on the 1e-3 lattice", cabs, crel));
}

} // namespace

std::vector<CoeffSet> inv_sqrt_sets() {
  const double lo = std::numbers::sqrt2, hi = 2.0;
  std::vector<CoeffSet> out;
  out.push_back(make_set(inv_sqrt_2pz, "thesis-1", lo, hi, {0.64, -0.07}, "thesis (printed)", 5e-4, 0.0012));
  out.push_back(make_set(inv_sqrt_2pz, "thesis-2", lo, hi, {0.681, -0.119, 0.014}, "thesis (printed)", 2e-5, 0.00004));
  add_fitted(out, inv_sqrt_2pz, lo, hi, 1, 5e-4, 0.0012);
  add_fitted(out, inv_sqrt_2pz, lo, hi, 2, 2e-5, 0.00004);
  return out;
}

std::vector<CoeffSet> h_sets() {
  const double lo = 0.0, hi = 1.0;
  std::vector<CoeffSet> out;
  out.push_back(
      make_set(h_of_r, "thesis-3", lo, hi, {0.707, -0.341, 0.193, -0.059}, "thesis (printed)", 3.8e-4, 0.00054));
  add_fitted(out, h_of_r, lo, hi, 2, 0.002, 0.0036);
  add_fitted(out, h_of_r, lo, hi, 3, 3.8e-4, 0.00054);
  return out;
}

const CoeffSet& find_set(const std::vector<CoeffSet>& sets, const std::string& name) {
  for (const CoeffSet& s : sets)
    if (s.name == name) return s;
  throw std::out_of_range("approx: no coefficient set named " + name);
}

} // namespace hwsim::approx
