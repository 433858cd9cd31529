// The step session's commands as data: names, gdb-style short names, usage
// and help text, for `help`, `help COMMAND` and tab completion.
#pragma once

#include <string>
#include <vector>

namespace hwsim::host::step {

struct CommandHelp {
  std::string name;
  std::vector<std::string> aliases; ///< short names (s, n, c, p, b, i, q …)
  std::string usage;
  std::string summary; ///< one line, for `help`
  std::string details; ///< more, for `help COMMAND`; may be empty
};

const std::vector<CommandHelp>& command_table();
/// The command `word` names (itself or by a short name), or nullptr.
const CommandHelp* find_command(const std::string& word);
/// What `help` prints (every command, one line each) and `help COMMAND`.
std::string help_text();
std::string help_text(const std::string& command);

} // namespace hwsim::host::step
