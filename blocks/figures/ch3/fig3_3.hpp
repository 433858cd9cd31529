// Fig. 3.3 — arccos x by a piecewise second-degree polynomial A x² + B x + C:
// comparator Cmp picks the interval (and so the coefficients, wired
// constants held in KA, KB, KC), counter CT2 steps multiplexer MS through
// C, A, RG, B; multiplier MUL, register RG and accumulating adder PSm form
// the sum. Microcoded (microcode/fig3_3.uc); 4 clocks per result.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/numerics/approx.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/counter.hpp"
#include "blocks/primitives/interval_comparator.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"
#include "blocks/primitives/prom.hpp"
#include "blocks/primitives/register.hpp"
#include "microcode/sequencer.hpp"

namespace hwsim::figures {

class Fig3_3 final : public Device {
public:
  /// A coefficient set: per interval {lo, hi, A, B, C}.
  struct Row {
    double lo, hi, a, b, c;
  };
  /// Table 3.1 as printed ("thesis") or the fitted rows ("fitted").
  static std::vector<Row> coefficient_rows(const std::string& set);
  struct Config {
    std::vector<Row> rows;      ///< the intervals and their coefficients (the PROMs' words)
    int frac = 16;              ///< F
    microcode::Program program; ///< assembled against the control word it declares
  };

  Fig3_3(Simulator& sim, std::string name, const Config& c);
  const std::vector<Row>& rows() const { return rows_; }

private:
  std::vector<Row> rows_;
  Format cf_; // coefficient / accumulator word

public:
  Signal x;                       // the argument
  blocks::Constant zero;          // tie-off 0
  blocks::Constant one;           // tie-off 1
  blocks::IntervalComparator cmp; // Cmp: interval of |x|, sign
  blocks::Prom ka, kb, kc;        // coefficients A, B, C (C' = π − C for x < 0)
  blocks::Counter ct2;            // CT2: drives MS
  blocks::Multiplexer ms;         // MS: C, A, RG, B
  blocks::Multiplier mul;         // MS · x
  blocks::Register rg;            // RG: A·x
  blocks::AccumulatingAdder psm;  // PSm: C + A x² + B x
  microcode::Sequencer seq;       // SEQ: uPC + CROM
};

} // namespace hwsim::figures
