// The temporaries' registry and the signal handler that empties it. Only
// async-signal-safe calls in the handler: atomic loads, unlink, rmdir,
// sigaction, raise, and for a tree open, getdents64, unlinkat, close.
#include "host/io/cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <stdexcept>
#include <sys/syscall.h>
#include <unistd.h>

namespace hwsim::host::io {

namespace {

constexpr int kSlots = 256;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};

enum : int { kFree = 0, kWriting = 1, kArmed = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  bool folder = false;
  bool tree = false;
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

// Empties the folder open as `fd`, folders inside first (to a depth that
// no scratch folder reaches), on stack buffers only. Entries are removed
// while the folder is read, so it is read again from the start until a read
// finds nothing left.
void remove_below(int fd, int depth) noexcept {
  struct Entry {
    std::uint64_t ino;
    std::int64_t off;
    unsigned short reclen;
    unsigned char type;
    char name[1];
  };
  alignas(8) char buf[2048];
  for (int pass = 0; pass < 64; ++pass) {
    if (lseek(fd, 0, SEEK_SET) != 0) return;
    bool any = false;
    for (long n; (n = syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;)
      for (long at = 0; at < n;) {
        const Entry* e = reinterpret_cast<const Entry*>(buf + at);
        at += e->reclen;
        const char* name = e->name;
        if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
        any = true;
        if (e->type != DT_DIR && unlinkat(fd, name, 0) == 0) continue;
        if (depth >= 16) continue;
        const int sub = openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub < 0) continue;
        remove_below(sub, depth + 1);
        close(sub);
        unlinkat(fd, name, AT_REMOVEDIR);
      }
    if (!any) return;
  }
}

// A tree's folder emptied and removed; emptied again if a program still
// writing there added a file meanwhile.
void remove_tree(const char* path) noexcept {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    remove_below(fd, 0);
    close(fd);
    if (rmdir(path) == 0 || errno == ENOENT) return;
  }
}

} // namespace

void remove_registered() noexcept {
  for (Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kArmed && !s.folder) unlink(s.path);
  for (Slot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == kArmed && s.tree) remove_tree(s.path);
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

Cleanup::Cleanup(const std::string& path, bool folder) : Cleanup(path, folder, false) {}

Cleanup Cleanup::tree(const std::string& path) { return Cleanup(path, true, true); }

Cleanup::Cleanup(const std::string& path, bool folder, bool tree) {
  if (path.size() >= PATH_MAX) throw std::runtime_error(path + ": the path is too long");
  install();
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].folder = folder;
    g_slots[i].tree = tree;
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
