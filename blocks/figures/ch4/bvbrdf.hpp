// BVBRDF, Fig. 4.10's distribution-function block: the specular model of
// chapter 3 (exact cos^n for phong and blinn, Figs. 3.6/3.7, Lyon's,
// Schlick's), streaming one cos γ a pixel through RG1 — or one cos^n run a
// pixel through COSN — and forming (its own MUL3–MUL5) the R, G, B products
// W·ks·I_s.
#pragma once

#include "blocks/figures/ch3/cosn.hpp"
#include "blocks/figures/ch3/fig3_6.hpp"
#include "blocks/figures/ch3/schlick.hpp"
#include "blocks/figures/ch4/methods.hpp"
#include "blocks/primitives/key_block.hpp"

#include <memory>
#include <variant>

namespace hwsim::figures::subsystem {

class Distribution final : public Module {
public:
  using Config = std::variant<Cosn::Config, Fig3_6::Config, Schlick::Config>;
  /// The nets BVBRDF reads.
  struct Nets {
    const Signal* clk = nullptr;
    const Signal* cos = nullptr;        // BVcos's max(0, cos γ)
    const Signal* vs = nullptr;         // the pass-1 stream's strobe (one pass: RG1's load)
    const Signal* rd = nullptr;         // RD: pass 2 reads a pixel (two passes: RG1's load)
    const Signal* hl = nullptr;         // BVNV's HL
    const Signal* brdf_load = nullptr;  // BRDF.load: a one-clock model's RG2–RG5 load
    const Signal* brdf_start = nullptr; // BRDF.start: one cos^n run
  };
  Distribution(Module& parent, std::string name, const Nets& in, Brdf brdf, bool two_pass, const Config& c);

  SpecularModel& model() const { return *model_; }
  /// The model's sequencer: its done is Fig. 4.10's BRDF.done.
  const Signal& done() const;

  std::unique_ptr<Cosn> cosn;           // the cos^n device (phong, blinn)
  std::unique_ptr<Fig3_6> quadratic;    // Figs. 3.6, 3.7 and Lyon's
  std::unique_ptr<Schlick> schlick;     // Schlick's
  std::unique_ptr<blocks::KeyBlock> gr; // GR: RG1's load strobe in the one-pass build, closed without a highlight
  std::unique_ptr<blocks::KeyBlock> gb; // GB: the model's start (its load of RG2–RG5), closed without a highlight

private:
  SpecularModel* model_ = nullptr;
};

} // namespace hwsim::figures::subsystem
