// The float reference of `hwsim render` (thesis §4.1): exact per-pixel Phong or
// Blinn–Phong in double precision over the rasteriser's spans, and the frame
// loop shared with the hardware path. The loop owns the rasteriser, z-buffer
// and image; a SpanShader shades one span at a time, so the hardware model
// replaces only the shading and differences come from shading alone.
#pragma once

#include "host/image/image.hpp"
#include "host/render/raster.hpp"
#include "host/render/render_types.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace hwsim::render {

enum class LightingModel {
  blinn, ///< specular max(0, N·H)^n, H = (L + V)/|L + V| (the default)
  phong, ///< specular max(0, R·V)^n, R = 2(N·L)N − L
};

enum class NormalInterp {
  linear, ///< classic Phong: screen-linear along edges and spans, normalised per pixel
  slerp,  ///< spherical interpolation between the span's unit end normals (the angular methods)
};

enum class ViewerMode {
  local,   ///< V toward the camera position from each point (perspective cameras)
  distant, ///< V constant: toward the camera from the scene centre, so H is constant over a span
};

/// The viewer as a span sees it. Screen cameras always give a distant viewer
/// along Camera::view_dir.
struct Viewer {
  bool distant = false;
  dvec3 position;  ///< local: the camera position (world)
  dvec3 direction; ///< distant: unit vector toward the viewer
};

/// One light at the two ends of a span (index 0 at xl, 1 at xr).
struct LightAtEnds {
  const Light* light = nullptr; ///< the scene's light (kind, position, direction)
  bool point = false;           ///< a point light (else directional: L constant)
  dvec3 colour;                 ///< Id = Is, per channel
  dvec3 l[2];                   ///< unit, point → light
  dvec3 h[2];                   ///< unit halfway vector (L + V)/|L + V| (zero if L = −V)
};

/// Everything a shading path needs for one span, computed by the host.
struct SpanContext {
  const ScreenTriangle* triangle = nullptr; ///< the span's triangle (vertex normals, for per-triangle choices)
  const Material* material = nullptr;
  dvec3 ambient_light; ///< Ia
  Viewer viewer;
  int m = 0;         ///< pixels in the span, xr − xl + 1 (ends included: t = i/(m − 1))
  dvec3 n_walked[2]; ///< end normals as walked (Span::nl, nr), not normalised
  dvec3 n[2];        ///< end normals normalised: N_a (xl), N_b (xr)
  dvec3 v[2];        ///< unit point → viewer at both ends
  std::span<const LightAtEnds> lights;
};

/// Shades one span. Implementations: ReferenceShader here; the hardware model
/// elsewhere. A frame gives each thread its own instance (see ShaderFactory).
class SpanShader {
public:
  virtual ~SpanShader() = default;
  /// Writes the colours of pixels xl … xr (out.size() == ctx.m), xl first. The
  /// result must depend only on the arguments, so frames are bit-identical for
  /// any number of threads.
  virtual void shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) = 0;
  /// Optionally the unclamped linear intensities, for EXR output; returns
  /// false when the shader has none (the default).
  virtual bool shade_linear(const Span&, const SpanContext&, std::span<dvec3>) { return false; }
  /// A shader that shades many spans at once (the hardware in lanes) takes
  /// them here and returns true: the colours of every span queued are in its
  /// `out` after flush(), which the frame calls once a band's spans are in
  /// (and `out` stays valid until then). By default none is queued (false):
  /// the frame calls shade().
  virtual bool queue(const Span&, const SpanContext&, std::span<RGB8>) { return false; }
  virtual void flush() {}
};

/// Makes one shader; called once per rendering thread, on the calling thread.
using ShaderFactory = std::function<std::unique_ptr<SpanShader>()>;

/// Builds SpanContexts for one scene, reusing its storage (no allocation per
/// span). Not thread-safe: one per thread.
class SpanContextBuilder {
public:
  SpanContextBuilder(const Scene& scene, ViewerMode viewer);
  /// The context of `span` of `triangle`; valid until the next call.
  const SpanContext& build(const Span& span, const ScreenTriangle& triangle);
  const Viewer& viewer() const { return ctx_.viewer; }

private:
  const Scene& scene_;
  SpanContext ctx_;
  std::vector<LightAtEnds> lights_;
};

/// The material of a triangle (a default one when the scene has none).
/// Throws std::out_of_range for a bad index.
const Material& material_of(const Scene& scene, int index);

/// The centre of the bounding box of all world-space vertices.
dvec3 scene_centre(const Scene& scene);

// ---------------------------------------------------------------- shading ----

/// ka·Ia·ambient, per channel.
dvec3 ambient_term(const Material& mat, const dvec3& Ia);

struct LightTerms {
  dvec3 diffuse;  ///< kd·Id·max(0, N·L)·diffuse
  dvec3 specular; ///< ks·Is·max(0, N·H)^n·specular (Blinn) or ks·Is·max(0, R·V)^n·specular (Phong)
};

/// One light's diffuse and specular terms at one point. N, L and V are used
/// as given (the caller normalises them); the specular is not gated by N·L,
/// exactly as the formula reads.
LightTerms light_terms(const dvec3& N, const dvec3& L, const dvec3& V, const Material& mat, const dvec3& Id,
                       const dvec3& Is, LightingModel model);

/// An intensity to 8 bits: clamp to [0, 1], scale by 255, round to nearest.
std::uint8_t to_8bit(double intensity);

/// Spherical interpolation between unit vectors a and b at t ∈ [0, 1]
/// (normalised linear interpolation when they are almost parallel).
dvec3 slerp(const dvec3& a, const dvec3& b, double t);

struct ReferenceOptions {
  LightingModel model = LightingModel::blinn;
  NormalInterp interp = NormalInterp::linear;
};

/// Exact per-pixel shading: per pixel t = i/(m − 1); N from the span's end
/// normals (as `interp` says); the world position screen-linear between the
/// ends; L and V from it (point → light, point → viewer; constant for
/// directional lights and a distant viewer); I = ambient + Σ lights
/// (diffuse + specular), per channel.
class ReferenceShader final : public SpanShader {
public:
  explicit ReferenceShader(ReferenceOptions options = {}) : options_(options) {}
  void shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) override;
  bool shade_linear(const Span& span, const SpanContext& ctx, std::span<dvec3> out) override;

private:
  ReferenceOptions options_;
  std::vector<dvec3> buffer_; ///< the span's linear intensities, reused
};

ShaderFactory reference_factory(ReferenceOptions options = {});

// ------------------------------------------------------------------ frame ----

struct RenderOptions {
  ViewerMode viewer = ViewerMode::local;
  TransformOptions transform;
  bool linear = false; ///< also keep the shader's linear intensities (Frame::linear)
  int band_rows = 8;   ///< scanlines a thread takes at a time
};

struct Frame {
  Image image;               ///< background where nothing is covered
  Mask coverage;             ///< pixels some span wrote
  std::vector<double> depth; ///< the z-buffer (+∞ where uncovered)
  FloatImage linear;         ///< when RenderOptions::linear and the shader supports it
  std::size_t triangles = 0, spans = 0;
  std::size_t shaded_pixels = 0; ///< pixels the shader computed (spans with some visible pixel)
  double cpu_s = 0;              ///< CPU time of the shading threads, together
};

/// Shades `spans` (of `triangles`) into a frame of the camera's size: spans
/// are clipped to the image, depth-tested per pixel (strictly nearer wins, so
/// on ties the earlier triangle stays) and shaded whole when any pixel is
/// visible. Bands of `band_rows` scanlines go to `threads` threads (0: the
/// hardware's count), each with its own shader from `factory`; the result is
/// bit-identical for any thread count.
Frame render_spans(const Scene& scene, const std::vector<ScreenTriangle>& triangles, const std::vector<Span>& spans,
                   const ShaderFactory& factory, int threads, const RenderOptions& options = {});

/// transform → walk_triangles → render_spans.
Frame render_frame(const Scene& scene, const ShaderFactory& factory, int threads, const RenderOptions& options = {});

} // namespace hwsim::render
