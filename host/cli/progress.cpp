#include "host/cli/progress.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <iostream>
#include <unistd.h>

namespace hwsim::host {

Progress::Progress(std::string label, std::uint64_t total) : Progress(std::move(label), own_, total) {}

Progress::Progress(std::string label, const std::atomic<std::uint64_t>& done, std::uint64_t total)
    : label_(std::move(label)), done_(done), total_(total) {
  if (isatty(STDERR_FILENO)) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() { stop(); }

void Progress::stop() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (shown_) std::cerr << "\r" << std::string(72, ' ') << "\r" << std::flush;
  shown_ = false;
}

void Progress::loop() {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  while (!cv_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; })) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s < 1) continue;
    std::string line;
    if (total_ > 0) {
      const double f = std::min(1.0, static_cast<double>(done_.load()) / static_cast<double>(total_));
      const int bar = static_cast<int>(f * 30);
      line = fmt::format("\r{} [{}{}] {:3.0f}% {:.1f} s", label_, std::string(bar, '#'), std::string(30 - bar, '.'),
                         100 * f, s);
    } else {
      line = fmt::format("\r{} … {:.1f} s", label_, s);
    }
    std::cerr << line << std::flush;
    shown_ = true;
  }
}

} // namespace hwsim::host
