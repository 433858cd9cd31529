// Running the synthesis tools (Yosys, nextpnr): a child process with its
// output in a log file and a deadline, and the first error line of that log.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace hwsim::hardware {

/// How a tool's run ended.
struct ToolRun {
  int status = -1;        ///< exit status; -1 when killed or not started
  bool timed_out = false; ///< killed at the deadline
};

/// Runs `argv` (argv[0] looked up on PATH) with `cwd` as its working
/// directory, standard input from /dev/null, standard output and error into
/// `log`; killed once `deadline` passes.
ToolRun run_tool(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                 const std::filesystem::path& log, std::chrono::steady_clock::time_point deadline);

/// Whether `tool` is an executable on PATH.
bool on_path(const std::string& tool);

/// The first line of `log` that holds "ERROR" (Yosys's and nextpnr's
/// marker), else its last line that is not blank; trimmed.
std::string first_error_line(const std::filesystem::path& log);

/// The first line `tool flag` prints (its version), empty if it printed none.
std::string tool_version(const std::string& tool, const std::string& flag, const std::filesystem::path& dir);

/// A fresh directory under $TMPDIR (or /tmp) named `prefix`XXXXXX.
std::filesystem::path make_temp_dir(const std::string& prefix);

} // namespace hwsim::hardware
