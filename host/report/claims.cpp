// The claims table (SPEC.md §6): each claim measured and judged. Error
// claims by dense sweeps of the formulas in double and of the schematics at
// their default formats; the speed claims from CPU timings
// (claims_speed.cpp); the worked example recomputed; the Fig. 4.9 triangle
// rendered with each method (claims_images.cpp, or the hardware renderer).
//
// Verdicts: "holds" when what the thesis prints meets what it claims;
// "fails" when it does not; "conditional" when it holds only under a stated
// condition (fitted instead of printed coefficients, one baseline of two,
// short spans, chosen colours) — the finding says which.
#include "host/report/claims.hpp"

#include "blocks/numerics/approx.hpp"
#include "host/cli/cli_support.hpp"
#include "host/render/scene.hpp"
#include "host/cli/sweep_core.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace hwsim::claims {

namespace {

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
std::string pct(double v) { return std::isfinite(v) ? fmt::format("{:.3g} %", 100 * v) : "unbounded"; }
std::string sci(double v) { return fmt::format("{:.3g}", v); }

std::string poly_text(const std::vector<double>& a, const char* var) {
  std::string s;
  for (std::size_t i = a.size(); i-- > 0;) {
    const double c = a[i];
    std::string term = fmt::format("{:.6g}", std::fabs(c));
    if (i >= 1) term += var;
    if (i >= 2) term += fmt::format("^{}", i);
    s += s.empty() ? (c < 0 ? "−" + term : term) : (c < 0 ? " − " : " + ") + term;
  }
  return s;
}

bool meets(const ErrorMax& e, double cabs, double crel) { return e.max_abs <= cabs && e.max_rel <= crel; }

/// A coefficient set measured in double and, where the schematic takes it, in hardware.
struct SetResult {
  approx::CoeffSet set;
  ErrorMax dbl;
  std::optional<ErrorMax> hw;
  std::string hw_params;
};

SetResult measure_set(const approx::CoeffSet& set, const approx::Func& f, const std::string& schematic,
                      const std::string& in, const std::string& out, int samples) {
  SetResult r{set, poly_error(f, set.a, set.lo, set.hi, samples), std::nullopt, ""};
  if (!schematic.empty()) {
    r.hw_params = "coeffs=" + set.name;
    r.hw = schematic_error(schematic, {r.hw_params}, in, out, set.lo, set.hi, samples);
  }
  return r;
}

json set_json(const SetResult& r, const std::string& schematic) {
  json j{{"name", r.set.name}, {"source", r.set.source}, {"coefficients", r.set.a}};
  j.update(error_json(r.dbl));
  if (r.hw) {
    j["schematic"] = {{"id", schematic}, {"params", r.hw_params + " frac_bits=16"}};
    j["schematic"].update(error_json(*r.hw));
  }
  return j;
}

std::string hw_text(const SetResult& r, const std::string& schematic) {
  return r.hw ? fmt::format("; {} at 16 fraction bits: abs {}, rel {}", schematic, sci(r.hw->max_abs), pct(r.hw->max_rel))
              : "";
}

/// Weighted minimax quadratic by Lawson's iteration on a grid: the smallest
/// max over x of |p − f| / min(cabs, crel·|f|). ≤ 1 means one quadratic
/// meets both claims at once.
std::pair<std::vector<double>, double> both_claims_fit(const approx::Func& f, double lo, double hi, int d, double cabs,
                                                       double crel) {
  const int n = 2001;
  std::vector<double> x(n), fx(n), w(n), u(n, 1.0 / n);
  for (int i = 0; i < n; ++i) {
    x[i] = lo + (hi - lo) * i / (n - 1);
    fx[i] = f(x[i]);
    w[i] = 1.0 / std::min(cabs, crel * std::fabs(fx[i]));
  }
  const int k = d + 1;
  std::vector<double> best;
  double best_err = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 400; ++it) {
    // Weighted least squares Σ u_i w_i² (p(x_i) − f_i)², normal equations in
    // the powers of t = (x − lo)/(hi − lo) ∈ [0, 1].
    std::vector<double> A(static_cast<std::size_t>(k * k), 0.0), b(static_cast<std::size_t>(k), 0.0);
    for (int i = 0; i < n; ++i) {
      const double t = (x[i] - lo) / (hi - lo), c = u[i] * w[i] * w[i];
      std::vector<double> pw(static_cast<std::size_t>(k), 1.0);
      for (int j = 1; j < k; ++j) pw[j] = pw[j - 1] * t;
      for (int r = 0; r < k; ++r) {
        b[r] += c * pw[r] * fx[i];
        for (int s = 0; s < k; ++s) A[r * k + s] += c * pw[r] * pw[s];
      }
    }
    for (int col = 0; col < k; ++col) // Gaussian elimination (SPD, no pivoting needed)
      for (int r = col + 1; r < k; ++r) {
        const double m = A[r * k + col] / A[col * k + col];
        for (int s = col; s < k; ++s) A[r * k + s] -= m * A[col * k + s];
        b[r] -= m * b[col];
      }
    std::vector<double> ct(static_cast<std::size_t>(k));
    for (int r = k - 1; r >= 0; --r) {
      double s = b[r];
      for (int c = r + 1; c < k; ++c) s -= A[r * k + c] * ct[c];
      ct[r] = s / A[r * k + r];
    }
    double sum = 0, emax = 0;
    std::vector<double> e(n);
    for (int i = 0; i < n; ++i) {
      const double t = (x[i] - lo) / (hi - lo);
      double p = 0;
      for (int j = k; j-- > 0;) p = p * t + ct[j];
      e[i] = std::fabs(p - fx[i]) * w[i];
      emax = std::max(emax, e[i]);
      sum += u[i] * e[i];
    }
    if (emax < best_err) {
      best_err = emax;
      // Back to powers of x: t = (x − lo)/(hi − lo).
      std::vector<double> a(static_cast<std::size_t>(k), 0.0), pw{1.0};
      const double s = 1 / (hi - lo), o = -lo / (hi - lo);
      for (int j = 0; j < k; ++j) {
        for (std::size_t q = 0; q < pw.size(); ++q) a[q] += ct[j] * pw[q];
        std::vector<double> next(pw.size() + 1, 0.0);
        for (std::size_t q = 0; q < pw.size(); ++q) {
          next[q] += o * pw[q];
          next[q + 1] += s * pw[q];
        }
        pw = next;
      }
      best = a;
    }
    for (int i = 0; i < n; ++i) u[i] = u[i] * e[i] / sum;
  }
  return {best, best_err};
}

const Ratio* find_ratio(const std::vector<Ratio>& rs, const std::string& w, const std::string& b, const std::string& m) {
  for (const Ratio& r : rs)
    if (r.workload == w && r.baseline == b && r.method == m) return &r;
  return nullptr;
}

json speed_measured(const SpeedResults& sp, const std::vector<Ratio>& rs, const std::string& w,
                    const std::string& method, const std::vector<std::string>& baselines) {
  json j;
  const Ratio* main = find_ratio(rs, w, baselines[0], method);
  j["ratio"] = main ? num(main->ratio) : json(nullptr);
  j["workload"] = w;
  j["method_kernel"] = method;
  json others = json::object();
  for (const std::string& b : baselines)
    if (const Ratio* r = find_ratio(rs, w, b, method)) others[b] = r->ratio;
  j["ratio_vs"] = others;
  json ns = json::object();
  for (const Timing& t : sp.timings)
    if (t.workload == w) ns[t.kernel] = t.ns_per_item;
  j["ns_per_item"] = ns;
  j["source"] = sp.source;
  if (!sp.file.empty()) j["file"] = sp.file;
  j["compiler"] = sp.compiler;
  j["flags"] = sp.flags;
  return j;
}

std::string spans_text(const std::string& w) {
  const auto& s = workload(w);
  double m = 0, ang = 0;
  for (const auto& x : s) {
    m += x.m;
    ang += std::acos(std::clamp(cpu::dot(x.na, x.nb), -1.0f, 1.0f)) * 180 / std::numbers::pi;
  }
  return fmt::format("{} spans, mean {:.1f} pixels, mean end-normal angle {:.2f}°", s.size(), m / s.size(),
                     ang / s.size());
}

/// Timings on a shared machine scatter by several per cent from run to run,
/// so a ratio within 10 % of the claim counts as reproducing it. Against
/// both baselines: holds; against std::sqrt only (the thesis's "traditional
/// way"): conditional.
constexpr double kSpeedTolerance = 0.9;
Verdict speed_verdict(double vs_sqrt, double vs_rsqrt, double claimed) {
  const double bar = kSpeedTolerance * claimed;
  if (vs_sqrt >= bar && vs_rsqrt >= bar) return Verdict::holds;
  if (vs_sqrt >= bar || vs_rsqrt >= bar) return Verdict::conditional;
  return Verdict::fails;
}

// --------------------------------------------------------------- the claims

// The fitted sets (Remez fits and lattice searches), made once per process.
const std::vector<approx::CoeffSet>& inv_sqrt_sets() {
  static const std::vector<approx::CoeffSet> s = approx::inv_sqrt_sets();
  return s;
}
const std::vector<approx::CoeffSet>& h_sets() {
  static const std::vector<approx::CoeffSet> s = approx::h_sets();
  return s;
}

Claim c1_c2(const Options& o, int degree) {
  const auto& sets = inv_sqrt_sets();
  const double cabs = degree == 1 ? 5e-4 : 2e-5, crel = degree == 1 ? 0.0012 : 0.00004;
  const std::string d = std::to_string(degree);
  const SetResult printed = measure_set(approx::find_set(sets, "thesis-" + d), approx::inv_sqrt_2pz, "fig2_5", "z", "y", o.samples);
  std::vector<SetResult> fitted;
  for (const char* n : {"chebyshev-", "minimax-abs-", "minimax-rel-", "best-abs-"})
    fitted.push_back(measure_set(approx::find_set(sets, n + d + (std::string(n) == "best-abs-" ? "-r3" : "")),
                                 approx::inv_sqrt_2pz, "fig2_5", "z", "y", o.samples));
  Claim c;
  c.id = degree == 1 ? "C1" : "C2";
  c.where = "§2.1";
  c.claimed = degree == 1 ? "1/sqrt(2+z) ≈ −0.07z + 0.64 on [√2, 2]: max abs error ≤ 5·10⁻⁴, rel ≤ 0.12 %"
                          : "1/sqrt(2+z) ≈ 0.014z² − 0.119z + 0.681 on [√2, 2]: max abs error ≤ 2·10⁻⁵, rel ≤ 0.004 %";
  c.method = fmt::format("printed coefficients against 1/sqrt(2+z) in double on {} uniform points of [√2, 2], "
                         "and the fig2_5 schematic (16 fraction bits) on the same points rounded to its s3.19 input; "
                         "fitted sets beside them", o.samples);
  c.measured = {{"max_abs", num(printed.dbl.max_abs)}, {"max_rel", num(printed.dbl.max_rel)},
                {"printed", set_json(printed, "fig2_5")}};
  for (const auto& f : fitted) c.measured["fitted"].push_back(set_json(f, "fig2_5"));
  const bool ok = meets(printed.dbl, cabs, crel);
  bool any_fit = false;
  for (const auto& f : fitted) any_fit |= meets(f.dbl, cabs, crel);
  c.verdict = ok ? Verdict::holds : Verdict::fails;
  const SetResult& cheb = fitted[0];
  const SetResult& mm = fitted[1];
  c.finding = fmt::format(
      "printed {}: abs {}, rel {} (claimed {}, {}){}. Unrounded Chebyshev interpolant {}: abs {}, rel {}; "
      "minimax abs: abs {}, rel {}{}. {}",
      poly_text(printed.set.a, "z"), sci(printed.dbl.max_abs), pct(printed.dbl.max_rel), sci(cabs), pct(crel),
      hw_text(printed, "fig2_5"), poly_text(cheb.set.a, "z"), sci(cheb.dbl.max_abs), pct(cheb.dbl.max_rel),
      sci(mm.dbl.max_abs), pct(mm.dbl.max_rel), hw_text(mm, "fig2_5"),
      any_fit ? "A fitted set meets the claim: it is the unrounded fit's error; rounding to three decimals costs it."
              : "No polynomial of this degree meets both bounds: the minimax error is above the claimed one.");
  return c;
}

Claim c4(const Options& o, const std::vector<Ratio>& rs, const SpeedResults& sp) {
  const auto& sets = h_sets();
  std::vector<SetResult> fitted;
  for (const char* n : {"chebyshev-2", "minimax-abs-2", "minimax-rel-2"})
    fitted.push_back(measure_set(approx::find_set(sets, n), approx::h_of_r, "h", "r", "h", o.samples));
  const auto [both, both_w] = both_claims_fit(approx::h_of_r, 0.0, 1.0, 2, 0.002, 0.0036);
  const ErrorMax both_err = poly_error(approx::h_of_r, both, 0.0, 1.0, o.samples);
  const Ratio* r = find_ratio(rs, "teapot", "centre_sqrt", "centre_poly");
  const double ratio = r ? r->ratio : 0;
  Claim c;
  c.id = "C4";
  c.where = "§2.2";
  c.claimed = "second-order h(r) = 1/sqrt(2(1+r)) on [0, 1]: abs ≤ 0.002, rel ≤ 0.36 %; "
              "the centre normal computed more than 2.5× faster";
  c.method = fmt::format("the thesis's coefficients are illegible: fitted quadratics (Chebyshev interpolation, the "
                         "thesis's method; minimax abs and rel; a weighted minimax against both bounds) against h "
                         "in double on {} points and through the h schematic (16 fraction bits); speed: the span "
                         "centre normal h(N_l·N_p)(N_l + N_p) against (N_l + N_p)/|N_l + N_p| on the CPU over {}",
                         o.samples, spans_text("teapot"));
  c.measured = speed_measured(sp, rs, "teapot", "centre_poly", {"centre_sqrt"});
  c.measured["max_abs"] = num(fitted[0].dbl.max_abs);
  c.measured["max_rel"] = num(fitted[0].dbl.max_rel);
  for (const auto& f : fitted) c.measured["fitted"].push_back(set_json(f, "h"));
  c.measured["fitted"].push_back({{"name", "both-bounds-2"},
                                  {"source", "weighted minimax against min(0.002, 0.0036·h)"},
                                  {"coefficients", both}});
  c.measured["fitted"].back().update(error_json(both_err));
  const bool err_ok = meets(both_err, 0.002, 0.0036);
  const bool speed_ok = ratio >= kSpeedTolerance * 2.5;
  c.verdict = speed_ok ? (err_ok ? Verdict::conditional : Verdict::fails) : Verdict::fails;
  c.finding = fmt::format(
      "no coefficients printed. Chebyshev interpolant: abs {}, rel {}; minimax abs: abs {}, rel {}; minimax rel: "
      "abs {}, rel {}. One quadratic meeting both bounds {} (weighted fit: abs {}, rel {}). Centre normal on the "
      "CPU: {:.2f}× faster (claimed > 2.5×).",
      sci(fitted[0].dbl.max_abs), pct(fitted[0].dbl.max_rel), sci(fitted[1].dbl.max_abs), pct(fitted[1].dbl.max_rel),
      sci(fitted[2].dbl.max_abs), pct(fitted[2].dbl.max_rel), err_ok ? "exists" : "does not exist",
      sci(both_err.max_abs), pct(both_err.max_rel), ratio);
  return c;
}

Claim c5(const Options& o) {
  const auto& sets = h_sets();
  const SetResult printed = measure_set(approx::find_set(sets, "thesis-3"), approx::h_of_r, "h", "r", "h", o.samples);
  std::vector<SetResult> fitted;
  for (const char* n : {"chebyshev-3", "minimax-abs-3", "minimax-rel-3"})
    fitted.push_back(measure_set(approx::find_set(sets, n), approx::h_of_r, "h", "r", "h", o.samples));
  Claim c;
  c.id = "C5";
  c.where = "§2.2";
  c.claimed = "h(r) ≈ −0.059r³ + 0.193r² − 0.341r + 0.707 on [0, 1]: abs ≤ 3.8·10⁻⁴, rel ≤ 0.054 %";
  c.method = fmt::format("printed coefficients against h(r) = 1/sqrt(2(1+r)) in double on {} points of [0, 1] and "
                         "through the h schematic (16 fraction bits, s2.16 input); fitted sets beside them",
                         o.samples);
  c.measured = {{"max_abs", num(printed.dbl.max_abs)}, {"max_rel", num(printed.dbl.max_rel)},
                {"printed", set_json(printed, "h")}};
  for (const auto& f : fitted) c.measured["fitted"].push_back(set_json(f, "h"));
  c.verdict = meets(printed.dbl, 3.8e-4, 0.00054) ? Verdict::holds : Verdict::fails;
  c.finding = fmt::format("printed: abs {}, rel {}{} (claimed 3.8e-4, 0.054 %). The claim is the unrounded "
                          "Chebyshev interpolant's error (abs {}, rel {}); minimax rel meets both (abs {}, rel {}){}.",
                          sci(printed.dbl.max_abs), pct(printed.dbl.max_rel), hw_text(printed, "h"),
                          sci(fitted[0].dbl.max_abs), pct(fitted[0].dbl.max_rel), sci(fitted[2].dbl.max_abs),
                          pct(fitted[2].dbl.max_rel), hw_text(fitted[2], "h"));
  return c;
}

Claim c3(const std::vector<Ratio>& rs, const SpeedResults& sp) {
  const Ratio* a = find_ratio(rs, "pow2", "lerp_sqrt", "bisect");
  const Ratio* b = find_ratio(rs, "pow2", "lerp_rsqrt", "bisect");
  const double ra = a ? a->ratio : 0, rb = b ? b->ratio : 0;
  const KernelAccuracy acc = kernel_accuracy("bisect", "pow2");
  Claim c;
  c.id = "C3";
  c.where = "§2.1";
  c.claimed = "bisection with the second-order polynomial computes a vector 2.4× faster than v/|v|";
  c.method = "CPU, single precision: every pixel normal of a span by binary angle division (one y = thesis-2 "
             "polynomial per level, (a + b)·y per pixel) against linear interpolation + v/|v| (std::sqrt and a "
             "division; and a fast reciprocal square root), over " + spans_text("pow2") +
             " (the teapot's spans with m − 1 moved to a power of two, which pure bisection needs); a ratio within "
             "10 % of the claim counts as reproducing it (run-to-run scatter)";
  c.measured = speed_measured(sp, rs, "pow2", "bisect", {"lerp_sqrt", "lerp_rsqrt"});
  c.measured["max_angle_deg"] = acc.max_angle_slerp_deg;
  c.measured["max_length_err"] = acc.max_len_err;
  c.verdict = speed_verdict(ra, rb, 2.4);
  c.finding = fmt::format("{:.2f}× against std::sqrt, {:.2f}× against the fast rsqrt (claimed 2.4×); the normals "
                          "are off the great circle by ≤ {:.3g}° and their length by ≤ {:.2g} (the polynomial's "
                          "error compounds over the levels).",
                          ra, rb, acc.max_angle_slerp_deg, acc.max_len_err);
  return c;
}

Claim c6(const std::vector<Ratio>& rs, const SpeedResults& sp) {
  const Ratio* a = find_ratio(rs, "triangle", "lerp_sqrt", "quad_fwd");
  const Ratio* b = find_ratio(rs, "triangle", "lerp_rsqrt", "quad_fwd");
  const Ratio* d = find_ratio(rs, "triangle", "lerp_sqrt", "quad_direct");
  const Ratio* t = find_ratio(rs, "teapot", "lerp_sqrt", "quad_fwd");
  const double ra = a ? a->ratio : 0, rb = b ? b->ratio : 0;
  const KernelAccuracy acc = kernel_accuracy("quad_fwd", "triangle");
  Claim c;
  c.id = "C6";
  c.where = "§2.2";
  c.claimed = "forward differences compute the normals of a typical triangle 3.6× faster than the traditional approach";
  c.method = "CPU, single precision: per span the set-up (h by the thesis's cubic, G, P, Q, W₀, 2GΔt²), then "
             "N += W, W += 2GΔt² per pixel, against linear interpolation + v/|v|, over the Fig. 4.9 triangle (" +
             spans_text("triangle") + "); also direct evaluation, and the teapot's spans";
  c.measured = speed_measured(sp, rs, "triangle", "quad_fwd", {"lerp_sqrt", "lerp_rsqrt"});
  c.measured["ratio_direct"] = d ? num(d->ratio) : json(nullptr);
  c.measured["ratio_teapot"] = t ? num(t->ratio) : json(nullptr);
  c.measured["max_angle_deg"] = acc.max_angle_lerp_deg;
  c.measured["max_length_err"] = acc.max_len_err;
  c.verdict = speed_verdict(ra, rb, 3.6);
  c.finding = fmt::format("{:.2f}× against std::sqrt, {:.2f}× against the fast rsqrt (claimed 3.6×); direct "
                          "evaluation {:.2f}×; on the teapot's short spans {:.2f}×.",
                          ra, rb, d ? d->ratio : 0.0, t ? t->ratio : 0.0);
  return c;
}

Claim c7(const std::vector<Ratio>& rs, const SpeedResults& sp) {
  const Ratio* a = find_ratio(rs, "triangle", "lerp_sqrt", "angular");
  const Ratio* b = find_ratio(rs, "triangle", "lerp_rsqrt", "angular");
  const Ratio* t = find_ratio(rs, "teapot", "lerp_sqrt", "angular");
  const double ra = a ? a->ratio : 0, rb = b ? b->ratio : 0;
  const KernelAccuracy acc = kernel_accuracy("angular", "triangle");
  Claim c;
  c.id = "C7";
  c.where = "§3.3";
  c.claimed = "spherical-angular interpolation computes normals 1.7× faster for a mid-size triangle";
  c.method = "CPU, single precision: per span acos, cos and two sines for N(1), then N(t+1) = 2cos θ·N(t) − N(t−1) "
             "per pixel, against linear interpolation + v/|v|, over the Fig. 4.9 triangle (" +
             spans_text("triangle") + "); also the teapot's spans";
  c.measured = speed_measured(sp, rs, "triangle", "angular", {"lerp_sqrt", "lerp_rsqrt"});
  c.measured["ratio_teapot"] = t ? num(t->ratio) : json(nullptr);
  c.measured["max_angle_slerp_deg"] = acc.max_angle_slerp_deg;
  c.verdict = speed_verdict(ra, rb, 1.7);
  c.finding = fmt::format("{:.2f}× against std::sqrt, {:.2f}× against the fast rsqrt (claimed 1.7×); on the "
                          "teapot's short spans {:.2f}× (the per-span acos/sin/cos weighs more); drift off the "
                          "slerp ≤ {:.2g}° in single precision.",
                          ra, rb, t ? t->ratio : 0.0, acc.max_angle_slerp_deg);
  return c;
}

Claim c8(const Options& o) {
  const auto rows = approx::table31_printed();
  const auto fitted = approx::fitted_arccos_rows();
  const approx::Func acos_f = [](double x) { return std::acos(x); };
  Claim c;
  c.id = "C8";
  c.where = "§3.2";
  c.claimed = "arccos x by the piecewise quadratic of Table 3.1 on [0, 1]: relative error ≤ 0.2 %";
  c.method = fmt::format("each row's printed values as a0 + a1·x + a2·x² in print order (the order that fits; the "
                         "other five are tried too) against std::acos on {} points of its interval; the fig3_3 "
                         "schematic (16 fraction bits, coeffs=thesis and coeffs=fitted) on the same points; "
                         "minimax fits beside them; relative errors where arccos x ≥ 2⁻¹⁶, one LSB of the output "
                         "word (below it a relative error measures the word: at x = 1 arccos x is 0)",
                         o.samples);
  json iv = json::array(), fit_iv = json::array(), hw_iv = json::array(), hwf_iv = json::array();
  ErrorMax all;
  int failing = 0;
  std::string rows_text;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::array<double, 3> v{r.v1, r.v2, r.v3};
    std::array<int, 3> p{0, 1, 2};
    ErrorMax best;
    best.max_abs = std::numeric_limits<double>::infinity();
    std::array<int, 3> best_p = p;
    do {
      const ErrorMax e = poly_error(acos_f, {v[p[0]], v[p[1]], v[p[2]]}, r.lo, r.hi, o.samples);
      if (e.max_abs < best.max_abs) {
        best = e;
        best_p = p;
      }
    } while (std::next_permutation(p.begin(), p.end()));
    const ErrorMax fe = poly_error(acos_f, fitted[i].a, r.lo, r.hi, o.samples);
    const ErrorMax hw = schematic_error("fig3_3", {"coeffs=thesis"}, "x", "y", r.lo, r.hi, o.samples);
    const ErrorMax hwf = schematic_error("fig3_3", {"coeffs=fitted"}, "x", "y", r.lo, r.hi, o.samples);
    const auto interval = [&](const ErrorMax& e) {
      json j{{"lo", r.lo}, {"hi", r.hi}};
      j.update(error_json(e));
      return j;
    };
    iv.push_back(interval(best));
    fit_iv.push_back(interval(fe));
    fit_iv.back()["coefficients"] = fitted[i].a;
    fit_iv.back()["source"] = fitted[i].source;
    hw_iv.push_back(interval(hw));
    hwf_iv.push_back(interval(hwf));
    all.max_abs = std::max(all.max_abs, best.max_abs);
    if (!(all.max_rel >= best.max_rel)) all.max_rel = best.max_rel;
    all.rel_skipped += best.rel_skipped;
    if (!(best.max_rel <= 0.002)) ++failing;
    rows_text += fmt::format("{}[{}, {}] {}{}", i ? "; " : "", r.lo, r.hi, pct(best.max_rel),
                             best_p == std::array<int, 3>{0, 1, 2} ? "" : " (not in print order)");
  }
  c.measured = {{"max_abs", num(all.max_abs)},
                {"max_rel", num(all.max_rel)},
                {"rel_skipped", all.rel_skipped},
                {"intervals", iv},
                {"fitted", {{"intervals", fit_iv}}},
                {"schematic", {{"id", "fig3_3"}, {"thesis", {{"intervals", hw_iv}}}, {"fitted", {{"intervals", hwf_iv}}}}}};
  c.verdict = failing == 0 ? Verdict::holds : failing < static_cast<int>(rows.size()) ? Verdict::conditional : Verdict::fails;
  // The last interval is not a fit: no verdict better than "fails" while it stays.
  if (!(iv.back()["max_abs"].is_number() && iv.back()["max_abs"].get<double>() < 0.01)) c.verdict = Verdict::fails;
  c.finding = fmt::format("max relative error by interval: {}. Row [0.96, 1] is off by {} rad at x = 1 (the "
                          "minimax quadratic there: {}); arccos 1 = 0, so no polynomial bounds the relative error "
                          "on the last interval. Fitted minimax rows 1–4: {}, {}, {}, {}.",
                          rows_text, sci(iv.back()["max_abs"].get<double>()),
                          sci(fit_iv.back()["max_abs"].get<double>()), pct(fit_iv[0]["max_rel"].get<double>()),
                          pct(fit_iv[1]["max_rel"].get<double>()), pct(fit_iv[2]["max_rel"].get<double>()),
                          pct(fit_iv[3]["max_rel"].get<double>()));
  return c;
}

Claim c9() {
  const WorkedExample p = worked_example(false), e = worked_example(true);
  Claim c;
  c.id = "C9";
  c.where = "§4.1";
  c.claimed = "worked Phong example (N = (0,0,1), L = (0.577,0.577,0.577), V = (0,0,1), ka 0.1, kd 0.7, ks 0.5, "
              "Ia 0.2, Id 0.8, Is 1, n = 10): ambient 0.02, diffuse 0.323, specular 0.5 × 0.003 = 0.0015, total 0.3445";
  c.method = "recomputed in double: R = 2(N·L)N − L, specular ks·Is·(R·V)^n, with L as printed and with the exact "
             "unit (1,1,1)/√3";
  c.measured = {{"ambient", p.ambient},   {"diffuse", p.diffuse}, {"specular", p.specular}, {"total", p.total},
                {"r_dot_v", p.r_dot_v},   {"power", p.power},
                {"exact_l", {{"ambient", e.ambient}, {"diffuse", e.diffuse}, {"specular", e.specular}, {"total", e.total}, {"power", e.power}}},
                {"thesis", {{"ambient", 0.02}, {"diffuse", 0.323}, {"specular", 0.0015}, {"total", 0.3445}, {"power", 0.003}}}};
  c.verdict = std::fabs(p.total - 0.3445) <= 5e-5 ? Verdict::holds : Verdict::fails;
  c.finding = fmt::format("0.577^10 = {:.5f}, not 0.003, so specular = {:.5f} and total = {:.5f} (thesis 0.3445, "
                          "off by {:.2g}); with the exact unit L: R·V = {:.5f}, specular {:.5f}, total {:.5f}.",
                          p.power, p.specular, p.total, p.total - 0.3445, e.r_dot_v, e.specular, e.total);
  return c;
}

std::vector<ImageResult> triangle_images(const std::string& scene_name, const Options& o) {
  const render::Scene scene = render::load_scene(scene_name);
  const render::Frame ref = render_reference(scene, o.threads);
  std::vector<ImageResult> out;
  for (const MethodSpec& m : image_methods()) {
    std::optional<render::Image> img;
    std::string source = "formulas in double";
    if (o.renderer) {
      img = o.renderer(scene, m);
      if (img) source = "hardware";
    }
    if (!img) img = render_formulas(scene, m, o.threads).image;
    out.push_back({m, source, render::compare(ref.image, *img, &ref.coverage)});
  }
  return out;
}

json images_json(const std::vector<ImageResult>& rs) {
  json a = json::array();
  for (const ImageResult& r : rs)
    a.push_back({{"method", r.method.label()},
                 {"source", r.source},
                 {"mnse", num(r.metrics.overall.mnse)},
                 {"mnse_skipped", r.metrics.overall.mnse_skipped},
                 {"nmse", num(r.metrics.overall.nmse)},
                 {"psnr", num(r.metrics.overall.psnr)},
                 {"max_abs", r.metrics.overall.max_abs}});
  return a;
}

Claim c10(const Options& o, std::vector<ImageResult>& keep) {
  keep = triangle_images("thesis-triangle", o);
  const auto n50 = triangle_images("thesis-triangle-n50", o);
  Claim c;
  c.id = "C10";
  c.where = "§4.1";
  c.claimed = "Fig. 4.9 triangle (n = 100): MNSE 0.005535 between the method's image and the reference";
  const bool hw = std::any_of(keep.begin(), keep.end(), [](const ImageResult& r) { return r.source == "hardware"; });
  c.method = std::string("scenes thesis-triangle (n = 100) and thesis-triangle-n50 at 400×200: the figure's "
                         "vertices, normals and light; colours chosen (illegible in the figure): diffuse (0.75, 0.3, "
                         "0.2), white light and highlight, ka = 0, kd = ks = 1 as the thesis's calcColor; viewer "
                         "along +z. Reference: exact Blinn–Phong, normals interpolated linearly and normalised. Each "
                         "method's image ") +
             (hw ? "from the simulated Fig. 4.10 subsystem (hwsim render's pipeline, distant viewer; the angular "
                   "method holds L and H at each span's centre, as it must with this point light), its formulas in "
                   "double where the hardware refuses a scene"
                 : "from its formulas in double (hwsim claims --formulas; the simulated hardware otherwise)") +
             "; MNSE as the thesis prints it (terms with I = Ī skipped), over the covered pixels";
  // The printed formula divides each pixel's error by (I − Ī)², which makes
  // it large wherever a pixel is near the mean; the usual NMSE is a ratio of
  // sums. Both are reported, and the method closest to 0.005535 in either.
  struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    void add(double v) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  } mnse, nmse;
  std::string closest, worst;
  double closest_d = std::numeric_limits<double>::infinity(), worst_v = -1;
  for (const ImageResult& r : keep) {
    if (r.method.label() == "baseline+blinn") continue;
    if (std::isfinite(r.metrics.overall.nmse) && r.metrics.overall.nmse > worst_v) {
      worst_v = r.metrics.overall.nmse;
      worst = fmt::format("{} ({}: NMSE {:.3g}, max {} levels)", r.method.label(), r.source, worst_v,
                          r.metrics.overall.max_abs);
    }
    mnse.add(r.metrics.overall.mnse);
    nmse.add(r.metrics.overall.nmse);
    for (const auto& [name, v] : {std::pair<const char*, double>{"MNSE", r.metrics.overall.mnse},
                                  std::pair<const char*, double>{"NMSE", r.metrics.overall.nmse}}) {
      if (!std::isfinite(v) || v <= 0) continue;
      const double d = std::fabs(std::log(v / 0.005535));
      if (d < closest_d) {
        closest_d = d;
        closest = fmt::format("{} of {} = {:.4g}", name, r.method.label(), v);
      }
    }
  }
  c.measured = {{"mnse_min", num(mnse.lo)}, {"mnse_max", num(mnse.hi)}, {"nmse_min", num(nmse.lo)}, {"worst", worst},
                {"nmse_max", num(nmse.hi)}, {"closest", closest}, {"methods", images_json(keep)},
                {"n50", images_json(n50)}, {"source", hw ? "hardware where available" : "formulas in double"}};
  c.verdict = Verdict::conditional;
  c.finding = fmt::format("the printed MNSE ranges {:.3g} … {:.3g} over the methods, the usual NMSE {:.3g} … {:.3g} "
                          "(closest to 0.005535: {}). The printed per-pixel formula is dominated by pixels near the "
                          "mean, so the thesis's small value looks like the ratio-of-sums NMSE; the number depends on "
                          "the colours and viewer, which the figure does not give, and on the method the panel shows: "
                          "reproducible in order of magnitude at best. Largest error: {}.",
                          mnse.lo, mnse.hi, nmse.lo, nmse.hi, closest, worst);
  return c;
}

Claim c11(const Options& o, const std::vector<Ratio>& rs, const SpeedResults& sp) {
  const Ratio* bis = find_ratio(rs, "pow2", "lerp_sqrt", "bisect");
  const Ratio* bisr = find_ratio(rs, "pow2", "lerp_rsqrt", "bisect");
  const Ratio* fwd = find_ratio(rs, "teapot", "lerp_sqrt", "quad_fwd");
  const Ratio* fwdr = find_ratio(rs, "teapot", "lerp_rsqrt", "quad_fwd");
  const KernelAccuracy ab = kernel_accuracy("bisect", "pow2"), aq = kernel_accuracy("quad_fwd", "teapot");
  // "Insignificant": under what moves an 8-bit diffuse term by one level,
  // |ΔN| < 1/255·½ → angle < 0.11° and | |N| − 1 | < 2⁻⁹.
  constexpr double kAngle = 0.11, kLength = 1.0 / 512;
  json hw = json::array();
  std::string hw_text_all;
  for (const auto& [id, params] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"fig2_7", {}}, {"fig2_9a", {"coeffs=thesis-3"}}, {"baseline_norm", {}}}) {
    if (!schematics::find(id)) continue;
    host::RunOptions run;
    run.id = id;
    const auto v = host::sweep_variant(run, params, id, o.span_samples, 1, {}, nullptr);
    const auto& st = v.outputs.front();
    hw.push_back({{"id", id}, {"samples", v.runs}, {"max_angle_deg", st.max_angle_deg}, {"max_length_err", st.max_len_err},
                  {"clocks_per_pixel", v.results ? double(v.clocks) / double(v.results) : 0.0}});
    hw_text_all += fmt::format("{}{} {:.3g}° / {:.2g}", hw_text_all.empty() ? "" : ", ", id, st.max_angle_deg, st.max_len_err);
  }
  Claim c;
  c.id = "C11";
  c.where = "abstract";
  c.claimed = "normalisation of interpolated normals 2–2.4× faster \"with insignificant error\"";
  c.method = "the CPU timings of C3 (bisection) and C6 (forward differences, teapot spans) against v/|v|; error of "
             "the same kernels against the exact normalised normal in double; \"insignificant\" read as below one "
             "8-bit level of a diffuse term (angle from the slerp normal < 0.11°, | |N| − 1 | < 2⁻⁹); and the "
             "schematics' own sweeps (max angle / length error against their references, 16 fraction bits); "
             "ratios within 10 % of the claim count as reproducing it";
  c.measured = {{"ratio", bis ? num(bis->ratio) : json(nullptr)},
                {"ratio_bisect_vs_rsqrt", bisr ? num(bisr->ratio) : json(nullptr)},
                {"ratio_fwd", fwd ? num(fwd->ratio) : json(nullptr)},
                {"ratio_fwd_vs_rsqrt", fwdr ? num(fwdr->ratio) : json(nullptr)},
                {"bisect", {{"max_angle_deg", ab.max_angle_slerp_deg}, {"max_angle_lerp_deg", ab.max_angle_lerp_deg},
                            {"max_length_err", ab.max_len_err}}},
                {"quad_fwd", {{"max_angle_deg", aq.max_angle_slerp_deg}, {"max_angle_lerp_deg", aq.max_angle_lerp_deg},
                              {"max_length_err", aq.max_len_err}}},
                {"schematics", hw},
                {"source", sp.source}};
  const double rb = bis ? bis->ratio : 0, rf = fwd ? fwd->ratio : 0;
  const double rbr = bisr ? bisr->ratio : 0, rfr = fwdr ? fwdr->ratio : 0;
  const double bar = kSpeedTolerance * 2;
  const bool fast = rb >= bar && rf >= bar, fast_all = fast && rbr >= bar && rfr >= bar;
  // Both methods aim at the equal-angle (slerp) normal; its difference from
  // the normalised linear one is the interpolation's, not the method's error.
  const bool small_b = ab.max_angle_slerp_deg < kAngle && ab.max_len_err < kLength;
  const bool small_q = aq.max_angle_slerp_deg < kAngle && aq.max_len_err < kLength;
  c.verdict = fast_all && small_b && small_q ? Verdict::holds
              : fast && (small_b || small_q) ? Verdict::conditional
                                             : Verdict::fails;
  c.finding = fmt::format("bisection {:.2f}× ({:.2f}× vs rsqrt), angle {:.2g}°, length error {:.2g}{}; forward "
                          "differences on the teapot's spans {:.2f}× ({:.2f}× vs rsqrt), angle {:.2g}° ({:.2g}° from "
                          "the normalised linear normal), length error {:.2g}{}. Schematics (angle / length): {}. "
                          "The error that matters for a highlight is the length: the specular term scales as |N|^n.",
                          rb, rbr, ab.max_angle_slerp_deg, ab.max_len_err, small_b ? "" : " (above 2⁻⁹: visible)", rf,
                          rfr, aq.max_angle_slerp_deg, aq.max_angle_lerp_deg, aq.max_len_err,
                          small_q ? "" : " (visible)", hw_text_all);
  return c;
}

} // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
  case Verdict::holds: return "holds";
  case Verdict::fails: return "fails";
  case Verdict::conditional: return "conditional";
  }
  return "?";
}

namespace {
/// Folds one point into `e`: |d| always, the relative error only where the
/// reference reaches the floor.
void tally(ErrorMax& e, double x, double got, double ref, double floor) {
  if (!std::isfinite(got) || !std::isfinite(ref)) {
    ++e.no_reference;
    return;
  }
  const double d = std::fabs(got - ref);
  if (d > e.max_abs) e.max_abs = d, e.at_abs = x;
  if (std::fabs(ref) < floor) {
    ++e.rel_skipped;
    return;
  }
  const double r = d / std::fabs(ref);
  if (std::isnan(e.max_rel) || r > e.max_rel) e.max_rel = r, e.at_rel = x;
}
} // namespace

nlohmann::json error_json(const ErrorMax& e) {
  json j{{"max_abs", num(e.max_abs)}, {"max_rel", num(e.max_rel)}, {"rel_skipped", e.rel_skipped}};
  if (std::isnan(e.max_rel))
    j["max_rel_reason"] = fmt::format("the reference is below {:g} at every point", kRelFloor);
  if (e.no_reference) j["no_reference"] = e.no_reference;
  return j;
}

ErrorMax poly_error(const std::function<double(double)>& f, const std::vector<double>& a, double lo, double hi,
                    int samples, double rel_floor) {
  if (samples < 2) throw std::invalid_argument("poly_error: fewer than 2 samples");
  ErrorMax e{0, lo, std::numeric_limits<double>::quiet_NaN(), lo, 0, 0};
  for (int i = 0; i < samples; ++i) {
    const double x = i == samples - 1 ? hi : lo + (hi - lo) * i / (samples - 1);
    double p = 0;
    for (std::size_t k = a.size(); k-- > 0;) p = p * x + a[k];
    tally(e, x, p, f(x), rel_floor);
  }
  return e;
}

std::vector<Sample> schematic_samples(const std::string& id, const std::vector<std::string>& params,
                                      const std::string& in_port, const std::string& out_port, double lo, double hi,
                                      int samples) {
  if (samples < 2) throw std::invalid_argument("schematic_samples: fewer than 2 samples");
  auto inst = host::build(id, host::make_params(params, 0, ""));
  auto& s = *inst.top;
  schematics::Values in;
  host::default_inputs(s, in);
  Format fin;
  double lsb = 0;
  bool found = false;
  for (const auto& p : s.ports()) {
    if (p.input && p.name == in_port) fin = p.format, found = true;
    if (!p.input && p.name == out_port) lsb = p.format.lsb();
  }
  if (!found) throw std::invalid_argument(id + " has no input " + in_port);
  if (lsb == 0) throw std::invalid_argument(id + " has no output " + out_port);
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    const double x0 = i == samples - 1 ? hi : lo + (hi - lo) * i / (samples - 1);
    const double x = fin.to_double(from_double(x0, fin).bits);
    in[in_port] = {x};
    s.run(in);
    out.push_back({x, s.outputs().at(out_port).at(0), s.reference(in).at(out_port).at(0), lsb});
  }
  return out;
}

ErrorMax schematic_error(const std::string& id, const std::vector<std::string>& params, const std::string& in_port,
                         const std::string& out_port, double lo, double hi, int samples) {
  ErrorMax e{0, lo, std::numeric_limits<double>::quiet_NaN(), lo, 0, 0};
  for (const Sample& p : schematic_samples(id, params, in_port, out_port, lo, hi, samples))
    tally(e, p.x, p.hw, p.ref, p.lsb);
  return e;
}

WorkedExample worked_example(bool exact_l) {
  const double l = exact_l ? 1 / std::sqrt(3.0) : 0.577;
  const std::array<double, 3> N{0, 0, 1}, L{l, l, l}, V{0, 0, 1};
  const auto dot = [](const auto& a, const auto& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  WorkedExample w;
  w.n_dot_l = dot(N, L);
  const std::array<double, 3> R{2 * w.n_dot_l * N[0] - L[0], 2 * w.n_dot_l * N[1] - L[1], 2 * w.n_dot_l * N[2] - L[2]};
  w.r_dot_v = dot(R, V);
  w.power = std::pow(std::max(0.0, w.r_dot_v), 10);
  w.ambient = 0.1 * 0.2;
  w.diffuse = 0.7 * 0.8 * std::max(0.0, w.n_dot_l);
  w.specular = 0.5 * 1.0 * w.power;
  w.total = w.ambient + w.diffuse + w.specular;
  return w;
}

Evaluation evaluate(const Options& o) {
  Evaluation ev;
  ev.speed = o.speed ? *o.speed : time_builtin(o.timing_seconds);
  const auto rs = speed_ratios(ev.speed);
  ev.claims.push_back(c1_c2(o, 1));
  ev.claims.push_back(c1_c2(o, 2));
  ev.claims.push_back(c3(rs, ev.speed));
  ev.claims.push_back(c4(o, rs, ev.speed));
  ev.claims.push_back(c5(o));
  ev.claims.push_back(c6(rs, ev.speed));
  ev.claims.push_back(c7(rs, ev.speed));
  ev.claims.push_back(c8(o));
  ev.claims.push_back(c9());
  ev.claims.push_back(c10(o, ev.c10));
  ev.claims.push_back(c11(o, rs, ev.speed));
  return ev;
}

Options make_options(const std::string& bench, int samples, SpeedResults& storage, bool hardware_images) {
  Options o;
  o.samples = samples;
  if (!bench.empty()) {
    storage = read_speed(bench);
    o.speed = &storage;
  }
  if (hardware_images) o.renderer = hardware_renderer(0);
  return o;
}

json claims_json(const std::vector<Claim>& claims) {
  json a = json::array();
  for (const Claim& c : claims)
    a.push_back({{"id", c.id}, {"claimed", c.claimed}, {"measured", c.measured}, {"verdict", verdict_name(c.verdict)},
                 {"method", c.method}});
  return {{"claims", a}};
}

} // namespace hwsim::claims
