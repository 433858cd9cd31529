// Fig. 4.10 netlist, the software set-up of a span, and the choices the
// thesis leaves open.
//
// Reuse. Each method's device is the catalogue's schematic itself, adopted
// into its block (Module::adopt) and put on the subsystem's clock: its own
// clock generator is stopped and every input bound to its clock is rebound
// to fig4_10's. Its start comes from fig4_10's sequencer, its done goes back
// as a status, and its frame-buffer write port (the Sink it streams into) is
// where the next block taps the stream. The set-up software loads its host
// buses through its own load(), so its input checks stay in force. Two
// inputs of the BRDF block are rebound as well: RG1 takes cos γ (from BVcos,
// or from CGB) and loads on the pipeline's strobe, so the model streams one
// pixel a clock; cos^n's powering unit takes cos γ through COSN.CW instead.
//
// Passes (microcode/fig4_10.uc). The pass-1 source streams one pixel a
// clock with its strobe VS, and VS drives a three-stage pipeline: stage 0
// (BVIK.RGD1: the diffuse term; BVBRDF.RG1: cos γ; BVSS.ADR1: the address),
// stage 1 (BVSS.RGS: the specular terms; RGD2), stage 2 (ACC[x] ← base +
// diffuse + specular; the 8-bit pixel to FB). A span is then one pass of
// m + 4 clocks (baseline). Two methods need a second pass, through the line
// buffer CGB: the angular method, whose Fig. 3.2 writes cos γ from the span's
// two ends toward the foot of H, and cos^n, which takes several clocks a
// pixel; pass 2 reads CGB in pixel order through the same pipeline (RD for
// VS, the diffuse terms cleared, ACC the base).
//
// Suspension: BVNV's HL gates the model's start (GB), RG1's strobe (GR),
// Fig. 3.2's start (GC), CGB's writes (GW) and the specular terms (BVSS.GS),
// and without it the second pass is skipped — the specular blocks stay idle
// (the thesis's saving).
//
// Several lights. One run is one light: ACC starts from the ambient term on
// the first light (`first`), adds each light's diffuse and specular terms,
// and the last light's run (`last`) writes the saturated 8-bit sums. So a
// frame with k lights runs the subsystem k times per span, summed in ACC
// before rounding — not k images added after it.
//
// The highlight test (the thesis: "best done in software"). BVNV compares
// two words from the set-up: cos_max, an upper bound of cos γ over the span
// plus a margin (parameter margin, default 0.02) for the normal path's own
// error, and cos_thr, the largest cos γ at which this model's W times the
// largest ks·I_s component is still below a quarter of the products' LSB, so
// its rounded R, G, B products are zero. The bound is exact for the great
// circle N_a…N_b that both the slerp and the normalised linear
// interpolation follow: cos γ(t) = cos β·cos(ψ − tφ), extreme at the ends or
// at the foot of H. For Phong's R·V, with θ the angle of L and V and M the
// largest |N·H|, R·V = 2(N·L)(N·V) − cos θ ≤ (1 + cos θ)M² − cos θ (the
// product of two numbers is at most the square of their mean, and N·L + N·V
// = 2cos(θ/2)·N·H). A point light's H turns over the span: the bound takes
// the worse end and adds the angle between the ends' H. So suspension is
// meant to change no pixel; tests/host/render_hw_test.cpp renders with
// suspend=off beside it and compares.
//
// Point lights. The normal path computes L per pixel: the set-up hands BVN
// the unnormalised light − P at the span's ends (scaled by a common factor
// so the longer is 1), LA steps it linearly — world positions are linear
// along the span, so this is the exact direction — and NORML, NORMH
// normalise L and L + V. The angular method needs L and H constant over the
// span (Fig. 3.2's ψ and β, Fig. 3.5's recurrence): its set-up uses the
// directions at the span's centre (the renderer refuses point lights for it
// unless asked).
//
// Formats (F = frac_bits, default 16):
//   N, L, H, V, cos γ, the dot products       s2.F (formats::unit)
//   LA, ΔL                                     s3.(F+10): 255 additions of a
//                                              rounded ΔL stay within 0.12 LSB
//   kd·I_d, diffuse terms                      u2.F in, u3.F out of MUL
//   ambient, ACC, the sums                     u3.F, saturating: k lights
//                                              add up to below 8
//   the 8-bit pixels                           u8: Q8 = min(255, round(255·I)),
//                                              ties up (the reference's lround)
#include "blocks/figures/ch4/fig4_10.hpp"
#include "blocks/figures/ch2/norm_common.hpp"

#include "blocks/figures/ch3/cosn.hpp"
#include "blocks/figures/formats.hpp"
#include "microcode/assembler.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <limits>
#include <numbers>

namespace hwsim::schematics {

using subsystem::Vec3;

namespace {

constexpr double pi = std::numbers::pi;

Format unit_f(int f) { return formats::unit(f); }
Format colour_f(int f) { return Format::u(f + 3, f); }
Format kd_f(int f) { return Format::u(f + 2, f); }
Format step_f(int f) { return Format::s(f + 13, f + 10); }
Format addr_f() { return Format::u(8, 0); }

double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double len3(const Vec3& a) { return std::sqrt(dot3(a, a)); }
Vec3 add3(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub3(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 mul3(const Vec3& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
Vec3 unit3(const Vec3& a) {
  const double l = len3(a);
  return l > 0 ? mul3(a, 1 / l) : Vec3{0, 0, 0};
}
Vec3 lerp3(const Vec3& a, const Vec3& b, double t) { return add3(a, mul3(sub3(b, a), t)); }

/// Every In of `m`'s subtree bound to `from` is bound to `to` instead.
void rebind(Module& m, const Signal& from, const Signal& to) {
  for (In* in : m.inputs())
    if (in->bound() && &in->signal() == &from) in->bind(to);
  for (Module* c : m.children()) rebind(*c, from, to);
}

/// Takes schematic `s` (a top of the same simulator) into `block` under its
/// catalogue id and onto `clk`.
void adopt_schematic(Module& block, Schematic& s, const Signal& clk) {
  block.adopt(s, s.info().id);
  s.clock.stop();
  rebind(s, s.clk, clk);
}

void collect_sinks(Module& m, std::vector<blocks::Sink*>& out) {
  if (auto* s = dynamic_cast<blocks::Sink*>(&m)) out.push_back(s);
  for (Module* c : m.children()) collect_sinks(*c, out);
}

Module* child_named(Module& m, const std::string& name) {
  for (Module* c : m.children())
    if (c->name() == name) return c;
  return nullptr;
}

std::string choice(const Params& p, const std::string& name, const std::vector<std::string>& choices) {
  auto it = p.values.find(name);
  if (it == p.values.end()) return choices.front();
  for (const auto& c : choices)
    if (c == it->second) return c;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw InputError(fmt::format("fig4_10: {} must be one of {}, not '{}'", name, list, it->second));
}

// Numeric parameters are read as the normalisation schematics read theirs.
using normc::int_param;
using normc::real_param;

const char* const kBlockPrefixes[] = {"bvnt.", "bvcos.", "bvds.", "bvbrdf."};

/// The parameters handed to the schematic adopted into block `prefix`
/// ("bvnt."): frac_bits, then the user's "PREFIX.NAME=VALUE" ones.
Params child_params(const Params& p, const std::string& prefix, std::map<std::string, std::string> base) {
  Params c;
  c.values = std::move(base);
  for (const auto& [k, v] : p.values)
    if (k.rfind(prefix, 0) == 0) c.values[k.substr(prefix.size())] = v;
  return c;
}

microcode::Program program_of(const Params& p) {
  if (p.microcode_text.empty())
    return microcode::assemble(microcode::builtin("fig4_10"), "builtin:microcode/fig4_10.uc",
                               Fig4_10::control_fields(), Fig4_10::status_inputs());
  return microcode::assemble(p.microcode_text, p.microcode_file, Fig4_10::control_fields(), Fig4_10::status_inputs());
}

/// The extremes of f(x) = cos β·cos x over the arc x ∈ [ψ − φ, ψ] of a span
/// (its ends, and x = kπ inside it).
std::pair<double, double> arc_extremes(const Vec3& na, const Vec3& nb, const Vec3& h, int m) {
  const auto s = angular::span_setup(na, nb, h, m);
  if (s.degenerate) return {s.cos_beta, s.cos_beta};
  const double x0 = s.psi - s.phi, x1 = s.psi;
  double lo = std::min(s.cos_beta * std::cos(x0), s.cos_beta * std::cos(x1));
  double hi = std::max(s.cos_beta * std::cos(x0), s.cos_beta * std::cos(x1));
  for (int k = -2; k <= 2; ++k) {
    const double x = k * pi;
    if (x > x0 && x < x1) {
      lo = std::min(lo, s.cos_beta * std::cos(x));
      hi = std::max(hi, s.cos_beta * std::cos(x));
    }
  }
  return {lo, hi};
}

double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(len3(c), dot3(a, b));
}

} // namespace

// ---------------------------------------------------------------- devices ----

namespace subsystem {

DotProduct::DotProduct(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> a,
                       std::array<const Signal*, 3> b, int frac)
    : Module(parent, std::move(name)),
      mul(*this, "MUL", a[0]->format(), b[0]->format(), unit_f(frac), Quant::round_half_even, Overflow::saturate),
      sm(*this, "Sm", unit_f(frac), 3, unit_f(frac), Overflow::saturate) {
  for (unsigned i = 0; i < 3; ++i) {
    mul[i].a(*a[i]);
    mul[i].b(*b[i]);
    mul[i].clk(clk);
    sm.in(i)(mul[i].p);
  }
}

VectorH::VectorH(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> v, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      la(*this, "LA", step_f(frac), Overflow::saturate), lt(*this, "LT", step_f(frac), 0, Format::s(frac + 7, frac + 4)),
      norml(*this, "NORML", clk, {&lt.x.y, &lt.y.y, &lt.z.y}, frac, 6, 2),
      smh(*this, "SmH", unit_f(frac), unit_f(frac), Format::s(frac + 3, frac), Overflow::saturate),
      normh(*this, "NORMH", clk, {&smh.x.sum, &smh.y.sum, &smh.z.sum}, frac, 6, 2) {
  for (std::size_t i = 0; i < 3; ++i) {
    lt[i].x(la[i].q);
    smh[i].a(norml.n(i)); smh[i].b(*v[i]); smh[i].cin(zero.y); smh[i].sub(zero.y);
  }
}

HighlightPresence::HighlightPresence(Module& parent, std::string name, int frac)
    : Module(parent, std::move(name)), cmp(*this, "CMP", unit_f(frac)) {}

PointNormals::PointNormals(Module& parent, std::string name) : Module(parent, std::move(name)) {}

CosGamma::CosGamma(Module& parent, std::string name) : Module(parent, std::move(name)) {}

Diffuse::Diffuse(Module& parent, std::string name) : Module(parent, std::move(name)) {}

Distribution::Distribution(Module& parent, std::string name) : Module(parent, std::move(name)) {}

Specular::Specular(Module& parent, std::string name, int frac)
    : Module(parent, std::move(name)), one(*this, "ONE", Format::bit(), 1), zero(*this, "ZERO", Format::bit(), 0),
      v1(*this, "V1", Format::bit()), adr1(*this, "ADR1", addr_f()), gs(*this, "GS", Format::u(frac + 1, frac)),
      sw(*this, "SW", Format::u(frac + 1, frac), 0, colour_f(frac)), rgs(*this, "RGS", colour_f(frac)),
      ads(*this, "ADS", addr_f()), v2(*this, "V2", Format::bit()) {
  v1.en(one.y); v1.clr(zero.y);
  v2.d(v1.q); v2.en(one.y); v2.clr(zero.y);
  adr1.clr(zero.y);
  for (std::size_t i = 0; i < 3; ++i) {
    sw[i].x(gs[i].y);
    rgs[i].d(sw[i].y); rgs[i].en(v1.q); rgs[i].clr(zero.y);
  }
  ads.d(adr1.q); ads.en(v1.q); ads.clr(zero.y);
}

ColourIntensity::ColourIntensity(Module& parent, std::string name, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      mfs(*this, "MFS", Format::bit(), 2), rgd1(*this, "RGD1", colour_f(frac)), rgd2(*this, "RGD2", colour_f(frac)),
      acc(*this, "ACC", colour_f(frac), 8), mb(*this, "MB", colour_f(frac), 2),
      sm(*this, "Sm", colour_f(frac), 3u, colour_f(frac), Overflow::saturate), k255(*this, "K255", Format::u(8, 0), 255),
      q8(*this, "Q8", colour_f(frac), Format::u(8, 0), Format::u(8, 0), Quant::round_half_up, Overflow::saturate),
      ge1(*this, "GE1", Format::bit()), ge2(*this, "GE2", Format::bit()), fba(*this, "FBA", addr_f()),
      fb(*this, "FB", Format::u(8, 0)) {
  ge2.d(ge1.y);
  for (std::size_t i = 0; i < 3; ++i) {
    rgd2[i].d(rgd1[i].q); rgd2[i].clr(zero.y);
    acc[i].wdata(sm[i].sum);
    mb[i].in(0)(acc[i].rdata); mb[i].sel(mfs.y);
    sm[i].in(0)(mb[i].y); sm[i].in(1)(rgd2[i].q);
    q8[i].a(sm[i].sum); q8[i].b(k255.y);
    fb[i].d(q8[i].p); fb[i].valid(ge2.y);
  }
  fba.valid(ge2.y);
}

} // namespace subsystem

// ----------------------------------------------------------------- names ----

Fig4_10::Method Fig4_10::parse_method(const std::string& s) {
  for (Method m : {Method::baseline, Method::bisect, Method::quadratic, Method::fwd_diff, Method::angular})
    if (s == method_name(m)) return m;
  throw InputError(
      fmt::format("unknown method '{}' (hardware methods: baseline, bisect, quadratic, fwd-diff, angular)", s));
}

Fig4_10::Brdf Fig4_10::parse_brdf(const std::string& s) {
  for (Brdf b : {Brdf::phong, Brdf::blinn, Brdf::cq2, Brdf::cq7, Brdf::lyon4, Brdf::lyon8, Brdf::schlick})
    if (s == brdf_name(b)) return b;
  throw InputError(fmt::format("unknown brdf '{}' (models: phong, blinn, cq2, cq7, lyon4, lyon8, schlick)", s));
}

const char* Fig4_10::method_name(Method m) {
  switch (m) {
  case Method::baseline: return "baseline";
  case Method::bisect: return "bisect";
  case Method::quadratic: return "quadratic";
  case Method::fwd_diff: return "fwd-diff";
  case Method::angular: return "angular";
  }
  return "";
}

const char* Fig4_10::brdf_name(Brdf b) {
  switch (b) {
  case Brdf::phong: return "phong";
  case Brdf::blinn: return "blinn";
  case Brdf::cq2: return "cq2";
  case Brdf::cq7: return "cq7";
  case Brdf::lyon4: return "lyon4";
  case Brdf::lyon8: return "lyon8";
  case Brdf::schlick: return "schlick";
  }
  return "";
}

const char* Fig4_10::method_device(Method m) {
  switch (m) {
  case Method::baseline: return "baseline_norm";
  case Method::bisect: return "fig2_7";
  case Method::quadratic: return "fig2_9a";
  case Method::fwd_diff: return "fig2_10";
  case Method::angular: return "fig3_2";
  }
  return "";
}

const char* Fig4_10::brdf_device(Brdf b) {
  switch (b) {
  case Brdf::phong:
  case Brdf::blinn: return "cosn";
  case Brdf::cq2: return "fig3_6";
  case Brdf::cq7: return "fig3_7";
  case Brdf::lyon4: return "lyon4";
  case Brdf::lyon8: return "lyon8";
  case Brdf::schlick: return "schlick";
  }
  return "";
}

const Info& Fig4_10::static_info() {
  static const Info i{"fig4_10", "Fig. 4.10",
                      "the shading subsystem: one span of one light a run, method and specular model by parameter"};
  return i;
}

std::vector<microcode::ControlField> Fig4_10::control_fields() {
  return {
      {"NP.start", 1, "start the pass-1 source: BVNT's generator, or BVDS's (and BVcos's) Fig. 3.5"},
      {"COS.start", 1, "start BVcos's Fig. 3.2 (angular; BVcos.GC closes it without a highlight)"},
      {"BRDF.load", 1, "start a one-clock model: RG2–RG5 ← n, ks·I_s (BVBRDF.GB closes it without a highlight)"},
      {"BRDF.start", 1, "start one cos^n run (COSN loads CGB[CTX])"},
      {"LA.load", 1, "BVN: LA ← L at pixel 0"},
      {"CTX.clr", 1, "CTX ← 0"},
      {"P2", 1, "pass 2: the stage-0 strobe is RD, the diffuse terms are 0, ACC is the base"},
      {"RD", 1, "pass 2: stage 0 takes pixel CTX (RG1 ← CGB[CTX]), CTX++"},
      {"EMIT", 1, "BVIK writes stage 2's sums to the frame buffer (on the last light)"},
  };
}

std::vector<microcode::StatusInput> Fig4_10::status_inputs() {
  return {{"P1.done", "the pass-1 sources have finished (GD: NP.done ∧ COS.done)"},
          {"BRDF.done", "the cos^n run has finished"},
          {"TWO", "a second pass is due: HL, for the angular method and cos^n (else a tie to 0)"},
          {"CTX.last", "CTX = m − 1"},
          {"MULTI", "the model takes several clocks a pixel (cos^n; a tie)"}};
}

// ------------------------------------------------------------ the netlist ----

Fig4_10::Fig4_10(Simulator& sim, const Params& p)
    : Schematic(sim, "fig4_10"),
      method_(parse_method(choice(p, "method", {"baseline", "bisect", "quadratic", "fwd-diff", "angular"}))),
      brdf_(parse_brdf(choice(p, "brdf", {"blinn", "phong", "cq2", "cq7", "lyon4", "lyon8", "schlick"}))),
      frac_(int_param(p, "frac_bits", 16, 8, 24)), nbits_(int_param(p, "n_bits", 8, 8, 10)),
      suspend_(choice(p, "suspend", {"on", "off"}) == "on"), margin_(real_param(p, "margin", 0.02, 0, 1)),
      m1(*this, "m1", addr_f()), first(*this, "first", Format::bit()), last(*this, "last", Format::bit()),
      amb_r(*this, "amb_r", colour_f(frac_)), amb_g(*this, "amb_g", colour_f(frac_)),
      amb_b(*this, "amb_b", colour_f(frac_)), kd_r(*this, "kd_r", kd_f(frac_)), kd_g(*this, "kd_g", kd_f(frac_)),
      kd_b(*this, "kd_b", kd_f(frac_)), cos_max(*this, "cos_max", unit_f(frac_)),
      cos_thr(*this, "cos_thr", unit_f(frac_)), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1), seq(*this, "SEQ", program_of(p)), mxs(*this, "MXS", Format::bit(), 2),
      ctx(*this, "CTX", 8), cmpl(*this, "CMPL", addr_f()), gd(*this, "GD", Format::bit()) {
  for (const auto& [k, v] : p.values) {
    bool ok = k == "method" || k == "brdf" || k == "frac_bits" || k == "n_bits" || k == "suspend" || k == "margin";
    for (const char* pre : kBlockPrefixes) ok |= k.rfind(pre, 0) == 0;
    if (!ok)
      throw InputError(fmt::format("fig4_10 has no parameter '{}' (parameters: method, brdf, frac_bits, n_bits, "
                                   "suspend, margin, and bvnt.NAME, bvcos.NAME, bvds.NAME, bvbrdf.NAME for the "
                                   "blocks' schematics)",
                                   k));
  }
  for (Signal* s : {&m1, &first, &last, &amb_r, &amb_g, &amb_b, &kd_r, &kd_g, &kd_b, &cos_max, &cos_thr})
    s->set_external();
  const std::string F = std::to_string(frac_);
  const bool phong = brdf_ == Brdf::phong;
  auto bus = [&](const char* name, Format f) {
    auto s = std::make_unique<Signal>(*this, name, f);
    s->set_external();
    return s;
  };
  if (!angular()) {
    la_x = bus("la_x", step_f(frac_)); la_y = bus("la_y", step_f(frac_)); la_z = bus("la_z", step_f(frac_));
    dl_x = bus("dl_x", step_f(frac_)); dl_y = bus("dl_y", step_f(frac_)); dl_z = bus("dl_z", step_f(frac_));
    v_x = bus("v_x", unit_f(frac_)); v_y = bus("v_y", unit_f(frac_)); v_z = bus("v_z", unit_f(frac_));
  } else if (phong) {
    lv = bus("lv", unit_f(frac_));
  }

  // The blocks, in the figure's order.
  if (!angular()) bvn = std::make_unique<subsystem::VectorH>(*this, "BVN", clk, std::array<const Signal*, 3>{v_x.get(), v_y.get(), v_z.get()}, frac_);
  bvnv = std::make_unique<subsystem::HighlightPresence>(*this, "BVNV", frac_);
  if (!angular()) {
    bvnt = std::make_unique<subsystem::PointNormals>(*this, "BVNT");
    const char* id = method_device(method_);
    const Entry* e = find(id);
    if (!e)
      throw InputError(fmt::format("method {} needs schematic {}, which this build does not have", method_name(method_), id));
    bvnt->gen = e->make(sim, child_params(p, "bvnt.", {{"frac_bits", F}}));
    adopt_schematic(*bvnt, *bvnt->gen, clk);
  }
  bvcos = std::make_unique<subsystem::CosGamma>(*this, "BVcos");
  bvds = std::make_unique<subsystem::Diffuse>(*this, "BVDS");
  if (angular()) {
    bvds->f35 = std::make_unique<Fig3_5>(sim, child_params(p, "bvds.", {}));
    adopt_schematic(*bvds, *bvds->f35, clk);
    if (phong) {
      bvcos->f35 = std::make_unique<Fig3_5>(sim, child_params(p, "bvcos.", {}));
      adopt_schematic(*bvcos, *bvcos->f35, clk);
    } else {
      bvcos->f32 = std::make_unique<Fig3_2>(sim, child_params(p, "bvcos.", {{"frac_bits", F}}));
      adopt_schematic(*bvcos, *bvcos->f32, clk);
    }
  }
  bvbrdf = std::make_unique<subsystem::Distribution>(*this, "BVBRDF");
  {
    std::map<std::string, std::string> base{{"frac_bits", F}, {"n_bits", std::to_string(nbits_)}};
    if (multi_cycle()) base["guard_bits"] = "8"; // cos^n exact to an LSB (cosn.cpp)
    auto s = find(brdf_device(brdf_))->make(sim, child_params(p, "bvbrdf.", base));
    if (!dynamic_cast<SpecularModel*>(s.get())) throw std::logic_error("fig4_10: the BRDF device is not a specular model");
    bvbrdf->model.reset(static_cast<SpecularModel*>(s.release()));
    adopt_schematic(*bvbrdf, *bvbrdf->model, clk);
  }
  bvss = std::make_unique<subsystem::Specular>(*this, "BVSS", frac_);
  bvik = std::make_unique<subsystem::ColourIntensity>(*this, "BVIK", frac_);
  wire();
  const std::vector<double> z(1, 0.0);
  np_in_ = {{"na", {0, 0, 1}}, {"nb", {0, 0, 1}}, {"m", {2}}};
  brdf_in_ = {{"cos_gamma", {0}}, {"n", {1}}, {"ks", {0, 0, 0}}};
  cos_in_ = {{"dphi", z}, {"cos_beta", z}, {"psi", z}, {"phi", z}, {"m", {2}}};
  ds_in_ = {{"i0", z}, {"i1", z}, {"cos_step", {1}}, {"m", {2}}};
  dv_in_ = ds_in_;
  thr_cache_.reserve(64);
}

Fig4_10::~Fig4_10() = default;

void Fig4_10::wire() {
  using namespace subsystem;
  const bool phong = brdf_ == Brdf::phong;
  const Signal& p2 = seq.control("P2");
  const Signal& rd = seq.control("RD");

  // The pass-1 stream: pixel strobe VS and, on the normal path, N.
  const Signal* vs = nullptr;
  const Signal* np_done = nullptr;
  std::array<const Signal*, 3> nn{};
  if (!angular()) {
    std::vector<blocks::Sink*> sinks;
    collect_sinks(*bvnt->gen, sinks);
    if (sinks.size() != 3 || !(sinks[0]->d.format() == unit_f(frac_)))
      throw std::logic_error(fmt::format("fig4_10: {} does not stream one s2.F normal a clock into three sinks",
                                         bvnt->gen->info().id));
    for (std::size_t i = 0; i < 3; ++i) {
      nn[i] = &sinks[i]->d.signal();
      if (&sinks[i]->valid.signal() != &sinks[0]->valid.signal())
        throw std::logic_error("fig4_10: the normal generator's sinks have different strobes");
    }
    vs = &sinks[0]->valid.signal();
    bvnt->n = nn;
    bvnt->valid = vs;
    bvnt->gen->sequencer()->start(seq.control("NP.start"));
    np_done = &bvnt->gen->sequencer()->done;
  } else {
    vs = &bvds->f35->fb.valid.signal();
    bvds->f35->seq.start(seq.control("NP.start"));
    np_done = &bvds->f35->seq.done;
  }

  // Stage 0's strobe and address.
  mxs.in(0)(*vs); mxs.in(1)(rd); mxs.sel(p2);
  const Signal& s0 = mxs.y;
  ctx.clk(clk); ctx.ld(m1); ctx.load(zero.y); ctx.clr(seq.control("CTX.clr")); ctx.en(s0); ctx.up(one.y);
  cmpl.a(ctx.q); cmpl.b(m1);

  // BVNV.
  bvnv->cmp.a(cos_max); bvnv->cmp.b(cos_thr);
  const Signal& hl = bvnv->cmp.gt;

  // BVN: L(t) steps with the stream.
  std::array<const Signal*, 3> l{}, h{}, v{};
  if (bvn) {
    const Signal* la[] = {la_x.get(), la_y.get(), la_z.get()};
    const Signal* dl[] = {dl_x.get(), dl_y.get(), dl_z.get()};
    for (std::size_t i = 0; i < 3; ++i) {
      auto& a = bvn->la[i];
      a.clk(clk); a.d(*dl[i]); a.ld(*la[i]); a.load(seq.control("LA.load")); a.en(*vs); a.clr(zero.y);
      a.sub(zero.y);
      l[i] = &bvn->norml.n(i);
      h[i] = &bvn->normh.n(i);
      v[i] = i == 0 ? v_x.get() : i == 1 ? v_y.get() : v_z.get();
    }
  }

  // BVDS: the diffuse terms.
  const Signal* ndotl = nullptr;
  if (!angular()) {
    bvds->dot = std::make_unique<DotProduct>(*bvds, "DOT", clk, nn, l, frac_);
    ndotl = &bvds->dot->y();
  } else {
    ndotl = &bvds->f35->fb.d.signal();
  }
  {
    const Format f = ndotl->format();
    bvds->z = std::make_unique<blocks::Constant>(*bvds, "Z", f, 0);
    bvds->cmp = std::make_unique<blocks::Comparator>(*bvds, "CMP", f);
    bvds->cl = std::make_unique<blocks::Multiplexer>(*bvds, "CL", f, 2);
    bvds->mul = std::make_unique<Trio<blocks::Multiplier>>(*bvds, "MUL", f, kd_f(frac_), colour_f(frac_),
                                                           Quant::round_half_even, Overflow::saturate);
    bvds->cmp->a(*ndotl); bvds->cmp->b(bvds->z->y);
    bvds->cl->in(0)(*ndotl); bvds->cl->in(1)(bvds->z->y); bvds->cl->sel(bvds->cmp->lt);
    const Signal* kd[] = {&kd_r, &kd_g, &kd_b};
    for (std::size_t i = 0; i < 3; ++i) {
      (*bvds->mul)[i].a(bvds->cl->y); (*bvds->mul)[i].b(*kd[i]); (*bvds->mul)[i].clk(clk);
    }
  }

  // BVcos: cos γ, per pixel of the stream (not Fig. 3.2's).
  const Signal* cosg = nullptr;
  if (!angular() && !phong) {
    bvcos->dot = std::make_unique<DotProduct>(*bvcos, "DOT", clk, nn, h, frac_);
    cosg = &bvcos->dot->y();
  } else if (phong) {
    const Signal* ndotv = nullptr;
    const Signal* ldotv = lv.get();
    if (!angular()) {
      bvcos->dotv = std::make_unique<DotProduct>(*bvcos, "DOTV", clk, nn, v, frac_);
      bvcos->dotlv = std::make_unique<DotProduct>(*bvcos, "DOTLV", clk, l, v, frac_);
      ndotv = &bvcos->dotv->y();
      ldotv = &bvcos->dotlv->y();
    } else {
      ndotv = &bvcos->f35->fb.d.signal();
      bvcos->f35->seq.start(seq.control("NP.start")); // in step with BVDS's
    }
    bvcos->x2 = std::make_unique<blocks::WiredShift>(*bvcos, "X2", ndotl->format(), 1);
    bvcos->x2->x(*ndotl);
    bvcos->mul = std::make_unique<blocks::Multiplier>(*bvcos, "MUL", bvcos->x2->y.format(), ndotv->format(),
                                                      unit_f(frac_), Quant::round_half_even, Overflow::saturate);
    bvcos->mul->a(bvcos->x2->y); bvcos->mul->b(*ndotv); bvcos->mul->clk(clk);
    bvcos->sm = std::make_unique<blocks::Adder>(*bvcos, "Sm", unit_f(frac_), Overflow::saturate);
    bvcos->sm->a(bvcos->mul->p); bvcos->sm->b(*ldotv); bvcos->sm->sub(one.y); bvcos->sm->cin(one.y);
    cosg = &bvcos->sm->sum;
  }
  // CGB (two passes): written in pass 1 — by Fig. 3.2 in its own order, or
  // at CTX by the stream — and read at CTX in pass 2.
  if (two_pass()) {
    bvcos->cgb = std::make_unique<blocks::LineBuffer>(*bvcos, "CGB", unit_f(frac_), 8);
    auto& cgb = *bvcos->cgb;
    cgb.clk(clk); cgb.raddr(ctx.q);
    if (bvcos->f32) {
      auto& f = *bvcos->f32;
      bvcos->adw = std::make_unique<blocks::WiredShift>(*bvcos, "ADW", f.fbx.d.format(), 0, addr_f());
      bvcos->adw->x(f.fbx.d.signal());
      cgb.waddr(bvcos->adw->y); cgb.wdata(f.fbd.d.signal()); cgb.we(f.fbx.valid.signal());
    } else {
      bvcos->gw = std::make_unique<blocks::KeyBlock>(*bvcos, "GW", Format::bit());
      bvcos->gw->d(*vs); bvcos->gw->open(hl);
      cgb.waddr(ctx.q); cgb.wdata(*cosg); cgb.we(bvcos->gw->y);
    }
  }
  if (bvcos->f32) {
    bvcos->gc = std::make_unique<blocks::KeyBlock>(*bvcos, "GC", Format::bit());
    bvcos->gc->d(seq.control("COS.start")); bvcos->gc->open(hl);
    bvcos->f32->seq.start(bvcos->gc->y);
    // Without a highlight Fig. 3.2 is not started and counts as done (its
    // done flag is low until its first run).
    bvcos->mcd = std::make_unique<blocks::Multiplexer>(*bvcos, "MCD", Format::bit(), 2);
    bvcos->mcd->in(0)(one.y); bvcos->mcd->in(1)(bvcos->f32->seq.done); bvcos->mcd->sel(hl);
    gd.d(*np_done); gd.open(bvcos->mcd->y);
  } else {
    gd.d(*np_done); gd.open(one.y);
  }

  // BVBRDF: cos γ from the stream (one pass) or from CGB; one pixel a clock
  // through RG1, or one cos^n run a pixel through COSN.CW.
  auto& model = *bvbrdf->model;
  // BVcos's output stage: max(0, cos γ), as Phong's formula reads. cos^n
  // needs it (an even n would turn a negative cos γ positive); the clamped
  // models give 0 there anyway.
  {
    const Signal& c = two_pass() ? bvcos->cgb->rdata : *cosg;
    bvcos->cz = std::make_unique<blocks::Constant>(*bvcos, "CZ", c.format(), 0);
    bvcos->cmpc = std::make_unique<blocks::Comparator>(*bvcos, "CMPC", c.format());
    bvcos->clc = std::make_unique<blocks::Multiplexer>(*bvcos, "CLC", c.format(), 2);
    bvcos->cmpc->a(c); bvcos->cmpc->b(bvcos->cz->y);
    bvcos->clc->in(0)(c); bvcos->clc->in(1)(bvcos->cz->y); bvcos->clc->sel(bvcos->cmpc->lt);
  }
  const Signal& cos_in = bvcos->clc->y;
  if (auto* c = dynamic_cast<Cosn*>(&model)) {
    c->unit.connect(clk, seq.control("BRDF.start"), cos_in, c->n);
  } else {
    auto* rg1 = dynamic_cast<blocks::Register*>(child_named(model, "RG1"));
    if (!rg1) throw std::logic_error(fmt::format("fig4_10: {} has no register RG1", model.info().id));
    rg1->d(cos_in);
    if (two_pass()) {
      rg1->en(rd);
    } else {
      bvbrdf->gr = std::make_unique<blocks::KeyBlock>(*bvbrdf, "GR", Format::bit());
      bvbrdf->gr->d(*vs); bvbrdf->gr->open(hl);
      rg1->en(bvbrdf->gr->y);
    }
    bvbrdf->gb = std::make_unique<blocks::KeyBlock>(*bvbrdf, "GB", Format::bit());
    bvbrdf->gb->d(seq.control("BRDF.load")); bvbrdf->gb->open(hl);
    model.sequencer()->start(bvbrdf->gb->y);
  }
  seq.status("BRDF.done")(model.sequencer()->done);
  seq.status("MULTI")(multi_cycle() ? one.y : zero.y);
  seq.status("TWO")(two_pass() ? hl : zero.y);
  seq.status("P1.done")(gd.y);
  seq.status("CTX.last")(cmpl.eq);

  // BVSS: stage 1.
  bvss->v1.clk(clk); bvss->v1.d(s0);
  bvss->adr1.clk(clk); bvss->adr1.d(ctx.q); bvss->adr1.en(s0);
  const blocks::Multiplier* prod[] = {&model.mul3, &model.mul4, &model.mul5};
  for (std::size_t i = 0; i < 3; ++i) {
    // One pass: the terms count where BVNV sees a highlight; two passes:
    // only in pass 2.
    bvss->gs[i].d(prod[i]->p); bvss->gs[i].open(two_pass() ? p2 : hl);
    bvss->rgs[i].clk(clk);
  }
  bvss->ads.clk(clk);
  bvss->v2.clk(clk);

  // BVIK: stage 2.
  auto& ik = *bvik;
  ik.mfs.in(0)(first); ik.mfs.in(1)(ik.zero.y); ik.mfs.sel(p2);
  const Signal* amb[] = {&amb_r, &amb_g, &amb_b};
  for (std::size_t i = 0; i < 3; ++i) {
    ik.rgd1[i].clk(clk); ik.rgd1[i].d((*bvds->mul)[i].p); ik.rgd1[i].en(s0); ik.rgd1[i].clr(p2);
    ik.rgd2[i].clk(clk); ik.rgd2[i].en(bvss->v1.q);
    ik.acc[i].clk(clk); ik.acc[i].waddr(bvss->ads.q); ik.acc[i].raddr(bvss->ads.q); ik.acc[i].we(bvss->v2.q);
    ik.mb[i].in(1)(*amb[i]);
    ik.sm[i].in(2)(bvss->rgs[i].q);
    ik.q8[i].clk(clk);
    ik.fb[i].clk(clk);
  }
  ik.ge1.d(bvss->v2.q); ik.ge1.open(seq.control("EMIT"));
  ik.ge2.open(last);
  ik.fba.clk(clk); ik.fba.d(bvss->ads.q);

  seq.clk(clk);
  seq.start(start);
}

// ---------------------------------------------------------------- set-up ----

double Fig4_10::brdf_model(double c, double n) const { return bvbrdf->model->model(c, n); }

Fig4_10::HighlightTest Fig4_10::highlight_test(const SpanInput& s) const {
  HighlightTest t;
  const double ks_max = std::max({s.ks[0], s.ks[1], s.ks[2]});
  // The threshold: bisection on the monotone W of the model, cached per
  // (n, largest ks·I_s) — a frame has a few materials under a few lights.
  double thr = 0;
  bool cached = false;
  for (const auto& [n, ks, th] : thr_cache_)
    if (n == s.n && ks == ks_max) {
      thr = th;
      cached = true;
      break;
    }
  if (!cached) {
    const double eps = std::ldexp(1.0, -(frac_ + 2)); // a quarter of the products' LSB
    if (!(ks_max > 0) || ks_max * brdf_model(1.0, s.n) < eps) {
      thr = 2; // never a visible specular term
    } else if (ks_max * brdf_model(-1.0, s.n) >= eps) {
      thr = -2; // visible everywhere
    } else {
      double lo = -1, hi = 1; // W(lo)·ks < eps ≤ W(hi)·ks
      for (int k = 0; k < 60; ++k) {
        const double mid = (lo + hi) / 2;
        (ks_max * brdf_model(mid, s.n) < eps ? lo : hi) = mid;
      }
      thr = lo;
    }
    if (thr_cache_.size() == 64) thr_cache_.clear();
    thr_cache_.push_back({s.n, ks_max, thr});
  }
  t.cos_threshold = thr;
  if (!suspend_) {
    t.cos_max = 2;
    t.cos_threshold = -2;
    return t;
  }
  const Vec3 na = unit3(s.na), nb = unit3(s.nb);
  const Vec3 la = unit3(s.la), lb = unit3(s.lb);
  const bool varying = angle_between(la, lb) > 1e-12;
  std::vector<std::pair<Vec3, Vec3>> ends; // (L, H) whose arcs bound the span
  double turn = 0;
  if (angular() && varying) {
    const Vec3 lc = unit3(add3(la, lb));
    ends.push_back({lc, unit3(add3(lc, s.v))});
  } else {
    ends.push_back({la, unit3(add3(la, s.v))});
    if (varying) {
      ends.push_back({lb, unit3(add3(lb, s.v))});
      turn = angle_between(ends[0].second, ends[1].second) + angle_between(la, lb);
    }
  }
  double bound = -2;
  for (const auto& [l, h] : ends) {
    if (len3(add3(l, s.v)) < 1e-6) continue; // L = −V: no halfway vector, no highlight
    const auto [lo, hi] = arc_extremes(na, nb, h, std::max(2, s.m));
    if (brdf_ == Brdf::phong) {
      const double mm = std::max(std::fabs(lo), std::fabs(hi)), c = dot3(l, s.v);
      bound = std::max(bound, (1 + c) * mm * mm - c);
    } else {
      bound = std::max(bound, hi);
    }
  }
  if (bound > -2) bound += turn + margin_;
  t.cos_max = bound;
  return t;
}

void Fig4_10::load_span(const SpanInput& s) {
  if (s.m < 2 || s.m > max_m)
    throw InputError(fmt::format("input m = {}: a span of the subsystem has 2 to {} pixels", s.m, max_m));
  const Vec3 na = unit3(s.na), nb = unit3(s.nb);
  if (len3(s.na) == 0 || len3(s.nb) == 0) throw InputError("input na or nb is a zero vector: no normal");
  if (len3(s.la) == 0 || len3(s.lb) == 0) throw InputError("input la or lb is a zero vector: no light direction");
  const int m = s.m;
  m1.write(static_cast<std::uint64_t>(m - 1));
  first.write(s.first ? 1 : 0);
  last.write(s.last ? 1 : 0);
  Signal* amb[] = {&amb_r, &amb_g, &amb_b};
  Signal* kd[] = {&kd_r, &kd_g, &kd_b};
  for (int c = 0; c < 3; ++c) {
    put(*amb[c], "ambient", s.ambient[c]);
    put(*kd[c], "kd", s.kd[c]);
  }
  // BVNV's words.
  const HighlightTest ht = highlight_test(s);
  const Format fu = unit_f(frac_);
  const auto word = [&](double x) {
    return from_double(std::clamp(x, fu.min_value(), fu.max_value()), fu, Quant::round_half_even, Overflow::saturate)
        .bits;
  };
  const std::uint64_t wmax = word(ht.cos_max), wthr = word(ht.cos_threshold);
  cos_max.write(wmax);
  cos_thr.write(wthr);
  hl_ = fu.raw(wmax) > fu.raw(wthr);

  if (!angular()) {
    // BVNT's generator: the end normals.
    auto& a = np_in_["na"];
    auto& b = np_in_["nb"];
    for (int i = 0; i < 3; ++i) a[i] = na[i], b[i] = nb[i];
    np_in_["m"][0] = m;
    bvnt->gen->load(np_in_);
    // BVN: L at the ends on a common scale (the longer one unit), its step.
    const double k = 1 / std::max(len3(s.la), len3(s.lb));
    const Vec3 l0 = mul3(s.la, k), l1 = mul3(s.lb, k);
    Signal* la[] = {la_x.get(), la_y.get(), la_z.get()};
    Signal* dl[] = {dl_x.get(), dl_y.get(), dl_z.get()};
    Signal* v[] = {v_x.get(), v_y.get(), v_z.get()};
    const Format fs = step_f(frac_);
    for (int i = 0; i < 3; ++i) {
      la[i]->write(from_double(l0[i], fs).bits);
      dl[i]->write(from_double((l1[i] - l0[i]) / (m - 1), fs).bits);
      put(*v[i], "v", s.v[i]);
    }
  } else {
    // The angular set-up (thesis Fig. 3.1: arccos, division, the geometry of
    // H in software), with L and H at the span's centre for a point light.
    const Vec3 la = unit3(s.la), lb = unit3(s.lb);
    const Vec3 l = angle_between(la, lb) > 1e-12 ? unit3(add3(la, lb)) : la;
    Vec3 hv = unit3(add3(l, s.v));
    if (len3(add3(l, s.v)) < 1e-6) hv = s.v; // no halfway vector: HL is 0 anyway
    const double phi = angle_between(na, nb);
    const Vec3 n1 = angular::slerp(na, nb, 1.0 / (m - 1));
    const double cstep = std::cos(phi / (m - 1));
    ds_in_["i0"][0] = dot3(na, l);
    ds_in_["i1"][0] = dot3(n1, l);
    ds_in_["cos_step"][0] = cstep;
    ds_in_["m"][0] = m;
    bvds->f35->load(ds_in_);
    if (brdf_ == Brdf::phong) {
      dv_in_["i0"][0] = dot3(na, s.v);
      dv_in_["i1"][0] = dot3(n1, s.v);
      dv_in_["cos_step"][0] = cstep;
      dv_in_["m"][0] = m;
      bvcos->f35->load(dv_in_);
      put(*lv, "lv", dot3(l, s.v));
    } else if (hl_) {
      const auto st = angular::span_setup(na, nb, hv, m);
      cos_in_["dphi"][0] = st.dphi;
      cos_in_["cos_beta"][0] = st.cos_beta;
      cos_in_["psi"][0] = st.psi;
      cos_in_["phi"][0] = st.phi;
      cos_in_["m"][0] = m;
      bvcos->f32->load(cos_in_);
    }
  }
  // BVBRDF's registers RG2–RG5.
  brdf_in_["n"][0] = s.n;
  auto& ks = brdf_in_["ks"];
  for (int c = 0; c < 3; ++c) ks[c] = s.ks[c];
  bvbrdf->model->load(brdf_in_);
  m_ = m;
  bvik->fba.clear(static_cast<std::size_t>(m));
  for (std::size_t c = 0; c < 3; ++c) bvik->fb[c].clear(static_cast<std::size_t>(m));
}

std::uint64_t Fig4_10::run_span(const SpanInput& s) {
  load_span(s);
  start.write(1);
  sim().settle();
  sim().sample_tracers();
  std::uint64_t n = 0;
  do {
    if (n == (1u << 20)) {
      std::string what;
      for (const auto* in : {&np_in_, &cos_in_, &ds_in_})
        for (const auto& [k, v] : *in) what += fmt::format(" {}={}", k, fmt::join(v, ","));
      throw std::runtime_error(fmt::format("{}: no 'done' within {} clocks (set-up:{})", path(), n, what));
    }
    step_clock();
    ++n;
  } while (!finished());
  return n;
}

bool Fig4_10::read_pixels(std::uint8_t* out) const {
  const auto& a = bvik->fba.words();
  if (a.size() != static_cast<std::size_t>(m_)) return false;
  std::vector<char> seen(static_cast<std::size_t>(m_), 0); // m ≤ 256: small, and only on this path
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] >= static_cast<std::uint64_t>(m_) || seen[a[k]]) return false;
    seen[a[k]] = 1;
    for (std::size_t c = 0; c < 3; ++c) out[3 * a[k] + c] = static_cast<std::uint8_t>(bvik->fb[c].words()[k]);
  }
  return true;
}

// ----------------------------------------------------------- host facing ----

std::vector<PortSpec> Fig4_10::ports() const {
  const Format fu = unit_f(frac_), fc = colour_f(frac_), fk = kd_f(frac_);
  const Format fks = bvbrdf->model->ks_r.format();
  std::vector<PortSpec> p{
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
      {"n", true, Shape::scalar, bvbrdf->model->n.format(), "specular exponent → BVBRDF's RG2", 1,
       double(bvbrdf->model->n_max()), fmt::format("whole numbers 1–{}", bvbrdf->model->n_max()), {50}},
      {"first", true, Shape::scalar, Format::bit(), "1: the span's first light (ACC starts from the ambient term)", 0,
       1, "0 or 1", {1}},
      {"last", true, Shape::scalar, Format::bit(), "1: the span's last light (the pixels go to FB)", 0, 1, "0 or 1",
       {1}},
      {"rgb", false, Shape::vector_span, Format::u(8, 0),
       "8-bit R, G, B per pixel, pixel i at t = i/(m − 1) (frame buffer FB; on the last light)", 0, 0, "", {}, true},
  };
  return p;
}

void Fig4_10::load(const Values& in) {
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
  if (std::fabs(len3(s.v) - 1) > 1e-3) throw InputError("input v must be a unit vector");
  load_span(s);
}

Values Fig4_10::outputs() const {
  std::vector<std::uint8_t> px(3 * static_cast<std::size_t>(m_), 0);
  std::vector<double> out(px.size(), std::numeric_limits<double>::quiet_NaN());
  if (read_pixels(px.data()))
    for (std::size_t i = 0; i < px.size(); ++i) out[i] = px[i];
  return {{"rgb", out}};
}

Values Fig4_10::reference(const Values& in) const {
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
  const Vec3 na = unit3(vec("na")), nb = unit3(vec("nb")), v = vec("v");
  const Vec3 la = vec("la"), lb = in.count("lb") ? vec("lb") : la;
  const Vec3 amb = vec("ambient"), kd = vec("kd"), ks = vec("ks");
  const double n = in.at("n")[0];
  const bool first_light = in.at("first")[0] == 1;
  std::vector<double> out;
  for (int i = 0; i < m; ++i) {
    const double t = static_cast<double>(i) / (m - 1);
    const Vec3 nv = angular() ? angular::slerp(na, nb, t) : unit3(lerp3(na, nb, t));
    const Vec3 l = unit3(lerp3(la, lb, t));
    const double nl = dot3(nv, l);
    double c;
    if (brdf_ == Brdf::phong) {
      const Vec3 r = sub3(mul3(nv, 2 * nl), l);
      c = dot3(r, v);
    } else {
      c = dot3(nv, unit3(add3(l, v)));
    }
    const double w = c > 0 ? std::pow(c, n) : 0.0;
    for (int ch = 0; ch < 3; ++ch) {
      const double I = (first_light ? amb[ch] : 0) + kd[ch] * std::max(0.0, nl) + ks[ch] * w;
      out.push_back(std::lround(std::clamp(I, 0.0, 1.0) * 255));
    }
  }
  return {{"rgb", out}};
}

std::map<std::string, std::string> Fig4_10::parameters() const {
  const bool phong = brdf_ == Brdf::phong;
  std::map<std::string, std::string> p{{"method", method_name(method_)},
                                       {"brdf", brdf_name(brdf_)},
                                       {"frac_bits", std::to_string(frac_)},
                                       {"n_bits", std::to_string(nbits_)},
                                       {"suspend", suspend_ ? "on" : "off"},
                                       {"margin", fmt::format("{}", margin_)},
                                       {"bvbrdf", bvbrdf->model->info().id}};
  // The blocks (Ukrainian abbreviations of Fig. 4.10, transliterated) and
  // what each is in this build.
  const std::string ds = bvds->f35 ? "fig3_5 (the recurrence)" : "DOT (N·L)";
  std::string cs = bvcos->f32 ? "fig3_2" : bvcos->f35 ? "fig3_5 (N·V) with N·L: R·V" : phong ? "DOTV, DOTLV: R·V" : "DOT (N·H)";
  if (bvcos->cgb) cs += ", line buffer CGB";
  if (bvn) p["block BVN"] = "vector H (vektor H): L per pixel (LA, NORML), H = (L + V)/|L + V| (NORMH)";
  p["block BVNV"] = "highlight presence (nayavnist vidblysku): CMP raises HL; without it the specular blocks stay idle";
  if (bvnt) p["block BVNT"] = "point normals (normali tochok): " + bvnt->gen->info().id;
  p["block BVcos"] = "cos γ: " + cs;
  p["block BVDS"] = "diffuse component (dyfuzna skladova): " + ds + ", max(0, ·), × kd·I_d";
  p["block BVBRDF"] = "distribution function (BRDF): " + bvbrdf->model->info().id;
  p["block BVSS"] = "specular component (spekuliarna skladova): W·ks·I_s (the BRDF block's MUL3–MUL5), RGS";
  p["block BVIK"] = "colour intensity (intensyvnist koloru): ACC += ambient + diffuse + specular; 8-bit R, G, B to FB";
  return p;
}

std::vector<Values> Fig4_10::sweep_inputs(std::size_t samples, std::uint64_t seed,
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
  const double n_hi = double(bvbrdf->model->n_max());
  Rng rng(seed);
  std::vector<Values> out;
  for (std::size_t k = 0; k < samples; ++k) {
    const Vec3 c = unit3({rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 1});
    const auto [na, nb] = angular::random_pair(rng, rng.uniform(0, 20 * pi / 180));
    const Vec3 a = unit3(add3(mul3(c, 2), na)), b = unit3(add3(mul3(c, 2), nb));
    const Vec3 l = unit3({rng.uniform(-1, 1), rng.uniform(0, 1), rng.uniform(0.5, 1.5)});
    const int m = static_cast<int>(std::lround(rm.lo * std::pow(rm.hi / rm.lo, rng.uniform(0, 1))));
    Values v{{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"m", {double(m)}},
             {"la", {l[0], l[1], l[2]}}, {"lb", {l[0], l[1], l[2]}}, {"v", {0, 0, 1}},
             {"ambient", {0.05, 0.04, 0.03}}, {"kd", {0.6, 0.25, 0.15}}, {"ks", {0.5, 0.5, 0.5}},
             {"n", {50}}, {"first", {1}}, {"last", {1}}};
    if (k >= samples / 2) {
      const auto colour = [&](double hi) { return std::vector<double>{rng.uniform(0, hi), rng.uniform(0, hi), rng.uniform(0, hi)}; };
      v["ambient"] = colour(7.99);
      v["kd"] = colour(3.99);
      v["ks"] = colour(1);
      v["n"] = {std::min(n_hi, 1 + std::floor(rng.uniform(0, n_hi)))};
      const Vec3 view = unit3({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.05, 1)});
      v["v"] = {view[0], view[1], view[2]};
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::unique_ptr<Schematic> make_fig4_10(Simulator& sim, const Params& p) { return std::make_unique<Fig4_10>(sim, p); }

} // namespace hwsim::schematics
