// How a step session shows things: a signal's value in the format asked
// for, the simulated time, and where the microprogram stands (the
// microinstruction the sequencer presents, disassembled from its control
// word, with its source file and line).
#pragma once

#include "blocks/benches/catalogue.hpp"

#include <cstdint>
#include <string>

namespace hwsim::host::step {

/// print/f (decimal with the binary point, the default), /x (the word in
/// hex), /b (binary), /d (the raw integer, signed if the format is),
/// /all (every one of them).
enum class Radix : std::uint8_t { f, x, b, d, all };

/// "x" (of print/x) → Radix::x; throws std::invalid_argument for another.
Radix radix_of(const std::string& suffix);
/// Radix::x → "x".
std::string radix_name(Radix r);

/// `name = value` in radix `r`: "PSm.q = 1.57000732 (0x00191ec s9.16)",
/// "CT2.q = 1 (0x1)", "PSm.q = 0x00191ec", …
std::string show(const std::string& name, const Format& f, std::uint64_t bits, Radix r = Radix::f);

/// Inputs as `load` takes them: "x=0.3 a=0.6,0.8,0".
std::string inputs_text(const schematics::Values& in);

/// Simulated time, in the largest unit it is a whole number of (ps, ns, µs).
std::string time_text(std::uint64_t ps);

/// The microinstruction in control word `word` as the assembler reads it:
/// the controls it asserts, its branch, `done`.
std::string disassemble(const microcode::Program& p, std::uint64_t word);

/// Where the microprogram's instruction `pc` is written: "microcode/fig3_3.uc:5".
std::string source_of(const microcode::Program& p, std::size_t pc);

/// The line shown at each stop: clock, time, and for a microcoded schematic
/// the instruction the next clock executes (or that it is done):
///   clock 1  uPC=1  5 ns  microcode/fig3_3.uc:6  CT2.inc RG.en
///   clock 4  uPC=0 (done)  35 ns
std::string stop_line(schematics::Bench& s);

} // namespace hwsim::host::step
