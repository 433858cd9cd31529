// Tests of hwsim::approx: Remez minimax, Chebyshev interpolation, error
// measurement, and the thesis's coefficient sets (Table 3.1, 1/sqrt(2+z), h(r)).
#include "blocks/numerics/approx.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace ax = hwsim::approx;

namespace {

double exp_f(double x) { return std::exp(x); }
double acos_f(double x) { return std::acos(x); }

/// Independent check of alternation: scans the weighted error of `a` on a
/// fine grid, takes the largest |error| of each run of constant sign, and
/// returns those (signed), in order.
std::vector<double> run_extrema(double (*f)(double), const std::vector<double>& a, double lo, double hi,
                                bool relative) {
  const int N = 200001;
  std::vector<double> out;
  double cur = 0;
  int sign = 0;
  for (int i = 0; i < N; ++i) {
    const double x = i == N - 1 ? hi : lo + (hi - lo) * i / (N - 1);
    double p = 0;
    for (std::size_t k = a.size(); k-- > 0;) p = p * x + a[k];
    double e = p - f(x);
    if (relative) e /= std::fabs(f(x));
    const int s = e < 0 ? -1 : 1;
    if (s != sign) {
      if (sign != 0) out.push_back(cur);
      sign = s;
      cur = e;
    } else if (std::fabs(e) > std::fabs(cur)) {
      cur = e;
    }
  }
  out.push_back(cur);
  return out;
}

void check_equioscillation(double (*f)(double), double lo, double hi, int d, ax::ErrorKind kind) {
  const auto r = ax::remez(f, lo, hi, d, kind);
  CHECK(r.converged);
  const auto ext = run_extrema(f, r.a, lo, hi, kind == ax::ErrorKind::relative);
  REQUIRE(ext.size() == static_cast<std::size_t>(d + 2));
  double mx = 0, mn = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ext.size(); ++i) {
    if (i > 0) CHECK((ext[i] < 0) != (ext[i - 1] < 0)); // alternating
    mx = std::max(mx, std::fabs(ext[i]));
    mn = std::min(mn, std::fabs(ext[i]));
  }
  CHECK(mx - mn <= 0.01 * mx); // equal magnitude within 1 %
  CHECK(r.levelled_error == doctest::Approx(mx).epsilon(1e-6));
}

} // namespace

TEST_CASE("eval_poly evaluates a0 + a1 x + a2 x^2 + ... by Horner") {
  CHECK(ax::eval_poly({}, 3.0) == 0.0);
  CHECK(ax::eval_poly({2.0}, 3.0) == 2.0);
  CHECK(ax::eval_poly({1.0, -2.0, 0.5}, 3.0) == doctest::Approx(1 - 6 + 4.5));
  CHECK(ax::eval_poly({0.707, -0.341, 0.193, -0.059}, 0.5) ==
        doctest::Approx(0.707 - 0.341 * 0.5 + 0.193 * 0.25 - 0.059 * 0.125));
}

TEST_CASE("Remez minimax error equioscillates at d+2 alternating extrema of equal magnitude") {
  SUBCASE("exp on [0,1], degree 3, absolute") { check_equioscillation(exp_f, 0.0, 1.0, 3, ax::ErrorKind::absolute); }
  SUBCASE("exp on [0,1], degree 4, relative") { check_equioscillation(exp_f, 0.0, 1.0, 4, ax::ErrorKind::relative); }
  SUBCASE("arccos on [0.75,0.9], degree 2, relative") {
    check_equioscillation(acos_f, 0.75, 0.9, 2, ax::ErrorKind::relative);
  }
  SUBCASE("arccos on [0.96,1], degree 2, absolute (square-root singularity at 1)") {
    check_equioscillation(acos_f, 0.96, 1.0, 2, ax::ErrorKind::absolute);
  }
  SUBCASE("1/sqrt(2+z) on [sqrt2,2], degree 2, relative") {
    check_equioscillation(ax::inv_sqrt_2pz, std::numbers::sqrt2, 2.0, 2, ax::ErrorKind::relative);
  }
}

TEST_CASE("A minimax fit of a polynomial of degree at most d reproduces it to 1e-12") {
  // 3 + x − 0.5x² + 0.25x³ is positive on [−1, 2], so relative error applies too.
  const auto f = [](double x) { return 3 + x - 0.5 * x * x + 0.25 * x * x * x; };
  const std::vector<double> want{3, 1, -0.5, 0.25, 0};
  for (const auto kind : {ax::ErrorKind::absolute, ax::ErrorKind::relative}) {
    for (int d = 3; d <= 4; ++d) {
      const auto a = ax::minimax_fit(f, -1.0, 2.0, d, kind);
      REQUIRE(a.size() == static_cast<std::size_t>(d + 1));
      for (int k = 0; k <= d; ++k)
        CHECK(std::fabs(a[static_cast<std::size_t>(k)] - want[static_cast<std::size_t>(k)]) < 1e-12);
    }
  }
  // A straight line fitted with degree 1 on an interval away from 0.
  const auto a =
      ax::minimax_fit([](double x) { return 0.64 - 0.07 * x; }, std::numbers::sqrt2, 2.0, 1, ax::ErrorKind::absolute);
  CHECK(std::fabs(a[0] - 0.64) < 1e-12);
  CHECK(std::fabs(a[1] + 0.07) < 1e-12);
}

TEST_CASE("The linear minimax of e^x on [0,1] has the analytically derived error") {
  // p(x) = a + b x, r(x) = e^x − p(x) is convex, so the alternation points are
  // 0, ξ, 1 with r(0) = r(1) = E and r(ξ) = −E, r'(ξ) = 0:
  //   r(0) = r(1):  1 − a = e − a − b       ⇒ b = e − 1
  //   r'(ξ) = 0:    e^ξ = b                 ⇒ ξ = ln(e − 1)
  //   r(0) = −r(ξ): 1 − a = −(e − 1 − a − (e − 1) ln(e − 1))
  //                 ⇒ a = (e − (e − 1) ln(e − 1)) / 2        ≈ 0.894067
  //   E = 1 − a = (2 − e + (e − 1) ln(e − 1)) / 2             ≈ 0.105933
  // (The form "(e − 1 − (e − 1) ln(e − 1))/2" ≈ 0.394 is not the error; the
  // derivation above gives E = 1 − e/2 + (e − 1) ln(e − 1)/2.)
  const double e = std::numbers::e;
  const double b = e - 1, xi = std::log(e - 1);
  const double a = (e - (e - 1) * std::log(e - 1)) / 2;
  const double E = (2 - e + (e - 1) * std::log(e - 1)) / 2;
  CHECK(E == doctest::Approx(0.105933).epsilon(1e-5));
  // The three conditions hold for the derived values themselves.
  CHECK(std::exp(0.0) - a == doctest::Approx(E));
  CHECK(std::exp(1.0) - a - b == doctest::Approx(E));
  CHECK(std::exp(xi) - a - b * xi == doctest::Approx(-E));

  const auto r = ax::remez(exp_f, 0.0, 1.0, 1, ax::ErrorKind::absolute);
  CHECK(r.converged);
  REQUIRE(r.a.size() == 2);
  CHECK(r.a[0] == doctest::Approx(a).epsilon(1e-10));
  CHECK(r.a[1] == doctest::Approx(b).epsilon(1e-10));
  CHECK(r.levelled_error == doctest::Approx(E).epsilon(1e-10));
  const auto s = ax::measure(exp_f, r.a, 0.0, 1.0);
  CHECK(s.max_abs == doctest::Approx(E).epsilon(1e-9));
}

TEST_CASE("chebyshev_fit interpolates f exactly at its Chebyshev nodes") {
  for (int d = 0; d <= 4; ++d) {
    const double lo = 0.5, hi = 2.0;
    const auto nodes = ax::chebyshev_nodes(lo, hi, d + 1);
    REQUIRE(nodes.size() == static_cast<std::size_t>(d + 1));
    const auto a = ax::chebyshev_fit(exp_f, lo, hi, d);
    REQUIRE(a.size() == static_cast<std::size_t>(d + 1));
    for (int k = 0; k <= d; ++k) {
      // The nodes are the zeros of T_{d+1}: (lo+hi)/2 − (hi−lo)/2 · cos((2k+1)π/(2(d+1))).
      const double x = (lo + hi) / 2 - (hi - lo) / 2 * std::cos((2 * k + 1) * std::numbers::pi / (2 * (d + 1)));
      CHECK(nodes[static_cast<std::size_t>(k)] == doctest::Approx(x).epsilon(1e-15));
      CHECK(ax::eval_poly(a, x) == doctest::Approx(std::exp(x)).epsilon(1e-13));
    }
  }
  // And on a thesis interval with large power-basis coefficients.
  const auto a = ax::chebyshev_fit(acos_f, 0.9, 0.96, 2);
  for (const double x : ax::chebyshev_nodes(0.9, 0.96, 3))
    CHECK(ax::eval_poly(a, x) == doctest::Approx(std::acos(x)).epsilon(1e-12));
}

TEST_CASE("measure includes both end points and reports relative error as infinite where f is zero") {
  // p = 0.1 against arccos on [0.96, 1]: worst absolute error at the left end
  // (arccos 0.96 ≈ 0.2838), infinite relative error at x = 1.
  const auto s = ax::measure(acos_f, {0.1}, 0.96, 1.0, 1001);
  CHECK(s.at_abs == 0.96);
  CHECK(s.max_abs == doctest::Approx(std::acos(0.96) - 0.1));
  CHECK(std::isinf(s.max_rel));
  CHECK(s.at_rel == 1.0);
  // p = x against x² on [0, 2]: worst at the right end point.
  const auto t = ax::measure([](double x) { return x * x; }, {0.0, 1.0}, 0.0, 2.0, 7);
  CHECK(t.at_abs == 2.0);
  CHECK(t.max_abs == doctest::Approx(2.0));
  CHECK_THROWS_AS(ax::measure(acos_f, {0.1}, 0.0, 1.0, 1), std::invalid_argument);
}

TEST_CASE("Relative minimax refuses an interval where f vanishes and bad arguments are rejected") {
  CHECK_THROWS_AS(ax::remez(acos_f, 0.96, 1.0, 2, ax::ErrorKind::relative), std::domain_error);
  CHECK_THROWS_AS(ax::minimax_fit(exp_f, 0.0, 1.0, 5, ax::ErrorKind::absolute), std::invalid_argument);
  CHECK_THROWS_AS(ax::chebyshev_fit(exp_f, 1.0, 1.0, 2), std::invalid_argument);
}

TEST_CASE("Remez copes with symmetric problems whose first reference forces a zero levelled error") {
  // |x| on [−1, 1]: the minimax constant is 1/2 and the minimax quadratic
  // 1/8 + x² (error 1/8); the end-point reference alone gives E = 0.
  const auto abs_f = [](double x) { return std::fabs(x); };
  const auto r0 = ax::remez(abs_f, -1.0, 1.0, 0, ax::ErrorKind::absolute);
  CHECK(r0.converged);
  CHECK(r0.a[0] == doctest::Approx(0.5));
  const auto r4 = ax::remez(abs_f, -1.0, 1.0, 4, ax::ErrorKind::absolute);
  CHECK(r4.converged);
  CHECK(ax::measure(abs_f, r4.a, -1.0, 1.0).max_abs <
        ax::measure(abs_f, ax::chebyshev_fit(abs_f, -1.0, 1.0, 4), -1.0, 1.0).max_abs);
  const auto r2 = ax::remez(abs_f, -1.0, 1.0, 2, ax::ErrorKind::absolute);
  CHECK(r2.levelled_error == doctest::Approx(0.125));
}

TEST_CASE("Table 3.1 holds the five rows exactly as printed") {
  const auto rows = ax::table31_printed();
  REQUIRE(rows.size() == 5);
  CHECK(rows[0].lo == 0.0);
  CHECK(rows[0].hi == 0.5);
  CHECK(rows[2].v2 == 2.154);
  CHECK(rows[3].v2 == 15.47);
  CHECK(rows[4].lo == 0.96);
  CHECK(rows[4].hi == 1.0);
  CHECK(rows[4].v1 == -33.838);
  CHECK(rows[4].v3 == -40.535);
}

TEST_CASE("Rows 1 to 4 of Table 3.1 fit arccos best as a0 + a1 x + a2 x^2 in the printed order") {
  const auto an = ax::analyse_table31();
  REQUIRE(an.size() == 5);
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    const auto& row = an[static_cast<std::size_t>(i)];
    const auto& best = row.orders[static_cast<std::size_t>(row.best)];
    CHECK(best.perm == std::array<int, 3>{0, 1, 2});
    CHECK(best.a == std::vector<double>{row.row.v1, row.row.v2, row.row.v3});

    // Independent bound, by hand: sample the printed polynomial against
    // std::acos at K points; between samples |e| can grow by at most L·h/2,
    // with L ≥ max |e'| ≤ max |a1 + 2 a2 x| + max 1/sqrt(1 − x²).
    const double lo = row.row.lo, hi = row.row.hi;
    const double a0 = row.row.v1, a1 = row.row.v2, a2 = row.row.v3;
    const auto err = [&](double x) { return std::fabs(a0 + a1 * x + a2 * x * x - std::acos(x)); };
    const int K = 4001;
    double sampled = 0;
    for (int k = 0; k < K; ++k) sampled = std::max(sampled, err(lo + (hi - lo) * k / (K - 1)));
    const double L = std::max(std::fabs(a1 + 2 * a2 * lo), std::fabs(a1 + 2 * a2 * hi)) + 1 / std::sqrt(1 - hi * hi);
    const double bound = sampled + L * (hi - lo) / (K - 1) / 2;
    CHECK(best.err.max_abs <= bound);
    CHECK(best.err.max_abs >= sampled * (1 - 1e-12));
    // The ends and the midpoint are lower bounds too.
    for (const double x : {lo, (lo + hi) / 2, hi}) CHECK(best.err.max_abs >= err(x) * (1 - 1e-12));
    CHECK(bound < 2.5e-3); // a fit: error of the order of the printed rounding
    // Every other order is far off.
    for (int k = 0; k < 6; ++k)
      if (k != row.best) CHECK(row.orders[static_cast<std::size_t>(k)].err.max_abs > 0.05);
    CHECK_FALSE(row.not_a_fit);
    // The thesis's method: Chebyshev-node interpolation, rounded to 1e-3.
    CHECK(row.printed_is_rounded_chebyshev);
  }
}

TEST_CASE("Table 3.1 misses its 0.2 % claim on rows 3 to 5 and row 5 is not a fit") {
  const auto an = ax::analyse_table31();
  REQUIRE(an.size() == 5);
  CHECK_FALSE(an[0].exceeds_claim);
  CHECK_FALSE(an[1].exceeds_claim);
  CHECK(an[2].exceeds_claim);
  CHECK(an[3].exceeds_claim);
  CHECK(an[4].exceeds_claim);
  CHECK(an[4].not_a_fit);
  CHECK_FALSE(an[4].printed_is_rounded_chebyshev);
  // Row 5 in its best order is off by ≈ 0.17 rad at x = 1 (printed value 0.174).
  const auto& b5 = an[4].orders[static_cast<std::size_t>(an[4].best)];
  CHECK(b5.err.max_abs == doctest::Approx(-33.838 + 74.547 - 40.535).epsilon(1e-9));
  CHECK(b5.err.at_abs == 1.0);
}

TEST_CASE("Fitted arccos quadratics meet 0.2 % relative error on the four intervals away from 1") {
  const auto rows = ax::fitted_arccos_rows();
  REQUIRE(rows.size() == 5);
  const auto an = ax::analyse_table31();
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    const auto& s = rows[static_cast<std::size_t>(i)];
    CHECK(s.source == "minimax rel");
    CHECK(s.a.size() == 3);
    CHECK(s.err.max_rel < 0.002);
    // Better (relative) than the printed row.
    CHECK(s.err.max_rel < an[static_cast<std::size_t>(i)]
                              .orders[static_cast<std::size_t>(an[static_cast<std::size_t>(i)].best)]
                              .err.max_rel);
  }
  // [0.96, 1]: arccos(1) = 0, so this one is minimax absolute.
  const auto& last = rows[4];
  CHECK(last.source == "minimax abs");
  CHECK(std::isinf(last.err.max_rel));
  CHECK(last.err.max_abs == doctest::Approx(an[4].fitted_abs));
  CHECK(last.err.max_abs < 0.02);
}

TEST_CASE("The printed 1/sqrt(2+z) and h(r) sets are Chebyshev interpolants rounded to three decimals") {
  const auto inv = ax::inv_sqrt_sets();
  const auto h = ax::h_sets();
  CHECK(ax::find_set(inv, "thesis-1").a == ax::find_set(inv, "chebyshev-1-r3").a);
  CHECK(ax::find_set(inv, "thesis-2").a == ax::find_set(inv, "chebyshev-2-r3").a);
  CHECK(ax::find_set(h, "thesis-3").a == ax::find_set(h, "chebyshev-3-r3").a);
  CHECK_THROWS_AS((void)ax::find_set(h, "no such set"), std::out_of_range);

  // The thesis's error claims are those of the unrounded interpolants (to the
  // claims' printed precision); the rounding to 1e−3 destroys them.
  const auto& c2 = ax::find_set(inv, "chebyshev-2");
  CHECK(c2.err.max_abs == doctest::Approx(2e-5).epsilon(0.1));
  CHECK(c2.err.max_rel == doctest::Approx(0.00004).epsilon(0.01));
  CHECK(ax::find_set(inv, "thesis-2").err.max_abs > 40 * 2e-5);
  const auto& c3 = ax::find_set(h, "chebyshev-3");
  CHECK(c3.err.max_abs == doctest::Approx(3.8e-4).epsilon(0.02));
  CHECK(c3.err.max_rel == doctest::Approx(0.00054).epsilon(0.01));
  CHECK(ax::find_set(h, "thesis-3").err.max_abs > 1.5 * 3.8e-4);
}

TEST_CASE("Minimax sets are no worse than the Chebyshev interpolant in the error they minimise") {
  for (const auto& sets : {ax::inv_sqrt_sets(), ax::h_sets()}) {
    for (const auto& s : sets) {
      if (s.source != "minimax abs" && s.source != "minimax rel") continue;
      CAPTURE(s.name);
      const std::size_t d = s.a.size() - 1;
      const auto& c = ax::find_set(sets, "chebyshev-" + std::to_string(d));
      if (s.source == "minimax abs") CHECK(s.err.max_abs <= c.err.max_abs);
      else CHECK(s.err.max_rel <= c.err.max_rel);
    }
  }
  // Degree 1 on [√2, 2] cannot reach the claimed 5e−4 absolute: the minimax
  // error is ≈ (hi−lo)²/16 · f''(mid) ≈ 6.1e−4.
  CHECK(ax::find_set(ax::inv_sqrt_sets(), "minimax-abs-1").err.max_abs > 5e-4);
}
