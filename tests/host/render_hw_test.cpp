// Tests of rendering through the simulated shading subsystem: fig4_10 on its
// own (clock counts from its microprograms, a span against the float
// reference), the hardware span shader over a small scene for every method
// and specular model against error bounds derived from the blocks' formats
// and the chapter 2 and 3 measurements, thread independence, the lossless
// highlight suspension, the software Gouraud and adaptive methods, and
// `hwsim render` as a user meets it: its report, its VCD window (the strict
// reader and headless GTKWave) and its errors.
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch3/angular_setup.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "host/image/image.hpp"
#include "host/render/hardware_shader.hpp"
#include "host/render/raster.hpp"
#include "host/render/reference.hpp"
#include "host/render/scene.hpp"
#include "hwsim/core/clock.hpp"
#include "tests/support/gtkwave.hpp"
#include "tests/support/hwsim_process.hpp"
#include "tests/support/vcd_reader.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace r = hwsim::render;
namespace s = hwsim::schematics;
namespace fs = std::filesystem;

namespace {

// Two spheres, n = 20 and n = 100, under two directional lights; 80×48, so a
// render takes a fraction of a second even with cos^n's several clocks a pixel.
const char* const kScene = R"(
name = "hwtest"
ambient_light = [0.2, 0.2, 0.2]
background = [0.05, 0.05, 0.08]
[camera]
position = [0, 0, 30]
target = [0, 0, 0]
fov = 7
width = 80
height = 48
[[light]]
direction = [-1, 1, 2]
colour = [0.9, 0.9, 0.9]
[[light]]
direction = [1, 0.3, 1]
colour = [0.3, 0.3, 0.35]
[[material]]
name = "broad"
n = 20
ka = 0.2
kd = 0.6
ks = 0.5
ambient = [0.8, 0.3, 0.2]
diffuse = [0.8, 0.3, 0.2]
[[material]]
name = "sharp"
n = 100
ka = 0.2
kd = 0.6
ks = 0.5
ambient = [0.2, 0.35, 0.8]
diffuse = [0.2, 0.35, 0.8]
[[object]]
mesh = "sphere"
segments = 24
rings = 12
translate = [-1.2, 0, 0]
material = "broad"
[[object]]
mesh = "sphere"
segments = 24
rings = 12
translate = [1.2, 0, 0]
material = "sharp"
)";

s::Params params_of(const std::string& method, const std::string& brdf) {
  s::Params p;
  p.values = {{"method", method}, {"brdf", brdf}};
  return p;
}

struct Prepared {
  r::Scene scene;
  std::vector<r::ScreenTriangle> triangles;
  std::vector<r::Span> spans;
};

const Prepared& test_scene() {
  static const Prepared p = [] {
    Prepared q;
    q.scene = r::parse_scene(kScene, "hwtest.toml");
    q.triangles = r::transform(q.scene);
    q.spans = r::walk_triangles(q.triangles);
    return q;
  }();
  return p;
}

r::RenderOptions distant() {
  r::RenderOptions o;
  o.viewer = r::ViewerMode::distant;
  return o;
}

const r::Frame& reference(r::LightingModel model) {
  static std::map<r::LightingModel, r::Frame> cache;
  auto it = cache.find(model);
  if (it == cache.end()) {
    const Prepared& p = test_scene();
    r::ReferenceOptions o;
    o.model = model;
    it = cache.emplace(model, r::render_spans(p.scene, p.triangles, p.spans, r::reference_factory(o), 1, distant()))
             .first;
  }
  return it->second;
}

struct HwRun {
  r::Frame frame;
  r::HardwareStats stats;
};

HwRun render_hw(const std::string& method, const std::string& brdf, int threads = 1,
                std::vector<std::string> params = {}) {
  const Prepared& p = test_scene();
  r::HardwareOptions o;
  o.method = method;
  o.brdf = brdf;
  o.params = std::move(params);
  auto frame = std::make_shared<r::HardwareFrame>();
  HwRun run;
  run.frame = r::render_spans(p.scene, p.triangles, p.spans, r::hardware_factory(o, frame), threads, distant());
  run.stats = frame->stats; // the shaders merged theirs when render_spans destroyed them
  return run;
}

// ------------------------------------------------------ derived bounds ----
//
// A pixel channel's hardware value differs from the reference's by
//   |Δ| ≤ 1 + e,   e = 255·(Σ_l kd_l·δd + Σ_l ks_l·k·n·δc) + 255·Σ_l ks_l·ΔW
// in 8-bit levels: 1 for the two roundings to 8 bits (each ≤ ½), e the value
// error — the diffuse terms move by kd·δd, the specular ones by at most
// ks·n·δc (every model's W has slope ≤ n on [0, 1]: cos^n, ((n/2)(c − 1) + 1)²
// and Lyon's ((n/k)(c − 1) + 1)^k reach n at c = 1, Schlick's
// c/(n(1 − c) + c) has slope n/(n(1 − c) + c)² ≤ n), k = 4 for Phong's
// R·V = 2(N·L)(N·V) − L·V (an error δ in N moves it by 2δ(N·V) + 2δ(N·L)),
// and ΔW the model's own distance from cos^n. δc, δd are the errors of cos γ
// and N·L the normal path leaves:
//  - baseline: N within 0.01 LSB + ½ LSB rounding per component
//    (baseline_norm.cpp: two Newton steps from a 6-bit seed), the linear
//    interpolation within 0.12 LSB; H from NORMH likewise; the dot product's
//    three roundings 1.5 LSB, and √3·(½ + ½) from N's and H's components:
//    under 4 LSB; 8 LSB of s2.16 (1.2·10⁻⁴) with a factor of two to spare.
//  - quadratic (Fig. 2.9a) and forward differences (Fig. 2.10): within
//    0.03 LSB (2.9a) and ½ + 1/8 LSB (2.10) of the quadratic through
//    N_l, h(r)(N_l + N_p), N_p; the thesis's cubic h(r) errs by δh(r) at
//    r = N_l·N_p, moving N_c by |N_l + N_p|·δh ≤ 2δh and N(t) by 4t(1 − t)
//    of that: δc ≤ 8 LSB + 2·max δh over the scene's span angles, computed
//    below from the printed coefficients.
//  - bisect (Fig. 2.7, d = 0.02): a span of angle φ with (5/32)(2 − 2cos φ)
//    < d is not halved, and linear interpolation between unit ends falls
//    short of unit length by up to 1 − cos(φ/2), so cos γ is up to that
//    fraction low; the halving device adds its thesis-2 polynomial's
//    1.0·10⁻³ (README). δc = 1 − cos(φ_max/2) + 1.0·10⁻³ + 8 LSB.
//  - angular: Fig. 3.2's bound (fig3_2.cpp) 2^(1−14) + 2^−17 + 2^−16 +
//    256·2^−27 = 1.45·10⁻⁴ for cos γ; Fig. 3.5 at F = 24 errs by far less for
//    N·L on spans this short, 4·10⁻⁴ kept for its cos θ rounding (δ/sin θ).
//    The slerp it follows and the reference's normalised linear
//    interpolation trace the same arc at parameters that differ by under
//    φ³/10 rad — below 10⁻⁵ for φ ≤ 5°.
struct Bound {
  int max_abs;     // the largest |Δ| allowed
  double psnr_min; // dB
};

double scene_phi_max() {
  double phi = 0;
  for (const r::Span& sp : test_scene().spans) {
    const glm::dvec3 a = glm::normalize(sp.nl), b = glm::normalize(sp.nr);
    phi = std::max(phi, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
  }
  return phi;
}

double h_cubic_error(double phi_max) {
  double e = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double rr = 1 - (1 - std::cos(phi_max)) * i / 2000.0;
    const double h = ((-0.059 * rr + 0.193) * rr - 0.341) * rr + 0.707;
    e = std::max(e, std::fabs(h - 1 / std::sqrt(2 * (1 + rr))));
  }
  return e;
}

double model_w(const std::string& brdf, double c, double n) {
  auto clamp_pow = [](double t, int k) { return t > 0 ? std::pow(t, k) : 0.0; };
  if (brdf == "cq2") return clamp_pow(1 - n / 2 * (1 - c), 2);
  if (brdf == "cq7") return clamp_pow(1 - 7 * n / 16 * (1 - c), 2);
  if (brdf == "lyon4") return clamp_pow(1 - n / 4 * (1 - c), 4);
  if (brdf == "lyon8") return clamp_pow(1 - n / 8 * (1 - c), 8);
  if (brdf == "schlick") return c > 0 ? c / (n - n * c + c) : 0.0;
  return c > 0 ? std::pow(c, n) : 0.0;
}

Bound bound_for(const std::string& method, const std::string& brdf) {
  const double lsb = std::ldexp(1.0, -16), phi = scene_phi_max();
  double dc = 8 * lsb, dd = 8 * lsb;
  if (method == "quadratic" || method == "fwd-diff") dc = dd = 8 * lsb + 2 * h_cubic_error(phi);
  if (method == "bisect") dc = dd = 1 - std::cos(phi / 2) + 1.0e-3 + 8 * lsb;
  if (method == "angular") dc = 1.45e-4, dd = 4e-4;
  // Σ over the two lights of kd·I_d and ks·I_s (largest channel), and the
  // model's distance from cos^n for the scene's exponents.
  const double kd = 0.6 * 0.8 * 0.9 + 0.6 * 0.8 * 0.35, ks = 0.5 * (0.9 + 0.35), n = 100;
  double dw = 0;
  for (double nn : {20.0, 100.0})
    for (int i = 0; i <= 20000; ++i) {
      const double c = i / 20000.0;
      dw = std::max(dw, std::fabs(model_w(brdf, c, nn) - std::pow(c, nn)));
    }
  const double k = brdf == "phong" ? 4 : 1;
  const double e = 255 * (kd * dd + ks * k * n * dc) + 255 * ks * dw;
  Bound b;
  b.max_abs = static_cast<int>(std::floor(1 + e));
  // PSNR: an error e < 1 level flips a rounding with probability |e|, so
  // where the specular term is small (|e| ≤ 255·kd·δd, well under 0.1
  // level) at most a tenth of the channels differ, by one level; the rest —
  // the highlights, under a quarter of the covered pixels here — by at most
  // max_abs. MSE ≤ 0.1 + max_abs²/4, hence the bound.
  b.psnr_min = 10 * std::log10(255.0 * 255.0 / (0.1 + b.max_abs * b.max_abs / 4.0));
  return b;
}

// ---------------------------------------------------------------- CLI ----

using hwsim::testing::quoted;
using hwsim::testing::slurp;
using Result = hwsim::testing::Exit;

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("render_hw_test", test); }

/// Runs hwsim in `dir`; `env` ("NAME=value …") is set for it alone.
Result run_hwsim(const fs::path& dir, const std::string& args, const std::string& env = "") {
  return hwsim::testing::hwsim_shell_in(dir, args, env);
}

fs::path write_scene(const fs::path& dir, const std::string& text = kScene) {
  const fs::path p = dir / "hwtest.toml";
  std::ofstream(p) << text;
  return p;
}

/// Every file under `dir` but the runner's stdout/stderr and the scenes.
std::set<std::string> outputs_in(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = fs::relative(e.path(), dir).string();
    if (name != "stdout.txt" && name != "stderr.txt" && e.path().extension() != ".toml") files.insert(name);
  }
  return files;
}

} // namespace

// ------------------------------------------------------------- fig4_10 ----

TEST_CASE("fig4_10 takes m + 4 clocks for a one-pass span, as its and baseline_norm's microprograms count") {
  // fig4_10.uc's first instruction starts baseline_norm (VA.load CT.load),
  // which then emits m pixels (pix) and ends (done): its done rises after
  // fig4_10's clock m + 2; f1 sees it in clock m + 3 and the drain
  // ("EMIT done") is clock m + 4. A one-clock model (cq2) keeps one pass.
  auto inst = s::instantiate("fig4_10", params_of("baseline", "cq2"));
  auto& hw = static_cast<s::Fig4_10Bench&>(*inst.top);
  for (int m : {2, 3, 16, 255, 256}) {
    s::Fig4_10Bench::SpanInput in;
    in.m = m;
    in.na = {0.3, 0.2, 0.933};
    in.nb = {-0.25, 0.15, 0.956};
    in.la = in.lb = {0.2, 0.3, 0.932};
    in.ks = {0.5, 0.5, 0.5};
    in.kd = {0.6, 0.3, 0.2};
    CAPTURE(m);
    CHECK(hw.run_span(in) == static_cast<std::uint64_t>(m + 4));
    std::vector<std::uint8_t> px(3 * static_cast<std::size_t>(m));
    CHECK(hw.read_pixels(px.data()));
  }
}

TEST_CASE("a span of fig4_10 matches its float reference within the derived bound, for every method and model") {
  // The span `hwsim run fig4_10` takes by default (16 pixels, 29° between
  // its ends, a highlight inside). Bound: as bound_for, with this span's
  // n = 50, kd ≤ 0.6, ks = 0.5, one light, and the span's own φ (0.51 rad).
  for (const char* method : {"baseline", "quadratic", "fwd-diff", "angular"})
    for (const char* brdf : {"phong", "blinn", "lyon8"}) {
      CAPTURE(method);
      CAPTURE(brdf);
      if (!s::find("fig2_10") && std::string(method) == "fwd-diff") continue;
      auto inst = s::instantiate("fig4_10", params_of(method, brdf));
      auto& sch = *inst.top;
      s::Values in;
      for (const auto& p : sch.ports())
        if (p.input) in[p.name] = p.example;
      sch.run(in);
      const auto hw = sch.outputs().at("rgb"), ref = sch.reference(in).at("rgb");
      REQUIRE(hw.size() == ref.size());
      const double phi = 0.51, lsb = std::ldexp(1.0, -16);
      double dc = 8 * lsb;
      if (std::string(method) == "quadratic" || std::string(method) == "fwd-diff") dc += 2 * h_cubic_error(phi);
      if (std::string(method) == "angular") dc = 1.45e-4 + 4e-4;
      double dw = 0;
      for (int i = 0; i <= 20000; ++i) {
        const double c = i / 20000.0;
        dw = std::max(dw, std::fabs(model_w(brdf, c, 50) - std::pow(c, 50)));
      }
      const double k = std::string(brdf) == "phong" ? 4 : 1;
      const double bound = 1 + 255 * (0.6 * dc + 0.5 * k * 50 * dc + 0.5 * dw);
      for (std::size_t i = 0; i < hw.size(); ++i) CHECK(std::fabs(hw[i] - ref[i]) <= bound);
    }
}

TEST_CASE("a top module adopted into another runs on its clock, under its path, and is no longer a top") {
  // Module::adopt, which no figure needs since Fig. 4.10 holds its blocks'
  // devices as members, on plain modules with a clock each.
  hwsim::Simulator sim;
  struct Clocked final : hwsim::Module {
    explicit Clocked(hwsim::Simulator& sm, std::string n)
        : hwsim::Module(sm, std::move(n)), clk(*this, "clk", hwsim::Format::bit()), q(*this, "q", hwsim::Format::bit()),
          blk(*this, "BLK"), clock(*this, clk) {
      q.set_external();
    }
    hwsim::Signal clk, q;
    struct Block final : hwsim::Module {
      Block(hwsim::Module& p, std::string n) : hwsim::Module(p, std::move(n)) {}
    } blk;
    hwsim::Clock clock;
  } top(sim, "top"), child(sim, "child");
  REQUIRE(sim.tops().size() == 2);
  top.blk.adopt(child, "fig3_6");
  CHECK(sim.tops().size() == 1);
  CHECK(child.path() == "top.BLK.fig3_6");
  CHECK(sim.find_signal("top.BLK.fig3_6.q") != nullptr);
  CHECK_THROWS_AS(top.blk.adopt(child, "again"), std::invalid_argument);
  CHECK_THROWS_AS(top.blk.adopt(top, "loop"), std::invalid_argument);
  child.clock.stop();
  sim.elaborate();
  top.clock.step(3);
  CHECK(child.clock.cycles() == 0); // stopped: no edge, no event
  CHECK(top.clock.cycles() == 3);
}

TEST_CASE("BVNV's bound on cos γ is at least every pixel's exact cos γ, for N·H and Phong's R·V") {
  // margin = 0 tests the bound itself: the maximum of N(t)·H over the
  // span's arc, and (1 + cos θ)·max|N·H|² − cos θ for R·V, against a dense
  // sampling of both interpolations.
  for (const char* brdf : {"blinn", "phong"}) {
    s::Params p = params_of("baseline", brdf);
    p.values["margin"] = "0";
    auto inst = s::instantiate("fig4_10", p);
    auto& hw = static_cast<s::Fig4_10Bench&>(*inst.top);
    s::Rng rng(5);
    for (int k = 0; k < 300; ++k) {
      s::Fig4_10Bench::SpanInput in;
      const auto [a, b] = s::angular::random_pair(rng, rng.uniform(0, 1.2));
      const auto l = s::angular::random_unit(rng);
      in.na = a;
      in.nb = b;
      in.la = in.lb = l;
      in.v = {0, 0, 1};
      in.m = 32;
      in.ks = {0.5, 0.5, 0.5};
      const double bound = hw.setup().highlight_test(in).cos_max;
      const glm::dvec3 na(a[0], a[1], a[2]), nb(b[0], b[1], b[2]), L(l[0], l[1], l[2]), V(0, 0, 1);
      if (glm::length(L + V) < 1e-3) continue;
      const glm::dvec3 H = glm::normalize(L + V);
      double worst = -2;
      for (int i = 0; i <= 400; ++i) {
        const double t = i / 400.0;
        for (const glm::dvec3 N : {glm::normalize(na + (nb - na) * t), r::slerp(na, nb, t)}) {
          const double c = std::string(brdf) == "phong" ? glm::dot(2 * glm::dot(N, L) * N - L, V) : glm::dot(N, H);
          worst = std::max(worst, c);
        }
      }
      CAPTURE(k);
      CHECK(bound >= worst - 1e-12);
    }
  }
}

// -------------------------------------------------------------- frames ----

TEST_CASE("a small scene through every method and model stays within the derived error bounds") {
  const double phi = scene_phi_max();
  CHECK(phi < 0.3); // the derivations above assume spans of under 17°
  struct Case {
    const char* method;
    const char* brdf;
  };
  const std::vector<Case> cases{
      {"baseline", "phong"},  {"baseline", "blinn"},  {"baseline", "cq2"},     {"baseline", "cq7"},
      {"baseline", "lyon4"},  {"baseline", "lyon8"},  {"baseline", "schlick"}, {"bisect", "blinn"},
      {"quadratic", "blinn"}, {"quadratic", "phong"}, {"fwd-diff", "lyon8"},   {"angular", "blinn"},
      {"angular", "phong"},   {"angular", "cq2"},     {"angular", "schlick"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.method);
    CAPTURE(c.brdf);
    if (!s::find("fig2_10") && std::string(c.method) == "fwd-diff") continue;
    const auto model = std::string(c.brdf) == "phong" ? r::LightingModel::phong : r::LightingModel::blinn;
    const r::Frame& ref = reference(model);
    const HwRun hw = render_hw(c.method, c.brdf);
    // The hardware covers exactly the reference's pixels.
    CHECK(hw.frame.coverage.covered == ref.coverage.covered);
    const r::Metrics m = r::compare(ref.image, hw.frame.image, &ref.coverage);
    const Bound b = bound_for(c.method, c.brdf);
    CAPTURE(b.max_abs);
    CAPTURE(b.psnr_min);
    CHECK(m.pixels > 1000);
    CHECK(m.overall.max_abs <= b.max_abs);
    CHECK(m.overall.psnr >= b.psnr_min);
    // Every pixel of every visible span is shaded once per light.
    CHECK(hw.stats.pixel_runs == 2 * hw.stats.pixels);
  }
}

TEST_CASE("the exact lobe through the baseline path is within two levels and the approximations are not") {
  // A sharper check of the exact paths than the bounds above: with cos^n the
  // only error left is rounding, e ≤ 1.9 levels at the n = 100 highlight.
  const r::Frame& ref = reference(r::LightingModel::blinn);
  const HwRun exact = render_hw("baseline", "blinn");
  const HwRun cq2 = render_hw("baseline", "cq2");
  const r::Metrics me = r::compare(ref.image, exact.frame.image, &ref.coverage);
  const r::Metrics mq = r::compare(ref.image, cq2.frame.image, &ref.coverage);
  CHECK(me.overall.max_abs <= 2);
  // Fig. 3.6's lobe is narrower than cos^n (zero beyond cos γ = 1 − 2/n):
  // at n = 20 its largest distance from cos^n is 0.12, ×0.56 (ks·I_s) ×255
  // ≈ 17 levels; the render must show a real difference, not a rounding one.
  CHECK(mq.overall.max_abs >= 8);
  CHECK(mq.overall.psnr < me.overall.psnr - 15);
}

TEST_CASE("rendering on 1 and 2 hardware instances gives the same image and the same clock count") {
  for (const char* method : {"baseline", "angular"}) {
    CAPTURE(method);
    const HwRun one = render_hw(method, "cq2", 1);
    const HwRun two = render_hw(method, "cq2", 2);
    CHECK(one.frame.image == two.frame.image);
    CHECK(one.stats.clocks == two.stats.clocks);
    CHECK(one.stats.suspended == two.stats.suspended);
    CHECK(one.stats.pixels == two.stats.pixels);
  }
}

TEST_CASE("suspending the specular blocks where BVNV sees no highlight changes no pixel") {
  // The threshold leaves W·ks below a quarter of the products' LSB and the
  // bound on cos γ is exact for the span's arc plus a 0.02 margin, so the
  // suspended products would have rounded to zero anyway.
  for (const char* method : {"baseline", "quadratic", "angular"})
    for (const char* brdf : {"phong", "blinn", "cq2", "schlick"}) {
      CAPTURE(method);
      CAPTURE(brdf);
      const HwRun on = render_hw(method, brdf);
      const HwRun off = render_hw(method, brdf, 1, {"suspend=off"});
      CHECK(on.frame.image == off.frame.image);
      CHECK(off.stats.suspended == 0);
      CHECK(on.stats.suspended > 0);
      // Suspension saves clocks: the second pass, or the model's work.
      if (std::string(method) == "angular" || std::string(brdf) == "phong" || std::string(brdf) == "blinn")
        CHECK(on.stats.clocks < off.stats.clocks);
    }
}

namespace {

// Scene `name`: a plane `size` units a side in two squares a side under a
// directional light, seen by the camera `camera` (its table's lines). The
// normals are flat, so every pixel's exact value is the same.
r::Scene flat_plane(const std::string& name, const std::string& camera, int size) {
  const std::string text = "name = \"" + name + "\"\n[camera]\n" + camera +
                           "[[light]]\ndirection = [0.3, 1, 0.5]\n[[material]]\nname = \"m\"\nn = 10\n"
                           "[[object]]\nmesh = \"plane\"\nsize = " +
                           std::to_string(size) + "\nsubdivisions = 2\n";
  return r::parse_scene(text, name + ".toml");
}

} // namespace

TEST_CASE("spans longer than 256 pixels run as segments and shade as the reference does") {
  // A plane seen from above filling a 600-pixel-wide frame, in two 20-unit
  // squares a side: spans of ~300 pixels, cut into two segments each. Flat
  // normals under a directional light make every pixel's exact value the
  // same, so a cut must not show.
  const r::Scene scene = flat_plane("wide",
                                    "position = [0, 20, 0]\ntarget = [0, 0, 0]\nup = [0, 0, -1]\nfov = 4\n"
                                    "width = 600\nheight = 24\n",
                                    40);
  const auto tris = r::transform(scene);
  const auto spans = r::walk_triangles(tris);
  const r::Frame ref = r::render_spans(scene, tris, spans, r::reference_factory(), 1, distant());
  r::HardwareOptions o;
  o.brdf = "lyon8";
  auto frame = std::make_shared<r::HardwareFrame>();
  const r::Frame hw = r::render_spans(scene, tris, spans, r::hardware_factory(o, frame), 1, distant());
  CHECK(frame->stats.segments > spans.size());
  const r::Metrics m = r::compare(ref.image, hw.image, &ref.coverage);
  CHECK(m.pixels > 10000);
  CHECK(m.overall.max_abs <= 2);
}

// ------------------------------------------------------ software methods ----

TEST_CASE("Gouraud is exact on a flat plane, and the adaptive rules differ on it as the appendix's code does") {
  // A flat plane under a directional light and a distant viewer: N, L, V
  // and H are the same at every point, so lighting at the vertices
  // interpolated is the per-pixel value.
  const r::Scene scene =
      flat_plane("flat", "position = [0, 6, 10]\ntarget = [0, 0, 0]\nfov = 20\nwidth = 64\nheight = 48\n", 4);
  const auto tris = r::transform(scene);
  const auto spans = r::walk_triangles(tris);
  const r::Frame ref = r::render_spans(scene, tris, spans, r::reference_factory(), 1, distant());
  const r::Frame g = r::render_spans(
      scene, tris, spans, [] { return std::make_unique<r::GouraudShader>(r::LightingModel::blinn); }, 1, distant());
  CHECK(r::compare(ref.image, g.image, &ref.coverage).overall.max_abs == 0);
  // Literal: |m_ij| = 1 > 0.9 picks Phong for every flat triangle; corrected:
  // m_ij = 1 ≥ 0.9 and equal q, p pick Gouraud.
  for (auto rule : {r::AdaptiveRule::literal, r::AdaptiveRule::corrected}) {
    auto counts = std::make_shared<r::AdaptiveCounts>();
    (void)r::render_spans(
        scene, tris, spans, [&] { return std::make_unique<r::AdaptiveShader>(r::ReferenceOptions{}, rule, counts); }, 1,
        distant());
    if (rule == r::AdaptiveRule::literal) {
      CHECK(counts->gouraud_spans == 0);
      CHECK(counts->phong_spans > 0);
    } else {
      CHECK(counts->phong_spans == 0);
      CHECK(counts->gouraud_spans > 0);
    }
  }
}

// ------------------------------------------------------------- the CLI ----

TEST_CASE("hwsim render writes the images and a report with every documented field") {
  const fs::path dir = out_dir("report");
  write_scene(dir);
  const Result res =
      run_hwsim(dir, "render hwtest.toml --method angular --brdf cq2 --out a.png --ref b.png --diff c.png "
                     "--report r.json --threads 2");
  REQUIRE(res.status == 0);
  CHECK(res.err.empty());
  CHECK(res.out.find("PSNR") != std::string::npos);
  CHECK(outputs_in(dir) == std::set<std::string>{"a.png", "b.png", "c.png", "r.json"});
  const auto j = nlohmann::json::parse(slurp(dir / "r.json"));
  for (const char* k : {"scene", "method", "brdf", "width", "height", "pixels", "clocks", "clocks_per_pixel", "metrics",
                        "sim", "outputs", "triangles", "spans", "suspended_specular", "reference"})
    CHECK_MESSAGE(j.contains(k), std::string(k));
  for (const char* k : {"psnr", "nmse", "mnse_thesis", "mnse_zero_denominator", "rmse", "max_abs", "over_1", "over_4"})
    CHECK_MESSAGE(j["metrics"].contains(k), std::string(k));
  for (const char* k : {"wall_s", "clocks_per_s", "pixels_per_s", "threads"})
    CHECK_MESSAGE(j["sim"].contains(k), std::string(k));
  for (const char* k : {"image", "reference", "diff"}) CHECK_MESSAGE(j["outputs"].contains(k), std::string(k));
  CHECK(j["scene"] == "hwtest");
  CHECK(j["width"] == 80);
  CHECK(j["sim"]["threads"] == 2);
  // The stages' times: each one measured, adding up to the total, the
  // simulation's own wall time inside its stage.
  double stages = 0;
  for (const char* k : {"setup_s", "reference_s", "method_s", "metrics_s", "traced_s", "library_s", "files_s"}) {
    REQUIRE_MESSAGE(j["time"].contains(k), std::string(k));
    CHECK(j["time"][k].get<double>() >= 0);
    stages += j["time"][k].get<double>();
  }
  CHECK(j["time"].size() == 8);
  CHECK(j["time"]["total_s"].get<double>() == doctest::Approx(stages).epsilon(1e-9));
  CHECK(j["sim"]["wall_s"].get<double>() <= j["time"]["method_s"].get<double>());
  CHECK(j["reference"]["wall_s"].get<double>() <= j["time"]["reference_s"].get<double>());
  CHECK(res.out.find(" in all (set-up ") != std::string::npos);
  CHECK(res.out.find(", simulation ") != std::string::npos);
  CHECK(j["clocks"].get<double>() ==
        doctest::Approx(j["clocks_per_pixel"].get<double>() * j["shaded_pixels"].get<double>()));
  // The image on disk is the one the metrics describe.
  const r::Image a = r::read_image(dir / "a.png"), b = r::read_image(dir / "b.png");
  CHECK(r::compare(b, a, nullptr).overall.max_abs == j["metrics"]["max_abs"].get<int>());
}

TEST_CASE("hwsim render says which schedule ran; without a C++ compiler it runs levelised, says so, same pixels") {
  const fs::path dir = out_dir("schedule");
  write_scene(dir);
  const Result lanes = run_hwsim(dir, "render hwtest.toml --out a.png --report a.json --threads 1");
  REQUIRE(lanes.status == 0);
  CHECK(lanes.out.find("  schedule: compiled, 8 spans at a time in lock-step lanes (its library ") !=
        std::string::npos);
  const auto ja = nlohmann::json::parse(slurp(dir / "a.json"));
  CHECK(ja["sim"]["schedule"] == "compiled");
  CHECK(ja["sim"]["lanes"] == 8);
  // A compiler that cannot be run, and a cache without the library: a note, levelised, the same image.
  const Result none = run_hwsim(dir, "render hwtest.toml --out b.png --report b.json --threads 1",
                                "HWSIM_CXX=/nonexistent/c++ HWSIM_CACHE_DIR=" + quoted((dir / "no-cache").string()));
  REQUIRE(none.status == 0);
  CHECK(none.out.find("  schedule: levelised, one instance a thread\n  note: no compiled schedule (the C++ compiler "
                      "/nonexistent/c++ failed: could not be run); the levelised schedule ran\n") != std::string::npos);
  const auto jb = nlohmann::json::parse(slurp(dir / "b.json"));
  CHECK(jb["sim"]["schedule"] == "levelised");
  CHECK(jb["sim"]["lanes"] == 1);
  CHECK(jb["clocks"] == ja["clocks"]);
  CHECK(slurp(dir / "b.png") == slurp(dir / "a.png"));
  // Asked for: the schedule named, no note.
  const Result lev = run_hwsim(dir, "render hwtest.toml --out c.png --scheduling levelised --threads 1");
  REQUIRE(lev.status == 0);
  CHECK(lev.out.find("  schedule: levelised, one instance a thread\n") != std::string::npos);
  CHECK(lev.out.find("note: no compiled") == std::string::npos);
  CHECK(slurp(dir / "c.png") == slurp(dir / "a.png"));
}

TEST_CASE("hwsim render writes its PNGs without loading OpenImageIO, which only an EXR loads") {
  // The dynamic loader's own log (LD_DEBUG=files) names every library the
  // process maps, the ones dlopen() brings included.
  const auto libraries_loaded = [](const fs::path& dir, const std::string& args, const std::string& env = "") {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().starts_with("ld.")) fs::remove(e.path());
    const Result res = run_hwsim(dir, args, "LD_DEBUG=files LD_DEBUG_OUTPUT=ld " + env);
    INFO("hwsim's stderr:\n" << res.err);
    REQUIRE(res.status == 0);
    std::string log;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().starts_with("ld.")) log += slurp(e.path());
    REQUIRE(log.find("file=libpng16") != std::string::npos); // the log is there and names libraries
    return log;
  };
  const fs::path dir = out_dir("no_oiio");
  write_scene(dir);
  const std::string pngs = "render hwtest.toml --method baseline --out a.png --ref b.png --diff c.png --threads ";
  for (const char* threads : {"1", "2"}) {
    CAPTURE(threads);
    CHECK(libraries_loaded(dir, pngs + threads).find("libOpenImageIO") == std::string::npos);
    CHECK(r::read_image(dir / "a.png").width == 80); // and the PNGs are complete
  }
  // OpenImageIO brings in DCMTK, whose logger (log4cplus) starts a pool of
  // threads as it loads. The leak checker stops every thread at exit, and
  // when one of those is stopping at that moment it gives up and fails the
  // run (status 1). The libraries loaded are what this case asks; the
  // render's own leaks are checked by the two runs above.
  CHECK(libraries_loaded(dir, pngs + "2 --ref-exr r.exr", "ASAN_OPTIONS=detect_leaks=0").find("file=libOpenImageIO") !=
        std::string::npos);
  CHECK(fs::exists(dir / "r.exr"));
}

TEST_CASE("a VCD window traces only the spans touching it, passes the strict reader and opens in GTKWave") {
  const fs::path dir = out_dir("vcd");
  write_scene(dir);
  const int x0 = 16, y0 = 20, x1 = 19, y1 = 21;
  const Result res = run_hwsim(dir, "render hwtest.toml --method baseline --brdf cq2 --report r.json --vcd w.vcd "
                                    "--vcd-window 16,20,19,21 --threads 1");
  REQUIRE(res.status == 0);
  const auto j = nlohmann::json::parse(slurp(dir / "r.json"));
  // The spans touching the window, counted here from the edge walk.
  std::size_t expected = 0, pixels = 0;
  for (const r::Span& sp : test_scene().spans)
    if (sp.y >= y0 && sp.y <= y1 && sp.xr >= x0 && sp.xl <= x1) {
      ++expected;
      pixels += static_cast<std::size_t>(std::max(2, sp.xr - sp.xl + 1)); // a 1-pixel span runs as 2
    }
  REQUIRE(expected > 0);
  CHECK(j["vcd_window"]["spans"] == expected);

  const hwsim::testing::VcdFile f = hwsim::testing::read_vcd_file((dir / "w.vcd").string());
  std::set<std::string> scopes;
  for (const auto& v : f.vars) // every scope on the way to each var
    for (auto dot = v.path.find('.'); dot != std::string::npos; dot = v.path.find('.', dot + 1))
      scopes.insert(v.path.substr(0, dot));
  for (const char* sc : {"fig4_10", "fig4_10.BVN", "fig4_10.BVNV", "fig4_10.BVNT.baseline_norm", "fig4_10.BVcos.DOTNH",
                         "fig4_10.BVDS.DOTNL", "fig4_10.BVBRDF.fig3_6", "fig4_10.BVSS", "fig4_10.BVIK.ACC.x",
                         "fig4_10.SEQ", "fig4_10.BVNT.baseline_norm.NORM"})
    CHECK_MESSAGE(scopes.count(sc) == 1, std::string(sc));
  // One run per span and light: start rises 2·spans times; the frame
  // buffer takes each pixel of each span once (the last light's run).
  std::string start_id, strobe_id, clk_id;
  for (const auto& v : f.vars) {
    if (v.path == "fig4_10.start") start_id = v.id;
    if (v.path == "fig4_10.BVIK.GE2.y") strobe_id = v.id;
    if (v.path == "fig4_10.clk") clk_id = v.id;
  }
  REQUIRE(!start_id.empty());
  REQUIRE(!strobe_id.empty());
  REQUIRE(!clk_id.empty());
  std::size_t starts = 0, writes = 0;
  bool strobe = f.initial.at(strobe_id) == "1";
  for (const auto& c : f.changes) {
    if (c.id == start_id && c.value == "1") ++starts;
    if (c.id == strobe_id) strobe = c.value == "1";
    if (c.id == clk_id && c.value == "1" && strobe) ++writes; // a rising edge with the strobe up
  }
  CHECK(starts == 2 * expected);
  CHECK(writes == pixels);

  // GTKWave loads it headless with the subsystem's hierarchy.
  const auto view = hwsim::testing::probe_with_gtkwave((dir / "w.vcd").string(), (dir / "w.gtkw").string());
  if (!hwsim::testing::gtkwave_ran(view)) return;
  CHECK(hwsim::testing::gtkwave_base_names(view.facs) == hwsim::testing::var_paths(f));
  bool seen = false;
  for (const auto& fac : view.facs) seen |= fac.rfind("fig4_10.BVBRDF.fig3_6.MUL2.p", 0) == 0;
  CHECK(seen);
}

TEST_CASE("hwsim render refuses bad input with one line, exit status 2 and no file written") {
  const fs::path dir = out_dir("errors");
  write_scene(dir);
  // A screen-coordinate triangle with a vertex left of the screen, and a
  // material whose n the 8-bit exponent register cannot hold: each error
  // names the file and the object or material.
  const std::string triangle = "[camera]\nkind = \"screen\"\nwidth = 64\nheight = 32\n"
                               "[[light]]\ndirection = [0, 0, 1]\n"
                               "[[material]]\nname = \"m\"\nn = {}\n"
                               "[[object]]\nname = \"T\"\nmesh = \"triangle\"\nmaterial = \"m\"\n"
                               "vertices = [[{}, 2, 0], [40, 30, 0], [60, 4, 0]]\n"
                               "normals = [[0, 0, 1], [0, 0, 1], [0, 0, 1]]\n";
  std::ofstream(dir / "left.toml") << fmt::format(fmt::runtime(triangle), 20, -3);
  std::ofstream(dir / "n300.toml") << fmt::format(fmt::runtime(triangle), 300, 5);
  struct Bad {
    std::string args, says;
  };
  const std::vector<Bad> bad{
      {"hwtest.toml --method phong2 --out a.png", "--method 'phong2'"},
      {"hwtest.toml --brdf cq3 --out a.png", "--brdf 'cq3'"},
      {"hwtest.toml --method gouraud --brdf cq2 --out a.png", "exact phong or blinn"},
      {"hwtest.toml --vcd w.vcd --vcd-window 1,2,3 --out a.png", "X0,Y0,X1,Y1"},
      {"hwtest.toml --vcd w.vcd --vcd-window 10,10,5,12 --out a.png", "--vcd-window"},
      {"hwtest.toml --vcd w.vcd --vcd-window 0,0,80,3 --out a.png", "< 80"},
      {"hwtest.toml --vcd-window 0,0,3,3 --out a.png", "needs --vcd"},
      {"hwtest.toml --out a.jpg", "must end in .png"},
      {"hwtest.toml --report r.txt", "must end in .json"},
      {"thesis-triangle --method angular --out a.png", "point light"},
      {"hwtest.toml --param suspend=maybe --out a.png", "suspend"},
      {"hwtest.toml --param colour=red --out a.png", "no parameter 'colour'"},
      {"no-such-scene --out a.png", "no-such-scene"},
      {"hwtest.toml --width 5000 --out a.png", "--width: Value 5000 not in range 1 to 4096"},
      // 0 is not "the scene's size" (that is leaving the option out).
      {"hwtest.toml --width 0 --out a.png", "--width: Value 0 not in range 1 to 4096"},
      {"hwtest.toml --height -3 --out a.png", "--height: Value -3 not in range 1 to 4096"},
      {"hwtest.toml --ref-interp cubic --out a.png", "--ref-interp"},
      {"left.toml --out a.png", "left.toml: object 'T', triangle 0: vertex 0 at screen (-3, 2) is outside"},
      {"n300.toml --out a.png", "n300.toml:7: material 'm': n = 300 does not fit the 8-bit exponent register"},
      // A path through a file; a folder no file can be created in (/proc); a
      // folder that cannot be made (in /proc): each refused before rendering,
      // so no other output is written either.
      {"hwtest.toml --out hwtest.toml/a.png", "hwtest.toml is not a folder"},
      {"hwtest.toml --out /proc/hwsim-render-test.png",
       "--out /proc/hwsim-render-test.png: cannot write /proc/hwsim-render-test.png: "},
      {"hwtest.toml --out /proc/hwsim-render-test/a.png",
       "--out /proc/hwsim-render-test/a.png: cannot make the folder /proc/hwsim-render-test"},
      {"hwtest.toml --out a.png --report new/r.json --ref /proc/hwsim-render-test.png",
       "--ref /proc/hwsim-render-test.png: cannot write /proc/hwsim-render-test.png: "},
      {"hwtest.toml --out a.png --vcd /proc/hwsim-render-test.vcd",
       "--vcd /proc/hwsim-render-test.vcd: cannot write /proc/hwsim-render-test.vcd: "},
      // A glob that matches no signal, with the VCD in folders still to be made.
      {"hwtest.toml --vcd new/deeper/w.vcd --vcd-signals 'nomatch*' --out a.png", "no signal matches 'nomatch*'"},
  };
  for (const Bad& b : bad) {
    CAPTURE(b.args);
    const Result res = run_hwsim(dir, "render " + b.args);
    CHECK(res.status == 2);
    CHECK(res.err.find(b.says) != std::string::npos);
    CHECK(std::count(res.err.begin(), res.err.end(), '\n') == 1);
    CHECK(res.err.rfind("hwsim: ", 0) == 0);
    CHECK(outputs_in(dir).empty());
  }
  CHECK_FALSE(fs::exists(dir / "new")); // folders are made only when their files are committed
  // A point light with the angular method renders when asked to hold L and H.
  const Result ok = run_hwsim(dir, "render thesis-triangle --method angular --brdf lyon8 --point-light centre "
                                   "--report r.json");
  CHECK(ok.status == 0);
}

TEST_CASE("hwsim render --blocks checks fig4_10's blocks over the frame on one instance, whatever --threads says") {
  const fs::path dir = out_dir("blocks");
  write_scene(dir);
  const auto blocks = [&](int threads) {
    const Result res = run_hwsim(dir, fmt::format("render hwtest.toml --blocks --report r.json --threads {}", threads));
    REQUIRE(res.status == 0);
    CHECK(res.out.find("blocks: each output against exact arithmetic") != std::string::npos);
    std::map<std::string, nlohmann::json> by_name;
    const auto j = nlohmann::json::parse(slurp(dir / "r.json"));
    CHECK(j["sim"]["threads"] == 1);
    for (const auto& b : j["blocks"]) by_name[b["instance"].get<std::string>()] = b;
    return by_name;
  };
  const auto one = blocks(1), two = blocks(2);
  REQUIRE(one.size() > 40);
  CHECK(one == two); // every count, error and place repeats
  for (const auto& [name, b] : one) {
    CAPTURE(name);
    CHECK(b["changes"].get<int>() > 0);
    if (name.rfind("BVIK.Q8.", 0) == 0) continue; // the 8-bit pixel, clamped at 255 by design
    // Every other word holds its values: a multiplier rounds to nearest
    // (≤ ½ LSB), an adder is exact, a wired shift truncates (< 1 LSB).
    CHECK(b["overflows"] == 0);
    if (b["kind"] == "multiplier") CHECK(b["max_err_lsb"].get<double>() <= 0.5);
    if (b["kind"] == "adder") CHECK(b["max_err_lsb"].get<double>() == 0);
    if (b["kind"] == "wired shift") CHECK(b["max_err_lsb"].get<double>() < 1);
    if (b["max_err_lsb"].get<double>() > 0) CHECK(b["worst_at"].get<std::string>().rfind("row ", 0) == 0);
  }
}

TEST_CASE(
    "hwsim render says NMSE and MNSE are undefined over a reference with no deviation, and when nothing is covered") {
  // A flat square under a directional light, seen by a distant viewer: the
  // same shade at every covered pixel, so the reference equals its mean
  // everywhere and both ratios divide by zero (0/0: no error either).
  const fs::path dir = out_dir("uniform");
  std::ofstream(dir / "flat.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  // The square at x = `x`, 24 pixels wide, on a 32×32 screen.
  const auto render_square_at = [&](int x, const std::string& options) {
    write_scene(dir, "[camera]\nkind = \"screen\"\nwidth = 32\nheight = 32\n"
                     "[[light]]\nkind = \"directional\"\ndirection = [0.3, 0.2, 1]\n"
                     "[[object]]\nobj = \"flat.obj\"\nscale = [24, 24, 1]\ntranslate = [" +
                         std::to_string(x) + ", 4, 0]\n");
    const Result res = run_hwsim(dir, "render hwtest.toml --report r.json " + options);
    CAPTURE(res.err);
    REQUIRE(res.status == 0);
    CHECK(res.out.find("nan") == std::string::npos);
    return res.out;
  };
  const std::string flat = render_square_at(4, "--method gouraud --brdf phong");
  CHECK(flat.find("NMSE undefined, the thesis's MNSE undefined") != std::string::npos);
  CHECK(flat.find("the reference has no deviation to divide by") != std::string::npos);
  // The square moved off the screen: nothing to compare, and no ∞ or nan.
  const std::string off = render_square_at(100, "");
  CHECK(off.find("covered pixels 0\n") != std::string::npos);
  CHECK(off.find("against the reference: no covered pixel to compare") != std::string::npos);
  CHECK(off.find("∞") == std::string::npos);
}

TEST_CASE("hwsim render --help explains the command with examples") {
  const fs::path dir = out_dir("help");
  const Result res = run_hwsim(dir, "render --help");
  CHECK(res.status == 0);
  for (const char* k :
       {"--method", "--brdf", "--vcd-window", "--threads", "--ref-interp", "Examples:", "hwsim render spheres"})
    CHECK_MESSAGE(res.out.find(k) != std::string::npos, std::string(k));
}
