// Span shaders of `hwsim render` beside the float reference: the simulated
// shading subsystem (fig4_10) and the two software-only methods the thesis
// compares it with, Gouraud and the appendix's adaptive Gouraud/Phong choice.
#pragma once

#include "blocks/benches/bench_lanes.hpp"
#include "blocks/benches/catalogue.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"
#include "host/cli/block_check.hpp"
#include "host/render/host_scope.hpp"
#include "host/render/reference.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace hwsim::render {

struct HardwareOptions {
  std::string method = "baseline"; ///< baseline | bisect | quadratic | fwd-diff | angular
  std::string brdf = "blinn";      ///< phong | blinn | cq2 | cq7 | lyon4 | lyon8 | schlick
  std::vector<std::string> params; ///< further fig4_10 parameters, NAME=VALUE (suspend=off, bvnt.d=0.005, …)
  /// The angular method with a point light: hold L and H constant over each
  /// span at its centre (otherwise such a scene is refused).
  bool point_light_centre = false;
  Scheduling scheduling = Scheduling::levelised; ///< the simulator's
  bool blocks = false; ///< check every arithmetic block against exact arithmetic (host::BlockCheck)
  /// The image's width, for a render's VCD: a host scope (HostScope) beside
  /// the subsystem follows the pixel it shades; 0: none.
  int host_scope_width = 0;
  /// More than 1: the subsystem's netlist in this many lock-step lanes of
  /// the compiled schedule (compiled::Lanes), a band's segments fed to
  /// them as they free (not with a host scope or `blocks`). 0 or 1: one
  /// instance under `scheduling`.
  int lanes = 0;
  /// The traced pass (with a host scope): its spans in one lane of the
  /// compiled schedule, shown to this instance's own tracers as it runs
  /// them (schematics::BenchLanes::show): its VCD is the one instance's,
  /// byte for byte, with the instance's simulator levelised (it only loads,
  /// settles and is read).
  bool traced_lane = false;
};

/// What the hardware did over a frame, summed over every shader (thread).
struct HardwareStats {
  std::uint64_t clocks = 0;     ///< simulated clocks, all runs
  std::uint64_t runs = 0;       ///< subsystem runs (segments × lights)
  std::uint64_t segments = 0;   ///< spans as fed (spans longer than 256 pixels are cut)
  std::uint64_t pixels = 0;     ///< pixels shaded (of every segment)
  std::uint64_t pixel_runs = 0; ///< pixels × lights
  std::uint64_t suspended = 0;  ///< pixel-light runs whose specular blocks BVNV suspended
  double max_n_rounding = 0;    ///< largest |n − round(n)| of a material (the exponent register is whole)
  void add(const HardwareStats& o);
};

/// Shared by the shaders of one frame: their statistics (merged as each
/// shader is destroyed) and a progress count any thread may read.
struct HardwareFrame {
  std::mutex mutex;
  HardwareStats stats;
  std::vector<host::BlockStats> blocks; ///< with HardwareOptions::blocks: the (one) shader's block check
  std::atomic<std::uint64_t> pixels_done{0};
};

/// The parameters of fig4_10 for these options, "NAME=VALUE" parsed;
/// throws std::invalid_argument naming a bad one.
schematics::Params fig4_10_params(const HardwareOptions& o);

/// Checks that `scene` can be rendered by the hardware with these options;
/// throws std::invalid_argument with a one-line reason (a point light with
/// the angular method, a material or light the blocks' words cannot hold).
void check_hardware_scene(const Scene& scene, const HardwareOptions& o);

/// Drives one fig4_10 instance (built once, reused for every span): cuts the
/// span into segments of at most 256 pixels, does the per-light set-up, runs
/// the subsystem once per light (ACC sums them) and reads the 8-bit pixels.
class HardwareShader final : public SpanShader {
public:
  HardwareShader(const HardwareOptions& o, std::shared_ptr<HardwareFrame> frame);
  ~HardwareShader() override;
  void shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) override;
  /// With lanes: the span's segments wait for flush(), which runs them all.
  bool queue(const Span& span, const SpanContext& ctx, std::span<RGB8> out) override;
  void flush() override;
  schematics::Bench& hardware() { return *inst_.top; }
  /// The lanes, or nullptr (one instance).
  const schematics::BenchLanes* lanes() const { return lanes_.get(); }
  const Module* host_scope() const { return host_.get(); }
  const HardwareStats& stats() const { return stats_; }

private:
  using SpanInput = schematics::Fig4_10Bench::SpanInput;
  // A segment's runs (one per light) and where its pixels go.
  struct Segment {
    int y = 0, x0 = 0, x1 = 0; // its row and pixels, for messages
    int a = 0;                 // its first pixel's index in the span
    int pixels = 0;
    RGB8* out = nullptr;
    std::vector<SpanInput> runs;
    std::vector<char> highlight; // per run, as its load found it
  };
  Segment segment(const Span& span, const SpanContext& ctx, int a, int b, std::span<RGB8> out);
  void shade_segment(const Segment& s);
  schematics::Instance inst_;
  schematics::Fig4_10Bench* hw_ = nullptr;
  std::unique_ptr<HostScope> host_; // after inst_: goes before its simulator
  std::shared_ptr<HardwareFrame> frame_;
  HardwareStats stats_;
  std::vector<std::uint8_t> px_;
  std::unique_ptr<host::BlockCheck> check_; // after inst_: detaches from its simulator first
  std::unique_ptr<schematics::BenchLanes> lanes_;
  bool traced_lane_ = false; // the lane shown to this instance's tracers (HardwareOptions::traced_lane)
  std::vector<Segment> queued_;
};

ShaderFactory hardware_factory(const HardwareOptions& o, std::shared_ptr<HardwareFrame> frame);

/// With lanes: their library built (or found in the cache) once, before the
/// shaders, which then find it loaded; the seconds it took and whether it was
/// built now. Throws what compiled::Lanes throws (no compiler, say).
std::pair<double, bool> prepare_lanes(const HardwareOptions& o);

/// Gouraud: exact lighting at the triangle's vertices, interpolated
/// screen-linearly (barycentric at each pixel centre), per channel.
class GouraudShader final : public SpanShader {
public:
  explicit GouraudShader(LightingModel model) : model_(model) {}
  void shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) override;

private:
  LightingModel model_;
};

/// The appendix's per-triangle choice (docs/THESIS.md §5.3): with m_ij = n_i·n_j,
/// q_i = n_i·H, p_i = n_i·L at the vertices and opt_m = 0.9, opt_q = 0.004,
/// opt_p = 0.008, Phong (the reference's per-pixel shading) or Gouraud.
///  literal:   Phong if some |m_ij| > opt_m, else if some |q_i − q_j| > opt_q,
///             else if some |p_i − p_j| > opt_p; H = L + V unnormalised, as the code
///  corrected: Phong if some m_ij < opt_m (normals that diverge) or either
///             difference exceeds its threshold; H normalised
/// Any light can ask for Phong.
enum class AdaptiveRule { literal, corrected };

struct AdaptiveCounts {
  std::atomic<std::uint64_t> phong_spans{0}, gouraud_spans{0};
};

class AdaptiveShader final : public SpanShader {
public:
  AdaptiveShader(ReferenceOptions ref, AdaptiveRule rule, std::shared_ptr<AdaptiveCounts> counts)
      : phong_(ref), gouraud_(ref.model), rule_(rule), counts_(std::move(counts)) {}
  void shade(const Span& span, const SpanContext& ctx, std::span<RGB8> out) override;
  /// The rule's choice for a triangle.
  static bool choose_phong(const ScreenTriangle& t, const SpanContext& ctx, AdaptiveRule rule);

private:
  ReferenceShader phong_;
  GouraudShader gouraud_;
  AdaptiveRule rule_;
  std::shared_ptr<AdaptiveCounts> counts_;
};

} // namespace hwsim::render
