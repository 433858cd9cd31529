#include "host/cli/step/interrupt.hpp"

#include <csignal>

namespace hwsim::host::step {

namespace {
volatile std::sig_atomic_t flag = 0;
struct sigaction before;
void on_interrupt(int) { flag = 1; }
} // namespace

InterruptScope::InterruptScope() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0; // no SA_RESTART: a read at the prompt returns EINTR
  flag = 0;
  sigaction(SIGINT, &sa, &before);
}

InterruptScope::~InterruptScope() { sigaction(SIGINT, &before, nullptr); }

bool interrupted() { return flag != 0; }
void clear_interrupt() { flag = 0; }

} // namespace hwsim::host::step
