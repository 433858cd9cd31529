// The microprogram sequencer, itself hardware: a micro-program counter `uPC`,
// a control PROM `CROM` holding the assembled program, and the decode that
// drives one control signal per field. It idles with every control at 0;
// `start` begins at address 0 in the same clock (so a program of k
// instructions takes k clocks), `done` rises after the `done` instruction.
#pragma once

#include "blocks/primitives/prom.hpp"
#include "microcode/assembler.hpp"
#include "microcode/ops/sequencer.hpp"

#include <memory>
#include <span>
#include <stdexcept>

namespace hwsim::microcode {

class Sequencer final : public Module {
public:
  Sequencer(Module& parent, std::string name, Program program);

  In clk;            // clock
  In start;          // begin the program at address 0
  Signal addr;       // address presented to the CROM (uPC, or 0 when starting)
  Signal upc;        // micro-program counter register
  Signal busy;       // running
  Signal done;       // the last run has finished (until the next start)
  blocks::Prom crom; // control PROM (CROM.data is the control word)

  /// The control signal of field `name` ("PSm.en"); throws if unknown.
  Signal& control(const std::string& name);
  /// The status input `name` ("Xneg"): bind it to the schematic's signal.
  In& status(const std::string& name);
  const Program& program() const { return program_; }

private:
  static std::vector<std::uint64_t> contents(const Program& p);

  Program program_;
  std::vector<std::unique_ptr<Signal>> controls_;
  std::vector<std::unique_ptr<In>> status_;
  std::vector<std::uint64_t> shift_, mask_; // per control field
  ops::Sequencer op_{};
};

} // namespace hwsim::microcode
