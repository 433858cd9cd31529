// The tracers' side of the simulator: which signals they watch, and the
// list of committed changes each sample hands them (the sample itself is
// the scheduler's, schedule/scheduler.cpp).
#include "hwsim/core/simulator.hpp"

#include <algorithm>

namespace hwsim {

void Simulator::add_tracer(Tracer& t) {
  tracers_.push_back(&t);
  compiled_.seen_stale = true;
  updates_.tracing = true;
}

void Simulator::mark_traced(const Signal& s) {
  Signal& m = const_cast<Signal&>(s);
  m.traced_ = true;
  compiled_.traced_lists_dirty = true;
  if (m.direct_ && m.slow_ == 0) m.slow_ = Signal::kListOnly;
  if (updates_.traced.size() < signals_.size()) updates_.traced.resize(signals_.size(), nullptr);
}

void Simulator::remove_tracer(Tracer& t) {
  tracers_.erase(std::remove(tracers_.begin(), tracers_.end(), &t), tracers_.end());
  if (tracers_.empty()) {
    updates_.tracing = false;
    updates_.n_traced = 0;
    ++updates_.sample;
  }
}

} // namespace hwsim
