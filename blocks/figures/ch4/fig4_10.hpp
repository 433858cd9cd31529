// Fig. 4.10 — the shading subsystem (docs/THESIS.md §5.2): one span of one light a
// run, the thesis's blocks as instances, each method's device from chapters 2
// and 3 as a whole schematic adopted into its block (BVNT.fig2_7,
// BVcos.fig3_2, BVDS.fig3_5, BVBRDF.fig3_6, …), all on the one clock.
//
//   BVN    vector H (blok vyznachennia vektora H): H = (L + V)/|L + V| per pixel
//   BVNV   highlight presence (nayavnosti vidblysku): the signal that suspends
//          the specular blocks
//   BVNT   point normals (normal-path methods only): the normal generator of
//          the method — baseline_norm, Fig. 2.7, Fig. 2.9a or Fig. 2.10
//   BVcos  cos γ: N·H (or Phong's R·V) per pixel; Fig. 3.2 for the angular
//          method; its line buffer CGB
//   BVDS   diffuse component (dyfuznoi skladovoi): max(0, N·L)·kd·I_d per
//          channel; Fig. 3.5's recurrence for the angular method
//   BVBRDF distribution function: Fig. 3.6, 3.7, Lyon's, Schlick's or cos^n
//   BVSS   specular component (spekuliarnoi skladovoi): the R, G, B products
//          W·ks·I_s (the BRDF block's own MUL3–MUL5) and their pipeline stage
//   BVIK   colour intensity (intensyvnosti koloru): ambient + diffuse +
//          specular per pixel, summed over lights in the line buffer ACC,
//          8-bit R, G, B out to the frame buffer FB
// (The blocks before them in the figure — vertex sorting BSV, coordinate
// increments BVPK, rasterisation BR, screen coordinates BEK, edge normals
// BVVN — are the host's software half: host/render/raster.cpp.)
//
// Also here: the software set-up of a span (SpanInput → the blocks' input
// words), which the renderer and `hwsim run fig4_10` share.
#pragma once

#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/line_buffer.hpp"
#include "blocks/primitives/multi_operand_adder.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/register.hpp"
#include "blocks/primitives/sink.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "blocks/figures/ch2/baseline_norm.hpp"
#include "blocks/figures/schematic.hpp"
#include "blocks/figures/ch3/specular_model.hpp"
#include "blocks/figures/ch3/fig3_2.hpp"
#include "blocks/figures/ch3/fig3_5.hpp"
#include "blocks/figures/trio.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace hwsim::schematics {

namespace subsystem {

using Vec3 = std::array<double, 3>;

/// Fig. 2.4's dot product as a device: MUL.x–z (rounded half-even to s2.F),
/// Sm the saturating sum.
class DotProduct final : public Module {
public:
  DotProduct(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> a,
             std::array<const Signal*, 3> b, int frac);
  const Signal& y() const { return sm.sum; }
  Trio<blocks::Multiplier> mul; // MUL: a_i·b_i
  blocks::MultiOperandAdder sm; // Sm: Σ
};

/// The blocks are containers; Fig4_10's constructor wires them together.

/// BVN: L per pixel by forward differences (LA += ΔL, L constant for a
/// directional light), normalised (NORML); H = (L + V)/|L + V| (SmH, NORMH).
class VectorH final : public Module {
public:
  VectorH(Module& parent, std::string name, const Signal& clk, std::array<const Signal*, 3> v, int frac);
  blocks::Constant zero;              // tie-off 0
  Trio<blocks::AccumulatingAdder> la; // LA: L(t), unnormalised, += ΔL a pixel
  Trio<blocks::WiredShift> lt;        // LT: LA cut to F + 4 fraction bits for NORML
  Normaliser norml;                   // NORML: L = LA/|LA|
  Trio<blocks::Adder> smh;            // SmH: L + V
  Normaliser normh;                   // NORMH: H = (L + V)/|L + V|
};

/// BVNV: CMP raises the highlight signal HL when the span's bound on cos γ
/// exceeds the threshold below which the specular term is zero.
class HighlightPresence final : public Module {
public:
  HighlightPresence(Module& parent, std::string name, int frac);
  blocks::Comparator cmp; // CMP: cos_max > cos_thr
};

/// BVNT (normal-path methods): the method's normal generator, a whole
/// schematic; its frame-buffer port is the pixel stream N, VS.
class PointNormals final : public Module {
public:
  PointNormals(Module& parent, std::string name);
  std::unique_ptr<Schematic> gen;          // the generator (its catalogue id is its instance name)
  std::array<const Signal*, 3> n{};        // N of the pixel streamed this clock
  const Signal* valid = nullptr;           // VS: a pixel this clock
};

/// BVcos: cos γ per pixel — straight into BVBRDF's RG1 (one pass), or into
/// the line buffer CGB (the angular method, cos^n: two passes).
class CosGamma final : public Module {
public:
  CosGamma(Module& parent, std::string name);
  std::unique_ptr<DotProduct> dot;                // DOT: N·H (normal path, not Phong)
  std::unique_ptr<DotProduct> dotv, dotlv;        // DOTV, DOTLV: N·V, L·V (normal path, Phong)
  std::unique_ptr<Fig3_2> f32;                    // fig3_2: cos γ (angular, not Phong)
  std::unique_ptr<Fig3_5> f35;                    // fig3_5: N·V by the recurrence (angular, Phong)
  std::unique_ptr<blocks::WiredShift> x2;         // X2: 2·N·L by wiring (Phong)
  std::unique_ptr<blocks::Multiplier> mul;        // MUL: 2(N·L)(N·V) (Phong)
  std::unique_ptr<blocks::Adder> sm;              // Sm: R·V = 2(N·L)(N·V) − L·V (Phong)
  std::unique_ptr<blocks::KeyBlock> gc;           // GC: Fig. 3.2's start, closed without a highlight
  std::unique_ptr<blocks::Multiplexer> mcd;       // MCD: Fig. 3.2's done, or 1 when it was not started
  std::unique_ptr<blocks::WiredShift> adw;        // ADW: Fig. 3.2's 10-bit pixel address on CGB's 8 wires
  std::unique_ptr<blocks::KeyBlock> gw;           // GW: CGB's write strobe, closed without a highlight
  std::unique_ptr<blocks::LineBuffer> cgb;     // CGB: cos γ of every pixel of the span (two passes)
  std::unique_ptr<blocks::Constant> cz;           // the 0 word
  std::unique_ptr<blocks::Comparator> cmpc;       // CMPC: cos γ < 0
  std::unique_ptr<blocks::Multiplexer> clc;       // CLC: max(0, cos γ), BVBRDF's input
};

/// BVDS: max(0, N·L)·kd·I_d per channel.
class Diffuse final : public Module {
public:
  Diffuse(Module& parent, std::string name);
  std::unique_ptr<DotProduct> dot;          // DOT: N·L (normal path)
  std::unique_ptr<Fig3_5> f35;              // fig3_5: N·L by the recurrence (angular)
  std::unique_ptr<blocks::Constant> z;      // the 0 word
  std::unique_ptr<blocks::Comparator> cmp;  // CMP: N·L < 0
  std::unique_ptr<blocks::Multiplexer> cl;  // CL: max(0, N·L)
  std::unique_ptr<Trio<blocks::Multiplier>> mul; // MUL: max(0, N·L)·kd·I_d, R G B
};

/// BVBRDF: the specular model, a whole schematic; it forms W and (its own
/// MUL3–MUL5) the R, G, B products W·ks·I_s.
class Distribution final : public Module {
public:
  Distribution(Module& parent, std::string name);
  std::unique_ptr<SpecularModel> model;
  std::unique_ptr<blocks::KeyBlock> gb; // GB: the model's start (its load of RG2–RG5), closed without a highlight
  std::unique_ptr<blocks::KeyBlock> gr; // GR: RG1's load strobe in the one-pass build, closed without a highlight
};

/// BVSS: stage 1 of the pipeline, the specular terms.
class Specular final : public Module {
public:
  Specular(Module& parent, std::string name, int frac);
  blocks::Constant one;          // tie-off 1
  blocks::Constant zero;         // tie-off 0
  blocks::Register v1;           // V1: stage 1 holds a pixel (the stage-0 strobe a clock later)
  blocks::Register adr1;         // ADR1: its address
  Trio<blocks::KeyBlock> gs;     // GS: W·ks·I_s, or 0 where this pass has no specular term
  Trio<blocks::WiredShift> sw;   // SW: widened to ACC's format
  Trio<blocks::Register> rgs;    // RGS: the R, G, B specular terms
  blocks::Register ads;          // ADS: stage 2's pixel address
  blocks::Register v2;           // V2: stage 2 holds a pixel
};

/// BVIK: stage 2, ACC[x] ← (first light, pass 1 ? ambient : ACC[x]) +
/// diffuse + specular; the last light's sums to 8 bits, into FB.
class ColourIntensity final : public Module {
public:
  ColourIntensity(Module& parent, std::string name, int frac);
  blocks::Constant zero;           // tie-off 0
  blocks::Constant one;            // tie-off 1
  blocks::Multiplexer mfs;         // MFS: the base is the ambient term (first light, pass 1)
  Trio<blocks::Register> rgd1;     // RGD1: the diffuse terms, stage 1 (cleared in pass 2)
  Trio<blocks::Register> rgd2;     // RGD2: the diffuse terms, stage 2
  Trio<blocks::LineBuffer> acc; // ACC: the span's R, G, B sums
  Trio<blocks::Multiplexer> mb;    // MB: the base, ACC[x] or the ambient term
  Trio<blocks::MultiOperandAdder> sm; // Sm: base + diffuse + specular, saturating
  blocks::Constant k255;           // 255
  Trio<blocks::Multiplier> q8;     // Q8: the sum to 8 bits, min(255, round(255·I))
  blocks::KeyBlock ge1, ge2;       // GE1, GE2: FB's strobe = V2 ∧ EMIT ∧ LAST
  blocks::Sink fba;                // FBA: frame-buffer write port, pixel address
  Trio<blocks::Sink> fb;           // FB: frame-buffer write port, R, G, B
};

} // namespace subsystem

class Fig4_10 final : public Schematic {
public:
  enum class Method { baseline, bisect, quadratic, fwd_diff, angular };
  enum class Brdf { phong, blinn, cq2, cq7, lyon4, lyon8, schlick };

  /// One span of one light, in double: what the software half hands the
  /// subsystem. The set-up (load_span) turns it into the blocks' words.
  struct SpanInput {
    int m = 16;                             ///< pixels, 2 … max_m, pixel i at t = i/(m − 1)
    subsystem::Vec3 na{0, 0, 1}, nb{0, 0, 1}; ///< end normals (normalised by the set-up)
    /// Point → light at the two ends. Equal for a directional light; for a
    /// point light the unnormalised vectors light − P (any common scale).
    subsystem::Vec3 la{0, 0, 1}, lb{0, 0, 1};
    subsystem::Vec3 v{0, 0, 1};             ///< toward the viewer, unit, the same over the span
    subsystem::Vec3 ambient{0, 0, 0};       ///< ka·I_a·ambient colour (added on the first light)
    subsystem::Vec3 kd{0, 0, 0};            ///< kd·I_d·diffuse colour
    subsystem::Vec3 ks{0, 0, 0};            ///< ks·I_s·specular colour
    double n = 50;                          ///< specular exponent (a whole number)
    bool first = true;                      ///< the first light of this span: ACC starts from the ambient term
    bool last = true;                       ///< the last light: write the 8-bit pixels
  };

  Fig4_10(Simulator& sim, const Params& p);
  ~Fig4_10() override;
  static const Info& static_info();
  const Info& info() const override { return static_info(); }
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  microcode::Sequencer* sequencer() override { return &seq; }
  std::map<std::string, std::string> parameters() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override { return scalar_dimensions({"m"}); } // the rest set up from random spans and a light

  static std::vector<microcode::ControlField> control_fields();
  static std::vector<microcode::StatusInput> status_inputs();

  /// Longest span the blocks take (the normal generators' Δt PROM and the
  /// 8-bit line-buffer addresses); the host cuts longer spans.
  static constexpr int max_m = 256;

  /// The software set-up and the load of every block's input words. Throws
  /// InputError for a span the blocks cannot take.
  void load_span(const SpanInput& s);
  /// load_span, start, clock until done; returns the clocks.
  std::uint64_t run_span(const SpanInput& s);
  /// After a last-light run: pixel i's R, G, B (0–255) into out[3i…3i+2];
  /// false if some pixel was not written exactly once.
  bool read_pixels(std::uint8_t* out) const;
  /// Whether the last load found a highlight (BVNV's output).
  bool highlight() const { return hl_; }

  Method method() const { return method_; }
  Brdf brdf() const { return brdf_; }
  bool angular() const { return method_ == Method::angular; }
  /// True for the models computed in several clocks a pixel (phong, blinn: cos^n).
  bool multi_cycle() const { return brdf_ == Brdf::phong || brdf_ == Brdf::blinn; }
  /// True when a highlight needs the second pass (CGB): the angular method's
  /// cos γ comes out of pixel order, cos^n takes several clocks a pixel.
  bool two_pass() const { return angular() || multi_cycle(); }
  /// The BRDF block's model in double (W for cos γ = c, exponent n).
  double brdf_model(double c, double n) const;
  int frac() const { return frac_; }

  static Method parse_method(const std::string& s);
  static Brdf parse_brdf(const std::string& s);
  static const char* method_name(Method m);
  static const char* brdf_name(Brdf b);
  /// The catalogue id of each method's and model's device.
  static const char* method_device(Method m);
  static const char* brdf_device(Brdf b);

  /// The highlight-presence test's two words (docs/THESIS.md §5.2: "best in
  /// software"): an upper bound of cos γ over the span plus the margin, and
  /// the cos γ below which this model's W·max(ks) rounds to zero in every
  /// colour product. BVNV compares them.
  struct HighlightTest {
    double cos_max = 1, cos_threshold = -1;
  };
  HighlightTest highlight_test(const SpanInput& s) const;

private:
  void wire();

  Method method_;
  Brdf brdf_;
  int frac_;
  int nbits_;
  bool suspend_;
  double margin_;
  bool hl_ = true;
  int m_ = 0;
  // The span's input values, kept so a load allocates nothing.
  Values np_in_, cos_in_, ds_in_, dv_in_, brdf_in_;
  // BVNV's thresholds by (n, largest ks·I_s), reserved so a lookup allocates nothing.
  struct Threshold {
    double n, ks, thr;
  };
  mutable std::vector<Threshold> thr_cache_;

public:
  // Host input buses (held by the host for the span).
  Signal m1;                  // m − 1 (CTX's last address)
  Signal first, last;         // first / last light of the span
  Signal amb_r, amb_g, amb_b; // ka·I_a·ambient → BVIK
  Signal kd_r, kd_g, kd_b;    // kd·I_d·diffuse → BVDS
  Signal cos_max, cos_thr;    // → BVNV
  // normal path: L at pixel 0 and its step (scaled), V; angular Phong: L·V
  std::unique_ptr<Signal> la_x, la_y, la_z, dl_x, dl_y, dl_z, v_x, v_y, v_z, lv;
  blocks::Constant zero, one;  // tie-offs
  microcode::Sequencer seq;    // SEQ: uPC + CROM (microcode/fig4_10.uc)
  blocks::Multiplexer mxs;     // MXS: the stage-0 strobe, VS (pass 1) or RD (pass 2)
  blocks::Counter ctx;         // CTX: stage 0's pixel address
  blocks::Comparator cmpl;     // CMPL: CTX = m − 1
  blocks::KeyBlock gd;         // GD: P1.done = NP.done ∧ COS.done

  std::unique_ptr<subsystem::VectorH> bvn;            // BVN (normal path)
  std::unique_ptr<subsystem::HighlightPresence> bvnv; // BVNV
  std::unique_ptr<subsystem::PointNormals> bvnt;      // BVNT (normal path)
  std::unique_ptr<subsystem::CosGamma> bvcos;         // BVcos
  std::unique_ptr<subsystem::Diffuse> bvds;           // BVDS
  std::unique_ptr<subsystem::Distribution> bvbrdf;    // BVBRDF
  std::unique_ptr<subsystem::Specular> bvss;          // BVSS
  std::unique_ptr<subsystem::ColourIntensity> bvik;   // BVIK
};

} // namespace hwsim::schematics
