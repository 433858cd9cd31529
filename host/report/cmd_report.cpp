// `hwsim report`: the comparison of the thesis's methods as one
// self-contained HTML page and the same content as Markdown — the claims
// table, CPU timings, hardware cost per method, SVG plots drawn here, the
// rendered contact sheet and the prior art. Every file the page references
// is written beside it; nothing is fetched from elsewhere.
#include "blocks/numerics/approx.hpp"
#include "host/report/claims.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"
#include "host/report/plot.hpp"
#include "host/render/scene.hpp"
#include "host/cli/sweep_core.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <numbers>
#include <system_error>

namespace hwsim::host {

namespace {

namespace fs = std::filesystem;
using plot::xml_escape;

/// The page, written as HTML and Markdown side by side.
struct Doc {
  std::string html, md;

  void heading(int level, const std::string& text, const std::string& id) {
    html += fmt::format("<h{0} id=\"{1}\">{2}</h{0}>\n", level, id, xml_escape(text));
    md += "\n" + std::string(static_cast<std::size_t>(level), '#') + " " + text + "\n\n";
  }
  void para(const std::string& text) {
    html += "<p>" + xml_escape(text) + "</p>\n";
    md += text + "\n\n";
  }
  void code(const std::string& text) {
    html += "<pre>" + xml_escape(text) + "</pre>\n";
    md += "```\n" + text + "\n```\n\n";
  }
  void list(const std::vector<std::string>& items) {
    html += "<ul>\n";
    for (const auto& i : items) {
      html += "<li>" + xml_escape(i) + "</li>\n";
      md += "- " + i + "\n";
    }
    html += "</ul>\n";
    md += "\n";
  }
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             const std::string& cls = "") {
    const auto cell = [](std::string s) {
      for (char& c : s)
        if (c == '\n') c = ' ';
      std::string o;
      for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
      return o;
    };
    html += cls.empty() ? "<table>\n<tr>" : "<table class=\"" + cls + "\">\n<tr>";
    md += "|";
    for (const auto& h : head) {
      html += "<th>" + xml_escape(h) + "</th>";
      md += " " + cell(h) + " |";
    }
    html += "</tr>\n";
    md += "\n|";
    for (std::size_t i = 0; i < head.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& r : rows) {
      html += "<tr>";
      md += "|";
      for (std::size_t i = 0; i < head.size(); ++i) {
        const std::string v = i < r.size() ? r[i] : "";
        const bool verdict = v == "holds" || v == "fails" || v == "conditional";
        html += verdict ? "<td class=\"" + v + "\">" + v + "</td>" : "<td>" + xml_escape(v) + "</td>";
        md += " " + (verdict ? "**" + v + "**" : cell(v)) + " |";
      }
      html += "</tr>\n";
      md += "\n";
    }
    html += "</table>\n";
    md += "\n";
  }
  void figure(const std::string& file, const std::string& caption) {
    html += fmt::format("<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n", xml_escape(file),
                        xml_escape(caption), xml_escape(caption));
    md += fmt::format("![{}]({})\n\n*{}*\n\n", caption, file, caption);
  }
  /// A grid of labelled images (the contact sheet), one row a vector.
  void sheet(const std::vector<std::vector<std::pair<std::string, std::string>>>& rows) {
    const auto cell = [](const std::string& v) {
      std::string o;
      for (char c : v) o += c == '|' ? std::string("\\|") : std::string(1, c);
      return o;
    };
    std::size_t cols = 0;
    for (const auto& r : rows) cols = std::max(cols, r.size());
    html += "<table class=\"sheet\">\n";
    for (const auto& r : rows) {
      html += "<tr>";
      for (const auto& [file, label] : r)
        html += fmt::format("<td><figure><img src=\"{}\" alt=\"{}\"><figcaption>{}</figcaption></figure></td>",
                            xml_escape(file), xml_escape(label), xml_escape(label));
      html += "</tr>\n";
    }
    html += "</table>\n";
    for (const auto& r : rows) {
      std::string head = "|", sep = "|", imgs = "|";
      for (const auto& [file, label] : r) {
        head += " " + cell(label) + " |";
        sep += "---|";
        imgs += " ![" + cell(label) + "](" + file + ") |";
      }
      md += head + "\n" + sep + "\n" + imgs + "\n\n";
    }
  }
};

/// Files to write, in memory until everything is computed.
struct Output {
  std::vector<std::pair<std::string, std::string>> text; // name, content
  std::vector<std::pair<std::string, render::Image>> png;
  void svg(const std::string& name, const plot::Plot& p) { text.emplace_back(name, plot::to_svg(p)); }
};

std::string fmt_g(double v, int digits = 3) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "—"; }

// ---------------------------------------------------------------- plots ---

plot::Series poly_abs_series(const std::string& label, const approx::Func& f, const std::vector<double>& a, double lo,
                             double hi, int n) {
  plot::Series s;
  s.label = label;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (hi - lo) * i / (n - 1);
    s.x.push_back(x);
    s.y.push_back(std::fabs(approx::eval_poly(a, x) - f(x)));
  }
  return s;
}

plot::Series hw_abs_series(const std::string& label, const std::string& id, const std::string& param,
                           const std::string& in, const std::string& out, double lo, double hi, int n) {
  plot::Series s;
  s.label = label;
  s.dashed = true;
  for (const auto& p : claims::schematic_samples(id, {param}, in, out, lo, hi, n)) {
    s.x.push_back(p.x);
    s.y.push_back(std::fabs(p.hw - p.ref));
  }
  return s;
}

plot::Plot inv_sqrt_plot(int n, int hw_n) {
  const auto sets = approx::inv_sqrt_sets();
  plot::Plot p;
  p.title = "1/sqrt(2 + z) on [√2, 2]: |p(z) − f(z)|";
  p.xlabel = "z = 2 cos ψ";
  p.ylabel = "absolute error";
  p.log_y = true;
  p.ymin = 1e-7;
  const double lo = std::numbers::sqrt2, hi = 2;
  for (const char* name : {"thesis-1", "thesis-2", "minimax-abs-1", "chebyshev-2", "minimax-abs-2"})
    p.series.push_back(poly_abs_series(name, approx::inv_sqrt_2pz, approx::find_set(sets, name).a, lo, hi, n));
  p.series.push_back(hw_abs_series("fig2_5, thesis-2, 16 bits", "fig2_5", "coeffs=thesis-2", "z", "y", lo, hi, hw_n));
  p.series.push_back(hw_abs_series("fig2_5, minimax-abs-2, 16 bits", "fig2_5", "coeffs=minimax-abs-2", "z", "y", lo, hi, hw_n));
  return p;
}

plot::Plot h_plot(int n, int hw_n) {
  const auto sets = approx::h_sets();
  plot::Plot p;
  p.title = "h(r) = 1/sqrt(2(1 + r)) on [0, 1]: |p(r) − h(r)|";
  p.xlabel = "r = N_l·N_p";
  p.ylabel = "absolute error";
  p.log_y = true;
  p.ymin = 1e-7;
  for (const char* name : {"thesis-3", "chebyshev-2", "minimax-abs-2", "chebyshev-3", "minimax-rel-3"})
    p.series.push_back(poly_abs_series(name, approx::h_of_r, approx::find_set(sets, name).a, 0, 1, n));
  p.series.push_back(hw_abs_series("h, thesis-3, 16 bits", "h", "coeffs=thesis-3", "r", "h", 0, 1, hw_n));
  return p;
}

plot::Plot arccos_plot(int n, int hw_n) {
  const auto rows = approx::table31_printed();
  const auto fitted = approx::fitted_arccos_rows();
  plot::Plot p;
  p.title = "arccos x by Table 3.1: |p(x) − arccos x|";
  p.xlabel = "x";
  p.ylabel = "absolute error (rad)";
  p.log_y = true;
  p.ymin = 1e-6;
  plot::Series printed, fit;
  printed.label = "Table 3.1 as printed";
  fit.label = "minimax fits (rel; abs on the last row)";
  for (int i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / (n - 1);
    std::size_t r = 0;
    while (r + 1 < rows.size() && x > rows[r].hi) ++r;
    printed.x.push_back(x);
    printed.y.push_back(std::fabs(approx::eval_poly({rows[r].v1, rows[r].v2, rows[r].v3}, x) - std::acos(x)));
    fit.x.push_back(x);
    fit.y.push_back(std::fabs(approx::eval_poly(fitted[r].a, x) - std::acos(x)));
  }
  p.series.push_back(printed);
  p.series.push_back(fit);
  p.series.push_back(hw_abs_series("fig3_3, thesis, 16 bits", "fig3_3", "coeffs=thesis", "x", "y", 0, 1, hw_n));
  p.series.push_back(hw_abs_series("fig3_3, fitted, 16 bits", "fig3_3", "coeffs=fitted", "x", "y", 0, 1, hw_n));
  return p;
}

const std::vector<std::pair<std::string, std::string>> kSpecular{
    {"blinn", "cos^n γ (exact)"},      {"cq2", "cosine-quadratic, Fig. 3.6"}, {"cq7", "7n/16 variant, Fig. 3.7"},
    {"lyon4", "Lyon, k = 4"},          {"lyon8", "Lyon, k = 8"},              {"schlick", "Schlick"}};

plot::Plot specular_plot(double n, int points) {
  plot::Plot p;
  p.title = fmt::format("Specular models against cos^n γ, n = {}", n);
  p.xlabel = "γ (degrees)";
  p.ylabel = "W";
  const double gmax = std::min(90.0, 1.25 * std::acos(std::pow(1e-3, 1 / n)) * 180 / std::numbers::pi);
  p.xmin = 0;
  p.xmax = gmax;
  p.ymin = 0;
  p.ymax = 1;
  for (const auto& [name, label] : kSpecular) {
    plot::Series s;
    s.label = label;
    if (name == "blinn") s.colour = "#000000";
    for (int i = 0; i < points; ++i) {
      const double g = gmax * i / (points - 1);
      s.x.push_back(g);
      s.y.push_back(claims::specular_model(name, std::cos(g * std::numbers::pi / 180), n));
    }
    p.series.push_back(s);
  }
  return p;
}

/// max over γ of |W − cos^n γ|.
double lobe_peak_error(const std::string& model, double n) {
  double e = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double c = std::cos(i * (std::numbers::pi / 2) / 4000);
    e = std::max(e, std::fabs(claims::specular_model(model, c, n) - std::pow(c, n)));
  }
  return e;
}

struct Scheme {
  const char* id;
  std::vector<std::string> params;
  const char* label;
};

plot::Plot frac_bits_plot(std::size_t samples, const std::vector<int>& fracs, std::vector<std::string>& notes) {
  const std::vector<Scheme> schemes{
      {"fig2_5", {"coeffs=minimax-abs-2"}, "fig2_5 1/sqrt(2+z), minimax-abs-2"},
      {"fig2_6", {"coeffs=minimax-rel-2"}, "fig2_6 bisection step"},
      {"fig2_7", {}, "fig2_7 adaptive bisection"},
      {"baseline_norm", {}, "baseline_norm (NR 1/sqrt)"},
      {"h", {"coeffs=minimax-abs-3"}, "h(r), minimax-abs-3"},
      {"fig2_9a", {"coeffs=minimax-abs-3"}, "fig2_9a quadratic, direct"},
      {"fig2_9b", {}, "fig2_9b quadratic, Horner"},
      {"fig2_10", {}, "fig2_10 forward differences"},
      {"fig3_3", {"coeffs=fitted"}, "fig3_3 arccos, fitted"},
      {"fig3_2", {}, "fig3_2 cos γ"},
      {"fig3_5", {"cos=exact"}, "fig3_5 diffuse recurrence"},
      {"fig3_6", {}, "fig3_6 cosine-quadratic"},
      {"cosn", {}, "cosn exact cos^n"},
  };
  plot::Plot p;
  p.title = "Largest absolute output error against the datapath's fraction bits";
  p.xlabel = "fraction bits F (--frac-bits)";
  p.ylabel = "max |hardware − reference|";
  p.log_y = true;
  p.height = 480;
  for (const Scheme& sc : schemes) {
    if (!schematics::find(sc.id)) {
      notes.push_back(std::string(sc.id) + ": not in the catalogue");
      continue;
    }
    plot::Series s;
    s.label = sc.label;
    std::string failed;
    for (int f : fracs) {
      try {
        RunOptions run;
        run.id = sc.id;
        run.frac_bits = f;
        const auto v = sweep_variant(run, sc.params, sc.id, samples, 1, {}, nullptr);
        s.x.push_back(f);
        s.y.push_back(v.outputs.front().max_abs);
      } catch (const std::exception& e) {
        failed += fmt::format("{}F = {} ({})", failed.empty() ? "" : ", ", f, e.what());
      }
    }
    if (!failed.empty()) notes.push_back(std::string(sc.id) + ": not measured at " + failed);
    if (!s.x.empty()) p.series.push_back(s);
  }
  plot::Series lsb;
  lsb.label = "2^−F (one LSB)";
  lsb.dashed = true;
  lsb.colour = "#000000";
  for (int f : fracs) {
    lsb.x.push_back(f);
    lsb.y.push_back(std::ldexp(1.0, -f));
  }
  p.series.push_back(lsb);
  return p;
}

// ---------------------------------------------------------- images, costs ---

/// The complete methods the contact sheet and the cost plot show, with the
/// cost row (claims::method_costs) of each.
const std::vector<std::pair<claims::MethodSpec, std::vector<std::string>>> kSheet{
    {{"baseline", "blinn"}, {"conventional"}},
    {{"baseline", "cq2"}, {"conventional + cq2"}},
    {{"bisect", "cq2"}, {"bisection"}},
    {{"quadratic", "cq2"}, {"quadratic, direct", "quadratic, Horner"}},
    {{"fwd-diff", "cq2"}, {"forward differences"}},
    {{"angular", "cq2"}, {"angular"}},
};

std::string file_stem(const claims::MethodSpec& m) { return m.normals + "_" + m.specular; }

struct SceneImages {
  std::string scene;
  std::vector<std::pair<claims::MethodSpec, render::Metrics>> metrics;
  std::vector<std::string> sources;
};

SceneImages render_scene(const std::string& name, bool quick, const claims::MethodRenderer& renderer, Output& out,
                         std::vector<std::vector<std::pair<std::string, std::string>>>& cells) {
  render::Scene scene = render::load_scene(name);
  if (quick) {
    scene.camera.width = std::max(16, scene.camera.width / 4);
    scene.camera.height = std::max(16, scene.camera.height / 4);
  }
  const render::Frame ref = claims::render_reference(scene);
  out.png.emplace_back(name + "_reference.png", ref.image);
  cells.push_back({{name + "_reference.png", name + ": reference (exact Blinn–Phong)"}});
  SceneImages si;
  si.scene = name;
  for (const auto& [m, rows] : kSheet) {
    std::optional<render::Image> img;
    std::string source = "formulas";
    if (renderer) {
      img = renderer(scene, m);
      if (img) source = "hardware";
    }
    if (!img) img = claims::render_formulas(scene, m).image;
    const render::Metrics met = render::compare(ref.image, *img, &ref.coverage);
    si.metrics.emplace_back(m, met);
    si.sources.push_back(source);
    const std::string stem = name + "_" + file_stem(m);
    out.png.emplace_back(stem + ".png", *img);
    out.png.emplace_back(stem + "_diff.png", render::heat_map(ref.image, *img, 16, &ref.coverage));
    cells.push_back({{stem + ".png", fmt::format("{}: {} ({}; PSNR {:.1f} dB)", name, m.label(), source,
                                                 met.overall.psnr)},
                     {stem + "_diff.png", fmt::format("{}: difference from the reference, max {} levels", name,
                                                      met.overall.max_abs)}});
  }
  // The normal paths alone (exact cos^n): metrics only, for the cost plot.
  for (const std::string normals : {"bisect", "quadratic", "fwd-diff", "angular"}) {
    const claims::MethodSpec m{normals, "blinn"};
    std::optional<render::Image> img;
    std::string source = "formulas";
    if (renderer) {
      img = renderer(scene, m);
      if (img) source = "hardware";
    }
    if (!img) img = claims::render_formulas(scene, m).image;
    si.metrics.emplace_back(m, render::compare(ref.image, *img, &ref.coverage));
    si.sources.push_back(source);
  }
  return si;
}

/// The GE of one stage of a method, 0 if absent.
double stage_ge(const claims::MethodCost& m, const std::string& id) {
  for (const auto& s : m.stages)
    if (s.id == id) return s.count * s.gates.ge;
  return 0;
}

plot::Plot cost_plot(const SceneImages& si, const std::vector<claims::MethodCost>& costs) {
  plot::Plot p;
  p.title = "Image error against hardware cost, " + si.scene;
  p.xlabel = "gate equivalents (thousands)";
  p.ylabel = "RMSE against the reference (8-bit levels)";
  p.ymin = 0;
  p.legend_outside = true;
  double cosn_ge = 0;
  for (const auto& c : costs)
    if (c.name == "conventional") cosn_ge = stage_ge(c, "cosn");
  plot::Series with, alone;
  with.label = "complete method (its specular model)";
  with.points = true;
  alone.label = "its normal path with exact cos^n";
  alone.points = true;
  for (std::size_t i = 0; i < kSheet.size(); ++i)
    for (const std::string& row : kSheet[i].second)
      for (const auto& c : costs) {
        if (c.name != row || !c.complete) continue;
        with.x.push_back(c.ge / 1000);
        with.y.push_back(si.metrics[i].second.overall.rmse);
        with.point_labels.push_back(c.name);
        // The same normal path with exact cos^n: fig3_6 swapped for cosn in the cost.
        const std::string normals = kSheet[i].first.normals;
        if (kSheet[i].first.specular == "blinn" || normals == "baseline") continue;
        for (std::size_t j = 0; j < si.metrics.size(); ++j)
          if (si.metrics[j].first.normals == normals && si.metrics[j].first.specular == "blinn") {
            alone.x.push_back((c.ge - stage_ge(c, "fig3_6") + cosn_ge) / 1000);
            alone.y.push_back(si.metrics[j].second.overall.rmse);
            alone.point_labels.push_back(c.name + " + cos^n");
          }
      }
  p.series.push_back(with);
  p.series.push_back(alone);
  return p;
}

// ------------------------------------------------------------- sections ---

void claims_section(Doc& d, const claims::Evaluation& ev) {
  d.heading(2, "The claims", "claims");
  d.para("Each claim of the thesis (SPEC.md §6), what this tool measured and a verdict: holds, fails, or "
         "conditional (holds only under the condition the row states). Error claims are measured by dense sweeps "
         "of the formulas in double and, separately, of the simulated schematics at their default formats (16 "
         "fraction bits). The full numbers are in claims.json (the output of hwsim claims --json).");
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : ev.claims) rows.push_back({c.id, c.claimed, c.finding, claims::verdict_name(c.verdict)});
  d.table({"", "the thesis claims", "measured", "verdict"}, rows, "claims");
  d.heading(3, "How each was measured", "claims-how");
  std::vector<std::string> how;
  for (const auto& c : ev.claims) how.push_back(c.id + " (" + c.where + "): " + c.method + ".");
  d.list(how);
}

void speed_section(Doc& d, const claims::SpeedResults& sp) {
  d.heading(2, "Speed on a CPU", "speed");
  d.para(fmt::format("The normalisation methods as plain single-precision C++ (host/report/cpu_kernels.hpp), timed by "
                     "{}{}. Compiler: {}; flags: {}. Times are per result (a pixel's normal; a span's centre normal "
                     "for the centre kernels); ratios are baseline time ÷ method time, so above 1 the method is "
                     "faster. Regenerate with build/bench/cpu_bench --summary FILE, then hwsim report --bench FILE.",
                     sp.source, sp.file.empty() ? "" : ", read from " + sp.file, sp.compiler, sp.flags));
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
  for (const auto& k : claims::kernels()) {
    std::vector<std::string> row{k.name, k.what};
    for (const auto& w : claims::workload_names()) {
      const auto ns = sp.ns(w, k.name);
      row.push_back(ns ? fmt::format("{:.3f}", *ns) : "—");
    }
    kt.push_back(row);
  }
  d.table({"kernel", "what", "teapot ns", "triangle ns", "pow2 ns"}, kt);
  std::vector<std::vector<std::string>> rt;
  for (const auto& r : claims::speed_ratios(sp))
    rt.push_back({r.claim, r.workload, r.baseline, r.method, fmt::format("{:.2f}×", r.ratio)});
  d.table({"claim", "workload", "baseline", "method", "ratio"}, rt);
}

void cost_section(Doc& d, const std::vector<claims::MethodCost>& costs) {
  d.heading(2, "Hardware cost per method", "cost");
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
                    std::to_string(m.comparators), m.prom_words, fmt::format("{:.1f}", m.ge / 1000)});
  }
  d.table({"method", "normal path", "specular", "clocks/pixel", "latency", "MUL", "adders", "registers", "mux", "cmp",
           "PROM words×bits", "kGE"},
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
       "C7: " + ratio("C7") + " on the Fig. 4.9 triangle (claimed 1.7×); slower than v/|v| on short spans, where "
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
       "C3: " + ratio("C3") + " against std::sqrt on the teapot's spans (claimed 2.4×); C1, C2: the printed "
           "polynomials miss their error claims (rounded to three decimals)."},
  };
  d.table({"method", "published work", "this tool's measurements"}, rows);
}

} // namespace

int cmd_report(const ReportOptions& ro) {
  claims::SpeedResults storage;
  claims::Options options;
  as_usage_error("--bench", [&] {
    options = claims::make_options(ro.bench, ro.quick ? std::min(ro.samples, 2001) : ro.samples, storage,
                                   !ro.formulas);
  });
  // The folder only once the options are good: a bad --bench leaves none.
  const fs::path dir = ro.out;
  {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw UsageError(fmt::format("--out {}: cannot create the folder ({})", ro.out,
                                   ec ? ec.message() : "a file of that name exists"));
  }
  // The quick look renders C10's triangle from the formulas (the hardware
  // images of the contact sheet stay, at a quarter of the size).
  const claims::MethodRenderer renderer = options.renderer;
  if (ro.quick) {
    options.span_samples = 20;
    options.renderer = {};
  }
  Progress progress("report");
  const claims::Evaluation ev = claims::evaluate(options);
  const auto costs = claims::method_costs();

  Output out;
  Doc d;
  d.heading(1, "Dembitsky (VNTU, 2025), measured: errors, CPU speed, hardware cost", "top");
  d.para("This page compares the methods of O. M. Dembitsky's thesis High-performance software and hardware for "
         "rendering graphic scenes with the conventional way, on three counts: their error (the formulas in double "
         "and the simulated fixed-point hardware), their speed as software on a CPU, and their cost as hardware. "
         "It is generated by hwsim report; regenerate it with:");
  d.code("cmake --build build --target hwsim cpu_bench\n"
         "build/bench/cpu_bench --summary cpu_bench.json   # optional: Google Benchmark timings\n"
         "build/hwsim report --out docs/report --bench cpu_bench.json");
  const bool hw_images = static_cast<bool>(renderer);
  if (!hw_images)
    d.para("Images in this version come from each method's formulas in double (the normal path and specular model "
           "the hardware implements, without its fixed-point rounding): the simulated render pipeline is not "
           "wired into the report yet. The claims and costs are complete.");

  claims_section(d, ev);
  speed_section(d, ev.speed);
  cost_section(d, costs);

  d.heading(2, "Plots", "plots");
  const int n = ro.quick ? 201 : 801, hw_n = ro.quick ? 41 : 201;
  d.heading(3, "Approximation error against its input", "plot-approx");
  out.svg("approx_inv_sqrt.svg", inv_sqrt_plot(n, hw_n));
  d.figure("approx_inv_sqrt.svg", "1/sqrt(2+z) of §2.1: the printed first- and second-order sets, fitted sets, "
                                  "and the fig2_5 schematic at 16 fraction bits (dashed).");
  out.svg("approx_h.svg", h_plot(n, hw_n));
  d.figure("approx_h.svg", "h(r) of §2.2: the printed cubic, fitted quadratics and cubics, and the h schematic "
                           "(dashed).");
  out.svg("approx_arccos.svg", arccos_plot(n, hw_n));
  d.figure("approx_arccos.svg", "arccos of Table 3.1 (§3.2), piecewise: as printed and fitted, and the fig3_3 "
                                "schematic (dashed). The last row, [0.96, 1], is not a fit.");

  d.heading(3, "Specular models against cos^n γ", "plot-specular");
  for (const double nn : {10.0, 50.0, 100.0}) {
    const std::string f = fmt::format("specular_n{}.svg", nn);
    out.svg(f, specular_plot(nn, ro.quick ? 121 : 481));
    d.figure(f, fmt::format("The specular models against the exact cos^n γ for n = {}.", nn));
  }

  d.heading(3, "Error against fraction bits", "plot-bits");
  std::vector<std::string> bit_notes;
  const std::vector<int> fracs = ro.quick ? std::vector<int>{8, 16} : std::vector<int>{8, 10, 12, 14, 16, 18, 20};
  out.svg("frac_bits.svg", frac_bits_plot(ro.quick ? 6 : 120, fracs, bit_notes));
  d.figure("frac_bits.svg", "Each scheme swept (its sweep inputs, default parameters) at several --frac-bits: the "
                            "error falls with the word until it meets the approximation's own.");
  if (!bit_notes.empty()) d.list(bit_notes);

  d.heading(2, "Rendered comparison", "images");
  d.para("Each complete method against the exact Blinn–Phong reference on the same pixels; beside each image its "
         "difference as a heat map (0 black … 16 levels and above pale yellow).");
  std::vector<SceneImages> scenes;
  for (const std::string name : {"spheres", "teapot"}) {
    std::vector<std::vector<std::pair<std::string, std::string>>> cells;
    scenes.push_back(render_scene(name, ro.quick, renderer, out, cells));
    d.heading(3, name, "images-" + name);
    d.sheet(cells);
    std::vector<std::vector<std::string>> mt;
    for (std::size_t i = 0; i < scenes.back().metrics.size(); ++i) {
      const auto& [m, met] = scenes.back().metrics[i];
      mt.push_back({m.label(), scenes.back().sources[i], fmt::format("{:.3f}", met.overall.rmse),
                    fmt::format("{:.2f}", met.overall.psnr), std::to_string(met.overall.max_abs),
                    fmt::format("{:.4g}", met.overall.nmse), fmt::format("{:.2f} %", 100 * met.overall.over_1)});
    }
    d.table({"method", "image from", "RMSE", "PSNR dB", "max", "NMSE", "pixels > 1 level"}, mt);
  }
  d.heading(3, "Image error against cost", "plot-cost");
  for (const auto& si : scenes) {
    const std::string f = "cost_" + si.scene + ".svg";
    out.svg(f, cost_plot(si, costs));
    d.figure(f, "Image error (RMSE in 8-bit levels) against the method's gate equivalents, " + si.scene +
                    (hw_images ? " (quadratic, Horner shares the direct quadratic's image: Fig. 4.10 has no Fig. "
                                 "2.9b path, and the two differ only in rounding)."
                               : "; images from the methods' formulas in double."));
  }

  prior_art_section(d, ev);

  out.text.emplace_back("claims.json", claims::claims_json(ev.claims).dump(2) + "\n");
  out.text.emplace_back("cpu_timings.json", claims::speed_json(ev.speed).dump(2) + "\n");
  std::vector<std::string> files;
  for (const auto& [name, text] : out.text) files.push_back(name);
  for (const auto& [name, img] : out.png) files.push_back(name);
  d.heading(2, "Files", "files");
  d.para("Everything this page shows, written beside it by hwsim report: " + [&] {
    std::string s;
    for (const auto& f : files) s += (s.empty() ? "" : ", ") + f;
    return s;
  }() + ".");

  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>hwsim report: the thesis's methods measured</title>\n<style>\n"
      "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;line-height:1.4;color:#222}\n"
      "table{border-collapse:collapse;margin:1em 0;font-size:90%}\n"
      "th,td{border:1px solid #bbb;padding:4px 6px;vertical-align:top;text-align:left}\n"
      "th{background:#eee}\ntd.holds{background:#d7f0d7;font-weight:bold}\n"
      "td.fails{background:#f6d3d3;font-weight:bold}\ntd.conditional{background:#f7ecc8;font-weight:bold}\n"
      "figure{margin:1em 0}\nfigcaption{font-size:90%;color:#444}\nimg{max-width:100%}\n"
      "table.sheet td{border:none}\n"
      "pre{background:#f4f4f4;padding:8px;overflow-x:auto}\n</style>\n</head>\n<body>\n" +
      d.html + "</body>\n</html>\n";
  out.text.emplace_back("index.html", html);
  out.text.emplace_back("report.md", d.md);

  progress.stop();
  // Everything is computed: write (each file through a temporary, renamed).
  for (const auto& [name, img] : out.png) render::write_png(img, dir / name);
  for (const auto& [name, text] : out.text) write_file_atomic((dir / name).string(), text);
  std::cout << fmt::format("report: {} ({} files; open {})\n", dir.string(), out.text.size() + out.png.size(),
                           (dir / "index.html").string());
  return 0;
}

} // namespace hwsim::host
