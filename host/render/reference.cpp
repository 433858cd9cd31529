// The float reference shader and the frame loop (bands of scanlines on
// threads, z-buffer, image) that the hardware path shares.
#include "host/render/reference.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace hwsim::render {

namespace {

dvec3 safe_normalize(const dvec3& v) {
  const double len = glm::length(v);
  return len > 0 ? v / len : dvec3(0);
}

dvec3 light_vector(const LightAtEnds& l, const dvec3& point) {
  return l.point ? safe_normalize(l.light->position - point) : safe_normalize(l.light->direction);
}

dvec3 view_vector(const Viewer& viewer, const dvec3& point) {
  return viewer.distant ? viewer.direction : safe_normalize(viewer.position - point);
}

} // namespace

const Material& material_of(const Scene& scene, int index) {
  static const Material fallback{};
  if (scene.materials.empty()) return fallback;
  if (index < 0 || static_cast<std::size_t>(index) >= scene.materials.size())
    throw std::out_of_range("material index " + std::to_string(index) + " out of range (" +
                            std::to_string(scene.materials.size()) + " materials)");
  return scene.materials[static_cast<std::size_t>(index)];
}

dvec3 scene_centre(const Scene& scene) {
  dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const Object& o : scene.objects)
    for (const dvec3& p : o.mesh.positions) {
      const dvec3 w = dvec3(o.model * glm::dvec4(p, 1));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
  return lo.x <= hi.x ? (lo + hi) * 0.5 : dvec3(0);
}

// ---------------------------------------------------------------- context ----

SpanContextBuilder::SpanContextBuilder(const Scene& scene, ViewerMode mode)
    : scene_(scene), lights_(scene.lights.size()) {
  const Camera& cam = scene.camera;
  if (cam.kind == "screen") {
    ctx_.viewer = {true, cam.position, safe_normalize(cam.view_dir)};
  } else if (mode == ViewerMode::distant) {
    ctx_.viewer = {true, cam.position, safe_normalize(cam.position - scene_centre(scene))};
  } else {
    ctx_.viewer = {false, cam.position, {}};
  }
  for (std::size_t i = 0; i < lights_.size(); ++i) {
    lights_[i].light = &scene.lights[i];
    lights_[i].point = scene.lights[i].kind == "point";
    lights_[i].colour = scene.lights[i].colour;
  }
  ctx_.ambient_light = scene.ambient_light;
  ctx_.lights = lights_;
}

const SpanContext& SpanContextBuilder::build(const Span& span, const ScreenTriangle& triangle) {
  ctx_.triangle = &triangle;
  ctx_.material = &material_of(scene_, triangle.material);
  ctx_.m = span.xr - span.xl + 1;
  ctx_.n_walked[0] = span.nl;
  ctx_.n_walked[1] = span.nr;
  const dvec3 w[2] = {span.wl, span.wr};
  for (int e = 0; e < 2; ++e) {
    ctx_.n[e] = safe_normalize(ctx_.n_walked[e]);
    ctx_.v[e] = view_vector(ctx_.viewer, w[e]);
  }
  for (LightAtEnds& l : lights_)
    for (int e = 0; e < 2; ++e) {
      l.l[e] = light_vector(l, w[e]);
      l.h[e] = safe_normalize(l.l[e] + ctx_.v[e]);
    }
  return ctx_;
}

// ---------------------------------------------------------------- shading ----

dvec3 ambient_term(const Material& mat, const dvec3& Ia) { return mat.ka * Ia * mat.ambient; }

LightTerms light_terms(const dvec3& N, const dvec3& L, const dvec3& V, const Material& mat, const dvec3& Id,
                       const dvec3& Is, LightingModel model) {
  const double nl = glm::dot(N, L);
  double c = 0;
  if (model == LightingModel::blinn) {
    c = glm::dot(N, safe_normalize(L + V));
  } else {
    const dvec3 R = 2 * nl * N - L;
    c = glm::dot(R, V);
  }
  const double spec = std::pow(std::max(0.0, c), mat.n);
  return {mat.kd * Id * std::max(0.0, nl) * mat.diffuse, mat.ks * Is * spec * mat.specular};
}

std::uint8_t to_8bit(double intensity) {
  const double v = std::clamp(intensity, 0.0, 1.0); // NaN stays NaN: caught below
  return v >= 0 ? static_cast<std::uint8_t>(std::lround(v * 255)) : 0;
}

dvec3 slerp(const dvec3& a, const dvec3& b, double t) {
  const double c = std::clamp(glm::dot(a, b), -1.0, 1.0);
  const double phi = std::acos(c), s = std::sin(phi);
  if (s < 1e-9) return safe_normalize(a + (b - a) * t);
  return (std::sin((1 - t) * phi) * a + std::sin(t * phi) * b) / s;
}

bool ReferenceShader::shade_linear(const Span& span, const SpanContext& ctx, std::span<dvec3> out) {
  const Material& mat = *ctx.material;
  const dvec3 ambient = ambient_term(mat, ctx.ambient_light);
  for (int i = 0; i < ctx.m; ++i) {
    const double t = ctx.m > 1 ? static_cast<double>(i) / (ctx.m - 1) : 0.0;
    const dvec3 N = options_.interp == NormalInterp::linear
                        ? safe_normalize(ctx.n_walked[0] + (ctx.n_walked[1] - ctx.n_walked[0]) * t)
                        : slerp(ctx.n[0], ctx.n[1], t);
    const dvec3 w = span.wl + (span.wr - span.wl) * t;
    const dvec3 V = view_vector(ctx.viewer, w);
    dvec3 I = ambient;
    for (const LightAtEnds& l : ctx.lights) {
      const LightTerms lt = light_terms(N, light_vector(l, w), V, mat, l.colour, l.colour, options_.model);
      I += lt.diffuse + lt.specular;
    }
    out[static_cast<std::size_t>(i)] = I;
  }
  return true;
}

void ReferenceShader::shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) {
  buffer_.resize(static_cast<std::size_t>(ctx.m)); // grows to the longest span, then stays
  shade_linear(span, ctx, buffer_);
  for (int i = 0; i < ctx.m; ++i) {
    const dvec3& I = buffer_[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(i)] = {to_8bit(I.r), to_8bit(I.g), to_8bit(I.b)};
  }
}

ShaderFactory reference_factory(ReferenceOptions options) {
  return [options] { return std::make_unique<ReferenceShader>(options); };
}

// ------------------------------------------------------------------ frame ----

namespace {

/// The span cut to columns [cl, cr], its end values moved along it.
Span clip_span(const Span& s, int cl, int cr) {
  if (cl == s.xl && cr == s.xr) return s;
  const double len = s.xr - s.xl;
  const auto at = [&](int x) { return (x - s.xl) / len; };
  Span c = s;
  const double tl = at(cl), tr = at(cr);
  c.xl = cl;
  c.xr = cr;
  c.nl = s.nl + (s.nr - s.nl) * tl;
  c.nr = s.nl + (s.nr - s.nl) * tr;
  c.zl = s.zl + (s.zr - s.zl) * tl;
  c.zr = s.zl + (s.zr - s.zl) * tr;
  c.wl = s.wl + (s.wr - s.wl) * tl;
  c.wr = s.wl + (s.wr - s.wl) * tr;
  return c;
}

} // namespace

Frame render_spans(const Scene& scene, const std::vector<ScreenTriangle>& triangles, const std::vector<Span>& spans,
                   const ShaderFactory& factory, int threads, const RenderOptions& options) {
  const int W = scene.camera.width, H = scene.camera.height;
  if (W < 1 || H < 1) throw std::invalid_argument("render: image size must be positive");
  for (const ScreenTriangle& t : triangles) (void)material_of(scene, t.material); // fail early, not in a thread
  for (const Span& s : spans)
    if (s.triangle < 0 || static_cast<std::size_t>(s.triangle) >= triangles.size())
      throw std::out_of_range("span of triangle " + std::to_string(s.triangle) + ": no such triangle");

  Frame f;
  f.triangles = triangles.size();
  f.spans = spans.size();
  const dvec3 bg = scene.background;
  f.image = Image(W, H, {to_8bit(bg.r), to_8bit(bg.g), to_8bit(bg.b)});
  f.coverage = Mask(W, H);
  f.depth.assign(static_cast<std::size_t>(W) * H, std::numeric_limits<double>::infinity());
  if (options.linear) {
    f.linear = FloatImage(W, H);
    for (std::size_t i = 0; i < f.linear.rgb.size(); ++i) f.linear.rgb[i] = static_cast<float>(bg[int(i % 3)]);
  }

  // Bucket the spans by row, keeping triangle order within a row (stable), so
  // the depth test sees the same sequence whichever thread takes the row.
  std::vector<std::size_t> row_start(static_cast<std::size_t>(H) + 1, 0), order(spans.size());
  for (const Span& s : spans)
    if (s.y >= 0 && s.y < H) ++row_start[static_cast<std::size_t>(s.y) + 1];
  for (int y = 0; y < H; ++y) row_start[y + 1] += row_start[y];
  {
    std::vector<std::size_t> fill(row_start.begin(), row_start.end() - 1);
    for (std::size_t i = 0; i < spans.size(); ++i)
      if (spans[i].y >= 0 && spans[i].y < H) order[fill[static_cast<std::size_t>(spans[i].y)]++] = i;
  }

  const int band_rows = std::max(1, options.band_rows);
  const int bands = (H + band_rows - 1) / band_rows;
  int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  n = std::clamp(n, 1, bands);
  // Each thread builds its own shader. A hardware shader's simulator writes
  // its small arrays (pending flags, update and runnable lists) on every
  // clock; built by one thread, two simulators' arrays came from one heap
  // arena side by side and shared cache lines, which the two cores then
  // passed back and forth. Built in its thread, each comes from that
  // thread's arena. (They are destroyed here, after the join, as before.)
  std::vector<std::unique_ptr<SpanShader>> shaders(static_cast<std::size_t>(n));

  std::atomic<int> next_band{0};
  std::atomic<bool> failed{false};
  std::atomic<std::size_t> shaded{0};
  std::exception_ptr error;
  std::mutex error_mutex;

  std::atomic<std::int64_t> cpu_ns{0};
  const auto thread_cpu_ns = [] {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  };
  const auto worker = [&](std::size_t index) {
    const std::int64_t cpu0 = thread_cpu_ns();
    try {
      shaders[index] = factory();
      if (!shaders[index]) throw std::runtime_error("render: the shader factory returned no shader");
      SpanShader& shader = *shaders[index];
      SpanContextBuilder builder(scene, options.viewer);
      std::vector<RGB8> rgb(static_cast<std::size_t>(W));
      std::vector<dvec3> lin(static_cast<std::size_t>(W));
      std::vector<char> visible(static_cast<std::size_t>(W));
      std::size_t count = 0;
      // Spans a batched shader queues: each one's colours and visible
      // pixels, written into the frame in order once the band is flushed.
      struct Queued {
        std::size_t row, offset;
        int xl, m;
      };
      std::vector<Queued> queued;
      std::vector<RGB8> band_rgb;
      std::vector<char> band_visible;
      for (int band; !failed && (band = next_band++) < bands;) {
        const int y_end = std::min(H, (band + 1) * band_rows);
        if (!options.linear) {
          // The band's pixels, at most: the queue's storage does not move while it fills.
          std::size_t most = 0;
          for (int y = band * band_rows; y < y_end; ++y)
            for (std::size_t k = row_start[y]; k < row_start[y + 1]; ++k) {
              const Span& whole = spans[order[k]];
              const int cl = std::max(whole.xl, 0), cr = std::min(whole.xr, W - 1);
              if (cl <= cr) most += static_cast<std::size_t>(cr - cl + 1);
            }
          if (band_rgb.size() < most) band_rgb.resize(most), band_visible.resize(most);
        }
        queued.clear();
        std::size_t used = 0;
        for (int y = band * band_rows; y < y_end; ++y) {
          for (std::size_t k = row_start[y]; k < row_start[y + 1]; ++k) {
            const Span& whole = spans[order[k]];
            const int cl = std::max(whole.xl, 0), cr = std::min(whole.xr, W - 1);
            if (cl > cr) continue;
            const Span s = clip_span(whole, cl, cr);
            const int m = s.xr - s.xl + 1;
            const std::size_t row = static_cast<std::size_t>(y) * W;
            bool any = false;
            for (int i = 0; i < m; ++i) {
              const double z = m > 1 ? s.zl + (s.zr - s.zl) * (static_cast<double>(i) / (m - 1)) : s.zl;
              const bool v = z < f.depth[row + s.xl + i];
              visible[i] = v;
              if (v) f.depth[row + s.xl + i] = z;
              any |= v;
            }
            if (!any) continue;
            const SpanContext& ctx = builder.build(s, triangles[static_cast<std::size_t>(s.triangle)]);
            if (!options.linear) {
              const std::span<RGB8> slot(band_rgb.data() + used, static_cast<std::size_t>(m));
              if (shader.queue(s, ctx, slot)) {
                std::copy(visible.begin(), visible.begin() + m,
                          band_visible.begin() + static_cast<std::ptrdiff_t>(used));
                queued.push_back({row, used, s.xl, m});
                used += static_cast<std::size_t>(m);
                count += static_cast<std::size_t>(m);
                continue;
              }
            }
            const std::span<RGB8> out(rgb.data(), static_cast<std::size_t>(m));
            shader.shade(s, ctx, out);
            const bool lin_ok = options.linear && shader.shade_linear(s, ctx, std::span(lin.data(), out.size()));
            count += static_cast<std::size_t>(m);
            for (int i = 0; i < m; ++i) {
              if (!visible[i]) continue;
              const std::size_t p = row + s.xl + i;
              f.image.pixels[p] = rgb[i];
              f.coverage.covered[p] = 1;
              if (lin_ok)
                for (int c = 0; c < 3; ++c) f.linear.rgb[p * 3 + c] = static_cast<float>(lin[i][c]);
            }
          }
        }
        if (queued.empty()) continue;
        shader.flush();
        for (const Queued& q : queued)
          for (int i = 0; i < q.m; ++i) {
            if (!band_visible[q.offset + static_cast<std::size_t>(i)]) continue;
            const std::size_t p = q.row + static_cast<std::size_t>(q.xl + i);
            f.image.pixels[p] = band_rgb[q.offset + static_cast<std::size_t>(i)];
            f.coverage.covered[p] = 1;
          }
      }
      shaded += count;
    } catch (...) {
      failed = true;
      const std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
    }
    cpu_ns += thread_cpu_ns() - cpu0;
  };

  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker, static_cast<std::size_t>(i));
  worker(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  f.shaded_pixels = shaded;
  f.cpu_s = static_cast<double>(cpu_ns.load()) * 1e-9;
  return f;
}

Frame render_frame(const Scene& scene, const ShaderFactory& factory, int threads, const RenderOptions& options) {
  const std::vector<ScreenTriangle> triangles = transform(scene, options.transform);
  const std::vector<Span> spans = walk_triangles(triangles);
  return render_spans(scene, triangles, spans, factory, threads, options);
}

} // namespace hwsim::render
