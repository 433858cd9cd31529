// hwsim/os/child: the one way hwsim starts a program. Each stream where the
// spawn says, the exit status, the working directory, a program that cannot
// start, and a child left running killed with its Child.
#include "hwsim/os/child.hpp"

#include <doctest/doctest.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <utility>

using hwsim::os::Child;
using hwsim::os::Spawn;
using hwsim::os::Stream;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::filesystem::path scratch(const char* name) {
  const auto d = std::filesystem::path(HWSIM_TEST_OUT) / "child" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

} // namespace

TEST_CASE("a child's standard output and error reach this process through pipes, with its exit status") {
  Child started({{"/bin/sh", "-c", "printf out; printf err >&2; exit 3"},
                 false,
                 {},
                 Stream::inherit(),
                 Stream::pipe(),
                 Stream::pipe()});
  const pid_t pid = started.pid();
  Child c(std::move(started)); // the child and its pipes move with it
  CHECK(started.pid() == -1);
  CHECK(started.from_out() == -1);
  REQUIRE(c.started());
  CHECK(c.pid() == pid);
  CHECK(c.error().empty());
  CHECK(c.read_all(c.from_out()) == "out");
  CHECK(c.read_all(c.from_err()) == "err");
  CHECK(c.wait() == 3);
}

TEST_CASE("a child's input is a pipe this process writes and closes; its output a file, errors after it") {
  const auto d = scratch("pipe-in");
  // clang-format off
  Child c({{"sh", "-c", "cat; echo done >&2"}, true, d.string(), Stream::pipe(), Stream::file((d / "log").string()),
           Stream::same_as_out()});
  // clang-format on
  REQUIRE(c.started());
  CHECK(c.from_out() == -1);
  const std::string text = "words\n";
  CHECK(write(c.to_child(), text.data(), text.size()) == static_cast<ssize_t>(text.size()));
  c.close_input();
  CHECK(c.wait() == 0);
  CHECK(slurp(d / "log") == "words\ndone\n");
}

TEST_CASE("a child started in a directory runs there; /dev/null gives it an empty input") {
  const auto d = scratch("cwd");
  Child c({{"sh", "-c", "pwd; wc -c"}, true, d.string(), Stream::null(), Stream::pipe(), Stream::inherit()});
  REQUIRE(c.started());
  const std::string out = c.read_all(c.from_out());
  CHECK(out.substr(0, out.find('\n')) == std::filesystem::canonical(d).string());
  CHECK(out.substr(out.find('\n') + 1).find('0') != std::string::npos);
  CHECK(c.wait() == 0);
}

TEST_CASE("a program that is not there does not start, and says why") {
  Child c({{"/nonexistent/hwsim-no-such-program"}, false, {}, Stream::inherit(), Stream::pipe(), Stream::pipe()});
  CHECK_FALSE(c.started());
  CHECK(c.error() == "No such file or directory");
  CHECK(c.from_out() == -1);
  CHECK(c.wait() == -1);
  int st = 0;
  CHECK(c.poll(st));
  CHECK(st == -1);
}

TEST_CASE("a child still running is killed: by kill(), and when its Child goes out of scope") {
  pid_t pid = -1;
  {
    Child c({{"sleep", "30"}, true, {}, Stream::null(), Stream::pipe(), Stream::inherit()});
    REQUIRE(c.started());
    pid = c.pid();
    int st = 0;
    CHECK_FALSE(c.poll(st));
    CHECK(::kill(pid, 0) == 0); // running
  }
  // Killed and reaped: no such process any more.
  errno = 0;
  CHECK(::kill(pid, 0) == -1);
  CHECK(errno == ESRCH);

  Child k({{"sleep", "30"}, true, {}, Stream::null(), Stream::inherit(), Stream::inherit()});
  REQUIRE(k.started());
  pid = k.pid();
  k.kill();
  CHECK(k.pid() == -1);
  errno = 0;
  CHECK(::kill(pid, 0) == -1);
  CHECK(errno == ESRCH);
  CHECK(k.wait() == -1); // reaped already: nothing left to wait for
}
