// `hwsim step`: a session on one schematic, its commands from a terminal
// (libedit: a prompt, history, completion; Ctrl-C interrupts a run) or from
// a script on standard input (no prompt; errors name their line and make
// the exit status 1).
#include "host/cli/commands.hpp"
#include "host/cli/step/interrupt.hpp"
#include "host/cli/step/line_reader.hpp"
#include "host/cli/step/session.hpp"

#include <fmt/format.h>
#include <optional>
#include <ostream>

namespace hwsim::host {

int cmd_step(const RunOptions& o, std::istream& in, std::ostream& out, std::ostream& err, bool terminal) {
  const schematics::Params params = make_params(o.params, o.frac_bits, o.microcode, o.scheduling);
  const std::string id = o.id;
  // Built once here to check the inputs; the session's time machine builds
  // its own (and again for every trip back).
  schematics::Values vals = parse_inputs(o.inputs);
  {
    auto probe = build(id, params);
    default_inputs(*probe.top, vals);
    try {
      probe.top->load(vals);
    } catch (const schematics::InputError& e) {
      throw UsageError(e.what());
    }
  }
  step::Session session([id, params] { return build(id, params); }, vals, out, err, terminal);
  auto& s = session.top();
  out << fmt::format("{} — {}; inputs loaded, start raised; clock 0. Type help for commands.\n", s.info().id,
                     s.info().title);
  std::optional<step::InterruptScope> ctrl_c;
  if (terminal) ctrl_c.emplace();
  auto reader = terminal ? step::terminal_reader([&](const std::string& before, const std::string& word) {
    return session.complete(before, word);
  })
                         : step::stream_reader(in);
  for (std::string line;;) {
    const step::Read r = reader->read(terminal ? session.prompt() : "", line);
    if (r == step::Read::end) break;
    step::clear_interrupt();
    if (r == step::Read::interrupted) continue;
    if (!session.command(line)) break;
  }
  session.finish();
  return !terminal && session.failures() > 0 ? 1 : 0;
}

} // namespace hwsim::host
