// The methods' images in software: each complete method (normal path +
// specular model) rendered from its formulas in double, over the same
// pixels, lights and viewer as the reference, so that an image difference
// comes from the method alone. The hardware renderer replaces these through
// Options::renderer once it exists.
#include "host/report/claims_detail.hpp"

#include "host/render/hardware_shader.hpp"
#include "host/render/reference.hpp"
#include "host/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace hwsim::claims {

namespace {

using render::dvec3;

/// The viewer every image here is rendered with, as `hwsim render` does: the
/// angular schemes assume a distant one, and all methods share it.
render::RenderOptions distant() {
  render::RenderOptions o;
  o.viewer = render::ViewerMode::distant;
  return o;
}

dvec3 safe_normalize(const dvec3& v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : dvec3(0);
}

/// The printed 1/sqrt(2+z) of §2.1 and h(r) of §2.2.
double thesis2(double z) { return (0.014 * z - 0.119) * z + 0.681; }
double thesis3(double r) { return ((-0.059 * r + 0.193) * r - 0.341) * r + 0.707; }

class FormulaShader final : public render::SpanShader {
public:
  explicit FormulaShader(MethodSpec m) : method_(std::move(m)) {
    if (method_.normals != "baseline" && method_.normals != "bisect" && method_.normals != "quadratic" &&
        method_.normals != "fwd-diff" && method_.normals != "angular")
      throw std::invalid_argument("no normal path '" + method_.normals + "'");
    (void)specular_model(method_.specular, 1, 1);
  }

  void shade(const render::Span& span, const render::SpanContext& ctx, std::span<render::RGB8> out) override {
    normals(ctx);
    const render::Material& mat = *ctx.material;
    const dvec3 ambient = render::ambient_term(mat, ctx.ambient_light);
    for (int i = 0; i < ctx.m; ++i) {
      const double t = ctx.m > 1 ? static_cast<double>(i) / (ctx.m - 1) : 0.0;
      const dvec3 N = n_[static_cast<std::size_t>(i)];
      const dvec3 w = span.wl + (span.wr - span.wl) * t;
      const dvec3 V = ctx.viewer.distant ? ctx.viewer.direction : safe_normalize(ctx.viewer.position - w);
      dvec3 I = ambient;
      for (const render::LightAtEnds& l : ctx.lights) {
        const dvec3 L = l.point ? safe_normalize(l.light->position - w) : safe_normalize(l.light->direction);
        const double W = specular_model(method_.specular, glm::dot(N, safe_normalize(L + V)), mat.n);
        I += mat.kd * l.colour * std::max(0.0, glm::dot(N, L)) * mat.diffuse + mat.ks * l.colour * W * mat.specular;
      }
      out[static_cast<std::size_t>(i)] = {render::to_8bit(I.r), render::to_8bit(I.g), render::to_8bit(I.b)};
    }
  }

private:
  /// The span's normals by the method, not renormalised (as its hardware).
  void normals(const render::SpanContext& ctx) {
    const int m = ctx.m;
    n_.resize(static_cast<std::size_t>(m));
    const dvec3 a = ctx.n[0], b = ctx.n[1];
    const auto t_of = [&](int i) { return m > 1 ? static_cast<double>(i) / (m - 1) : 0.0; };
    if (method_.normals == "baseline") {
      for (int i = 0; i < m; ++i)
        n_[i] = safe_normalize(ctx.n_walked[0] + (ctx.n_walked[1] - ctx.n_walked[0]) * t_of(i));
    } else if (method_.normals == "angular") {
      // Figs. 3.2 and 3.5 follow the slerp normal exactly (cos γ = cos β·cos(ψ − tΔφ)).
      for (int i = 0; i < m; ++i) n_[i] = render::slerp(a, b, t_of(i));
    } else if (method_.normals == "quadratic" || method_.normals == "fwd-diff") {
      // Forward differences evaluate the same quadratic: identical in double.
      const dvec3 s = a + b, nc = s * thesis3(glm::dot(a, b));
      const dvec3 g = 2.0 * s - 4.0 * nc, p = (b - a) - g;
      for (int i = 0; i < m; ++i) {
        const double t = t_of(i);
        n_[i] = (g * t + p) * t + a;
      }
    } else {
      bisect(a, b, m);
    }
  }

  /// Fig. 2.7 in double: halve (thesis's second-order 1/sqrt(2+z); exact
  /// below z = √2, as the schematic's wide domain) until the estimate
  /// (5/32)(2 − z₀)/4^K < d = 0.02 or the segment ends reach every pixel,
  /// then interpolate linearly inside each segment.
  void bisect(const dvec3& a, const dvec3& b, int m) {
    double z = 2 * glm::dot(a, b), e = 5.0 / 32.0 * (2 - z);
    int k = 0;
    while (e >= 0.02 && (1 << k) < m - 1 && k < 12) {
      e /= 4;
      ++k;
    }
    const int segs = 1 << k;
    pts_.assign(static_cast<std::size_t>(segs) + 1, dvec3(0));
    pts_[0] = a;
    pts_[static_cast<std::size_t>(segs)] = b;
    for (int stride = segs / 2; stride >= 1; stride /= 2) {
      const double y = z >= std::sqrt(2.0) ? thesis2(z) : 1 / std::sqrt(2 + z);
      for (int i = stride; i < segs; i += 2 * stride)
        pts_[static_cast<std::size_t>(i)] =
            (pts_[static_cast<std::size_t>(i - stride)] + pts_[static_cast<std::size_t>(i + stride)]) * y;
      z = (2 + z) * y;
    }
    for (int i = 0; i < m; ++i) {
      const double u = (m > 1 ? static_cast<double>(i) / (m - 1) : 0.0) * segs;
      const int j = std::min(static_cast<int>(u), segs - 1);
      const double s = u - j;
      n_[static_cast<std::size_t>(i)] = pts_[static_cast<std::size_t>(j)] +
                                        (pts_[static_cast<std::size_t>(j) + 1] - pts_[static_cast<std::size_t>(j)]) * s;
    }
  }

  MethodSpec method_;
  std::vector<dvec3> n_, pts_;
};

} // namespace

// docs/THESIS.md §4.1; Lyon 1993; Schlick 1994.
double specular_model(const std::string& name, double c, double n) {
  if (name == "blinn") return std::pow(std::max(0.0, c), n);
  const auto lobe = [&](double a, int k) { return std::pow(std::max(0.0, 1 - a * (1 - c)), k); };
  if (name == "cq2") return lobe(n / 2, 2);
  if (name == "cq7") return lobe(7 * n / 16, 2);
  if (name == "lyon4") return lobe(n / 4, 4);
  if (name == "lyon8") return lobe(n / 8, 8);
  if (name == "schlick") return c > 0 ? c / (n - n * c + c) : 0.0;
  throw std::invalid_argument("no specular model '" + name + "'");
}

std::vector<MethodSpec> image_methods() {
  // clang-format off
  return {{"baseline", "blinn"},  {"baseline", "cq2"},   {"baseline", "cq7"},   {"baseline", "lyon4"},
          {"baseline", "lyon8"},  {"baseline", "schlick"}, {"bisect", "blinn"}, {"quadratic", "blinn"},
          {"fwd-diff", "blinn"},  {"angular", "blinn"},  {"bisect", "cq2"},     {"quadratic", "cq2"},
          {"fwd-diff", "cq2"},    {"angular", "cq2"}};
  // clang-format on
}

render::Frame render_formulas(const render::Scene& scene, const MethodSpec& method, int threads) {
  (void)FormulaShader(method); // a bad name fails here, on this thread
  return render::render_frame(
      scene, [method] { return std::make_unique<FormulaShader>(method); }, threads, distant());
}

MethodRenderer hardware_renderer(int threads) {
  return [threads](const render::Scene& scene, const MethodSpec& m) -> std::optional<render::Image> {
    render::HardwareOptions o;
    o.method = m.normals;
    o.brdf = m.specular;
    // Fig. 3.2 needs L and H constant over a span: with a point light, hold
    // them at the span's centre (hwsim render's option for it).
    o.point_light_centre = m.normals == "angular";
    try {
      render::check_hardware_scene(scene, o);
    } catch (const std::invalid_argument&) {
      return std::nullopt; // a scene the blocks cannot take: the formulas stand in
    }
    auto frame = std::make_shared<render::HardwareFrame>();
    return render::render_frame(scene, render::hardware_factory(o, frame), threads, distant()).image;
  };
}

render::Frame render_reference(const render::Scene& scene, int threads) {
  return render::render_frame(scene, render::reference_factory(), threads, distant());
}

// ------------------------------------------------------------------- C10

namespace {

using detail::num;
using nlohmann::json;

std::vector<ImageResult> triangle_images(const std::string& scene_name, const Options& o) {
  const render::Scene scene = render::load_scene(scene_name);
  const render::Frame ref = render_reference(scene, o.threads);
  std::vector<ImageResult> out;
  for (const MethodSpec& m : image_methods()) {
    std::optional<render::Image> img;
    std::string source = "formulas in double";
    if (o.renderer) {
      img = o.renderer(scene, m);
      if (img) source = "hardware";
    }
    if (!img) img = render_formulas(scene, m, o.threads).image;
    out.push_back({m, source, render::compare(ref.image, *img, &ref.coverage)});
  }
  return out;
}

json images_json(const std::vector<ImageResult>& rs) {
  json a = json::array();
  for (const ImageResult& r : rs)
    // clang-format off
    a.push_back({{"method", r.method.label()},
                 {"source", r.source},
                 {"mnse", num(r.metrics.overall.mnse)},
                 {"mnse_skipped", r.metrics.overall.mnse_skipped},
                 {"nmse", num(r.metrics.overall.nmse)},
                 {"psnr", num(r.metrics.overall.psnr)},
                 {"max_abs", r.metrics.overall.max_abs}});
  // clang-format on
  return a;
}

} // namespace

namespace detail {

Claim c10(const Options& o, std::vector<ImageResult>& keep) {
  keep = triangle_images("thesis-triangle", o);
  const auto n50 = triangle_images("thesis-triangle-n50", o);
  Claim c;
  c.id = "C10";
  c.where = "§4.1";
  c.claimed = "Fig. 4.9 triangle (n = 100): MNSE 0.005535 between the method's image and the reference";
  const bool hw = std::any_of(keep.begin(), keep.end(), [](const ImageResult& r) { return r.source == "hardware"; });
  c.method = std::string("scenes thesis-triangle (n = 100) and thesis-triangle-n50 at 400×200: the figure's "
                         "vertices, normals and light; colours chosen (illegible in the figure): diffuse (0.75, 0.3, "
                         "0.2), white light and highlight, ka = 0, kd = ks = 1 as the thesis's calcColor; viewer "
                         "along +z. Reference: exact Blinn–Phong, normals interpolated linearly and normalised. Each "
                         "method's image ") +
             (hw ? "from the simulated Fig. 4.10 subsystem (hwsim render's pipeline, distant viewer; the angular "
                   "method holds L and H at each span's centre, as it must with this point light), its formulas in "
                   "double where the hardware refuses a scene"
                 : "from its formulas in double (hwsim claims --formulas; the simulated hardware otherwise)") +
             "; MNSE as the thesis prints it (terms with I = Ī skipped), over the covered pixels";
  // The printed formula divides each pixel's error by (I − Ī)², which makes
  // it large wherever a pixel is near the mean; the usual NMSE is a ratio of
  // sums. Both are reported, and the method closest to 0.005535 in either.
  struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    void add(double v) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  } mnse, nmse;
  std::string closest, worst;
  double closest_d = std::numeric_limits<double>::infinity(), worst_v = -1;
  for (const ImageResult& r : keep) {
    if (r.method.label() == "baseline+blinn") continue;
    if (std::isfinite(r.metrics.overall.nmse) && r.metrics.overall.nmse > worst_v) {
      worst_v = r.metrics.overall.nmse;
      worst = fmt::format("{} ({}: NMSE {:.3g}, max {} levels)", r.method.label(), r.source, worst_v,
                          r.metrics.overall.max_abs);
    }
    mnse.add(r.metrics.overall.mnse);
    nmse.add(r.metrics.overall.nmse);
    for (const auto& [name, v] : {std::pair<const char*, double>{"MNSE", r.metrics.overall.mnse},
                                  std::pair<const char*, double>{"NMSE", r.metrics.overall.nmse}}) {
      if (!std::isfinite(v) || v <= 0) continue;
      const double d = std::fabs(std::log(v / 0.005535));
      if (d < closest_d) {
        closest_d = d;
        closest = fmt::format("{} of {} = {:.4g}", name, r.method.label(), v);
      }
    }
  }
  // clang-format off
  c.measured = {{"mnse_min", num(mnse.lo)}, {"mnse_max", num(mnse.hi)}, {"nmse_min", num(nmse.lo)}, {"worst", worst},
                {"nmse_max", num(nmse.hi)}, {"closest", closest}, {"methods", images_json(keep)},
                {"n50", images_json(n50)}, {"source", hw ? "hardware where available" : "formulas in double"}};
  // clang-format on
  c.verdict = Verdict::conditional;
  c.finding = fmt::format("the printed MNSE ranges {:.3g} … {:.3g} over the methods, the usual NMSE {:.3g} … {:.3g} "
                          "(closest to 0.005535: {}). The printed per-pixel formula is dominated by pixels near the "
                          "mean, so the thesis's small value looks like the ratio-of-sums NMSE; the number depends on "
                          "the colours and viewer, which the figure does not give, and on the method the panel shows: "
                          "reproducible in order of magnitude at best. Largest error: {}.",
                          mnse.lo, mnse.hi, nmse.lo, nmse.hi, closest, worst);
  return c;
}

} // namespace detail

} // namespace hwsim::claims
