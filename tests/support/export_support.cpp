#include "tests/support/export_support.hpp"

#include "host/hardware/export.hpp"
#include "host/hardware/tool_run.hpp"
#include "tests/support/hwsim_process.hpp"

#include <chrono>
#include <cstdlib>
#include <doctest/doctest.h>

namespace hwsim::testing {

ScopedEnv::ScopedEnv(const char* n, const std::string& v) : name(n) { setenv(n, v.c_str(), 1); }
ScopedEnv::~ScopedEnv() { unsetenv(name.c_str()); }

std::pair<int, std::string> tool(const std::vector<std::string>& argv, const std::filesystem::path& dir) {
  const std::filesystem::path log = dir / (argv[0] + ".log");
  const auto r = hardware::run_tool(argv, dir, log, std::chrono::steady_clock::now() + std::chrono::minutes(5));
  return {r.status, slurp(log)};
}

hardware::CosimResult check_cosim_agrees(hardware::Simulator simulator, const char* id, std::uint64_t clocks,
                                         const std::filesystem::path& work) {
  auto e = hardware::export_schematic(id, {});
  hardware::CosimRequest r;
  r.simulator = simulator;
  r.clocks = clocks;
  r.work = work;
  const auto res = hardware::cosim(e, r);
  CHECK_MESSAGE(!res.first.has_value(), (res.first ? res.first->signal : std::string()));
  CHECK(res.clocks == clocks);
  CHECK(res.signals == e.bench.sim->signals().size() - e.design.unprobed.size());
  CHECK(res.signals > 10);
  CHECK(res.computations > 1);
  return res;
}

void check_narrow_adder_caught(hardware::Simulator simulator, std::uint64_t clocks, const std::filesystem::path& work) {
  const char* program = simulator == hardware::Simulator::icarus ? "iverilog" : "verilator";
  REQUIRE_MESSAGE(hardware::on_path(program), program << " is not installed (scripts/setup.sh test installs it)");
  ScopedEnv fault("HWSIM_VERILOG_FAULT", "Adder");
  auto e = hardware::export_schematic("fig2_5", {});
  hardware::CosimRequest r;
  r.simulator = simulator;
  r.clocks = clocks;
  r.work = work;
  const auto res = hardware::cosim(e, r);
  REQUIRE(res.first.has_value());
  // Fig. 2.5's first adder is Sm1 of the Horner chain POLY; a sum one bit
  // narrower loses its top bit, so the Verilog word is hwsim's without it.
  CHECK(res.first->signal == "fig2_5.POLY.Sm1.sum");
  const std::uint64_t top_bit = std::uint64_t{1} << (res.first->width - 1);
  CHECK((res.first->hwsim & top_bit) != 0);
  CHECK(res.first->rtl == (res.first->hwsim & ~top_bit));
}

} // namespace hwsim::testing
