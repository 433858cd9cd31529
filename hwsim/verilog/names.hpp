// How hwsim's names become Verilog identifiers: identifier() (writer.hpp)
// for instances and nets, class_name() for a device's module.
#pragma once

#include "hwsim/core/module.hpp"

#include <string>

namespace hwsim::verilog::detail {

/// A device's Verilog module name, from its class ("Fig3_6" → fig3_6,
/// "BaselineSpecular" → baseline_specular, Trio<Register> → trio_register),
/// never a primitive library module's.
std::string class_name(const Module& m);

} // namespace hwsim::verilog::detail
