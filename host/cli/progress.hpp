// Progress of a long command on standard error, as a bar with the share
// done and the seconds taken — only when standard error is a terminal, and
// only once the command has taken a second, so pipes, files and quick runs
// see nothing. One helper for render, sweep, claims, report and bench.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace hwsim::host {

class Progress {
public:
  /// Counts its own steps (tick()) out of `total`; 0: unknown, the time
  /// alone is shown.
  explicit Progress(std::string label, std::uint64_t total = 0);
  /// Shows a count kept elsewhere (a render's pixels, from every thread).
  Progress(std::string label, const std::atomic<std::uint64_t>& done, std::uint64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void tick(std::uint64_t n = 1) { own_ += n; }
  /// Ends the display and clears its line (the destructor does too).
  void stop();

private:
  void loop();
  std::string label_;
  std::atomic<std::uint64_t> own_{0};
  const std::atomic<std::uint64_t>& done_;
  std::uint64_t total_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false, shown_ = false;
};

} // namespace hwsim::host
