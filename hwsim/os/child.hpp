// A child process, through posix_spawn: each of its standard streams the
// parent's, /dev/null, a file it writes, or a pipe to this process; its
// working directory. The one way hwsim starts a program: the compiler of the
// compiled schedule, the synthesis tools, the co-simulated harness and the
// benchmark's peers.
#pragma once

#include <string>
#include <sys/resource.h>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace hwsim::os {

/// Where one of the child's standard streams goes.
struct Stream {
  enum class To { inherit, null, file, pipe, out };
  To to = To::inherit;
  std::string path; // To::file: written from its start; as this process names it (opened before the child's chdir)

  static Stream inherit() { return {}; }
  static Stream null() { return {To::null, {}}; }
  static Stream file(std::string p) { return {To::file, std::move(p)}; }
  static Stream pipe() { return {To::pipe, {}}; }
  /// Standard error only: into whatever standard output goes.
  static Stream same_as_out() { return {To::out, {}}; }
};

struct Spawn {
  std::vector<std::string> argv; ///< argv[0]: a path, or (search_path) a name looked up on PATH
  bool search_path = false;
  std::string cwd; ///< empty: this process's
  Stream in, out, err;
};

/// A running (or finished) child. Its pipes' ends here close, and a child
/// still running is killed and reaped, when it goes out of scope.
class Child {
public:
  /// Starts `s`; started() says whether it did, error() why not.
  explicit Child(const Spawn& s);
  ~Child();
  /// Moved, the child is the new Child's (so a function may return one); not copied.
  Child(Child&& o) noexcept;
  Child& operator=(Child&&) = delete;

  bool started() const { return pid_ > 0; }
  /// Its process id while it has not been waited for; else -1.
  pid_t pid() const { return pid_; }
  /// strerror of what kept it from starting; empty when it started.
  const std::string& error() const { return error_; }

  /// This process's ends of the pipes (-1 for a stream that is none).
  int to_child() const { return in_; }
  int from_out() const { return out_; }
  int from_err() const { return err_; }
  /// Closes the pipe to the child's standard input (its end of input).
  void close_input();
  /// Reads the stream's pipe to its end.
  std::string read_all(int fd);

  /// Waits for the exit: its status, or -1 if it did not exit normally (or
  /// never started). `usage`: the child's resource use, if given.
  int wait(rusage* usage = nullptr);
  /// Whether it has exited (then `status` holds wait()'s value), without waiting.
  bool poll(int& status);
  /// Kills it and waits for it.
  void kill();

private:
  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
  std::string error_;
};

} // namespace hwsim::os
