#include "tests/support/cosim_fault.hpp"

#include "host/hardware/export.hpp"
#include "host/hardware/tool_run.hpp"

#include <cstdlib>
#include <doctest/doctest.h>

namespace hwsim::testing {

namespace {
struct FaultEnv {
  explicit FaultEnv(const char* kind) { setenv("HWSIM_VERILOG_FAULT", kind, 1); }
  ~FaultEnv() { unsetenv("HWSIM_VERILOG_FAULT"); }
};
} // namespace

void check_narrow_adder_caught(hardware::Simulator simulator, std::uint64_t clocks, const std::filesystem::path& work) {
  const char* tool = simulator == hardware::Simulator::icarus ? "iverilog" : "verilator";
  REQUIRE_MESSAGE(hardware::on_path(tool), tool << " is not installed (scripts/setup.sh test installs it)");
  FaultEnv fault("Adder");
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
