#include "host/report/report_sections.hpp"

#include "host/report/report_plots.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::host::report {

namespace {
std::string fmt_g(double v, int digits = 3) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "—"; }

/// Where the page shows each claim's data (claims table → section).
struct Where {
  const char* id;
  const char* anchor;
  const char* what;
};
constexpr Where kWhere[] = {
    {"C1", "plot-inv-sqrt", "the 1/sqrt(2+z) plot"},
    {"C2", "plot-inv-sqrt", "the 1/sqrt(2+z) plot"},
    {"C3", "speed", "the CPU timings"},
    {"C4", "speed", "the CPU timings, the h(r) plot"},
    {"C5", "plot-h", "the h(r) plot"},
    {"C6", "speed", "the CPU timings"},
    {"C7", "speed", "the CPU timings"},
    {"C8", "plot-arccos", "the arccos plot"},
    {"C9", "claims-how", "how it was measured"},
    {"C10", "images", "the rendered comparison"},
    {"C11", "speed", "the CPU timings"},
};
const Where* where_of(const std::string& id) {
  for (const Where& w : kWhere)
    if (id == w.id) return &w;
  return nullptr;
}

/// "Claims C3, C4 (the claims table)": links back from a section.
std::string back_to(const std::vector<std::string>& ids) {
  std::string s;
  for (const auto& id : ids) s += (s.empty() ? "" : ", ") + Doc::link(id, "claim-" + id);
  return "For claims " + s + " (the " + Doc::link("claims table", "claims") + ").";
}
} // namespace

void claims_section(Doc& d, const claims::Evaluation& ev) {
  d.heading(2, "The claims", "claims");
  d.para("Each claim of the thesis (docs/THESIS.md §6), what this tool measured and a verdict: holds, fails, "
         "conditional (holds only under the condition the row states) or inconclusive (a timed claim whose "
         "measured interval straddles the claimed factor). Error claims are measured by dense sweeps of the "
         "formulas in double and, separately, of the simulated schematics at their default formats (16 fraction "
         "bits); relative errors only where the reference is at least 2⁻¹⁶, one output LSB. The full numbers are "
         "in claims.json (the output of hwsim claims --json).");
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : ev.claims) {
    const Where* w = where_of(c.id);
    rows.push_back({Doc::link(c.id, "claim-" + c.id), c.claimed, c.finding, claims::verdict_name(c.verdict),
                    w ? Doc::link(w->what, w->anchor) : ""});
  }
  d.table({"", "the thesis claims", "measured", "verdict", "data"}, rows, "claims");
  d.heading(3, "How each was measured", "claims-how");
  std::vector<std::string> how, ids;
  for (const auto& c : ev.claims) {
    const Where* w = where_of(c.id);
    how.push_back(c.id + " (" + c.where + "): " + c.method + "." +
                  (w && std::string(w->anchor) != "claims-how" ? " Data: " + Doc::link(w->what, w->anchor) + "." : "") +
                  " Back to the " + Doc::link("claims table", "claims") + ".");
    ids.push_back("claim-" + c.id);
  }
  d.list(how, ids);
}

void speed_section(Doc& d, const claims::SpeedResults& sp) {
  d.heading(2, "Speed on a CPU", "speed");
  d.para(fmt::format("The normalisation methods as plain single-precision C++ (host/report/cpu_kernels.hpp), timed by "
                     "{}{}. Compiler: {}; flags: {}. Times are per result (a pixel's normal; a span's centre normal "
                     "for the centre kernels); ratios are baseline time ÷ method time, so above 1 the method is "
                     "faster. Regenerate with build/bench/cpu_bench --summary FILE, then hwsim report --bench FILE.",
                     sp.source, sp.file.empty() ? "" : ", read from " + sp.file, sp.compiler, sp.flags));
  d.para(back_to({"C3", "C4", "C6", "C7", "C11"}));
  d.para("Two of the numbers below surprise at first and are CPU facts, not benchmark faults. Direct evaluation of "
         "the quadratic beats forward differences: its pixels are independent and the compiler computes four at a "
         "time (SSE), while each forward difference needs the one before — one float addition's latency a pixel. "
         "And the fast reciprocal square root beats std::sqrt only once its loop vectorises: the kernels read "
         "their span into locals, since through the span's reference the compiler must assume a store to the "
         "output may change it, reloads it every pixel and keeps the loop scalar (43 instructions a pixel against "
         "27, callgrind; it then lost to std::sqrt). std::sqrt stays scalar either way: without -fno-math-errno "
         "the compiler keeps a call to sqrtf for a negative argument.");
  std::vector<std::vector<std::string>> wl;
  for (const auto& w : claims::workload_names()) {
    const auto& s = claims::workload(w);
    double m = 0;
    for (const auto& x : s) m += x.m;
    wl.push_back({w, std::to_string(s.size()), fmt::format("{:.1f}", m / static_cast<double>(s.size()))});
  }
  d.para("Workloads: teapot = every span of the shipped teapot scene; triangle = the Fig. 4.9 triangle; pow2 = the "
         "teapot's spans with m − 1 moved to the nearest power of two (pure bisection needs it).");
  d.table({"workload", "spans", "mean pixels a span"}, wl);
  std::vector<std::vector<std::string>> kt;
  std::size_t runs = 0;
  for (const auto& k : claims::kernels()) {
    std::vector<std::string> row{k.name, k.what};
    for (const auto& w : claims::workload_names()) {
      const claims::Timing* t = nullptr;
      for (const auto& x : sp.timings)
        if (x.workload == w && x.kernel == k.name) t = &x;
      row.push_back(t ? fmt::format("{:.3f} ({:.3f}–{:.3f})", t->ns_per_item,
                                    *std::min_element(t->runs.begin(), t->runs.end()),
                                    *std::max_element(t->runs.begin(), t->runs.end()))
                      : "—");
      if (t) runs = std::max(runs, t->runs.size());
    }
    kt.push_back(row);
  }
  d.para(fmt::format("Each time is the median of {} runs, with the fastest and slowest in brackets.", runs));
  d.table({"kernel", "what", "teapot ns", "triangle ns", "pow2 ns"}, kt);
  d.para(fmt::format("Other work on a shared machine only adds time, and unevenly between kernels (another "
                     "process's thread on the same core slows a loop that walks memory more than one bound by its "
                     "divider), so each ratio is taken between the kernels' fastest runs, the least disturbed; its "
                     "interval spans the ratios among each kernel's fastest eighth of runs, and the whole spread "
                     "over all runs is beside it. A timed claim holds against a baseline only when that interval "
                     "lies at or above {:.0f} % of the claimed factor, fails only when it lies below, and is "
                     "inconclusive when it straddles.",
                     100 * claims::kSpeedTolerance));
  std::vector<std::vector<std::string>> rt;
  for (const auto& r : claims::speed_ratios(sp))
    rt.push_back({r.claim, r.workload, r.baseline, r.method, fmt::format("{:.2f}×", r.ratio),
                  fmt::format("{:.2f}–{:.2f}×", r.lo, r.hi), fmt::format("{:.2f}–{:.2f}×", r.min, r.max),
                  std::to_string(r.runs)});
  d.table({"claim", "workload", "baseline", "method", "fastest", "fastest eighth", "all runs", "runs"}, rt);
}

void cost_section(Doc& d, const std::vector<claims::MethodCost>& costs) {
  d.heading(2, "Hardware cost per method", "cost");
  if (!costs.empty() && !costs.front().host.what.empty())
    d.para(fmt::format("Host work outside every count below: the set-up of each span, in software and in double, "
                       "{} — {} per span and light, for every method (the table's host column). The hardware "
                       "starts from unit end normals; doing this in hardware would add the baseline's "
                       "reciprocal-square-root block to every method.",
                       costs.front().host.what, costs.front().host.ops()));
  d.para("Each complete method is the schematics of its normal path, its two dot products (N·L, N·H) and its "
         "specular model, from the catalogue. Components are counted from the netlists; clocks are measured by "
         "running each schematic (span stages at m = 9 and 33, so that the per-pixel slope and the set-up "
         "separate). Stages are taken to overlap as a pipeline: a method's clocks per pixel is its slowest "
         "stage's, its latency the sum of its stages' latencies to the first result.");
  d.para("Gate equivalents (1 GE = a two-input NAND): adder 7 GE a bit (a full adder); a×b array multiplier "
         "8·a·b; register bit 8 (flip-flop 6 + load enable 2); counter bit 11.5; multiplexer 2.25 a bit per extra "
         "channel; comparator 3.5 a bit; key block 1.25 a bit; PROM 0.25 a bit (mask ROM, decoder not counted). "
         "Wiring, clocks and decoders are not counted; multipliers dominate, so the estimate is good to the "
         "choice of multiplier architecture (about ±30 %) and is meant for comparing methods.");
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : costs) {
    if (!m.complete) {
      std::string missing;
      for (const auto& s : m.stages)
        if (!s.available) missing += (missing.empty() ? "" : "; ") + s.id + ": " + s.note;
      rows.push_back({m.name, m.normals, m.specular, "not available (" + missing + ")"});
      continue;
    }
    rows.push_back({m.name, m.normals, m.specular, fmt::format("{:.2f}", m.clocks_per_pixel),
                    fmt::format("{:.1f}", m.latency), std::to_string(m.multipliers), std::to_string(m.adders),
                    fmt::format("{} ({} bits)", m.registers, m.register_bits), std::to_string(m.muxes),
                    std::to_string(m.comparators), m.prom_words, fmt::format("{:.1f}", m.ge / 1000),
                    m.host.what.empty() ? "—" : m.host.ops()});
  }
  d.table({"method", "normal path", "specular", "clocks/pixel", "latency", "MUL", "adders", "registers", "mux", "cmp",
           "PROM words×bits", "kGE", "host work per span (software, not in kGE)"},
          rows);
  std::vector<std::vector<std::string>> st;
  for (const auto& m : costs)
    for (const auto& s : m.stages)
      st.push_back({m.name, s.id, s.role, std::to_string(s.count),
                    s.available ? fmt::format("{:.2f}", s.clocks_per_pixel) : "—",
                    s.available ? fmt::format("{:.1f}", s.latency) : "—",
                    s.available ? fmt::format("{:.1f}", s.gates.ge / 1000) : "—", s.note});
  d.table({"method", "schematic", "role", "×", "clocks/pixel", "latency", "kGE each", "note"}, st);
}

void prior_art_section(Doc& d, const claims::Evaluation& ev) {
  const auto find = [&](const std::string& id) -> const claims::Claim& {
    for (const auto& c : ev.claims)
      if (c.id == id) return c;
    return ev.claims.front();
  };
  const auto ratio = [&](const std::string& id) {
    const auto& m = find(id).measured;
    return m.contains("ratio") && m["ratio"].is_number() ? fmt::format("{:.2f}×", m["ratio"].get<double>()) : "—";
  };
  d.heading(2, "Prior art", "prior-art");
  d.para("What each method of the thesis relates to in the published literature, and how this tool's measurements "
         "compare.");
  std::vector<std::vector<std::string>> rows{
      {"cosine-quadratic specular W = ((n/2)(cos γ − 1) + 1)² (Figs. 3.6, 3.7)",
       "R. F. Lyon, Phong shading reformulation for hardware renderer simplification, Apple Computer Technical "
       "Report #43, 1993: W = max(0, 1 − (n/k)(1 − cos γ))^k; the thesis's model is Lyon's with k = 2 (Fig. 3.7 "
       "changes n/2 to 7n/16). C. Schlick, A fast alternative to Phong's specular model, Graphics Gems IV, 1994.",
       fmt::format("peak |W − cos^n γ| at n = 10 / 50 / 100: k = 2 {} / {} / {}; k = 4 {} / {} / {}; k = 8 {} / {} / "
                   "{}; Schlick {} / {} / {} (plots above).",
                   fmt_g(lobe_peak_error("cq2", 10), 2), fmt_g(lobe_peak_error("cq2", 50), 2),
                   fmt_g(lobe_peak_error("cq2", 100), 2), fmt_g(lobe_peak_error("lyon4", 10), 2),
                   fmt_g(lobe_peak_error("lyon4", 50), 2), fmt_g(lobe_peak_error("lyon4", 100), 2),
                   fmt_g(lobe_peak_error("lyon8", 10), 2), fmt_g(lobe_peak_error("lyon8", 50), 2),
                   fmt_g(lobe_peak_error("lyon8", 100), 2), fmt_g(lobe_peak_error("schlick", 10), 2),
                   fmt_g(lobe_peak_error("schlick", 50), 2), fmt_g(lobe_peak_error("schlick", 100), 2))},
      {"quadratic normal interpolation through the normalised centre (§2.2, Figs. 2.8–2.11)",
       "A. Hast, T. Barrera, E. Bengtsson, Improved bump mapping by using quadratic vector interpolation, "
       "Eurographics 2002 (short papers): a quadratic through the end vectors and the normalised midpoint; "
       "L. Seiler, Quadratic interpolation for near-Phong quality shading, SIGGRAPH 1998 sketch; and, for the "
       "division-free normalisation, A. Hast, T. Barrera, E. Bengtsson, Improved shading performance by avoiding "
       "vector normalization, WSCG 2001.",
       "C5/C4: the printed h(r) misses its error claim; forward differences " + ratio("C6") +
           " faster than v/|v| on the Fig. 4.9 triangle (claimed 3.6×); direct evaluation is faster still on a "
           "CPU, where the accumulation's serial dependency costs more than the multiplies."},
      {"equal-angle recurrence N(t+1) = 2cos θ·N(t) − N(t−1) (§3.3, Fig. 3.5)",
       "T. Barrera, A. Hast, E. Bengtsson, Faster shading by equal angle interpolation of vectors, IEEE TVCG 10(2), "
       "2004: the same Chebyshev recurrence for normals and directly for intensities; its set-up by table look-up.",
       "C7: " + ratio("C7") +
           " on the Fig. 4.9 triangle (claimed 1.7×); slower than v/|v| on short spans, where "
           "the per-span acos, sin and cos dominate — the set-up cost Barrera et al. move into tables."},
      {"angular interpolation of cos γ = cos β·cos(ψ − tΔφ) with a PROM of cosines (§3.2, Fig. 3.2)",
       "A. A. M. Kuijk, E. H. Blake, Faster Phong shading via angular interpolation, Computer Graphics Forum 8(4), "
       "1989: the spherical-triangle identity and interpolation of the angle along the span.",
       "In hardware: one PROM look-up and one multiply a pixel (see the cost table); the method follows the "
       "slerp normal exactly, so its image differs from linearly interpolated Phong by the interpolation, not by "
       "an approximation."},
      {"second-order expansion and forward differences (§2.2)",
       "G. Bishop, D. M. Weimer, Fast Phong shading, SIGGRAPH 1986 (Computer Graphics 20(4)): a second-order "
       "Taylor expansion of the shading over the triangle, evaluated by forward differences, two additions a "
       "pixel.",
       "Forward differences make the per-pixel work two additions a component, as Bishop and Weimer's; here they "
       "interpolate the normal, and its length error stays that of h(r)."},
      {"binary angle division with 1/sqrt(2+z) by a polynomial (§2.1, Figs. 2.5–2.7)",
       "Recursive midpoint subdivision on the sphere (the chord midpoint renormalised) is the classic slerp "
       "construction; the conventional baseline here is the reciprocal square root by a PROM seed and "
       "Newton–Raphson steps, and on a CPU a fast reciprocal square root (a bit-level seed and one Newton step).",
       "C3: " + ratio("C3") +
           " against std::sqrt on the teapot's spans (claimed 2.4×); C1, C2: the printed "
           "polynomials miss their error claims (rounded to three decimals)."},
  };
  d.table({"method", "published work", "this tool's measurements"}, rows);
}

} // namespace hwsim::host::report
