// The temporaries' registry and the signal handler that empties it. Only
// async-signal-safe calls in the handler: atomic loads, unlink, rmdir,
// sigaction, raise.
#include "host/io/cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace hwsim::host::io {

namespace {

constexpr int kSlots = 256;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};

enum : int { kFree = 0, kWriting = 1, kArmed = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  bool folder = false;
  char path[PATH_MAX];
};

Slot g_slots[kSlots];
std::atomic<int> g_holds{0};
std::atomic<int> g_pending{0};

void die_of(int sig) noexcept {
  remove_registered();
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
  // Delivered as soon as the handler returns (the signal is blocked while it
  // runs) or at once outside one: the death the signal would have been.
  raise(sig);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

extern "C" void on_signal(int sig) {
  const int saved = errno;
  if (g_holds.load() > 0) {
    int none = 0;
    g_pending.compare_exchange_strong(none, sig);
    errno = saved;
    return;
  }
  die_of(sig);
  errno = saved;
}

// Takes each signal whose action is still the default (it would end the
// process and leave the temporaries): one the process ignores stays
// ignored, and one the program handles itself (a debugger's Ctrl-C, a test
// runner's) stays its own. Checked at every registration, so a signal set
// back to its default meanwhile is taken again.
void install() {
  for (int sig : kSignals) {
    struct sigaction old {};
    if (sigaction(sig, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    for (int other : kSignals) sigaddset(&sa.sa_mask, other); // one handler at a time
    sigaction(sig, &sa, nullptr);
  }
}

} // namespace

void remove_registered() noexcept {
  for (Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kArmed && !s.folder) unlink(s.path);
  // Folders after the files in them, inner ones before outer ones: a pass
  // removes those already empty, until a pass removes none.
  for (bool progress = true; progress;) {
    progress = false;
    for (Slot& s : g_slots)
      if (s.state.load(std::memory_order_acquire) == kArmed && s.folder && rmdir(s.path) == 0) {
        s.folder = false;
        s.path[0] = '\0';
        progress = true;
      }
  }
}

Cleanup::Cleanup(const std::string& path, bool folder) {
  if (path.size() >= PATH_MAX) throw std::runtime_error(path + ": the path is too long");
  install();
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].folder = folder;
    g_slots[i].state.store(kArmed, std::memory_order_release);
    slot_ = i;
    return;
  }
  throw std::runtime_error("more than 256 temporary files at once");
}

Cleanup& Cleanup::operator=(Cleanup&& o) noexcept {
  if (this != &o) {
    release();
    slot_ = o.slot_;
    o.slot_ = -1;
  }
  return *this;
}

void Cleanup::release() {
  if (slot_ < 0) return;
  g_slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

HoldSignals::HoldSignals() { g_holds.fetch_add(1); }

HoldSignals::~HoldSignals() {
  if (g_holds.fetch_sub(1) != 1) return;
  if (const int sig = g_pending.exchange(0); sig != 0) die_of(sig);
}

} // namespace hwsim::host::io
