// Fig. 4.10's bench: the blocks' configurations from fig4_10's parameters
// (and the bvnt.*, bvcos.*, bvds.*, bvbrdf.* of the figures in its blocks),
// the span's set-up, and the float reference of the shading it approximates.
#include "blocks/benches/ch4/fig4_10.hpp"

#include "blocks/benches/ch2/baseline_norm.hpp"
#include "blocks/benches/ch2/fig2_10.hpp"
#include "blocks/benches/ch2/fig2_7.hpp"
#include "blocks/benches/ch2/fig2_9a.hpp"
#include "blocks/benches/ch3/angular_setup.hpp"
#include "blocks/benches/ch3/cosn.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_5.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch3/schlick.hpp"
#include "blocks/figures/ch4/words.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>

namespace hwsim::schematics {

using figures::Brdf;
using figures::Method;
using subsystem::Vec3;

namespace {

constexpr double pi = std::numbers::pi;
constexpr int max_m = figures::Fig4_10::max_m;

std::string choices_of(bool methods) {
  std::string list;
  if (methods)
    for (const auto& m : figures::kMethods) list += (list.empty() ? "" : ", ") + std::string(m.name);
  else
    for (const auto& b : figures::kBrdfs) list += (list.empty() ? "" : ", ") + std::string(b.name);
  return list;
}

} // namespace

Method parse_method(const std::string& s) {
  if (auto m = figures::method_named(s)) return *m;
  throw InputError(fmt::format("unknown method '{}' (hardware methods: {})", s, choices_of(true)));
}

Brdf parse_brdf(const std::string& s) {
  if (auto b = figures::brdf_named(s)) return *b;
  throw InputError(fmt::format("unknown brdf '{}' (models: {})", s, choices_of(false)));
}

figures::Fig4_10::Config Fig4_10Bench::config(ParamReader& r, int* n_bits) {
  figures::Fig4_10::Config c;
  // The first of each list is the default (blinn: the model the thesis shades with).
  c.method = parse_method(r.choice("method", {"baseline", "bisect", "quadratic", "fwd-diff", "angular"}));
  c.brdf = parse_brdf(r.choice("brdf", {"blinn", "phong", "cq2", "cq7", "lyon4", "lyon8", "schlick"}));
  c.frac = r.whole("frac_bits", 16, 8, 24);
  *n_bits = r.whole("n_bits", 8, 8, 10);
  const std::string F = std::to_string(c.frac);
  // The figures in the blocks read their own parameters, prefixed by the block.
  const bool f32 = c.method == Method::angular && c.brdf != Brdf::phong;
  using Base = std::map<std::string, std::string>;
  ParamReader nt = r.block("bvnt.", c.method != Method::angular ? Base{{"frac_bits", F}} : Base{});
  ParamReader cs = r.block("bvcos.", f32 ? Base{{"frac_bits", F}} : Base{});
  ParamReader ds = r.block("bvds.", {});
  Base base{{"frac_bits", F}, {"n_bits", std::to_string(*n_bits)}};
  if (figures::multi_cycle(c.brdf)) base["guard_bits"] = "8"; // cos^n exact to an LSB (cosn.cpp)
  ParamReader bd = r.block("bvbrdf.", base);
  switch (c.method) {
  case Method::baseline: c.normals = BaselineNormBench::config(nt); break;
  case Method::bisect: c.normals = Fig2_7Bench::config(nt); break;
  case Method::quadratic:
    c.normals = Fig2_9aBench::config(nt);
    (void)nt.text("angles", "");
    break;
  case Method::fwd_diff:
    c.normals = Fig2_10Bench::config(nt);
    (void)nt.text("angles", "");
    break;
  case Method::angular:
    c.recurrence = Fig3_5Bench::config(ds);
    if (f32) c.angle = Fig3_2Bench::config(cs);
    else c.cos_recurrence = Fig3_5Bench::config(cs);
    break;
  }
  switch (c.brdf) {
  case Brdf::phong:
  case Brdf::blinn: c.model = CosnBench::config(bd); break;
  case Brdf::cq2: c.model = Fig3_6Bench::config(bd, Fig3_6Bench::Variant::fig3_6); break;
  case Brdf::cq7: c.model = Fig3_6Bench::config(bd, Fig3_6Bench::Variant::fig3_7); break;
  case Brdf::lyon4: c.model = Fig3_6Bench::config(bd, Fig3_6Bench::Variant::lyon4); break;
  case Brdf::lyon8: c.model = Fig3_6Bench::config(bd, Fig3_6Bench::Variant::lyon8); break;
  case Brdf::schlick: c.model = SchlickBench::config(bd); break;
  }
  (void)bd.choice("reference", {"phong", "model"}); // the model's bench's own; no meaning here
  for (const ParamReader* b : {&nt, &cs, &ds, &bd}) b->finish();
  c.program = r.program("fig4_10");
  return c;
}

Fig4_10Bench::Fig4_10Bench(Simulator& sim, ParamReader r)
    : cfg_(config(r, &nbits_)), suspend_(r.choice("suspend", {"on", "off"}) == "on"),
      margin_(r.real("margin", 0.02, 0, 1)), setup_(cfg_.method, cfg_.brdf, cfg_.frac, suspend_, margin_),
      dev(sim, "fig4_10", cfg_) {
  attach(dev, r);
}

std::uint64_t Fig4_10Bench::run_span(const SpanInput& s) {
  load_span(s);
  return run_loaded(kMaxClocks, [&] { load_span(s); });
}

void Fig4_10Bench::load_span(const SpanInput& s) {
  hl_ = setup_.load(dev, s);
  m_ = s.m;
}

std::string Fig4_10Bench::overrun() const {
  const std::size_t k = dev.bvik->fba.words().size();
  if (k <= static_cast<std::size_t>(m_)) return {};
  return fmt::format("FB holds {} pixels for a span of {}", k, m_);
}

bool Fig4_10Bench::read_pixels(std::uint8_t* out, int m) const {
  const auto& a = dev.bvik->fba.words();
  if (a.size() != static_cast<std::size_t>(m)) return false;
  std::vector<char> seen(static_cast<std::size_t>(m), 0); // m ≤ 256: small, and only on this path
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] >= static_cast<std::uint64_t>(m) || seen[a[k]]) return false;
    seen[a[k]] = 1;
    for (std::size_t c = 0; c < 3; ++c) out[3 * a[k] + c] = static_cast<std::uint8_t>(dev.bvik->fb[c].words()[k]);
  }
  return true;
}

std::vector<PortSpec> Fig4_10Bench::ports() const {
  using namespace figures::subsystem;
  const int frac_ = dev.frac();
  const auto& model = dev.bvbrdf->model();
  const Format fu = unit_f(frac_), fc = colour_f(frac_), fk = kd_f(frac_);
  const Format fks = model.ks_r.format();
  std::vector<PortSpec> p{
      // clang-format off
      {"na", true, Shape::vector3, fu, "left end normal N_a (normalised by the set-up) → BVNT / BVcos, BVDS", -1, 1,
       "unit vectors", {0.3, 0.2, 0.933}},
      {"nb", true, Shape::vector3, fu, "right end normal N_b", -1, 1, "unit vectors", {-0.25, 0.15, 0.956}},
      {"m", true, Shape::scalar, Format::u(9, 0), "span length in pixels, both ends included (m − 1 → m1)", 2, max_m,
       fmt::format("whole numbers 2–{}", max_m), {16}},
      {"la", true, Shape::vector3, step_f(frac_),
       "point → light at pixel 0 (a direction; for a point light light − P) → BVN (angular: set-up)", -1e9, 1e9, "",
       {0.2, 0.3, 0.932}},
      {"lb", true, Shape::vector3, step_f(frac_), "point → light at pixel m − 1 (= la for a directional light)", -1e9,
       1e9, "", {0.2, 0.3, 0.932}},
      {"v", true, Shape::vector3, fu, "toward the viewer, unit, the same over the span → BVN", -1, 1, "unit vectors",
       {0, 0, 1}},
      {"ambient", true, Shape::vector3, fc, "ka·I_a·ambient colour R, G, B → BVIK (first light)", 0, 7.99, "[0, 8)",
       {0.05, 0.04, 0.03}},
      {"kd", true, Shape::vector3, fk, "kd·I_d·diffuse colour R, G, B → BVDS", 0, 3.99, "[0, 4)", {0.6, 0.25, 0.15}},
      {"ks", true, Shape::vector3, fks, "ks·I_s·specular colour R, G, B → BVBRDF's RG3–RG5", 0, 1, "[0, 1]",
       {0.5, 0.5, 0.5}},
      {"n", true, Shape::scalar, model.n.format(), "specular exponent → BVBRDF's RG2", 1,
       double(model.n_max()), fmt::format("whole numbers 1–{}", model.n_max()), {50}},
      {"first", true, Shape::scalar, Format::bit(), "1: the span's first light (ACC starts from the ambient term)", 0,
       1, "0 or 1", {1}},
      {"last", true, Shape::scalar, Format::bit(), "1: the span's last light (the pixels go to FB)", 0, 1, "0 or 1",
       {1}},
      {"rgb", false, Shape::vector_span, Format::u(8, 0),
       "8-bit R, G, B per pixel, pixel i at t = i/(m − 1) (frame buffer FB; on the last light)", 0, 0, "", {}, true},
      // clang-format on
  };
  return p;
}

void Fig4_10Bench::load(const Values& in) {
  SpanInput s;
  const double mv = get(in, "m", 1)[0];
  if (mv != std::floor(mv) || mv < 2 || mv > max_m)
    throw InputError(fmt::format("input m must be a whole number from 2 to {}, not {}", max_m, mv));
  s.m = static_cast<int>(mv);
  auto vec = [&](const char* name) {
    const auto& x = get(in, name, 3);
    return Vec3{x[0], x[1], x[2]};
  };
  s.na = vec("na");
  s.nb = vec("nb");
  s.la = vec("la");
  s.lb = in.count("lb") ? vec("lb") : s.la;
  s.v = vec("v");
  s.ambient = vec("ambient");
  s.kd = vec("kd");
  s.ks = vec("ks");
  s.n = get(in, "n", 1)[0];
  const double f = get(in, "first", 1)[0], l = get(in, "last", 1)[0];
  if ((f != 0 && f != 1) || (l != 0 && l != 1)) throw InputError("inputs first and last are 0 or 1");
  s.first = f == 1;
  s.last = l == 1;
  if (std::fabs(vec::norm(s.v) - 1) > 1e-3) throw InputError("input v must be a unit vector");
  load_span(s);
}

Values Fig4_10Bench::outputs() const {
  refuse_overrun();
  std::vector<std::uint8_t> px(3 * static_cast<std::size_t>(m_), 0);
  std::vector<double> out(px.size(), std::numeric_limits<double>::quiet_NaN());
  if (read_pixels(px.data()))
    for (std::size_t i = 0; i < px.size(); ++i) out[i] = px[i];
  return {{"rgb", out}};
}

Values Fig4_10Bench::reference(const Values& in) const {
  // Exact shading of the span this method approximates: the normalised
  // linear interpolation (slerp for the angular method, which follows equal
  // angles), L(t) the normalised linear light vector, H = (L + V)/|L + V|,
  // I = ambient (first light) + kd·max(0, N·L) + ks·max(0, cos γ)^n with cos γ
  // = N·H (Blinn) or R·V (Phong); 8 bits as the hardware rounds them.
  const int m = static_cast<int>(in.at("m")[0]);
  auto vec = [&](const char* name) {
    const auto& x = in.at(name);
    return Vec3{x[0], x[1], x[2]};
  };
  const Vec3 na = vec::unit(vec("na")), nb = vec::unit(vec("nb")), v = vec("v");
  const Vec3 la = vec("la"), lb = in.count("lb") ? vec("lb") : la;
  const Vec3 amb = vec("ambient"), kd = vec("kd"), ks = vec("ks");
  const double n = in.at("n")[0];
  const bool first_light = in.at("first")[0] == 1;
  std::vector<double> out;
  for (int i = 0; i < m; ++i) {
    const double t = static_cast<double>(i) / (m - 1);
    const Vec3 nv = dev.angular() ? angular::slerp(na, nb, t) : vec::unit(vec::lerp(na, nb, t));
    const Vec3 l = vec::unit(vec::lerp(la, lb, t));
    const double nl = vec::dot(nv, l);
    double c;
    if (dev.brdf() == figures::Brdf::phong) {
      const Vec3 r = vec::sub(vec::scaled(nv, 2 * nl), l);
      c = vec::dot(r, v);
    } else {
      c = vec::dot(nv, vec::unit(vec::add(l, v)));
    }
    const double w = c > 0 ? std::pow(c, n) : 0.0;
    for (int ch = 0; ch < 3; ++ch) {
      const double I = (first_light ? amb[ch] : 0) + kd[ch] * std::max(0.0, nl) + ks[ch] * w;
      out.push_back(std::lround(std::clamp(I, 0.0, 1.0) * 255));
    }
  }
  return {{"rgb", out}};
}

std::map<std::string, std::string> Fig4_10Bench::parameters() const {
  const bool phong = dev.brdf() == figures::Brdf::phong;
  // clang-format off
  std::map<std::string, std::string> p{{"method", figures::method_of(dev.method()).name},
                                       {"brdf", figures::brdf_of(dev.brdf()).name},
                                       {"frac_bits", std::to_string(dev.frac())},
                                       {"n_bits", std::to_string(nbits_)},
                                       {"suspend", suspend_ ? "on" : "off"},
                                       {"margin", fmt::format("{}", margin_)},
                                       {"bvbrdf", figures::brdf_of(dev.brdf()).device}};
  // clang-format on
  // The blocks (Ukrainian abbreviations of Fig. 4.10, transliterated) and
  // what each is in this build.
  const std::string ds = dev.bvds->f35 ? "fig3_5 (the recurrence)" : "DOTNL (N·L)";
  std::string cs = dev.bvcos->f32   ? "fig3_2"
                   : dev.bvcos->f35 ? "fig3_5 (N·V) with N·L: R·V"
                   : phong          ? "DOTV, DOTLV: R·V"
                                    : "DOTNH (N·H)";
  if (dev.bvcos->cgb) cs += ", line buffer CGB";
  if (dev.bvn) p["block BVN"] = "vector H (vektor H): L per pixel (LA, NORML), H = (L + V)/|L + V| (NORMH)";
  p["block BVNV"] = "highlight presence (nayavnist vidblysku): CMP raises HL; without it the specular blocks stay idle";
  if (dev.bvnt)
    p["block BVNT"] = std::string("point normals (normali tochok): ") + figures::method_of(dev.method()).device;
  p["block BVcos"] = "cos γ: " + cs;
  p["block BVDS"] = "diffuse component (dyfuzna skladova): " + ds + ", max(0, ·), × kd·I_d";
  p["block BVBRDF"] = std::string("distribution function (BRDF): ") + figures::brdf_of(dev.brdf()).device;
  p["block BVSS"] = "specular component (spekuliarna skladova): W·ks·I_s (the BRDF block's MUL3–MUL5), RGS";
  p["block BVIK"] = "colour intensity (intensyvnist koloru): ACC += ambient + diffuse + specular; 8-bit R, G, B to FB";
  return p;
}

std::vector<Values> Fig4_10Bench::sweep_inputs(std::size_t samples, std::uint64_t seed,
                                               const std::map<std::string, Range>& ranges) const {
  // Spans as a frame makes them: end normals up to 20° apart near the viewer,
  // a directional light from the upper half, m spread geometrically over its
  // domain. The first half has a frame's colours and n = 50; the second half
  // draws n, the colours and the viewer over their whole domains (a pixel
  // past 255 clamps in the hardware and the reference alike). Every span is
  // one light's whole run (first = last = 1): a later light's ACC starts from
  // the earlier one's pixels, which one span alone does not have.
  Range rm{2, double(max_m)};
  if (auto it = ranges.find("m"); it != ranges.end()) rm = it->second;
  rm.lo = std::clamp(std::ceil(rm.lo), 2.0, double(max_m));
  rm.hi = std::clamp(std::floor(rm.hi), rm.lo, double(max_m));
  const double n_hi = double(dev.bvbrdf->model().n_max());
  Rng rng(seed);
  std::vector<Values> out;
  for (std::size_t k = 0; k < samples; ++k) {
    const Vec3 c = vec::unit({rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 1});
    const auto [na, nb] = angular::random_pair(rng, rng.uniform(0, 20 * pi / 180));
    const Vec3 a = vec::unit(vec::add(vec::scaled(c, 2), na)), b = vec::unit(vec::add(vec::scaled(c, 2), nb));
    const Vec3 l = vec::unit({rng.uniform(-1, 1), rng.uniform(0, 1), rng.uniform(0.5, 1.5)});
    const int m = static_cast<int>(std::lround(rm.lo * std::pow(rm.hi / rm.lo, rng.uniform(0, 1))));
    // clang-format off
    Values v{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"m", {double(m)}},
             {"la", {l[0], l[1], l[2]}}, {"lb", {l[0], l[1], l[2]}}, {"v", {0, 0, 1}},
             {"ambient", {0.05, 0.04, 0.03}}, {"kd", {0.6, 0.25, 0.15}}, {"ks", {0.5, 0.5, 0.5}},
             {"n", {50}}, {"first", {1}}, {"last", {1}}};
    // clang-format on
    if (k >= samples / 2) {
      const auto colour = [&](double hi) {
        return std::vector<double>{rng.uniform(0, hi), rng.uniform(0, hi), rng.uniform(0, hi)};
      };
      v["ambient"] = colour(7.99);
      v["kd"] = colour(3.99);
      v["ks"] = colour(1);
      v["n"] = {std::min(n_hi, 1 + std::floor(rng.uniform(0, n_hi)))};
      const Vec3 view = vec::unit({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.05, 1)});
      v["v"] = {view[0], view[1], view[2]};
    }
    out.push_back(std::move(v));
  }
  return out;
}

} // namespace hwsim::schematics
