// A catalogue schematic at its example input under a chosen scheduling, and
// the VCD `hwsim run --vcd` would write of what a test does with it: for the
// tests that compare the schedules' traces.
#pragma once

#include "blocks/benches/catalogue.hpp"
#include "host/cli/cli_support.hpp"
#include "host/cli/trace.hpp"
#include "tests/support/hwsim_process.hpp"

#include <filesystem>
#include <string>

namespace hwsim::testing {

struct Example {
  schematics::Instance inst;
  schematics::Values in; ///< the bench's example inputs
};

inline Example example_under(const std::string& id, Scheduling scheduling) {
  schematics::Params p;
  p.scheduling = scheduling;
  Example e{schematics::instantiate(id, p), {}};
  host::default_inputs(*e.inst.top, e.in);
  return e;
}

/// Runs `run()` with `bench` traced into `path` as a VCD; returns the file's text.
template <class F> std::string traced_vcd(schematics::Bench& bench, const std::filesystem::path& path, F&& run) {
  {
    host::Trace trace(bench, host::VcdRequest{path.string(), {}, {}, false});
    run();
    trace.close();
  }
  return slurp(path);
}

} // namespace hwsim::testing
