// Fig. 3.5's bench, the thesis's step-cosine approximation, and the analyses.
#include "blocks/benches/ch3/fig3_5.hpp"

#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics {

namespace {

constexpr double pi = std::numbers::pi;

// θ of the reference: the exact step the inputs describe.
double theta_of(const Values& in, bool thesis, int m) {
  return thesis ? in.at("phi")[0] / (m - 1) : std::acos(std::clamp(in.at("cos_step")[0], -1.0, 1.0));
}

// K(t): the derived bound on pixel t's error in units of u = 2^−(F+1), for
// |x| ≤ 1 and an exact step cosine (the top of the file).
double bound_factor(int t) { return 1.5 * t * (t - 1.0) + 2.0 * t - 1; }

double closed_form_theta(double i0, double i1, double theta, int t) {
  const double s = std::sin(theta);
  const double u = s > 0 ? std::sin(t * theta) / s : t; // U_{t−1}(cos θ) → t as θ → 0
  return i0 * std::cos(t * theta) + (i1 - std::cos(theta) * i0) * u;
}

} // namespace

figures::Fig3_5::Config Fig3_5Bench::config(ParamReader& r) {
  figures::Fig3_5::Config c;
  c.frac = r.whole("frac_bits", 29, 8, 48);
  c.program = r.program("fig3_5");
  return c;
}

Fig3_5Bench::Fig3_5Bench(Simulator& sim, ParamReader r)
    : cfg_(config(r)), thesis_(r.choice("cos", {"exact", "thesis"}) == "thesis"), dev(sim, "fig3_5", cfg_) {
  attach(dev, r);
}

double Fig3_5Bench::thesis_cos(double phi, int m) { return (std::cos(phi) - 1) / ((m - 1.0) * (m - 1.0)) + 1; }

double Fig3_5Bench::closed_form(double i0, double i1, double c, int t) {
  return closed_form_theta(i0, i1, std::acos(std::clamp(c, -1.0, 1.0)), t);
}

std::vector<PortSpec> Fig3_5Bench::ports() const {
  const Format fv = dev.i0.format();
  std::vector<PortSpec> p{
      // clang-format off
      {"i0", true, Shape::scalar, fv, "I(0) = N_a·L (or N_a·H), from software → RG1", -1, 1, "[−1, 1]", {0.6}},
      {"i1", true, Shape::scalar, fv, "I(1) = N(1/(m−1))·L, the second pixel, from software → RG3", -1, 1, "[−1, 1]",
       {0.6 * std::cos(0.1) + 0.8 * std::sin(0.1)}},
      // clang-format on
  };
  if (thesis_)
    // clang-format off
    p.push_back({"phi", true, Shape::scalar, Format::u(2 + cfg_.frac, cfg_.frac),
                 "φ between N_a and N_b (rad); the set-up puts (cos φ − 1)/(m−1)² + 1 into RG2", 0, pi / 2,
                 "[0, π/2]", {1.5}});
  // clang-format on
  else
    // clang-format off
    p.push_back({"cos_step", true, Shape::scalar, dev.cos_bus.format(), "cos θ, θ = φ/(m−1) the per-pixel angle → RG2", 0,
                 1, "[0, 1] (θ ≤ 90°)", {std::cos(0.1)}});
  p.push_back({"m", true, Shape::scalar, Format::u(11, 0), "span length in pixels (m − 2 → CT)", 2,
               figures::Fig3_5::max_m, fmt::format("whole numbers 2–{}", figures::Fig3_5::max_m), {16}});
  p.push_back({"i", false, Shape::span, dev.fb.d.format(), "I per pixel, pixel i at t = i/(m−1) (frame buffer FB)", 0, 0,
               "", {}});
  // clang-format on
  return p;
}

void Fig3_5Bench::load(const Values& in) {
  const int m = get_whole(in, "m", 2, figures::Fig3_5::max_m);
  const double a = get(in, "i0", 1)[0], b = get(in, "i1", 1)[0];
  const double c = thesis_ ? thesis_cos(get(in, "phi", 1)[0], m) : get(in, "cos_step", 1)[0];
  load_span(dev, a, b, c, m, thesis_ ? "phi" : "cos_step");
  m_ = m;
}

void Fig3_5Bench::load_span(figures::Fig3_5& dev, double a, double b, double c, int m, const char* cos_port) {
  auto& i0 = dev.i0;
  auto& i1 = dev.i1;
  auto& cos_bus = dev.cos_bus;
  put(i0, "i0", a);
  put(i1, "i1", b);
  put(cos_bus, cos_port, c);
  // The recurrence's values with the word RG2 will hold: a sinusoid of
  // amplitude |(i0, (i1 − c·i0)/sin θ)|. Past ±2, 2I·cos θ leaves MUL's range;
  // true dot products never get there, so such inputs are not a span's.
  // The words as the registers will hold them, quantised here: the buses'
  // writes are committed only at the next update phase, so reading them back
  // (i0.to_double()) would give the previous span's values.
  const double cq = cos_bus.format().to_double(from_double(c, cos_bus.format()).bits);
  const double i0q = i0.format().to_double(from_double(a, i0.format()).bits);
  const double i1q = i1.format().to_double(from_double(b, i1.format()).bits);
  double peak = 0;
  for (int t = 0; t < m; ++t) peak = std::max(peak, std::fabs(closed_form(i0q, i1q, cq, t)));
  if (peak > 1.9)
    throw InputError(fmt::format("inputs i0 = {}, i1 = {} with cos θ = {} make values up to {:.3g} over {} pixels, "
                                 "beyond the datapath's ±2: i1 is not the next pixel of a span through i0",
                                 a, b, c, peak, m));
  dev.m2.write(static_cast<std::uint64_t>(m - 2));
  dev.fb.clear(static_cast<std::size_t>(m));
}

Values Fig3_5Bench::outputs() const {
  refuse_overrun();
  return {{"i", dev.fb.values()}};
}

std::string Fig3_5Bench::overrun() const {
  const std::size_t k = dev.fb.words().size();
  if (k <= static_cast<std::size_t>(m_)) return {};
  return fmt::format("FB holds {} intensities for a span of {} pixels", k, m_);
}

Values Fig3_5Bench::reference(const Values& in) const {
  const int m = static_cast<int>(in.at("m")[0]);
  const double th = theta_of(in, thesis_, m);
  std::vector<double> out(m);
  for (int t = 0; t < m; ++t) out[t] = closed_form_theta(in.at("i0")[0], in.at("i1")[0], th, t);
  return {{"i", out}};
}

Values Fig3_5Bench::inputs_for(const std::array<double, 3>& na, const std::array<double, 3>& nb,
                               const std::array<double, 3>& v, int m, bool thesis) {
  const double phi =
      std::atan2(std::sqrt(std::max(0.0, 1 - angular::dot(na, nb) * angular::dot(na, nb))), angular::dot(na, nb));
  // clang-format off
  Values in{{"i0", {angular::dot(na, v)}},
            {"i1", {angular::dot(angular::slerp(na, nb, 1.0 / (m - 1)), v)}},
            {"m", {static_cast<double>(m)}}};
  // clang-format on
  if (thesis) in["phi"] = {phi};
  else in["cos_step"] = {std::cos(phi / (m - 1))};
  return in;
}

std::vector<SweepDimension> Fig3_5Bench::sweep_dimensions() const {
  // The span's angle φ (not an input: i0, i1 and cos_step are set up from
  // it) and m; φ up to 90°, cos_step's domain.
  auto d = scalar_dimensions({"m"});
  d.insert(d.begin(), SweepDimension{"phi", 0, pi / 2, "[0, π/2] (the angle between the span's end normals, rad)"});
  return d;
}

std::vector<Values> Fig3_5Bench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                              const std::map<std::string, Range>& ranges) const {
  // End normals at an angle in [0, 90°] (phi's range under cos=thesis), a
  // random light direction, m over its whole domain 2–1024, spread
  // geometrically. The same seed gives the same spans under both cos variants.
  // Just inside 90°: φ is recomputed from the vectors, and a rounding past
  // π/2 would leave phi's documented domain.
  std::vector<Values> out;
  for (const auto& sp : angular::sweep_spans(samples, seed, ranges, figures::Fig3_5::max_m, 0.0, pi / 2 - 1e-12))
    out.push_back(inputs_for(sp.na, sp.nb, sp.h, sp.m, thesis_));
  return out;
}

std::vector<Table> Fig3_5Bench::sweep_analysis(std::size_t samples) {
  std::vector<Table> tables;
  auto make = [&](int frac, bool thesis) {
    Params p;
    p.values = {{"frac_bits", std::to_string(frac)}, {"cos", thesis ? "thesis" : "exact"}};
    return instantiate("fig3_5", p);
  };
  // 1. The thesis's cos(φ/(m−1)) ≈ (cos φ − 1)/(m−1)² + 1 is cos's Taylor
  // series with the φ⁴ term divided by (m−1)² instead of (m−1)⁴: it is high
  // by ≈ φ⁴/(24(m−1)²), so each step's angle is short by ≈ φ³/(24(m−1)²)
  // and the span's end by ≈ φ³/24 whatever m is. The hardware rows run
  // I(t) = cos(tθ) and sin(tθ) (L = N_a and L along the span's tangent).
  {
    Table t;
    t.title = fmt::format("fig3_5: endpoint drift of the thesis's cos(φ/(m−1)) ≈ (cos φ − 1)/(m−1)² + 1 (frac_bits {})",
                          cfg_.frac);
    t.columns = {"φ°",
                 "m",
                 "cos θ exact",
                 "thesis",
                 "end angle drift°",
                 "φ³/24 (°)",
                 "end err thesis",
                 "end err exact",
                 "max err thesis"};
    auto thesis_hw = make(cfg_.frac, true), exact_hw = make(cfg_.frac, false);
    for (double deg : {15.0, 30.0, 45.0, 60.0, 75.0, 90.0})
      for (int m : {4, 16, 64, 256, 1024}) {
        const double phi = deg * pi / 180, th = phi / (m - 1);
        const double ct = thesis_cos(phi, m);
        const double drift = (m - 1) * (th - std::acos(ct));
        double end_t = 0, end_e = 0, max_t = 0;
        for (int phase = 0; phase < 2; ++phase) {
          const double a = phase ? 0.0 : 1.0, b = phase ? std::sin(th) : std::cos(th);
          Values vt{{"i0", {a}}, {"i1", {b}}, {"phi", {phi}}, {"m", {double(m)}}};
          Values ve{{"i0", {a}}, {"i1", {b}}, {"cos_step", {std::cos(th)}}, {"m", {double(m)}}};
          thesis_hw.top->run(vt);
          exact_hw.top->run(ve);
          const auto ht = thesis_hw.top->outputs().at("i"), he = exact_hw.top->outputs().at("i");
          const auto rt = thesis_hw.top->reference(vt).at("i");
          end_t = std::max(end_t, std::fabs(ht.back() - rt.back()));
          end_e = std::max(end_e, std::fabs(he.back() - rt.back()));
          for (std::size_t i = 0; i < ht.size(); ++i) max_t = std::max(max_t, std::fabs(ht[i] - rt[i]));
        }
        t.rows.push_back({fmt::format("{:.0f}", deg), std::to_string(m), fmt::format("{:.9f}", std::cos(th)),
                          fmt::format("{:.9f}", ct), fmt::format("{:.4f}", drift * 180 / pi),
                          fmt::format("{:.4f}", std::pow(phi, 3) / 24 * 180 / pi), fmt::format("{:.3e}", end_t),
                          fmt::format("{:.3e}", end_e), fmt::format("{:.3e}", max_t)});
      }
    tables.push_back(std::move(t));
  }
  // 2. Fraction bits against span length (cos=exact, so only the fixed
  // point counts): max abs error over random spans, φ 0–90°.
  {
    const std::size_t n = std::clamp<std::size_t>(samples / 20, 4, 24);
    const std::vector<int> lengths{16, 64, 256, 1024};
    const std::vector<int> fracs{12, 16, 20, 24, 28, 32, 36, 40};
    Table t;
    t.title = fmt::format("fig3_5: max abs error against frac_bits (cos=exact, {} spans per cell, φ 0–90°)", n);
    t.columns = {"frac_bits"};
    for (int m : lengths) t.columns.push_back(fmt::format("m={}", m));
    std::vector<std::vector<double>> err(fracs.size(), std::vector<double>(lengths.size(), 0));
    for (std::size_t fi = 0; fi < fracs.size(); ++fi) {
      auto inst = make(fracs[fi], false);
      for (std::size_t li = 0; li < lengths.size(); ++li) {
        const Range r{double(lengths[li]), double(lengths[li])};
        for (const auto& in : inst.top->sweep_inputs(n, 11, {{"m", r}})) {
          inst.top->run(in);
          const auto hw = inst.top->outputs().at("i"), ref = inst.top->reference(in).at("i");
          for (std::size_t i = 0; i < hw.size(); ++i) err[fi][li] = std::max(err[fi][li], std::fabs(hw[i] - ref[i]));
        }
      }
      std::vector<std::string> row{std::to_string(fracs[fi])};
      for (double e : err[fi]) row.push_back(fmt::format("{:.2e}", e));
      t.rows.push_back(row);
    }
    // The bits a span needs for a given error: the error halves per bit, so
    // read it off the first row at or below the target.
    for (double target : {1.0 / 512, 1e-4}) {
      std::vector<std::string> row{target > 1e-3 ? "measured: F for ≤2^−9" : "measured: F for ≤1e−4"};
      for (std::size_t li = 0; li < lengths.size(); ++li) {
        std::string cell = fmt::format(">{}", fracs.back());
        for (std::size_t fi = 0; fi < fracs.size(); ++fi)
          if (err[fi][li] <= target) {
            const double need = fracs[fi] - std::floor(std::log2(target / std::max(err[fi][li], 1e-300)));
            const int floor_bits = fi ? fracs[fi - 1] + 1 : fracs.front(); // the row above did not reach it
            cell = std::to_string(std::max(floor_bits, static_cast<int>(need)));
            break;
          }
        row.push_back(cell);
      }
      t.rows.push_back(row);
    }
    // What the derived bound (the top of the file) guarantees: the smallest F
    // with u·K(m − 1) ≤ target, u = 2^−(F+1).
    for (double target : {1.0 / 512, 1e-4}) {
      std::vector<std::string> row{target > 1e-3 ? "bound: F for ≤2^−9" : "bound: F for ≤1e−4"};
      for (int m : lengths)
        row.push_back(std::to_string(static_cast<int>(std::ceil(std::log2(bound_factor(m - 1) / target) - 1))));
      t.rows.push_back(row);
    }
    tables.push_back(std::move(t));
  }
  // 3. The same block on N·H (cos=exact, this instance's F): the recurrence
  // through N_a·H and N(θ)·H against N(t)·H on the slerp, beside Fig. 3.2's
  // cos γ on the same spans (its default formats), and the bound's u·K.
  {
    const std::size_t n = std::clamp<std::size_t>(samples / 20, 4, 24);
    Table t;
    t.title = fmt::format("fig3_5 on N·H: max |I(t) − N(t)·H| against fig3_2's cos γ on the same spans "
                          "({} spans per row, φ 0–90°, H random; fig3_5 frac_bits {})",
                          n, cfg_.frac);
    t.columns = {"m", "fig3_5 N·H", "bound u·K(m−1)", "fig3_2 cos γ", "fig3_5 clk/px", "fig3_2 clk/px"};
    auto rec = make(cfg_.frac, false);
    auto f32 = instantiate("fig3_2");
    for (int m : {16, 64, 256, 1024}) {
      Rng rng(29 + static_cast<std::uint64_t>(m));
      double e5 = 0, e2 = 0;
      std::uint64_t c5 = 0, c2 = 0;
      for (std::size_t k = 0; k < n; ++k) {
        auto [na, nb] = angular::random_pair(rng, rng.uniform(0, pi / 2 - 1e-12));
        const angular::Vec3 h = angular::random_unit(rng);
        const Values in5 = inputs_for(na, nb, h, m, false), in2 = Fig3_2Bench::inputs_for(na, nb, h, m);
        c5 += rec.top->run(in5);
        c2 += f32.top->run(in2);
        const auto o5 = rec.top->outputs().at("i"), o2 = f32.top->outputs().at("cos_gamma");
        for (int i = 0; i < m; ++i) {
          const double ref = angular::dot(angular::slerp(na, nb, double(i) / (m - 1)), h);
          e5 = std::max(e5, std::fabs(o5[i] - ref));
          e2 = std::max(e2, std::fabs(o2[i] - ref));
        }
      }
      const double px = double(n) * m;
      t.rows.push_back({std::to_string(m), fmt::format("{:.2e}", e5),
                        fmt::format("{:.2e}", std::ldexp(bound_factor(m - 1), -(cfg_.frac + 1))),
                        fmt::format("{:.2e}", e2), fmt::format("{:.3f}", double(c5) / px),
                        fmt::format("{:.3f}", double(c2) / px)});
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

} // namespace hwsim::schematics
