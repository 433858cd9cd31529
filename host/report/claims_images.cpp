// The methods' images in software: each complete method (normal path +
// specular model) rendered from its formulas in double, over the same
// pixels, lights and viewer as the reference, so that an image difference
// comes from the method alone. The hardware renderer replaces these through
// Options::renderer once it exists.
#include "host/report/claims.hpp"

#include "host/render/hardware_shader.hpp"
#include "host/render/reference.hpp"

#include <algorithm>
#include <cmath>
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
        pts_[static_cast<std::size_t>(i)] = (pts_[static_cast<std::size_t>(i - stride)] + pts_[static_cast<std::size_t>(i + stride)]) * y;
      z = (2 + z) * y;
    }
    for (int i = 0; i < m; ++i) {
      const double u = (m > 1 ? static_cast<double>(i) / (m - 1) : 0.0) * segs;
      const int j = std::min(static_cast<int>(u), segs - 1);
      const double s = u - j;
      n_[static_cast<std::size_t>(i)] =
          pts_[static_cast<std::size_t>(j)] + (pts_[static_cast<std::size_t>(j) + 1] - pts_[static_cast<std::size_t>(j)]) * s;
    }
  }

  MethodSpec method_;
  std::vector<dvec3> n_, pts_;
};

} // namespace

// SPEC.md §4.1; Lyon 1993; Schlick 1994.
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
  return {{"baseline", "blinn"},  {"baseline", "cq2"},   {"baseline", "cq7"},   {"baseline", "lyon4"},
          {"baseline", "lyon8"},  {"baseline", "schlick"}, {"bisect", "blinn"}, {"quadratic", "blinn"},
          {"fwd-diff", "blinn"},  {"angular", "blinn"},  {"bisect", "cq2"},     {"quadratic", "cq2"},
          {"fwd-diff", "cq2"},    {"angular", "cq2"}};
}

render::Frame render_formulas(const render::Scene& scene, const MethodSpec& method, int threads) {
  (void)FormulaShader(method); // a bad name fails here, on this thread
  return render::render_frame(scene, [method] { return std::make_unique<FormulaShader>(method); }, threads, distant());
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

} // namespace hwsim::claims
