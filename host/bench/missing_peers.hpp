// What `hwsim bench` says about a peer it cannot find: the one step that is
// missing — build the target, configure again, or install the package —
// worked out from what CMake found when the build was configured and what
// is on the machine now.
#pragma once

#include <string>
#include <vector>

namespace hwsim::host {

struct PeerSetting {
  std::vector<std::string> configured; ///< engines CMake found (HWSIM_PEERS_CONFIGURED)
  std::string source_dir, build_dir;   ///< the checkout and the build hwsim came from
  bool own_dir = true;                 ///< looking in that build's tests/peers (no --peers)
  std::string peers_dir;               ///< where the peers were looked for
};

/// The package an engine needs ("verilator", "iverilog", "libsystemc-dev"),
/// empty for the hand-written peer (a C++ compiler is enough).
std::string peer_package(const std::string& engine);
/// Whether the engine's tool is installed now (its program on PATH, or the
/// SystemC library known to pkg-config's directories).
bool peer_tool_installed(const std::string& engine);
/// The missing step for `engine`, one sentence with the command to run.
std::string missing_peer_step(const std::string& engine, const PeerSetting& s, bool installed_now);

} // namespace hwsim::host
