// Ctrl-C in an interactive step session: it interrupts what runs (a `run`,
// a long `step`, a replay) and returns to the prompt with the state intact,
// instead of ending the session. A signal handler can only set a flag, so
// the flag is the one piece of global state here; the session polls it.
#pragma once

#include "host/io/scoped.hpp"

namespace hwsim::host::step {

/// While alive, SIGINT sets the flag instead of doing what it did before
/// (ending the process, or the handler that removes temporary files); the
/// handler before is put back at its end. Installed without SA_RESTART, so a
/// Ctrl-C at the prompt also ends the read in progress.
class InterruptScope : io::Scoped {
public:
  InterruptScope();
  ~InterruptScope();
};

/// A Ctrl-C came since the last clear_interrupt().
bool interrupted();
void clear_interrupt();

} // namespace hwsim::host::step
