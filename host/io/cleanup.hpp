// What an interrupted command leaves behind: nothing of its own. Every
// temporary an output is written to is registered here, and SIGINT, SIGTERM,
// SIGHUP, SIGPIPE or SIGXFSZ removes them all before the process dies of the
// signal as it would have. A commit (outputs renamed into place together)
// holds such a signal until it is done, so an interrupt leaves the old
// outputs or the whole new set, never a mix.
#pragma once

#include "host/io/scoped.hpp"

#include <string>

namespace hwsim::host::io {

/// A path removed if the process is ended by one of those signals, while
/// registered: a file (unlinked) or a folder (removed if empty, after every
/// file). The registry is a fixed table written before a slot is armed, so
/// the handler reads it without locks or allocation. Registering installs
/// the handler for each of those signals whose action is the default (one
/// the process ignores, or handles itself, is left as it is).
class Cleanup {
public:
  Cleanup() = default;
  /// Throws std::runtime_error if the table is full or the path too long.
  explicit Cleanup(const std::string& path, bool folder = false);
  /// A folder removed with everything below it: a scratch folder another
  /// program fills (a compiler's build), whose files are not known here.
  static Cleanup tree(const std::string& path);
  ~Cleanup() { release(); }
  Cleanup(Cleanup&& o) noexcept : slot_(o.slot_) { o.slot_ = -1; }
  Cleanup& operator=(Cleanup&& o) noexcept;
  Cleanup(const Cleanup&) = delete;
  Cleanup& operator=(const Cleanup&) = delete;

  /// No longer removed on a signal (the path was renamed or removed).
  void release();
  bool armed() const { return slot_ >= 0; }

private:
  Cleanup(const std::string& path, bool folder, bool tree);
  int slot_ = -1;
};

/// While one lives, a signal that would remove the temporaries is held; the
/// last one to go delivers it (temporaries removed, then the default action).
class HoldSignals : io::Scoped {
public:
  HoldSignals();
  ~HoldSignals();
};

/// Removes every registered path now. Async-signal-safe: for a program's own
/// handler of a signal it takes over.
void remove_registered() noexcept;

} // namespace hwsim::host::io
