// Schlick's specular model W = c / (n − n·c + c), c = cos γ, beside the
// thesis's: the denominator d = n(1 − c) + c ∈ [1, n] needs a division, done
// as a reciprocal — normalise d = m·2^e (CMP finds e, MSD shifts by wiring),
// a PROM seed for 1/m, one Newton step r(2 − m·r), shift back by 2^−e (MSR),
// multiply by c. RG1–RG5 load on the start clock; one clock per pixel.
#pragma once

#include "blocks/figures/ch3/specular_model.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/wired_shift.hpp"
#include "microcode/sequencer.hpp"

#include <memory>

namespace hwsim::figures {

class Schlick final : public SpecularModel {
public:
  struct Config {
    int frac = 16;              ///< F
    int n_bits = 8;             ///< the exponent's width
    bool newton = true;         ///< one Newton step after the PROM seed
    int recip_bits = 8;         ///< the PROM's address bits k (default_recip_bits)
    microcode::Program program; ///< assembled against the control word it declares (microcode/specular_load.uc)
  };
  /// The PROM size each choice needs: ⌈(F + 1)/2⌉ with the Newton step, else F + 1 (at most 16).
  static int default_recip_bits(bool newton, int frac);

  /// Alone, on its own pins.
  Schlick(Simulator& sim, std::string name, const Config& c) : Schlick(sim, std::move(name), nullptr, c) {}
  /// Inside `parent` on its clock, the pins kept (cos_stream, start_on as Fig3_6's).
  Schlick(Module& parent, std::string name, const Signal& clk, const Config& c)
      : Schlick(parent, std::move(name), &clk, c) {}

  /// The reciprocal seed of interval j of m ∈ [1, 2) (2^k intervals): the
  /// reciprocal of its midpoint, which levels |1 − m·r| at both ends.
  static double seed(unsigned j, int k);
  int recip_bits() const { return k_; }
  bool newton() const { return newton_; }

private:
  template <class Place> Schlick(Place& place, std::string name, const Signal* clk, const Config& c);
  bool newton_;
  int k_; // PROM address bits

public:
  blocks::Register rg1;                                 // RG1: cos γ
  blocks::Register rg2;                                 // RG2: n
  blocks::Constant k1;                                  // the wired 1.0
  blocks::Adder sm1;                                    // Sm1: 1 − cos γ
  blocks::Multiplier mul1;                              // MUL1: n(1 − cos γ), exact
  blocks::Adder sm2;                                    // Sm2: d = n(1 − cos γ) + cos γ
  blocks::IntervalComparator cmp;                       // CMP: e = ⌊log2 d⌋ (comparators against 2, 4, 8, …)
  blocks::WiredShift esel;                              // E: e without CMP's sign bit
  std::vector<std::unique_ptr<blocks::WiredShift>> shd; // SHDe: d·2^−e, wired
  blocks::Multiplexer msd;                              // MSD: m = d·2^−e ∈ [1, 2)
  blocks::WiredShift adr;                               // ADR: the top k fraction bits of m
  blocks::Prom prom;                                    // PROM: seed r0 ≈ 1/m
  std::unique_ptr<blocks::Multiplier> mul6;             // newton: m·r0
  std::unique_ptr<blocks::Constant> k2;                 // newton: the wired 2.0
  std::unique_ptr<blocks::Adder> sm3;                   // newton: 2 − m·r0
  std::unique_ptr<blocks::Multiplier> mul7;             // newton: r1 = r0(2 − m·r0)
  std::vector<std::unique_ptr<blocks::WiredShift>> shr; // SHRe: r·2^−e, wired (exact)
  blocks::Multiplexer msr;                              // MSR: 1/d = r·2^−e
  blocks::Multiplier mul2;                              // MUL2: W = cos γ · (1/d)
  microcode::Sequencer seq;                             // SEQ: uPC + CROM (microcode/specular_load.uc)
};

} // namespace hwsim::figures
