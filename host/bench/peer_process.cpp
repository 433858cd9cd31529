// `hwsim bench`'s peers as child processes: spawned with their output
// captured and timed from outside, their result line parsed.
#include "host/bench/bench_rows.hpp"

#include <chrono>
#include <cstring>
#include <map>
#include <spawn.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hwsim::host::bench {

Spawned spawn(const std::vector<std::string>& argv) {
  Spawned r;
  int out[2], err[2];
  if (pipe(out) != 0) return r;
  if (pipe(err) != 0) {
    close(out[0]);
    close(out[1]);
    return r;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, out[1], 1);
  posix_spawn_file_actions_adddup2(&fa, err[1], 2);
  posix_spawn_file_actions_addclose(&fa, out[0]);
  posix_spawn_file_actions_addclose(&fa, err[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto w0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(out[1]);
  close(err[1]);
  if (rc != 0) {
    close(out[0]);
    close(err[0]);
    r.err = std::strerror(rc);
    return r;
  }
  // The outputs are a line or two: read stdout to its end, then stderr.
  char buf[4096];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) r.out.append(buf, static_cast<std::size_t>(n));
  for (ssize_t n; (n = read(err[0], buf, sizeof buf)) > 0;) r.err.append(buf, static_cast<std::size_t>(n));
  close(out[0]);
  close(err[0]);
  int st = 0;
  rusage ru{};
  if (wait4(pid, &st, 0, &ru) == pid && WIFEXITED(st)) r.status = WEXITSTATUS(st);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return r;
}

/// The result line: clocks=N pixels=P hash=H [wall_s=T cpu_s=C].
std::optional<Run> parse_result(const std::string& out) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("clocks=", 0) != 0) continue;
    std::map<std::string, std::string> kv;
    std::istringstream words(line);
    for (std::string w; words >> w;)
      if (auto eq = w.find('='); eq != std::string::npos) kv[w.substr(0, eq)] = w.substr(eq + 1);
    try {
      Run r;
      r.clocks = std::stoull(kv.at("clocks"));
      r.pixels = std::stoull(kv.at("pixels"));
      r.hash = std::stoull(kv.at("hash"), nullptr, 16);
      if (kv.count("wall_s")) r.wall_s = std::stod(kv["wall_s"]);
      if (kv.count("cpu_s")) r.cpu_s = std::stod(kv["cpu_s"]);
      return r;
    } catch (...) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::string first_line(const std::string& s) {
  std::string l = s.substr(0, s.find('\n'));
  return l.empty() ? "no output" : l;
}

} // namespace hwsim::host::bench
