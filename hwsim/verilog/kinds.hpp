// The writer's one table: from a cell's kind and constants (CellField, as
// its op's visit() lists them) to the primitive library's module, its
// parameters and its ports. Nothing here knows a block's behaviour; the
// modules do, and tests/blocks/verilog_primitives_test.cpp proves them.
#pragma once

#include "hwsim/core/module.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hwsim::verilog::detail {

/// One port of the library module: the signals on it, element 0 in the low
/// bits (a packed bus), or `tie` zero bits when none.
struct PortMap {
  std::string port;
  bool output = false;
  std::vector<const Signal*> nets;
  int tie = 0;
};

/// A memory image parameter: its words, each `width` bits.
struct Memory {
  std::string param;
  std::string inner; ///< the instance below the cell that holds it ("CROM"), or empty
  std::vector<std::uint64_t> words;
  int width = 1;
};

/// Where a signal of the cell is inside its module: `inner` a scope below
/// the instance ("CROM"), `var` the variable, bits from `lsb`.
struct InnerProbe {
  const Signal* signal;
  std::string inner, var;
  int lsb = 0;
};

struct Instance {
  std::string module;               ///< "adder"
  std::vector<std::string> library; ///< the files it needs ("adder.v", "requantize.v")
  std::vector<std::pair<std::string, std::string>> params;
  std::vector<PortMap> ports;
  std::vector<Memory> memories;
  std::vector<InnerProbe> probes;
  bool skip = false; ///< a cell with no hardware of its own (a sink: the host's record)
};

/// The instance for block `m`, whose cell is `c`; `fault`: write one
/// parameter wrong. Throws ExportError for a kind without a module.
Instance map_cell(const Module& m, const Cell& c, bool fault);

} // namespace hwsim::verilog::detail
