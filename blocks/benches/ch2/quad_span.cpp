// The quadratic span benches' shared ports, references and sweep.
#include "blocks/benches/ch2/quad_span.hpp"

#include "blocks/benches/ch2/h.hpp"
#include "blocks/benches/ch2/span_io.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <tuple>

namespace hwsim::schematics {

// ---- the double model ----

namespace quad {

Coeffs coeffs(const Vec& nl, const Vec& np, const Vec& nc) {
  Coeffs c;
  for (std::size_t i = 0; i < 3; ++i) {
    c.g[i] = 2 * nl[i] + 2 * np[i] - 4 * nc[i];
    c.p[i] = 4 * nc[i] - np[i] - 3 * nl[i];
    c.q[i] = nl[i];
  }
  return c;
}

Vec eval(const Coeffs& c, double t) {
  Vec v;
  for (std::size_t i = 0; i < 3; ++i) v[i] = c.q[i] + c.p[i] * t + c.g[i] * t * t;
  return v;
}

Vec centre_exact(const Vec& nl, const Vec& np) {
  const Vec s{nl[0] + np[0], nl[1] + np[1], nl[2] + np[2]};
  const double n = norm(s);
  return {s[0] / n, s[1] / n, s[2] / n};
}

Vec centre_poly(const Vec& nl, const Vec& np, const std::vector<double>& a) {
  const double h = approx::eval_poly(a, dot(nl, np));
  return {h * (nl[0] + np[0]), h * (nl[1] + np[1]), h * (nl[2] + np[2])};
}

} // namespace quad

// ---- QuadraticSpanBench ----

namespace {

std::pair<double, double> angles_param(ParamReader& r) {
  const std::string v = r.text("angles", "0:90");
  const auto colon = v.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("");
    std::size_t u1 = 0, u2 = 0;
    const double lo = std::stod(v.substr(0, colon), &u1), hi = std::stod(v.substr(colon + 1), &u2);
    if (u1 != colon || u2 != v.size() - colon - 1 || !(0 <= lo && lo <= hi && hi <= 180))
      throw std::invalid_argument("");
    return {lo, hi};
  } catch (...) {
    throw InputError(
        fmt::format("angles is the sweep's span-angle range LO:HI in degrees, 0 ≤ LO ≤ HI ≤ 180, not '{}'", v));
  }
}

quad::Vec vec_of(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

} // namespace

figures::QuadraticSpan::Config QuadraticSpanBench::config(ParamReader& r, const std::string& id) {
  figures::QuadraticSpan::Config c;
  c.h = h_set(r).a;
  c.frac = r.whole("frac_bits", 16, 4, 30);
  c.program = r.program(id);
  return c;
}

QuadraticSpanBench::QuadraticSpanBench(ParamReader& r) : set_(&h_set(r)) {
  const int frac = r.whole("frac_bits", 16, 4, 30);
  std::tie(angle_lo_, angle_hi_) = angles_param(r);
  // clang-format off
  params_ = {{"coeffs", set_->name},
             {"frac_bits", std::to_string(frac)},
             {"angles", fmt::format("{}:{}", angle_lo_, angle_hi_)}};
  // clang-format on
}

void QuadraticSpanBench::bind(figures::QuadraticSpan& dev, microcode::Sequencer& seq) {
  dev_ = &dev;
  seq_ = &seq;
  attach(dev);
}

std::string QuadraticSpanBench::overrun() const { return span_overrun("NX–NZ", dev_->nx, dev_->ny, dev_->nz, m_); }

std::vector<PortSpec> QuadraticSpanBench::ports() const {
  const Format u = formats().unit();
  return {
      // clang-format off
      {"na", true, Shape::vector3, u, "left end normal N_l (x,y,z)", -1, 1,
       "unit vector, at most 90° from nb", {0.8, 0, 0.6}},
      {"nb", true, Shape::vector3, u, "right end normal N_p (x,y,z)", -1, 1,
       "unit vector, at most 90° from na", {0, 0.6, 0.8}},
      {"m", true, Shape::scalar, figures::quad::Formats::m(), "span length in pixels, both ends included", 2, 256,
       "whole number 2–256", {16}},
      {"n", false, Shape::vector_span, u, "N(t) at t = i/(m − 1), i = 0…m − 1 (sinks NX, NY, NZ)", 0, 0, "", {}},
      // clang-format on
  };
}

void QuadraticSpanBench::load(const Values& in) {
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const double mv = get(in, "m", 1)[0];
  if (!(mv == std::floor(mv)) || mv < 2)
    throw InputError(fmt::format("input m: a span has a whole number of pixels, at least 2 (both ends), not {}", mv));
  load_ends(*dev_, a, b, mv);
  m_ = static_cast<std::size_t>(mv);
  for (blocks::Sink* s : {&dev_->nx, &dev_->ny, &dev_->nz}) s->clear(m_);
}

Values QuadraticSpanBench::outputs() const {
  refuse_overrun();
  const auto x = dev_->nx.values(), y = dev_->ny.values(), z = dev_->nz.values();
  std::vector<double> n;
  const std::size_t k = std::min({x.size(), y.size(), z.size()});
  n.reserve(3 * k);
  for (std::size_t i = 0; i < k; ++i) {
    n.push_back(x[i]);
    n.push_back(y[i]);
    n.push_back(z[i]);
  }
  return {{"n", n}};
}

Values QuadraticSpanBench::reference(const Values& in) const {
  const quad::Vec nl = vec_of(in.at("na")), np = vec_of(in.at("nb"));
  const auto mm = static_cast<std::size_t>(in.at("m").at(0));
  const auto c = quad::coeffs(nl, np, quad::centre_exact(nl, np));
  std::vector<double> n;
  for (std::size_t i = 0; i < mm; ++i) {
    const auto v = quad::eval(c, mm > 1 ? static_cast<double>(i) / static_cast<double>(mm - 1) : 0.0);
    n.insert(n.end(), v.begin(), v.end());
  }
  return {{"n", n}};
}

std::vector<double> QuadraticSpanBench::scheme_double(const Values& in) const {
  // The ends as the input registers hold them.
  auto q = [&](double v) { return formats().unit().to_double(from_double(v, formats().unit()).bits); };
  const auto& a = in.at("na");
  const auto& b = in.at("nb");
  const quad::Vec nl{q(a[0]), q(a[1]), q(a[2])}, np{q(b[0]), q(b[1]), q(b[2])};
  const auto mm = static_cast<std::size_t>(in.at("m").at(0));
  const auto c = quad::coeffs(nl, np, quad::centre_poly(nl, np, set_->a));
  std::vector<double> n;
  for (std::size_t i = 0; i < mm; ++i) {
    const auto v = quad::eval(c, static_cast<double>(i) / static_cast<double>(mm - 1));
    n.insert(n.end(), v.begin(), v.end());
  }
  return n;
}

quad::Coeffs QuadraticSpanBench::hardware_coeffs() const {
  quad::Coeffs c;
  const Signal* na[3] = {&dev_->nax, &dev_->nay, &dev_->naz};
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    c.g[k] = dev_->gpq.lane(i).g().to_double();
    c.p[k] = dev_->gpq.lane(i).p().to_double();
    c.q[k] = na[i]->to_double();
  }
  return c;
}

std::vector<std::string> QuadraticSpanBench::domain_warnings(const Values& in) const {
  auto w = Bench::domain_warnings(in);
  auto a = in.find("na"), b = in.find("nb");
  for (auto it : {a, b})
    if (it != in.end() && it->second.size() == 3) {
      const double n = quad::norm(vec_of(it->second));
      if (std::fabs(n - 1) > 1e-3)
        w.push_back(fmt::format("{} is not a unit vector (|{}| = {:.6g}): h·(N_l + N_p) is the unit centre only for "
                                "unit ends, so the span is not meaningful",
                                it->first, it->first, n));
    }
  if (a != in.end() && b != in.end() && a->second.size() == 3 && b->second.size() == 3) {
    const quad::Vec va = vec_of(a->second), vb = vec_of(b->second);
    if (quad::norm(va) > 0 && quad::norm(vb) > 0 && quad::dot(va, vb) < -1e-9)
      w.push_back(fmt::format("the angle between na and nb is {:.2f}°, outside the scheme's 0–90°: h is fitted on "
                              "r = cos ψ ∈ [0, 1] and extrapolates beyond it (and the quadratic itself is off by "
                              "more than 1.6° from the unit arc there)",
                              quad::angle_deg(va, vb)));
  }
  return w;
}

std::vector<Values> QuadraticSpanBench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                                     const std::map<std::string, Range>& ranges) const {
  return normc::span_sweep_inputs(samples, seed, ranges, angle_lo_, angle_hi_);
}

std::vector<Table> QuadraticSpanBench::sweep_analysis(std::size_t samples) {
  std::vector<Table> tables;
  const std::string sname = set_->name;

  // 1. The method's own error: the quadratic through N_l, N_c, N_p against
  // the unit slerp normal at the same t (1001 points of t; the error does not
  // depend on m or on the span's orientation, only on ψ).
  {
    auto worst = [&](double psi_deg, bool exact) {
      const double p = psi_deg * std::numbers::pi / 180;
      const quad::Vec nl{1, 0, 0}, np{std::cos(p), std::sin(p), 0};
      const auto c = quad::coeffs(nl, np, exact ? quad::centre_exact(nl, np) : quad::centre_poly(nl, np, set_->a));
      const auto ce = quad::coeffs(nl, np, quad::centre_exact(nl, np));
      double ang = 0, len = 0, dev = 0;
      for (int k = 0; k <= 1000; ++k) {
        const double t = k / 1000.0;
        const auto v = quad::eval(c, t), s = quad::slerp(nl, np, t), e = quad::eval(ce, t);
        ang = std::max(ang, quad::angle_deg(v, s));
        len = std::max(len, std::fabs(quad::norm(v) - 1));
        dev = std::max(dev, quad::norm({v[0] - e[0], v[1] - e[1], v[2] - e[2]}));
      }
      return std::array<double, 3>{ang, len, dev};
    };
    // Where the exact quadratic crosses 0.1° (bisection; the error grows with ψ).
    double lo = 1, hi = 90;
    for (int i = 0; i < 50; ++i) {
      const double mid = (lo + hi) / 2;
      (worst(mid, true)[0] < 0.1 ? lo : hi) = mid;
    }
    Table t;
    t.title = fmt::format("The method's own error: the quadratic through N_l, N_c, N_p against the unit slerp normal "
                          "at the same t (double). With the exact centre it stays within 0.1° only for ψ ≤ {:.1f}°",
                          lo);
    t.columns = {"ψ",
                 "domain",
                 "exact h: angle",
                 "exact h: ||N|−1|",
                 sname + ": angle",
                 sname + ": ||N|−1|",
                 sname + " vs exact-h quadratic: |ΔN|"};
    for (double psi : {5.0, 10.0, 15.0, 20.0, 30.0, 32.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 150.0, 170.0}) {
      const auto e = worst(psi, true), a = worst(psi, false);
      t.rows.push_back({fmt::format("{:g}°", psi), psi <= 90 ? "in" : "OUTSIDE", fmt::format("{:.4f}°", e[0]),
                        fmt::format("{:.2e}", e[1]), fmt::format("{:.4f}°", a[0]), fmt::format("{:.2e}", a[1]),
                        fmt::format("{:.2e}", a[2])});
    }
    tables.push_back(std::move(t));
  }

  // 2. The hardware against the same scheme in double (same h polynomial,
  // inputs on the input grid, t = i/(m − 1)): the rounding alone, in LSBs of
  // the output word. The | |n| | column is the length criterion: the
  // hardware adds at most this to the approximation's own length error.
  {
    Rng rng(20251212);
    const double lsb = formats().unit().lsb();
    const std::size_t per = std::clamp<std::size_t>(samples / 250, 3, 20);
    Table t;
    t.title = "The hardware against the scheme in double (same coefficients, inputs on the grid): rounding only";
    t.columns = {"m",
                 "spans",
                 "clocks",
                 "clk/pixel",
                 "max comp err (LSB)",
                 "max ||n_hw|−|n_dbl|| (LSB)",
                 "max angle hw vs dbl",
                 "max angle hw vs slerp"};
    for (int mv : {2, 3, 16, 64, 256}) {
      double ce = 0, le = 0, ae = 0, as = 0;
      std::uint64_t clocks = 0;
      for (std::size_t k = 0; k < per; ++k) {
        const double ang = k == 0 ? 90.0 : k == 1 ? 0.0 : k == 2 ? 45.0 : rng.uniform(0, 90);
        const quad::Vec a = quad::random_unit(rng), b = quad::at_angle(a, ang, rng);
        auto q = [&](double v) { return formats().unit().to_double(from_double(v, formats().unit()).bits); };
        const Values in{{"na", {q(a[0]), q(a[1]), q(a[2])}}, {"nb", {q(b[0]), q(b[1]), q(b[2])}}, {"m", {double(mv)}}};
        clocks = run(in);
        const auto hw = outputs().at("n");
        const auto db = scheme_double(in);
        const quad::Vec na{in.at("na")[0], in.at("na")[1], in.at("na")[2]};
        const quad::Vec nb{in.at("nb")[0], in.at("nb")[1], in.at("nb")[2]};
        for (std::size_t i = 0; i + 2 < hw.size() && i + 2 < db.size(); i += 3) {
          const quad::Vec h{hw[i], hw[i + 1], hw[i + 2]}, d{db[i], db[i + 1], db[i + 2]};
          for (int j = 0; j < 3; ++j)
            ce = std::max(ce, std::fabs(h[static_cast<std::size_t>(j)] - d[static_cast<std::size_t>(j)]) / lsb);
          le = std::max(le, std::fabs(quad::norm(h) - quad::norm(d)) / lsb);
          ae = std::max(ae, quad::angle_deg(h, d));
          as = std::max(as, quad::angle_deg(h, quad::slerp(na, nb, static_cast<double>(i / 3) / (mv - 1))));
        }
      }
      t.rows.push_back({std::to_string(mv), std::to_string(per), std::to_string(clocks),
                        fmt::format("{:.3f}", static_cast<double>(clocks) / mv), fmt::format("{:.2f}", ce),
                        fmt::format("{:.2f}", le), fmt::format("{:.5f}°", ae), fmt::format("{:.4f}°", as)});
    }
    tables.push_back(std::move(t));
  }

  for (auto& t : scheme_analysis(samples)) tables.push_back(std::move(t));
  return tables;
}

} // namespace hwsim::schematics
