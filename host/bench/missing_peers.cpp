#include "host/bench/missing_peers.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>

namespace hwsim::host {

namespace fs = std::filesystem;

std::string peer_package(const std::string& engine) {
  if (engine == "verilator") return "verilator";
  if (engine == "icarus") return "iverilog";
  if (engine == "systemc") return "libsystemc-dev";
  return "";
}

namespace {
bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::error_code ec;
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && fs::exists(fs::path(d) / program, ec)) return true;
  return false;
}
} // namespace

bool peer_tool_installed(const std::string& engine) {
  if (engine == "verilator") return on_path("verilator");
  if (engine == "icarus") return on_path("iverilog") && on_path("vvp");
  if (engine == "systemc") {
    std::error_code ec;
    for (const char* pc : {"/usr/lib/x86_64-linux-gnu/pkgconfig/systemc.pc", "/usr/lib/pkgconfig/systemc.pc",
                           "/usr/share/pkgconfig/systemc.pc", "/usr/local/lib/pkgconfig/systemc.pc"})
      if (fs::exists(pc, ec)) return true;
    return false;
  }
  return true; // the hand-written peer: the compiler that built hwsim
}

std::string missing_peer_step(const std::string& engine, const PeerSetting& s, bool installed_now) {
  const std::string build = fmt::format("cmake --build {} --target peers", s.build_dir);
  if (!s.own_dir)
    return fmt::format("not in --peers {} (the peers of a build are in its tests/peers, made by `{}`)", s.peers_dir,
                       build);
  const bool configured = std::find(s.configured.begin(), s.configured.end(), engine) != s.configured.end();
  if (configured) return fmt::format("found by CMake but not built: run `{}`", build);
  if (installed_now)
    return fmt::format("installed after this build was configured: run `cmake -S {} -B {} && {}`", s.source_dir,
                       s.build_dir, build);
  return fmt::format("not installed: `apt-get install {}` (or scripts/setup.sh bench), then `cmake -S {} -B {} && {}`",
                     peer_package(engine), s.source_dir, s.build_dir, build);
}

} // namespace hwsim::host
