// Child processes through posix_spawn (hwsim/os/child.hpp).
#include "hwsim/os/child.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

extern char** environ;

namespace hwsim::os {

namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

int exit_status(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : -1; }

} // namespace

Child::Child(const Spawn& s) {
  // Pipes close on exec: the child keeps only the ends dup'ed onto its
  // streams, so a reader here sees the end of a stream when the child exits.
  int pipes[3][2] = {{-1, -1}, {-1, -1}, {-1, -1}};
  const Stream* streams[3] = {&s.in, &s.out, &s.err};
  const auto close_pipes = [&] {
    for (auto& p : pipes) {
      close_fd(p[0]);
      close_fd(p[1]);
    }
  };
  for (int k = 0; k < 3; ++k)
    if (streams[k]->to == Stream::To::pipe && ::pipe2(pipes[k], O_CLOEXEC) != 0) {
      error_ = std::strerror(errno);
      close_pipes();
      return;
    }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  for (int k = 0; k < 3; ++k) {
    const Stream& st = *streams[k];
    switch (st.to) {
    case Stream::To::inherit: break;
    case Stream::To::null:
      posix_spawn_file_actions_addopen(&fa, k, "/dev/null", k == 0 ? O_RDONLY : O_WRONLY, 0);
      break;
    case Stream::To::file:
      posix_spawn_file_actions_addopen(&fa, k, st.path.c_str(), k == 0 ? O_RDONLY : O_WRONLY | O_CREAT | O_TRUNC, 0644);
      break;
    case Stream::To::pipe: posix_spawn_file_actions_adddup2(&fa, pipes[k][k == 0 ? 0 : 1], k); break;
    case Stream::To::out: posix_spawn_file_actions_adddup2(&fa, 1, k); break;
    }
  }
  if (!s.cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, s.cwd.c_str());
  std::vector<char*> argv;
  for (const std::string& a : s.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = s.search_path ? posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ)
                               : posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    error_ = std::strerror(rc);
    close_pipes();
    return;
  }
  pid_ = pid;
  // The child's ends are its own now; this process keeps the others.
  close_fd(pipes[0][0]);
  close_fd(pipes[1][1]);
  close_fd(pipes[2][1]);
  in_ = pipes[0][1];
  out_ = pipes[1][0];
  err_ = pipes[2][0];
}

Child::Child(Child&& o) noexcept
    : pid_(std::exchange(o.pid_, -1)), in_(std::exchange(o.in_, -1)), out_(std::exchange(o.out_, -1)),
      err_(std::exchange(o.err_, -1)), error_(std::move(o.error_)) {}

Child::~Child() {
  close_fd(in_);
  close_fd(out_);
  close_fd(err_);
  int st = 0;
  if (pid_ > 0 && !poll(st)) kill();
}

void Child::close_input() { close_fd(in_); }

std::string Child::read_all(int fd) {
  std::string s;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return s;
    s.append(buf, static_cast<std::size_t>(n));
  }
}

int Child::wait(rusage* usage) {
  if (pid_ <= 0) return -1;
  int st = 0;
  pid_t w;
  while ((w = usage ? ::wait4(pid_, &st, 0, usage) : ::waitpid(pid_, &st, 0)) < 0 && errno == EINTR) {}
  pid_ = -1;
  return w < 0 ? -1 : exit_status(st);
}

bool Child::poll(int& status) {
  if (pid_ <= 0) {
    status = -1;
    return true;
  }
  int st = 0;
  const pid_t w = ::waitpid(pid_, &st, WNOHANG);
  if (w == 0) return false;
  pid_ = -1;
  status = w < 0 ? -1 : exit_status(st);
  return true;
}

void Child::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int st = 0;
  while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {}
  pid_ = -1;
}

} // namespace hwsim::os
