// The bench of the conventional specular path.
#include "blocks/benches/ch3/baseline_specular.hpp"

#include "blocks/benches/ch2/norm_common.hpp"
#include "blocks/benches/ch3/specular.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

namespace {

constexpr int max_m = figures::BaselineSpecular::max_m;

// The lobe probe: with cos_gamma given, a flat two-pixel span N_a = N_b = z
// and H = (sin γ, 0, cos γ), so N·H = cos γ and every pixel's W is cos^n γ
// through the whole path (interpolator, normaliser, N·H, COSN) — how
// `hwsim models` sweeps it over γ beside the specular models. Otherwise the
// inputs as given.
Values span_of(const Values& in) {
  auto it = in.find("cos_gamma");
  if (it == in.end()) return in;
  if (it->second.size() != 1) throw InputError(fmt::format("input cos_gamma takes 1 value, got {}", it->second.size()));
  const double c = it->second[0];
  if (!(c >= -1 && c <= 1)) throw InputError(fmt::format("input cos_gamma = {} is not a cosine", c));
  Values out = in;
  out.erase("cos_gamma");
  out["na"] = out["nb"] = {0, 0, 1};
  out["h"] = {std::sqrt(1 - c * c), 0, c};
  out["m"] = {2};
  return out;
}

} // namespace

figures::BaselineSpecular::Config BaselineSpecularBench::config(ParamReader& r) {
  figures::BaselineSpecular::Config c;
  c.frac = r.whole("frac_bits", 16, 4, 30);
  c.seed_bits = r.whole("seed_bits", 6, 3, 12);
  c.nr = r.whole("nr", 2, 0, 4);
  c.guard_bits = r.whole("guard_bits", 0, 0, 16);
  c.program = r.program("baseline_specular");
  c.cosn_program = builtin_program("cosn");
  return c;
}

std::string BaselineSpecularBench::overrun() const {
  const std::size_t k = dev.out.words().size();
  if (k <= m_) return {};
  return fmt::format("OUT holds {} values of W for a span of {} pixels", k, m_);
}

std::vector<PortSpec> BaselineSpecularBench::ports() const {
  const Format f = dev.nax.format();
  return {
      // clang-format off
      {"na", true, Shape::vector3, f, "left end normal N_a (x,y,z)", -1, 1, "unit vectors at most 90° apart",
       {0.6, 0.8, 0.0}},
      {"nb", true, Shape::vector3, f, "right end normal N_b (x,y,z)", -1, 1, "unit vectors at most 90° apart",
       {0.0, 0.6, 0.8}},
      {"h", true, Shape::vector3, f, "unit halfway vector H = (L + V)/|L + V|", -1, 1, "a unit vector",
       {0.0, 0.8, 0.6}},
      {"n", true, Shape::scalar, dev.n.format(), "specular exponent (COSN.RGN)", 0, 255, "whole numbers 0–255", {50}},
      {"ks", true, Shape::vector3, dev.ksr.format(), "ks·I_light for R, G, B", 0, 1, "components in [0, 1]",
       {0.9, 0.7, 0.5}},
      {"m", true, Shape::scalar, dev.m.format(), "span length in pixels, both ends included", 2, max_m,
       fmt::format("whole numbers 2–{}", max_m), {16}},
      {"cos_gamma", true, Shape::scalar, f,
       "optional, in place of na, nb, h, m: a flat 2-pixel span with N·H = cos γ (N = z, H = (sin γ, 0, cos γ))", 0,
       1, "[0, 1]", {}},
      {"w", false, Shape::span, dev.out.d.format(), "W = max(0, N·H)^n per pixel, pixel i at t = i/(m−1) (OUT)", 0, 0,
       "", {}},
      {"spec", false, Shape::vector_span, dev.outs.x.d.format(), "ks·W for R, G, B per pixel (MUL3–MUL5 → OUTS)", 0, 0,
       "", {}, true},
      // clang-format on
  };
}

void BaselineSpecularBench::load(const Values& given) {
  const Values in = span_of(given);
  const auto& a = get(in, "na", 3);
  const auto& b = get(in, "nb", 3);
  const auto& hv = get(in, "h", 3);
  const auto& ks = get(in, "ks", 3);
  const int mv = get_whole(in, "m", 2, max_m);
  const int nv = get_whole(in, "n", 0, 255);
  // clang-format off
  put(dev.nax, "na", a[0]); put(dev.nay, "na", a[1]); put(dev.naz, "na", a[2]);
  put(dev.nbx, "nb", b[0]); put(dev.nby, "nb", b[1]); put(dev.nbz, "nb", b[2]);
  put(dev.hx, "h", hv[0]); put(dev.hy, "h", hv[1]); put(dev.hz, "h", hv[2]);
  put(dev.ksr, "ks", ks[0]); put(dev.ksg, "ks", ks[1]); put(dev.ksb, "ks", ks[2]);
  // clang-format on
  put(dev.n, "n", nv);
  put(dev.m, "m", mv);
  m_ = static_cast<std::size_t>(mv);
  dev.out.clear(m_);
  for (std::size_t i = 0; i < 3; ++i) dev.outs[i].clear(m_);
}

Values BaselineSpecularBench::outputs() const {
  refuse_overrun();
  std::vector<double> w = dev.out.values();
  w.resize(m_, 0.0);
  return {{"w", w}, {"spec", normc::interleave(dev.outs.x, dev.outs.y, dev.outs.z, m_)}};
}

Values BaselineSpecularBench::reference(const Values& given) const {
  const Values in = span_of(given);
  // The conventional method in double: N(t) = normalize(N_a + t(N_b − N_a)),
  // W = max(0, N(t)·H)^n, spec = ks·W, at t = i/(m − 1).
  const normc::Vec a = normc::vec_of(in, "na"), b = normc::vec_of(in, "nb"), h = normc::vec_of(in, "h");
  const normc::Vec ks = normc::vec_of(in, "ks");
  const int mv = static_cast<int>(in.at("m").at(0));
  const double nv = in.at("n").at(0);
  std::vector<double> w, spec;
  for (int i = 0; i < mv; ++i) {
    const normc::Vec v = normc::normalize(normc::lerp(a, b, static_cast<double>(i) / (mv - 1)));
    const double wi = specular::phong(normc::dot(v, h), nv);
    w.push_back(wi);
    for (double k : ks) spec.push_back(k * wi);
  }
  return {{"w", w}, {"spec", spec}};
}

std::vector<std::string> BaselineSpecularBench::domain_warnings(const Values& given) const {
  auto w = Bench::domain_warnings(given);
  const Values in = span_of(given);
  for (auto& s : normc::unit_warnings(in, {"na", "nb", "h"})) w.push_back(s);
  for (auto& s : normc::angle_warnings(in, 90, "the interpolator's domain (as baseline_norm's)")) w.push_back(s);
  return w;
}

std::vector<Values> BaselineSpecularBench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                                        const std::map<std::string, Range>& ranges) const {
  // baseline_norm's spans (corners, a grid over m × angle, random), each with
  // an H near the span half the time (so the highlight is on it), an exponent
  // from a ladder, and ks = 1 on the first half, random on the rest.
  auto spans = normc::span_sweep_inputs(samples, seed, ranges, 0, 90);
  Rng rng(seed ^ 0x5bd1e995u);
  static constexpr double ladder[] = {1, 5, 10, 20, 50, 100, 200, 255};
  for (std::size_t k = 0; k < spans.size(); ++k) {
    Values& v = spans[k];
    v["m"][0] = std::clamp(v["m"][0], 2.0, double(max_m));
    const normc::Vec a = normc::vec_of(v, "na"), b = normc::vec_of(v, "nb");
    normc::Vec h = normc::random_unit(rng);
    if (k % 2 == 0) {
      const normc::Vec s = normc::slerp(a, b, rng.uniform(0, 1)), r = normc::random_unit(rng);
      const double e = rng.uniform(0, 0.3);
      h = normc::normalize({s[0] + e * r[0], s[1] + e * r[1], s[2] + e * r[2]});
    }
    v["h"] = {h[0], h[1], h[2]};
    if (k < spans.size() / 2) {
      v["n"] = {ladder[k % std::size(ladder)]};
      v["ks"] = {1, 1, 1};
    } else {
      v["n"] = {std::min(255.0, std::floor(rng.uniform(0, 256)))};
      v["ks"] = {rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)};
    }
  }
  return spans;
}

std::vector<Table> BaselineSpecularBench::sweep_analysis(std::size_t samples) {
  // Per exponent: the peak |W − cos^n| over spans whose H lies near the span
  // (the highlight on it), clocks per pixel, against this instance's formats.
  const std::size_t spans = std::clamp<std::size_t>(samples / 20, 4, 40);
  Table t;
  t.title = fmt::format("baseline_specular: W against max(0, N(t)·H)^n by exponent ({} spans of 64 pixels each, "
                        "0–90°, H near the span; frac_bits {}, guard_bits {})",
                        spans, cfg_.frac, cfg_.guard_bits);
  t.columns = {"n", "max abs W", "mean abs W", "max W LSB", "clk/px", "clocks (m=64)"};
  const double lsb = std::ldexp(1.0, -cfg_.frac);
  for (unsigned nn : specular::analysis_n) {
    Rng rng(nn);
    double mx = 0, sum = 0;
    std::size_t cnt = 0;
    std::uint64_t clocks = 0;
    for (std::size_t k = 0; k < spans; ++k) {
      const normc::Vec a = normc::random_unit(rng), b = normc::at_angle(a, rng.uniform(0, 90), rng);
      const normc::Vec s = normc::slerp(a, b, rng.uniform(0, 1)), r = normc::random_unit(rng);
      const double e = rng.uniform(0, 0.2);
      const normc::Vec h = normc::normalize({s[0] + e * r[0], s[1] + e * r[1], s[2] + e * r[2]});
      // clang-format off
      const Values in{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"h", {h[0], h[1], h[2]}},
                      {"n", {double(nn)}},          {"ks", {1, 1, 1}},          {"m", {64}}};
      // clang-format on
      clocks = run(in);
      const auto hw = outputs().at("w"), ref = reference(in).at("w");
      for (std::size_t i = 0; i < hw.size(); ++i) {
        const double d = std::fabs(hw[i] - ref[i]);
        mx = std::max(mx, d);
        sum += d;
        ++cnt;
      }
    }
    t.rows.push_back({std::to_string(nn), fmt::format("{:.3e}", mx), fmt::format("{:.3e}", cnt ? sum / cnt : 0.0),
                      fmt::format("{:.1f}", mx / lsb), fmt::format("{:.3f}", double(clocks) / 64),
                      std::to_string(clocks)});
  }
  return {t};
}

} // namespace hwsim::schematics
