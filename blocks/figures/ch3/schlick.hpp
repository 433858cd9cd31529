// Schlick's specular model W = c / (n − n·c + c), c = cos γ, beside the
// thesis's: the denominator d = n(1 − c) + c ∈ [1, n] needs a division, done
// as a reciprocal — normalise d = m·2^e (CMP finds e, MSD shifts by wiring),
// a PROM seed for 1/m, one Newton step r(2 − m·r), shift back by 2^−e (MSR),
// multiply by c. RG1–RG5 load on the start clock; one clock per pixel.
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/figures/ch3/specular_model.hpp"
#include "blocks/primitives/wired_shift.hpp"

#include <memory>

namespace hwsim::schematics {

class Schlick final : public SpecularModel {
public:
  Schlick(Simulator& sim, const Params& p);
  static const Info& static_info();
  const Info& info() const override { return static_info(); }
  /// c / (n − n·c + c) for c > 0, else 0 (the hardware's W saturates at 0).
  double model(double c, double n) const override;
  microcode::Sequencer* sequencer() override { return &seq; }
  std::map<std::string, std::string> parameters() const override;
  /// With and without the Newton step (at the default PROM size of each).
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"newton", {"1", "0"}};
  }
  /// The reciprocal seed of interval j of m ∈ [1, 2) (2^k intervals): the
  /// reciprocal of its midpoint, which levels |1 − m·r| at both ends.
  static double seed(unsigned j, int k);
  int recip_bits() const { return k_; }
  bool newton() const { return newton_; }

private:
  std::string w_meaning() const override;
  bool newton_;
  int k_; // PROM address bits

public:
  blocks::Register rg1;                 // RG1: cos γ
  blocks::Register rg2;                 // RG2: n
  blocks::Constant k1;                  // the wired 1.0
  blocks::Adder sm1;                    // Sm1: 1 − cos γ
  blocks::Multiplier mul1;              // MUL1: n(1 − cos γ), exact
  blocks::Adder sm2;                    // Sm2: d = n(1 − cos γ) + cos γ
  blocks::IntervalComparator cmp;       // CMP: e = ⌊log2 d⌋ (comparators against 2, 4, 8, …)
  blocks::WiredShift esel;              // E: e without CMP's sign bit
  std::vector<std::unique_ptr<blocks::WiredShift>> shd; // SHDe: d·2^−e, wired
  blocks::Multiplexer msd;              // MSD: m = d·2^−e ∈ [1, 2)
  blocks::WiredShift adr;               // ADR: the top k fraction bits of m
  blocks::Prom prom;                    // PROM: seed r0 ≈ 1/m
  std::unique_ptr<blocks::Multiplier> mul6; // newton: m·r0
  std::unique_ptr<blocks::Constant> k2;     // newton: the wired 2.0
  std::unique_ptr<blocks::Adder> sm3;       // newton: 2 − m·r0
  std::unique_ptr<blocks::Multiplier> mul7; // newton: r1 = r0(2 − m·r0)
  std::vector<std::unique_ptr<blocks::WiredShift>> shr; // SHRe: r·2^−e, wired (exact)
  blocks::Multiplexer msr;              // MSR: 1/d = r·2^−e
  blocks::Multiplier mul2;              // MUL2: W = cos γ · (1/d)
  microcode::Sequencer seq;             // SEQ: uPC + CROM (microcode/specular_load.uc)
};

} // namespace hwsim::schematics
