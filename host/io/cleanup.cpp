// The temporaries' registry and the signal handler that empties it. Only
// async-signal-safe calls in the handler: atomic loads, unlink, rmdir,
// sigaction, raise.
#include "host/io/cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <mutex>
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
// The handlers the process had before ours, by signal number.
struct sigaction g_previous[NSIG];
std::atomic<int> g_holds{0};
std::atomic<int> g_pending{0};
std::once_flag g_installed;

void die_of(int sig) noexcept {
  remove_registered();
  struct sigaction dfl{};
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

extern "C" void on_signal(int sig, siginfo_t* info, void* context) {
  const int saved = errno;
  const struct sigaction& prev = g_previous[sig];
  if (prev.sa_flags & SA_SIGINFO) {
    if (prev.sa_sigaction) {
      prev.sa_sigaction(sig, info, context);
      errno = saved;
      return;
    }
  } else if (prev.sa_handler != SIG_DFL && prev.sa_handler != SIG_IGN && prev.sa_handler != nullptr) {
    prev.sa_handler(sig); // the program handles this signal itself
    errno = saved;
    return;
  }
  if (g_holds.load() > 0) {
    int none = 0;
    g_pending.compare_exchange_strong(none, sig);
    errno = saved;
    return;
  }
  die_of(sig);
  errno = saved;
}

void install() {
  for (int sig : kSignals) {
    struct sigaction old{};
    if (sigaction(sig, nullptr, &old) != 0) continue;
    if (!(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_IGN) continue; // ignored stays ignored
    g_previous[sig] = old;
    struct sigaction sa{};
    sa.sa_sigaction = on_signal;
    sa.sa_flags = SA_SIGINFO | SA_RESTART;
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
  std::call_once(g_installed, install);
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
