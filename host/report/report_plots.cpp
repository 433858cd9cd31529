#include "host/report/report_plots.hpp"

#include "blocks/benches/catalogue.hpp"
#include "blocks/numerics/approx.hpp"
#include "host/cli/sweep_core.hpp"
#include "host/report/claims.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <string>
#include <utility>

namespace hwsim::host::report {

namespace {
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

// An approximation's error over its domain: log y from `ymin`, the legend
// outside (inside, it covers the curves at the domain's ends).
plot::Plot error_plot(std::string title, std::string xlabel, std::string ylabel, double ymin) {
  plot::Plot p;
  p.title = std::move(title);
  p.xlabel = std::move(xlabel);
  p.ylabel = std::move(ylabel);
  p.log_y = true;
  p.ymin = ymin;
  p.legend_outside = true;
  return p;
}

} // namespace

plot::Plot inv_sqrt_plot(int n, int hw_n) {
  const auto sets = approx::inv_sqrt_sets();
  plot::Plot p = error_plot("1/sqrt(2 + z) on [√2, 2]: |p(z) − f(z)|", "z = 2 cos ψ", "absolute error", 1e-7);
  const double lo = std::numbers::sqrt2, hi = 2;
  for (const char* name : {"thesis-1", "thesis-2", "minimax-abs-1", "chebyshev-2", "minimax-abs-2"})
    p.series.push_back(poly_abs_series(name, approx::inv_sqrt_2pz, approx::find_set(sets, name).a, lo, hi, n));
  p.series.push_back(hw_abs_series("fig2_5, thesis-2, 16 bits", "fig2_5", "coeffs=thesis-2", "z", "y", lo, hi, hw_n));
  p.series.push_back(
      hw_abs_series("fig2_5, minimax-abs-2, 16 bits", "fig2_5", "coeffs=minimax-abs-2", "z", "y", lo, hi, hw_n));
  return p;
}

plot::Plot h_plot(int n, int hw_n) {
  const auto sets = approx::h_sets();
  plot::Plot p = error_plot("h(r) = 1/sqrt(2(1 + r)) on [0, 1]: |p(r) − h(r)|", "r = N_l·N_p", "absolute error", 1e-7);
  for (const char* name : {"thesis-3", "chebyshev-2", "minimax-abs-2", "chebyshev-3", "minimax-rel-3"})
    p.series.push_back(poly_abs_series(name, approx::h_of_r, approx::find_set(sets, name).a, 0, 1, n));
  p.series.push_back(hw_abs_series("h, thesis-3, 16 bits", "h", "coeffs=thesis-3", "r", "h", 0, 1, hw_n));
  return p;
}

plot::Plot arccos_plot(int n, int hw_n) {
  const auto rows = approx::table31_printed();
  const auto fitted = approx::fitted_arccos_rows();
  // (The legend inside would cover the last row's error near x = 1.)
  plot::Plot p = error_plot("arccos x by Table 3.1: |p(x) − arccos x|", "x", "absolute error (rad)", 1e-6);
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
    {"blinn", "cos^n γ (exact)"},       {"cq2", "cosine-quadratic, Fig. 3.6"},
    {"cq7", "7n/16 variant, Fig. 3.7"}, {"lyon4", "Lyon, k = 4"},
    {"lyon8", "Lyon, k = 8"},           {"schlick", "Schlick"}};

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
  p.legend_outside = true;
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
  p.markers = true;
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
        s.y.push_back(v.outputs.front().err.max_abs().value_or(NAN));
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

} // namespace hwsim::host::report
