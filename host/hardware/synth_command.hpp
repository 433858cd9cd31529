// `hwsim synth-verilog`: the synthesis driver on Verilog files a user names.
#pragma once

#include "host/hardware/synth.hpp"

namespace CLI {
class App;
}

namespace hwsim::host {

struct SynthVerilogOptions {
  hardware::SynthRequest request;
  bool json = false;
};

/// Adds the `synth-verilog` subcommand to `app`, its options into `o`.
CLI::App* add_synth_verilog(CLI::App& app, SynthVerilogOptions& o);
int cmd_synth_verilog(const SynthVerilogOptions& o);

} // namespace hwsim::host
