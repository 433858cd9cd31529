// The built hwsim as a process, for the tests of what it leaves behind: run
// to its end with its output captured, or started and sent a signal; and
// run through the shell, as a user types it, by the tests of the command
// line.
#pragma once

#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace hwsim::testing {

struct Exit {
  int status = -1; ///< exit status, or −1 if it died of a signal
  int signal = 0;  ///< the signal it died of, or 0
  std::string out, err;
};

/// Runs `hwsim ARGS...` in `dir` (no shell), standard input from `input`
/// (/dev/null if empty), to its end.
Exit run_hwsim(const std::filesystem::path& dir, const std::vector<std::string>& args, const std::string& input = "");

/// Starts `hwsim ARGS...` in `dir`, output to files there (stdout.txt,
/// stderr.txt), standard input from `input` (a FIFO the test writes, say);
/// returns its pid.
pid_t start_hwsim(const std::filesystem::path& dir, const std::vector<std::string>& args,
                  const std::filesystem::path& input = "/dev/null");
/// Waits for `pid` to end.
Exit wait_hwsim(pid_t pid, const std::filesystem::path& dir);

/// The regular files below `dir` (relative names), and whether any name
/// holds ".tmp" (a temporary left behind).
std::vector<std::string> files_below(const std::filesystem::path& dir);
bool has_temporary(const std::filesystem::path& dir);

/// A fresh, empty folder `suite/test` below the build's test output.
std::filesystem::path test_dir(const std::string& suite, const std::string& test);

/// Runs `hwsim ARGS` through the shell (ARGS as written, already quoted),
/// standard input from `input` (through DIR/stdin.txt) or /dev/null, its
/// standard output and error captured through DIR/stdout.txt and
/// DIR/stderr.txt (left there); throws if the shell cannot be run.
Exit hwsim_shell(const std::filesystem::path& dir, const std::string& args, const std::string& input = "");
/// The same run in DIR, with `env` ("NAME=value …") set for hwsim alone.
Exit hwsim_shell_in(const std::filesystem::path& dir, const std::string& args, const std::string& env = "");
/// `s` in single quotes, for the shell.
std::string quoted(const std::string& s);

std::string slurp(const std::filesystem::path& p);
void spit(const std::filesystem::path& p, const std::string& text);

} // namespace hwsim::testing
