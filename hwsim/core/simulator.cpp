// The simulator's registry: what modules declare as the netlist is built.
#include "hwsim/core/simulator.hpp"
#include "hwsim/core/module.hpp"

#include <fmt/format.h>

namespace hwsim {

void Simulator::require_not_elaborated(const char* what) const {
  if (elaborated_) throw ElaborationError(fmt::format("cannot {} after elaboration", what));
}

void Simulator::register_signal(Signal& s) {
  require_not_elaborated("add a signal");
  s.index_ = static_cast<std::uint32_t>(signals_.size());
  signals_.push_back(&s);
  updates_.items.push_back(nullptr); // capacity: each signal is queued at most once per delta
}

Process& Simulator::new_process() {
  require_not_elaborated("add a process");
  runnable_.push_back(nullptr);
  running_.push_back(nullptr);
  Process& p = processes_.emplace_back();
  p.index = static_cast<std::uint32_t>(processes_.size() - 1);
  return p;
}

Signal* Simulator::find_signal(const std::string& path) const {
  auto dot = path.find('.');
  const std::string head = path.substr(0, dot);
  for (Module* m : tops_)
    if (m->name() == head) return dot == std::string::npos ? nullptr : m->find_signal(path.substr(dot + 1));
  return nullptr;
}

} // namespace hwsim
