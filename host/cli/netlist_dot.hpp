// `hwsim describe ID --dot`: a schematic's netlist as a Graphviz graph,
// drawn from the walk the Verilog export makes (hwsim/verilog/writer.hpp):
// every block with a cell is a node named as in the figure and in the VCD
// (RG1, Sm2, MUL3, PROM, SEQ), every device without one (a figure's
// sub-figure, a block of Fig. 4.10) a cluster around its blocks, and an
// edge runs from the block whose cell writes a signal to each block whose
// cell reads it. Three like blocks of a vector (a Trio: x, y, z) are one
// node marked ×3; tie-off constants, the clock and the host's record are
// left out, as the figures leave them out.
#pragma once

#include "hwsim/core/module.hpp"

#include <string>

namespace hwsim::host {

/// The graph of `top` (elaborated, the top of its simulator), `title` as
/// its label.
std::string netlist_dot(const Module& top, const std::string& title);

} // namespace hwsim::host
