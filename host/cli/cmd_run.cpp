// `hwsim run`: one computation, outputs beside the float reference.
#include "host/cli/block_check.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/reference_error.hpp"
#include "host/cli/trace.hpp"

#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

int cmd_run(const RunOptions& o) {
  auto inst = build(o.id, make_params(o.params, o.frac_bits, o.microcode, o.scheduling));
  auto& s = *inst.top;
  schematics::Values in = parse_inputs(o.inputs);
  default_inputs(s, in);

  std::unique_ptr<Trace> trace;
  std::uint64_t clocks = 0;
  try {
    s.load(in); // reject bad inputs before any file is opened
  } catch (const schematics::InputError& e) {
    throw UsageError(e.what());
  }
  s.sim().settle();
  // Warn only about inputs that fit their format: a rejected one gets its
  // error alone, on one line. The JSON carries them too.
  const std::vector<std::string> warnings = s.domain_warnings(in);
  for (const auto& w : warnings) std::cerr << "hwsim: warning: " << w << "\n";
  if (!o.vcd.path.empty()) trace = std::make_unique<Trace>(s, o.vcd);
  std::unique_ptr<BlockCheck> check;
  if (o.blocks) check = std::make_unique<BlockCheck>(s);
  try {
    clocks = s.run(in); // a microprogram that writes past the span is the user's input
  } catch (const schematics::InputError& e) {
    throw UsageError(e.what());
  }
  if (check) check->finish();
  if (trace) {
    s.clock().step(); // one more clock so a viewer shows the settled result
    trace->close();
  }

  const auto out = s.outputs();
  const auto ref = s.reference(in);
  nlohmann::json j_in = nlohmann::json::object(), j_out, j_ref, j_err;
  const auto ports = s.ports();
  for (const auto& [k, v] : in)
    for (const auto& p : ports)
      if (p.input && p.name == k) j_in[k] = shaped_json(p, v);
  std::string text = fmt::format("{} — {} ({})\nclocks: {}\n", s.info().id, s.info().title, s.info().figure, clocks);
  text += result_table(s, in);
  for (const auto& p : ports) {
    if (p.input) continue;
    const auto& hv = out.at(p.name);
    const auto& rv = ref.at(p.name);
    ReferenceError e(p.format.lsb());
    for (std::size_t i = 0; i < hv.size(); ++i) e.add(hv[i], rv[i]);
    j_out[p.name] = shaped_json(p, hv);
    j_ref[p.name] = shaped_json(p, rv);
    j_err[p.name] = e.json();
  }
  if (check) text += "\n" + check->table();
  if (trace)
    text += trace->gtkw_path().empty()
                ? fmt::format("vcd: {}\n", trace->path())
                : fmt::format("vcd: {} (GTKWave: gtkwave {})\n", trace->path(), trace->gtkw_path());
  if (o.json) {
    // clang-format off
    nlohmann::json j{{"schematic", s.info().id}, {"clocks", clocks}, {"inputs", j_in}, {"outputs", j_out},
                     {"reference", j_ref}, {"error", j_err}};
    // clang-format on
    if (!warnings.empty()) j["warnings"] = warnings;
    if (check) j["blocks"] = block_json(check->stats());
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << text;
  }
  return 0;
}

} // namespace hwsim::host
