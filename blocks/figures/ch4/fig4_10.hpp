// Fig. 4.10 — the shading subsystem (docs/THESIS.md §5.2): one span of one light a
// run, its blocks as instances on the one clock, each holding the figure of
// chapter 2 or 3 its method and specular model call for:
//
//   BVN    vector H (blok vyznachennia vektora H): H = (L + V)/|L + V| per pixel
//   BVNV   highlight presence (nayavnosti vidblysku): the signal that suspends
//          the specular blocks
//   BVNT   point normals (normal-path methods only): the method's normal
//          generator — baseline_norm, Fig. 2.7, Fig. 2.9a or Fig. 2.10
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
// BVVN — are the host's software half: host/render/raster.cpp. The span's
// set-up, SpanInput to these words, is the bench's: blocks/benches/ch4.)
#pragma once

#include "blocks/figures/ch4/bvbrdf.hpp"
#include "blocks/figures/ch4/bvcos.hpp"
#include "blocks/figures/ch4/bvds.hpp"
#include "blocks/figures/ch4/bvik.hpp"
#include "blocks/figures/ch4/bvn.hpp"
#include "blocks/figures/ch4/bvnt.hpp"
#include "blocks/figures/ch4/bvnv.hpp"
#include "blocks/figures/ch4/bvss.hpp"
#include "blocks/figures/ch4/methods.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/key_block.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "microcode/sequencer.hpp"

#include <memory>

namespace hwsim::figures {

class Fig4_10 final : public Device {
public:
  struct Config {
    Method method = Method::baseline;
    Brdf brdf = Brdf::blinn;
    int frac = 16;                           ///< F of every word (words.hpp)
    microcode::Program program;              ///< assembled against the control word it declares
    subsystem::PointNormals::Config normals; ///< BVNT's generator (normal path)
    Fig3_2::Config angle;                    ///< BVcos's Fig. 3.2 (angular, not Phong)
    Fig3_5::Config recurrence;               ///< BVDS's Fig. 3.5 (angular)
    Fig3_5::Config cos_recurrence;           ///< BVcos's Fig. 3.5 (angular, Phong: N·V)
    subsystem::Distribution::Config model;   ///< BVBRDF's model
  };

  /// Longest span the blocks take (the normal generators' Δt PROM and the
  /// 8-bit line-buffer addresses); the host cuts longer spans.
  static constexpr int max_m = 256;

  Fig4_10(Simulator& sim, std::string name, const Config& c);

  Method method() const { return method_; }
  Brdf brdf() const { return brdf_; }
  bool angular() const { return method_ == Method::angular; }
  /// True for the models computed in several clocks a pixel (phong, blinn: cos^n).
  bool multi_cycle() const { return figures::multi_cycle(brdf_); }
  /// True when a highlight needs the second pass (CGB): the angular method's
  /// cos γ comes out of pixel order, cos^n takes several clocks a pixel.
  bool two_pass() const { return angular() || multi_cycle(); }
  int frac() const { return frac_; }

private:
  Method method_;
  Brdf brdf_;
  int frac_;

public:
  // The host's buses (held for the span).
  Signal m1;                  // m − 1 (CTX's last address)
  Signal first, last;         // first / last light of the span
  Signal amb_r, amb_g, amb_b; // ka·I_a·ambient → BVIK
  Signal kd_r, kd_g, kd_b;    // kd·I_d·diffuse → BVDS
  Signal cos_max, cos_thr;    // → BVNV
  blocks::Constant zero, one; // tie-offs
  microcode::Sequencer seq;   // SEQ: uPC + CROM (microcode/fig4_10.uc)
  blocks::Multiplexer mxs;    // MXS: the stage-0 strobe, VS (pass 1) or RD (pass 2)
  blocks::Counter ctx;        // CTX: stage 0's pixel address
  blocks::Comparator cmpl;    // CMPL: CTX = m − 1
  blocks::KeyBlock gd;        // GD: P1.done = NP.done ∧ COS.done
  // normal path: L at pixel 0 and its step (scaled), V; angular Phong: L·V
  std::unique_ptr<Signal> la_x, la_y, la_z, dl_x, dl_y, dl_z, v_x, v_y, v_z, lv;

  std::unique_ptr<subsystem::VectorH> bvn;            // BVN (normal path)
  std::unique_ptr<subsystem::HighlightPresence> bvnv; // BVNV
  std::unique_ptr<subsystem::PointNormals> bvnt;      // BVNT (normal path)
  std::unique_ptr<subsystem::CosGamma> bvcos;         // BVcos
  std::unique_ptr<subsystem::Diffuse> bvds;           // BVDS
  std::unique_ptr<subsystem::Distribution> bvbrdf;    // BVBRDF
  std::unique_ptr<subsystem::Specular> bvss;          // BVSS
  std::unique_ptr<subsystem::ColourIntensity> bvik;   // BVIK
};

} // namespace hwsim::figures
