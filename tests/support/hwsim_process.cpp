#include "tests/support/hwsim_process.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace hwsim::testing {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

namespace {

pid_t spawn(const fs::path& dir, const std::vector<std::string>& args, const fs::path& in) {
  std::vector<std::string> argv_s{HWSIM_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // The child: the default dispositions, whatever the test process set.
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ}) std::signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int i = ::open(in.c_str(), O_RDONLY), o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
              e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (i < 0 || o < 0 || e < 0) ::_exit(126);
    ::dup2(i, 0), ::dup2(o, 1), ::dup2(e, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

} // namespace

pid_t start_hwsim(const fs::path& dir, const std::vector<std::string>& args, const fs::path& input) {
  return spawn(dir, args, input);
}

Exit wait_hwsim(pid_t pid, const fs::path& dir) {
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  Exit x;
  if (WIFEXITED(st)) x.status = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) x.signal = WTERMSIG(st);
  x.out = slurp(dir / "stdout.txt");
  x.err = slurp(dir / "stderr.txt");
  fs::remove(dir / "stdout.txt");
  fs::remove(dir / "stderr.txt");
  return x;
}

Exit run_hwsim(const fs::path& dir, const std::vector<std::string>& args, const std::string& input) {
  fs::path in = "/dev/null";
  if (!input.empty()) {
    in = dir / "stdin.txt";
    spit(in, input);
  }
  Exit x = wait_hwsim(spawn(dir, args, in), dir);
  if (!input.empty()) fs::remove(in);
  return x;
}

fs::path test_dir(const std::string& suite, const std::string& test) {
  const fs::path dir = fs::path(HWSIM_TEST_OUT) / suite / test;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

namespace {
Exit shell(const fs::path& dir, const std::string& args, const std::string& input, const std::string& prefix) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt", in = dir / "stdin.txt";
  std::string cmd =
      prefix + quoted(HWSIM_BINARY) + " " + args + " >" + quoted(out.string()) + " 2>" + quoted(err.string());
  if (!input.empty()) {
    spit(in, input);
    cmd += " <" + quoted(in.string());
  } else {
    cmd += " </dev/null";
  }
  const int rc = std::system(cmd.c_str());
  if (rc == -1) throw std::runtime_error("cannot run the shell for: " + cmd);
  Exit x;
  if (WIFEXITED(rc)) x.status = WEXITSTATUS(rc);
  if (WIFSIGNALED(rc)) x.signal = WTERMSIG(rc);
  x.out = slurp(out);
  x.err = slurp(err);
  return x;
}
} // namespace

Exit hwsim_shell(const fs::path& dir, const std::string& args, const std::string& input) {
  return shell(dir, args, input, "");
}

Exit hwsim_shell_in(const fs::path& dir, const std::string& args, const std::string& env) {
  return shell(dir, args, "", "cd " + quoted(dir.string()) + " && " + env + (env.empty() ? "" : " "));
}

std::vector<std::string> files_below(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory()) v.push_back(e.path().lexically_relative(dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

bool has_temporary(const fs::path& dir) {
  for (const auto& name : files_below(dir))
    if (name.find(".tmp") != std::string::npos || name.find(".old-") != std::string::npos) return true;
  return false;
}

} // namespace hwsim::testing
