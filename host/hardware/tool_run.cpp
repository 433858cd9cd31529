// Child processes through posix_spawn: the log file as both output streams,
// the working directory set in the child, polled until it exits or its
// deadline passes.
#include "host/hardware/tool_run.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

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
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ToolRun r;
  if (rc != 0) {
    std::ofstream(log, std::ios::app) << "cannot start " << argv[0] << ": " << std::strerror(rc) << "\n";
    return r;
  }
  // Polled rather than blocked on, so the deadline holds without a signal
  // handler; a tool run lasts seconds, so 20 ms of latency is nothing.
  for (;;) {
    int st = 0;
    const pid_t w = waitpid(pid, &st, WNOHANG);
    if (w == pid) {
      if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
      return r;
    }
    if (w < 0) return r;
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      r.timed_out = true;
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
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
