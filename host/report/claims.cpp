// The claims table (docs/THESIS.md §6): each claim measured and judged. Error
// claims by dense sweeps of the formulas in double and of the schematics at
// their default formats (here); the timed claims from CPU timings
// (claims_timed.cpp, claims_speed.cpp); the worked example recomputed; the
// Fig. 4.9 triangle rendered with each method (claims_images.cpp, or the
// hardware renderer).
//
// Verdicts: "holds" when what the thesis prints meets what it claims;
// "fails" when it does not; "conditional" when it holds only under a stated
// condition (fitted instead of printed coefficients, one baseline of two,
// short spans, chosen colours) — the finding says which; "inconclusive" when
// a timed claim's repeated runs fall on both sides of it.
#include "host/report/claims_detail.hpp"

#include "host/cli/cli_support.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace hwsim::claims {

namespace detail {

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
  return r.hw ? fmt::format("; {} at 16 fraction bits: abs {}, rel {}", schematic, sci(r.hw->max_abs),
                            pct(r.hw->max_rel))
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
  const SetResult printed =
      measure_set(approx::find_set(sets, "thesis-" + d), approx::inv_sqrt_2pz, "fig2_5", "z", "y", o.samples);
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
                         "fitted sets beside them",
                         o.samples);
  // clang-format off
  c.measured = {{"max_abs", num(printed.dbl.max_abs)}, {"max_rel", num(printed.dbl.max_rel)},
                {"printed", set_json(printed, "fig2_5")}};
  // clang-format on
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
  // clang-format off
  c.measured = {{"max_abs", num(printed.dbl.max_abs)}, {"max_rel", num(printed.dbl.max_rel)},
                {"printed", set_json(printed, "h")}};
  // clang-format on
  for (const auto& f : fitted) c.measured["fitted"].push_back(set_json(f, "h"));
  c.verdict = meets(printed.dbl, 3.8e-4, 0.00054) ? Verdict::holds : Verdict::fails;
  c.finding = fmt::format("printed: abs {}, rel {}{} (claimed 3.8e-4, 0.054 %). The claim is the unrounded "
                          "Chebyshev interpolant's error (abs {}, rel {}); minimax rel meets both (abs {}, rel {}){}.",
                          sci(printed.dbl.max_abs), pct(printed.dbl.max_rel), hw_text(printed, "h"),
                          sci(fitted[0].dbl.max_abs), pct(fitted[0].dbl.max_rel), sci(fitted[2].dbl.max_abs),
                          pct(fitted[2].dbl.max_rel), hw_text(fitted[2], "h"));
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
  // clang-format off
  c.measured = {{"max_abs", num(all.max_abs)},
                {"max_rel", num(all.max_rel)},
                {"rel_skipped", all.rel_skipped},
                {"intervals", iv},
                {"fitted", {{"intervals", fit_iv}}},
                {"schematic", {{"id", "fig3_3"}, {"thesis", {{"intervals", hw_iv}}}, {"fitted", {{"intervals", hwf_iv}}}}}};
  // clang-format on
  c.verdict = failing == 0                              ? Verdict::holds
              : failing < static_cast<int>(rows.size()) ? Verdict::conditional
                                                        : Verdict::fails;
  // The last interval is not a fit: no verdict better than "fails" while it stays.
  if (!(iv.back()["max_abs"].is_number() && iv.back()["max_abs"].get<double>() < 0.01)) c.verdict = Verdict::fails;
  c.finding =
      fmt::format("max relative error by interval: {}. Row [0.96, 1] is off by {} rad at x = 1 (the "
                  "minimax quadratic there: {}); arccos 1 = 0, so no polynomial bounds the relative error "
                  "on the last interval. Fitted minimax rows 1–4: {}, {}, {}, {}.",
                  rows_text, sci(iv.back()["max_abs"].get<double>()), sci(fit_iv.back()["max_abs"].get<double>()),
                  pct(fit_iv[0]["max_rel"].get<double>()), pct(fit_iv[1]["max_rel"].get<double>()),
                  pct(fit_iv[2]["max_rel"].get<double>()), pct(fit_iv[3]["max_rel"].get<double>()));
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
  // clang-format off
  c.measured = {{"ambient", p.ambient},   {"diffuse", p.diffuse}, {"specular", p.specular}, {"total", p.total},
                {"r_dot_v", p.r_dot_v},   {"power", p.power},
                {"exact_l", {{"ambient", e.ambient}, {"diffuse", e.diffuse}, {"specular", e.specular}, {"total", e.total}, {"power", e.power}}},
                {"thesis", {{"ambient", 0.02}, {"diffuse", 0.323}, {"specular", 0.0015}, {"total", 0.3445}, {"power", 0.003}}}};
  // clang-format on
  c.verdict = std::fabs(p.total - 0.3445) <= 5e-5 ? Verdict::holds : Verdict::fails;
  c.finding = fmt::format("0.577^10 = {:.5f}, not 0.003, so specular = {:.5f} and total = {:.5f} (thesis 0.3445, "
                          "off by {:.2g}); with the exact unit L: R·V = {:.5f}, specular {:.5f}, total {:.5f}.",
                          p.power, p.specular, p.total, p.total - 0.3445, e.r_dot_v, e.specular, e.total);
  return c;
}

} // namespace detail

using detail::num;
using nlohmann::json;

const char* verdict_name(Verdict v) {
  switch (v) {
  case Verdict::holds: return "holds";
  case Verdict::fails: return "fails";
  case Verdict::conditional: return "conditional";
  case Verdict::inconclusive: return "inconclusive";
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
  if (std::isnan(e.max_rel)) j["max_rel_reason"] = fmt::format("the reference is below {:g} at every point", kRelFloor);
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
  using namespace detail;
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
    // clang-format off
    a.push_back({{"id", c.id}, {"claimed", c.claimed}, {"measured", c.measured}, {"verdict", verdict_name(c.verdict)},
                 {"method", c.method}});
  // clang-format on
  return {{"claims", a}};
}

} // namespace hwsim::claims
