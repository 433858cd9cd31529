// The specular models' shared port table, references and lobe measurements.
#include "blocks/benches/ch3/specular.hpp"

#include "blocks/benches/catalogue.hpp"
#include "blocks/figures/ch3/fig3_6.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

namespace specular {

double phong(double c, double n) {
  if (n == 0) return 1;
  return c > 0 ? std::pow(c, n) : 0.0;
}

double exact_half_max(double n) { return std::acos(std::exp2(-1.0 / n)); }

namespace {
Format cos_format(const Bench& s) {
  for (const auto& p : s.ports())
    if (p.input && p.name == "cos_gamma") return p.format;
  throw std::invalid_argument(s.info().id + " has no input cos_gamma: not a specular model");
}

Point run_point(Bench& s, unsigned n, double gamma, Format fc) {
  const double c = std::cos(gamma);
  const Values in{{"cos_gamma", {c}}, {"n", {static_cast<double>(n)}}, {"ks", {1.0, 1.0, 1.0}}};
  Point p;
  p.gamma = gamma;
  p.c_word = fc.to_double(from_double(c, fc, Quant::round_half_even, Overflow::saturate).bits);
  p.clocks = s.run(in);
  p.w = s.outputs().at("w").at(0);
  return p;
}

double grid_gamma(std::size_t i, std::size_t points) {
  return (std::numbers::pi / 2) * static_cast<double>(i) / static_cast<double>(points - 1);
}

// Where a lobe sampled on the grid falls through 1/2 (linear between the two
// grid points around it); NaN if it starts below 1/2 or never falls.
double half_max_of(const std::vector<double>& w, std::size_t points) {
  if (w.empty() || w[0] < 0.5) return NAN;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (w[i] < 0.5) {
      const double g0 = grid_gamma(i - 1, points), g1 = grid_gamma(i, points);
      return g0 + (w[i - 1] - 0.5) / (w[i - 1] - w[i]) * (g1 - g0);
    }
  return NAN;
}

double energy_ratio_of(const std::vector<double>& w, unsigned n, std::size_t points) {
  double e = 0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double g0 = grid_gamma(i, points), g1 = grid_gamma(i + 1, points);
    e += 0.5 * (g1 - g0) * (w[i] * std::sin(g0) + w[i + 1] * std::sin(g1));
  }
  return e * (n + 1.0);
}
} // namespace

Point run_at(Bench& s, unsigned n, double gamma) { return run_point(s, n, gamma, cos_format(s)); }

Lobe sweep_lobe(Bench& s, unsigned n, std::size_t points) {
  points = std::max<std::size_t>(points, 2);
  const Format fc = cos_format(s);
  Lobe l;
  std::vector<double> w;
  for (std::size_t i = 0; i < points; ++i) {
    Point p = run_point(s, n, grid_gamma(i, points), fc);
    const double err = std::fabs(p.w - phong(std::cos(p.gamma), n));
    if (err > l.peak_err) {
      l.peak_err = err;
      l.peak_at = p.gamma;
    }
    if (p.w > 0) l.support_end = p.gamma;
    l.max_clocks = std::max(l.max_clocks, p.clocks);
    w.push_back(p.w);
    l.points.push_back(p);
  }
  l.half_max = half_max_of(w, points);
  l.energy_ratio = energy_ratio_of(w, n, points);
  return l;
}

FormulaLobe formula_lobe(const std::function<double(double)>& f, unsigned n, std::size_t points) {
  points = std::max<std::size_t>(points, 2);
  std::vector<double> w;
  for (std::size_t i = 0; i < points; ++i) w.push_back(f(std::cos(grid_gamma(i, points))));
  return {half_max_of(w, points), energy_ratio_of(w, n, points)};
}

} // namespace specular

namespace {
std::string deg(double rad) { return std::isnan(rad) ? "-" : fmt::format("{:.2f}°", rad * 180 / std::numbers::pi); }
} // namespace

SpecularBench::SpecularBench(ParamReader& r) : params_(r.given()), ref_(r.choice("reference", {"phong", "model"})) {}

void SpecularBench::attach(figures::SpecularModel& dev, const ParamReader& r) {
  dev_ = &dev;
  Bench::attach(dev, r);
}

microcode::Program SpecularBench::load_program(ParamReader& r) { return r.program("specular_load"); }

std::vector<PortSpec> SpecularBench::ports() const {
  const double nmax = n_max();
  return {
      // clang-format off
      {"cos_gamma", true, Shape::scalar, dev_->cos_gamma.format(), "cos γ = N·H (RG1)", 0, 1,
       "[0, 1] (the hemisphere toward H; below 0 there is no highlight)", {0.99}},
      {"n", true, Shape::scalar, dev_->n.format(), "specular exponent (RG2)", 1, nmax,
       fmt::format("whole numbers 1…{}", n_max()), {50}},
      {"ks", true, Shape::vector3, dev_->ks_r.format(), "ks·I_light for R, G, B (RG3–RG5)", 0, 1, "components in [0, 1]",
       {0.9, 0.7, 0.5}},
      {"w", false, Shape::scalar, w_word().format(), w_meaning(), 0, 0, "", {}},
      {"spec", false, Shape::vector3, dev_->mul3.p.format(), "specular intensity R, G, B = W·RG3…RG5 (MUL3–MUL5)", 0, 0,
       "", {}, true},
      // clang-format on
  };
}

void SpecularBench::load(const Values& in) {
  const double c = get(in, "cos_gamma", 1)[0];
  const double nv = get(in, "n", 1)[0];
  load_words(*dev_, c, nv, get(in, "ks", 3));
}

void SpecularBench::load_words(figures::SpecularModel& dev, double c, double nv, const std::vector<double>& ks) {
  put(dev.cos_gamma, "cos_gamma", c);
  if (nv != std::floor(nv)) throw InputError(fmt::format("input n: the exponent is a whole number, not {}", nv));
  put(dev.n, "n", nv);
  put(dev.ks_r, "ks", ks[0]);
  put(dev.ks_g, "ks", ks[1]);
  put(dev.ks_b, "ks", ks[2]);
}

Values SpecularBench::outputs() const {
  // clang-format off
  return {{"w", {w_word().to_double()}},
          {"spec", {dev_->mul3.p.to_double(), dev_->mul4.p.to_double(), dev_->mul5.p.to_double()}}};
  // clang-format on
}

Values SpecularBench::reference(const Values& in) const {
  double c = in.at("cos_gamma").at(0);
  const double nv = in.at("n").at(0);
  std::vector<double> ks = in.at("ks");
  double w;
  if (ref_ == "model") {
    auto word = [](double v, Format f) {
      return f.to_double(from_double(v, f, Quant::round_half_even, Overflow::saturate).bits);
    };
    c = word(c, dev_->cos_gamma.format());
    for (double& k : ks) k = word(k, dev_->ks_r.format());
    w = model(c, nv);
  } else {
    w = specular::phong(c, nv);
  }
  return {{"w", {w}}, {"spec", {ks[0] * w, ks[1] * w, ks[2] * w}}};
}

std::vector<Values> SpecularBench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                                const std::map<std::string, Range>& ranges) const {
  Rng rng(seed);
  double nlo = 1, nhi = n_max(), clo = 0, chi = 1;
  if (auto it = ranges.find("n"); it != ranges.end()) {
    nlo = std::max(0.0, std::ceil(it->second.lo));
    nhi = std::min<double>(n_max(), std::floor(it->second.hi));
    if (nlo > nhi) nlo = nhi = std::clamp(std::round(it->second.lo), 0.0, double(n_max()));
  }
  if (auto it = ranges.find("cos_gamma"); it != ranges.end()) {
    clo = std::clamp(it->second.lo, -1.0, 1.0);
    chi = std::clamp(it->second.hi, -1.0, 1.0);
  }
  std::vector<double> ladder;
  for (double v : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, double(n_max())})
    if (v >= nlo && v <= nhi) ladder.push_back(v);
  if (ladder.empty()) ladder.push_back(nlo);
  const std::size_t g = samples / 2;
  const std::size_t per_n = std::max<std::size_t>(2, (g + ladder.size() - 1) / ladder.size());
  const double glo = std::acos(chi), ghi = std::acos(clo);
  std::vector<Values> out;
  for (std::size_t k = 0; k < samples; ++k) {
    double c, nv;
    std::vector<double> ks{1.0, 1.0, 1.0};
    if (k < g) {
      nv = ladder[k % ladder.size()];
      const double t = static_cast<double>(k / ladder.size()) / static_cast<double>(per_n - 1);
      c = std::cos(glo + (ghi - glo) * std::min(t, 1.0));
    } else {
      nv = std::min(nhi, nlo + std::floor(rng.uniform(0, 1) * (nhi - nlo + 1)));
      c = rng.uniform(clo, chi);
      for (double& v : ks) v = rng.uniform(0, 1);
    }
    out.push_back({{"cos_gamma", {c}}, {"n", {nv}}, {"ks", ks}});
  }
  return out;
}

std::vector<const Signal*> SpecularBench::registers() const {
  auto r = Bench::registers();
  std::sort(r.begin(), r.end(), [](const Signal* a, const Signal* b) { return a->path() < b->path(); });
  return r;
}

namespace {
/// The datapath's own rounding, max |W_hw − model(cos γ word, n)|, over every
/// exponent n = 1 … n_max — odd and even apart, since the wired n/2 is exact
/// only for even n (Fig. 3.6: odd n round MUL1's product as well) — at
/// `points` values of γ each.
struct Rounding {
  double lsb[2] = {0, 0}; ///< [even, odd], in LSBs of W
  unsigned at_n[2] = {0, 0};
  double at_gamma[2] = {0, 0};
};
Rounding every_n_rounding(SpecularBench& m, std::size_t points) {
  Rounding r;
  const double lsb = m.w_word().format().lsb();
  for (unsigned nv = 1; nv <= m.n_max(); ++nv)
    for (const auto& q : specular::sweep_lobe(m, nv, points).points) {
      const double e = std::fabs(q.w - m.model(q.c_word, nv)) / lsb;
      const int odd = nv % 2;
      if (e > r.lsb[odd]) r.lsb[odd] = e, r.at_n[odd] = nv, r.at_gamma[odd] = q.gamma;
    }
  return r;
}
} // namespace

std::vector<Table> SpecularBench::sweep_analysis(std::size_t samples) {
  const std::size_t points = std::max<std::size_t>(samples, 200);
  const std::string id = info().id;
  const double lsb = w_word().format().lsb();
  std::vector<Table> out;

  Table lobe{fmt::format("{}: W against cos^n γ over γ = 0°…90° ({} values, through the hardware, ks = 1); "
                         "energy = ∫W sin γ dγ ÷ 1/(n+1); rounding = max |W_hw − model(cos γ word)| at that n "
                         "(every n below)",
                         id, points),
             {"n", "peak |err|", "at γ", "clamp γ", "W>0 to γ", "γ½ exact", "γ½ model", "γ½ hw", "energy model",
              "energy hw", "rounding"},
             {}};
  for (unsigned nv : specular::analysis_n) {
    if (nv > n_max()) continue;
    const auto l = specular::sweep_lobe(*this, nv, points);
    const auto fl = specular::formula_lobe([&](double c) { return model(c, nv); }, nv, points);
    double rounding = 0;
    for (const auto& p : l.points) rounding = std::max(rounding, std::fabs(p.w - model(p.c_word, nv)));
    const double cc = clamp_cos(nv);
    lobe.rows.push_back({std::to_string(nv), fmt::format("{:.3e}", l.peak_err), deg(l.peak_at),
                         cc > -1 ? deg(std::acos(cc)) : "none", deg(l.support_end), deg(specular::exact_half_max(nv)),
                         deg(fl.half_max), deg(l.half_max), fmt::format("{:.4f}", fl.energy_ratio),
                         fmt::format("{:.4f}", l.energy_ratio), fmt::format("{:.2f} LSB", rounding / lsb)});
  }
  out.push_back(std::move(lobe));

  // The rounding over the whole domain of n: the rows above are four even
  // exponents, and odd ones round more.
  const std::size_t rpoints = std::max<std::size_t>(points / 8, 64);
  const Rounding every = every_n_rounding(*this, rpoints);
  Table all_n{fmt::format("{}: the datapath's own rounding max |W_hw − model(cos γ word)| over every n = 1…{} "
                          "({} values of γ each)",
                          id, n_max(), rpoints),
              {"exponents", "rounding", "at n", "at γ"},
              {}};
  for (int odd : {0, 1})
    all_n.rows.push_back({odd ? "odd n" : "even n", fmt::format("{:.2f} LSB", every.lsb[odd]),
                          std::to_string(every.at_n[odd]), deg(every.at_gamma[odd])});
  out.push_back(std::move(all_n));

  // The error's shape: W_hw − cos^n γ at multiples of the exact half-maximum
  // angle, the same multiples for every n, so lobes of any width compare.
  Table shape{fmt::format("{}: W_hw − cos^n γ at γ = r·γ½ (γ½ the exact half-maximum angle of each n)", id), {"r"}, {}};
  for (unsigned nv : specular::analysis_n)
    if (nv <= n_max()) shape.columns.push_back(fmt::format("n={}", nv));
  for (double r : {0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 4.0}) {
    std::vector<std::string> row{fmt::format("{:.2f}", r)};
    for (unsigned nv : specular::analysis_n) {
      if (nv > n_max()) continue;
      const double g = std::min(r * specular::exact_half_max(nv), std::numbers::pi / 2);
      const auto p = specular::run_at(*this, nv, g);
      row.push_back(fmt::format("{:+.3e}", p.w - specular::phong(std::cos(g), nv)));
    }
    shape.rows.push_back(std::move(row));
  }
  out.push_back(std::move(shape));

  // Against the word width: the same schematic rebuilt at each frac_bits.
  const std::size_t wpoints = std::max<std::size_t>(points / 4, 200);
  Table widths{fmt::format("{}: peak |W_hw − cos^n γ| against the fraction bits F of the datapath ({} values of γ); "
                           "rounding = max |W_hw − model(cos γ word)| in LSBs of that width over every n = 1…{} "
                           "({} values of γ each)",
                           id, wpoints, n_max(), std::max<std::size_t>(wpoints / 8, 32)),
               {"frac_bits"},
               {}};
  for (unsigned nv : specular::analysis_n)
    if (nv <= n_max()) widths.columns.push_back(fmt::format("n={}", nv));
  widths.columns.push_back("rounding");
  for (int f : {8, 10, 12, 14, 16, 18, 20, 24}) {
    Params p = params_;
    p.values["frac_bits"] = std::to_string(f);
    p.values.erase("reference");
    Instance inst = instantiate(id, p);
    auto& m = static_cast<SpecularBench&>(*inst.top);
    std::vector<std::string> row{std::to_string(f)};
    for (unsigned nv : specular::analysis_n) {
      if (nv > n_max()) continue;
      row.push_back(fmt::format("{:.3e}", specular::sweep_lobe(m, nv, wpoints).peak_err));
    }
    const Rounding r = every_n_rounding(m, std::max<std::size_t>(wpoints / 8, 32));
    row.push_back(fmt::format("{:.2f}", std::max(r.lsb[0], r.lsb[1])));
    widths.rows.push_back(std::move(row));
  }
  out.push_back(std::move(widths));
  return out;
}

} // namespace hwsim::schematics
