// The software half of a span of Fig. 4.10 (the set-up, in double): from a
// SpanInput — the end normals, the light at both ends, V, the colours, n —
// to the words of the blocks' input registers: the end normals normalised,
// the light's ends and step on a common scale, the angular method's Fig. 3.1
// geometry (φ, Δφ, cos β, ψ; the recurrences' first two values), and the
// highlight test's two words. The device takes words only; `hwsim run
// fig4_10` and the renderer both set spans up through this one module.
#pragma once

#include "blocks/benches/vec3.hpp"
#include "blocks/figures/ch4/fig4_10.hpp"

#include <array>
#include <vector>

namespace hwsim::schematics::subsystem {

using vec::Vec3;

/// One span of one light, in double: what the software half hands the
/// subsystem.
struct SpanInput {
  int m = 16;                    ///< pixels, 2 … max_m, pixel i at t = i/(m − 1)
  Vec3 na{0, 0, 1}, nb{0, 0, 1}; ///< end normals (normalised by the set-up)
  /// Point → light at the two ends. Equal for a directional light; for a
  /// point light the unnormalised vectors light − P (any common scale).
  Vec3 la{0, 0, 1}, lb{0, 0, 1};
  Vec3 v{0, 0, 1};       ///< toward the viewer, unit, the same over the span
  Vec3 ambient{0, 0, 0}; ///< ka·I_a·ambient colour (added on the first light)
  Vec3 kd{0, 0, 0};      ///< kd·I_d·diffuse colour
  Vec3 ks{0, 0, 0};      ///< ks·I_s·specular colour
  double n = 50;         ///< specular exponent (a whole number)
  bool first = true;     ///< the first light of this span: ACC starts from the ambient term
  bool last = true;      ///< the last light: write the 8-bit pixels
};

/// The highlight-presence test's two words (docs/THESIS.md §5.2: "best in
/// software"): an upper bound of cos γ over the span plus the margin, and
/// the cos γ below which this model's W·max(ks) rounds to zero in every
/// colour product. BVNV compares them.
struct HighlightTest {
  double cos_max = 1, cos_threshold = -1;
};

/// The BRDF block's model in double: W for cos γ = c and exponent n.
double brdf_model(figures::Brdf b, double c, double n);

/// The set-up of one subsystem's spans: its method and model, and the
/// highlight test's options (suspend=off gives every span a highlight).
class SpanSetup {
public:
  SpanSetup(figures::Method method, figures::Brdf brdf, int frac, bool suspend, double margin);
  HighlightTest highlight_test(const SpanInput& s) const;
  /// Writes the span's words into `dev`'s pins and clears its frame-buffer
  /// port; returns whether BVNV sees a highlight. InputError for a span the
  /// blocks cannot take.
  bool load(figures::Fig4_10& dev, const SpanInput& s) const;

private:
  figures::Method method_;
  figures::Brdf brdf_;
  int frac_;
  bool suspend_;
  double margin_;
  // BVNV's thresholds by (n, largest ks·I_s), reserved so a lookup allocates nothing.
  struct Threshold {
    double n, ks, thr;
  };
  mutable std::vector<Threshold> thr_cache_;
};

} // namespace hwsim::schematics::subsystem
