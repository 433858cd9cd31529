// The tools as child processes (hwsim/os/child.hpp): the log file as both
// output streams, the working directory set in the child, polled until it
// exits or its deadline passes.
#include "host/hardware/tool_run.hpp"

#include "hwsim/os/child.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

namespace hwsim::hardware {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

} // namespace

ToolRun run_tool(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& log,
                 std::chrono::steady_clock::time_point deadline) {
  os::Child c(
      {argv, true, cwd.string(), os::Stream::null(), os::Stream::file(log.string()), os::Stream::same_as_out()});
  ToolRun r;
  if (!c.started()) {
    std::ofstream(log, std::ios::app) << "cannot start " << argv[0] << ": " << c.error() << "\n";
    return r;
  }
  // Polled rather than blocked on, so the deadline holds without a signal
  // handler; a tool run lasts seconds, so 20 ms of latency is nothing.
  while (!c.poll(r.status)) {
    if (std::chrono::steady_clock::now() >= deadline) {
      c.kill();
      r.timed_out = true;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return r;
}

bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs = path;
  for (std::size_t b = 0; b <= dirs.size();) {
    std::size_t e = dirs.find(':', b);
    if (e == std::string::npos) e = dirs.size();
    const fs::path p = fs::path(e > b ? dirs.substr(b, e - b) : ".") / tool;
    if (access(p.c_str(), X_OK) == 0 && !fs::is_directory(p)) return true;
    b = e + 1;
  }
  return false;
}

std::string first_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find("ERROR") != std::string::npos) return trim(line);
    if (!trim(line).empty()) last = trim(line);
  }
  return last;
}

std::string tool_version(const std::string& tool, const std::string& flag, const fs::path& dir) {
  const fs::path log = dir / (tool + "-version.log");
  run_tool({tool, flag}, dir, log, std::chrono::steady_clock::now() + std::chrono::seconds(30));
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (!trim(line).empty()) return trim(line);
  return "";
}

fs::path make_temp_dir(const std::string& prefix) {
  const char* t = std::getenv("TMPDIR");
  const fs::path base = t != nullptr && *t != '\0' ? fs::path(t) : fs::path("/tmp");
  std::string tmpl = (base / (prefix + "XXXXXX")).string();
  if (mkdtemp(tmpl.data()) == nullptr)
    throw std::runtime_error("cannot make a temporary directory in " + base.string() + ": " + std::strerror(errno));
  return tmpl;
}

} // namespace hwsim::hardware
