// The timed claims C3, C4, C6, C7 and C11: each speed-up as the spread of
// its ratio over the repeated, interleaved runs (claims_speed.cpp), judged by
// the whole spread against kSpeedTolerance × the claimed factor — holds or
// fails only when every run falls on one side, inconclusive otherwise —
// with the numbers in the finding and the JSON.
#include "host/cli/sweep_core.hpp"
#include "host/report/claims_detail.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::claims::detail {

namespace {

using nlohmann::json;

const Ratio* find_ratio(const std::vector<Ratio>& rs, const std::string& w, const std::string& b,
                        const std::string& m) {
  for (const Ratio& r : rs)
    if (r.workload == w && r.baseline == b && r.method == m) return &r;
  return nullptr;
}

json spread_json(const Ratio& r) {
  return {{"fastest", r.ratio}, {"interval", {r.lo, r.hi}}, {"min", r.min}, {"max", r.max}, {"runs", r.runs}};
}

/// "3.47× (fastest eighth 3.43–3.52; all runs 3.00–3.84, 21 each)", or "not timed".
std::string ratio_text(const Ratio* r) {
  if (!r) return "not timed";
  if (r->runs < 2) return fmt::format("{:.2f}× (one run)", r->ratio);
  return fmt::format("{:.2f}× (fastest eighth {:.2f}–{:.2f}; all runs {:.2f}–{:.2f}, {} each)", r->ratio, r->lo, r->hi,
                     r->min, r->max, r->runs);
}

/// How the spread lies against the bar, in words.
std::string side_text(const Ratio* r, double claimed) {
  switch (side_of(r, claimed)) {
  case Side::above: return "the interval reaches";
  case Side::below: return "the interval misses";
  case Side::straddles: return r ? "the interval straddles" : "no timing for";
  }
  return "";
}

/// The rule every timed claim states, from the constant the code uses.
std::string rule_text() {
  return fmt::format("each kernel timed in repeated rounds, every kernel once a round in a shuffled order; since "
                     "other work on the machine only adds time, and unevenly between kernels, a ratio is taken "
                     "between the kernels' fastest runs, and its interval spans the ratios among each kernel's "
                     "fastest eighth of runs; a speed-up counts as reproduced against a baseline when that "
                     "interval lies at or above {:.0f} % of the claimed factor (the claimed factor read as a lower "
                     "bound), as not reproduced when it lies below, and the verdict is inconclusive when it "
                     "straddles that bar",
                     100 * kSpeedTolerance);
}

json speed_measured(const SpeedResults& sp, const std::vector<Ratio>& rs, const std::string& w,
                    const std::string& method, const std::vector<std::string>& baselines, double claimed) {
  json j;
  const Ratio* main = find_ratio(rs, w, baselines[0], method);
  j["ratio"] = main ? num(main->ratio) : json(nullptr);
  if (main) j["ratio_spread"] = spread_json(*main);
  j["claimed_factor"] = claimed;
  j["tolerance"] = kSpeedTolerance;
  j["bar"] = kSpeedTolerance * claimed;
  j["workload"] = w;
  j["method_kernel"] = method;
  json others = json::object();
  for (const std::string& b : baselines)
    if (const Ratio* r = find_ratio(rs, w, b, method)) others[b] = spread_json(*r);
  j["ratio_vs"] = others;
  json ns = json::object(), spread = json::object();
  for (const Timing& t : sp.timings)
    if (t.workload == w) {
      ns[t.kernel] = t.ns_per_item;
      // clang-format off
      spread[t.kernel] = {{"median", t.ns_per_item},
                          {"min", *std::min_element(t.runs.begin(), t.runs.end())},
                          {"max", *std::max_element(t.runs.begin(), t.runs.end())},
                          {"runs", t.runs.size()}};
      // clang-format on
    }
  j["ns_per_item"] = ns;
  j["ns_spread"] = spread;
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

/// Against both baselines: holds; against one (std::sqrt, the thesis's
/// "traditional way", or the fast rsqrt): conditional; against neither: fails.
Verdict two_baselines(const std::vector<bool>& meets) {
  if (meets[0] && meets[1]) return Verdict::holds;
  if (meets[0] || meets[1]) return Verdict::conditional;
  return Verdict::fails;
}

/// The verdict and finding of a claim timed against std::sqrt and the fast rsqrt.
struct TwoWay {
  const Ratio *sqrt, *rsqrt;
  Verdict verdict;
  std::string text; ///< "…× against std::sqrt (…), …× against the fast rsqrt (…)"
};
TwoWay two_way(const std::vector<Ratio>& rs, const std::string& w, const std::string& method, double claimed) {
  TwoWay t{find_ratio(rs, w, "lerp_sqrt", method), find_ratio(rs, w, "lerp_rsqrt", method), Verdict::fails, ""};
  t.verdict = judge_speed({{t.sqrt, claimed}, {t.rsqrt, claimed}}, two_baselines);
  t.text = fmt::format("{} against std::sqrt ({} {:.2f}×), {} against the fast rsqrt ({} it)", ratio_text(t.sqrt),
                       side_text(t.sqrt, claimed), kSpeedTolerance * claimed, ratio_text(t.rsqrt),
                       side_text(t.rsqrt, claimed));
  return t;
}

/// A claim that `method` computes normals `claimed`× faster than linear
/// interpolation + v/|v| over the spans `w`, timed against std::sqrt and
/// the fast rsqrt: the claim with its id, place and wording, the speed
/// measurements and two_way's verdict; the caller adds its method, its own
/// measurements and its finding (from t's text and acc, the kernel's error).
struct SpeedClaim {
  Claim c;
  TwoWay t;
  KernelAccuracy acc;
};
SpeedClaim speed_claim(const std::vector<Ratio>& rs, const SpeedResults& sp, const char* id, const char* where,
                       const char* claimed_text, const std::string& w, const std::string& method, double claimed) {
  SpeedClaim s{{}, two_way(rs, w, method, claimed), kernel_accuracy(method, w)};
  s.c.id = id;
  s.c.where = where;
  s.c.claimed = claimed_text;
  s.c.measured = speed_measured(sp, rs, w, method, {"lerp_sqrt", "lerp_rsqrt"}, claimed);
  s.c.verdict = s.t.verdict;
  return s;
}

} // namespace

Claim c3(const std::vector<Ratio>& rs, const SpeedResults& sp) {
  constexpr double claimed = 2.4;
  auto [c, t, acc] = speed_claim(rs, sp, "C3", "§2.1",
                                 "bisection with the second-order polynomial computes a vector 2.4× faster than v/|v|",
                                 "pow2", "bisect", claimed);
  c.method = "CPU, single precision: every pixel normal of a span by binary angle division (one y = thesis-2 "
             "polynomial per level, (a + b)·y per pixel) against linear interpolation + v/|v| (std::sqrt and a "
             "division; and a fast reciprocal square root), over " +
             spans_text("pow2") +
             " (the teapot's spans with m − 1 moved to a power of two, which pure bisection needs); " + rule_text();
  c.measured["max_angle_deg"] = acc.max_angle_slerp_deg;
  c.measured["max_length_err"] = acc.max_len_err;
  c.finding = fmt::format("{} (claimed 2.4×); the normals are off the great circle by ≤ {:.3g}° and their length by "
                          "≤ {:.2g} (the polynomial's error compounds over the levels).",
                          t.text, acc.max_angle_slerp_deg, acc.max_len_err);
  return c;
}

Claim c4(const Options& o, const std::vector<Ratio>& rs, const SpeedResults& sp) {
  constexpr double claimed = 2.5;
  const auto& sets = h_sets();
  std::vector<SetResult> fitted;
  for (const char* n : {"chebyshev-2", "minimax-abs-2", "minimax-rel-2"})
    fitted.push_back(measure_set(approx::find_set(sets, n), approx::h_of_r, "h", "r", "h", o.samples));
  const auto [both, both_w] = both_claims_fit(approx::h_of_r, 0.0, 1.0, 2, 0.002, 0.0036);
  const ErrorMax both_err = poly_error(approx::h_of_r, both, 0.0, 1.0, o.samples);
  const Ratio* r = find_ratio(rs, "teapot", "centre_sqrt", "centre_poly");
  Claim c;
  c.id = "C4";
  c.where = "§2.2";
  c.claimed = "second-order h(r) = 1/sqrt(2(1+r)) on [0, 1]: abs ≤ 0.002, rel ≤ 0.36 %; "
              "the centre normal computed more than 2.5× faster";
  c.method = fmt::format("the thesis's coefficients are illegible: fitted quadratics (Chebyshev interpolation, the "
                         "thesis's method; minimax abs and rel; a weighted minimax against both bounds) against h "
                         "in double on {} points and through the h schematic (16 fraction bits); speed: the span "
                         "centre normal h(N_l·N_p)(N_l + N_p) against (N_l + N_p)/|N_l + N_p| on the CPU over {}; {}",
                         o.samples, spans_text("teapot"), rule_text());
  c.measured = speed_measured(sp, rs, "teapot", "centre_poly", {"centre_sqrt"}, claimed);
  c.measured["max_abs"] = num(fitted[0].dbl.max_abs);
  c.measured["max_rel"] = num(fitted[0].dbl.max_rel);
  for (const auto& f : fitted) c.measured["fitted"].push_back(set_json(f, "h"));
  // clang-format off
  c.measured["fitted"].push_back({{"name", "both-bounds-2"},
                                  {"source", "weighted minimax against min(0.002, 0.0036·h)"},
                                  {"coefficients", both}});
  // clang-format on
  c.measured["fitted"].back().update(error_json(both_err));
  const bool err_ok = meets(both_err, 0.002, 0.0036);
  // Both halves must hold; the error half needs fitted coefficients, so at best conditional.
  c.verdict = judge_speed({{r, claimed}}, [err_ok](const std::vector<bool>& fast) {
    return fast[0] && err_ok ? Verdict::conditional : Verdict::fails;
  });
  c.finding = fmt::format(
      "no coefficients printed. Chebyshev interpolant: abs {}, rel {}; minimax abs: abs {}, rel {}; minimax rel: "
      "abs {}, rel {}. One quadratic meeting both bounds {} (weighted fit: abs {}, rel {}). Centre normal on the "
      "CPU: {} faster (claimed > 2.5×; {} {:.2f}×).",
      sci(fitted[0].dbl.max_abs), pct(fitted[0].dbl.max_rel), sci(fitted[1].dbl.max_abs), pct(fitted[1].dbl.max_rel),
      sci(fitted[2].dbl.max_abs), pct(fitted[2].dbl.max_rel), err_ok ? "exists" : "does not exist",
      sci(both_err.max_abs), pct(both_err.max_rel), ratio_text(r), side_text(r, claimed), kSpeedTolerance * claimed);
  return c;
}

Claim c6(const std::vector<Ratio>& rs, const SpeedResults& sp) {
  constexpr double claimed = 3.6;
  auto [c, t, acc] = speed_claim(
      rs, sp, "C6", "§2.2",
      "forward differences compute the normals of a typical triangle 3.6× faster than the traditional approach",
      "triangle", "quad_fwd", claimed);
  const Ratio* d = find_ratio(rs, "triangle", "lerp_sqrt", "quad_direct");
  const Ratio* tp = find_ratio(rs, "teapot", "lerp_sqrt", "quad_fwd");
  c.method = "CPU, single precision: per span the set-up (h by the thesis's cubic, G, P, Q, W₀, 2GΔt²), then "
             "N += W, W += 2GΔt² per pixel, against linear interpolation + v/|v|, over the Fig. 4.9 triangle (" +
             spans_text("triangle") + "); also direct evaluation, and the teapot's spans; " + rule_text();
  c.measured["ratio_direct"] = d ? num(d->ratio) : json(nullptr);
  c.measured["ratio_teapot"] = tp ? num(tp->ratio) : json(nullptr);
  c.measured["max_angle_deg"] = acc.max_angle_lerp_deg;
  c.measured["max_length_err"] = acc.max_len_err;
  c.finding = fmt::format("{} (claimed 3.6×); direct evaluation {}: its pixels are independent and go four at a time "
                          "(SSE), where each forward difference waits for the one before; on the teapot's short spans "
                          "{}.",
                          t.text, ratio_text(d), ratio_text(tp));
  return c;
}

Claim c7(const std::vector<Ratio>& rs, const SpeedResults& sp) {
  constexpr double claimed = 1.7;
  auto [c, t, acc] = speed_claim(rs, sp, "C7", "§3.3",
                                 "spherical-angular interpolation computes normals 1.7× faster for a mid-size triangle",
                                 "triangle", "angular", claimed);
  const Ratio* tp = find_ratio(rs, "teapot", "lerp_sqrt", "angular");
  c.method = "CPU, single precision: per span acos, cos and two sines for N(1), then N(t+1) = 2cos θ·N(t) − N(t−1) "
             "per pixel, against linear interpolation + v/|v|, over the Fig. 4.9 triangle (" +
             spans_text("triangle") + "); also the teapot's spans; " + rule_text();
  c.measured["ratio_teapot"] = tp ? num(tp->ratio) : json(nullptr);
  c.measured["max_angle_slerp_deg"] = acc.max_angle_slerp_deg;
  c.finding = fmt::format("{} (claimed 1.7×); on the teapot's short spans {} (the per-span acos/sin/cos weighs more); "
                          "drift off the slerp ≤ {:.2g}° in single precision.",
                          t.text, ratio_text(tp), acc.max_angle_slerp_deg);
  return c;
}

Claim c11(const Options& o, const std::vector<Ratio>& rs, const SpeedResults& sp) {
  constexpr double claimed = 2; // the lower end of "2–2.4×"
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
    // clang-format off
    hw.push_back({{"id", id}, {"samples", v.runs}, {"max_angle_deg", st.max_angle_deg}, {"max_length_err", st.max_len_err},
                  {"clocks_per_pixel", v.results ? double(v.clocks) / double(v.results) : 0.0}});
    // clang-format on
    hw_text_all +=
        fmt::format("{}{} {:.3g}° / {:.2g}", hw_text_all.empty() ? "" : ", ", id, st.max_angle_deg, st.max_len_err);
  }
  Claim c;
  c.id = "C11";
  c.where = "abstract";
  c.claimed = "normalisation of interpolated normals 2–2.4× faster \"with insignificant error\"";
  c.method = "the CPU timings of C3 (bisection) and C6 (forward differences, teapot spans) against v/|v|; error of "
             "the same kernels against the exact normalised normal in double; \"insignificant\" read as below one "
             "8-bit level of a diffuse term (angle from the slerp normal < 0.11°, | |N| − 1 | < 2⁻⁹); and the "
             "schematics' own sweeps (max angle / length error against their references, 16 fraction bits); the "
             "claimed factor is the range's lower end, 2×; " +
             rule_text();
  // clang-format off
  c.measured = {{"ratio", bis ? num(bis->ratio) : json(nullptr)},
                {"ratio_bisect_vs_rsqrt", bisr ? num(bisr->ratio) : json(nullptr)},
                {"ratio_fwd", fwd ? num(fwd->ratio) : json(nullptr)},
                {"ratio_fwd_vs_rsqrt", fwdr ? num(fwdr->ratio) : json(nullptr)},
                {"ratio_spreads", json::object()},
                {"claimed_factor", claimed},
                {"tolerance", kSpeedTolerance},
                {"bar", kSpeedTolerance * claimed},
                {"bisect", {{"max_angle_deg", ab.max_angle_slerp_deg}, {"max_angle_lerp_deg", ab.max_angle_lerp_deg},
                            {"max_length_err", ab.max_len_err}}},
                {"quad_fwd", {{"max_angle_deg", aq.max_angle_slerp_deg}, {"max_angle_lerp_deg", aq.max_angle_lerp_deg},
                              {"max_length_err", aq.max_len_err}}},
                {"schematics", hw},
                {"source", sp.source}};
  // clang-format on
  for (const auto& [name, r] : {std::pair<const char*, const Ratio*>{"bisect_vs_sqrt", bis},
                                {"bisect_vs_rsqrt", bisr},
                                {"fwd_vs_sqrt", fwd},
                                {"fwd_vs_rsqrt", fwdr}})
    if (r) c.measured["ratio_spreads"][name] = spread_json(*r);
  // Both methods aim at the equal-angle (slerp) normal; its difference from
  // the normalised linear one is the interpolation's, not the method's error.
  const bool small_b = ab.max_angle_slerp_deg < kAngle && ab.max_len_err < kLength;
  const bool small_q = aq.max_angle_slerp_deg < kAngle && aq.max_len_err < kLength;
  // Fast against std::sqrt (both methods) and small (either): conditional;
  // and against the fast rsqrt too, with both small: holds.
  c.verdict = judge_speed({{bis, claimed}, {fwd, claimed}, {bisr, claimed}, {fwdr, claimed}},
                          [small_b, small_q](const std::vector<bool>& m) {
                            const bool fast = m[0] && m[1], fast_all = fast && m[2] && m[3];
                            return fast_all && small_b && small_q ? Verdict::holds
                                   : fast && (small_b || small_q) ? Verdict::conditional
                                                                  : Verdict::fails;
                          });
  c.finding = fmt::format(
      "bisection {} against std::sqrt, {} against the fast rsqrt; angle {:.2g}°, length error "
      "{:.2g}{}; forward differences on the teapot's spans {} against std::sqrt, {} against the "
      "fast rsqrt; angle {:.2g}° ({:.2g}° from the normalised linear normal), length error {:.2g}{}. "
      "Bar: {:.2f}×. Schematics (angle / length): {}. The error that matters for a highlight is "
      "the length: the specular term scales as |N|^n.",
      ratio_text(bis), ratio_text(bisr), ab.max_angle_slerp_deg, ab.max_len_err, small_b ? "" : " (above 2⁻⁹: visible)",
      ratio_text(fwd), ratio_text(fwdr), aq.max_angle_slerp_deg, aq.max_angle_lerp_deg, aq.max_len_err,
      small_q ? "" : " (visible)", kSpeedTolerance * claimed, hw_text_all);
  return c;
}

} // namespace hwsim::claims::detail
