#include "host/cli/step/time_machine.hpp"

namespace hwsim::host::step {

TimeMachine::TimeMachine(Build build, schematics::Values first) : build_(std::move(build)), inst_(build_()) {
  loads_.push_back({0, std::move(first)});
  inst_.top->begin(loads_[0].in);
  applied_ = 1;
}

std::size_t TimeMachine::apply_due(schematics::Bench& s, std::size_t next, const std::function<void()>& on_load) const {
  for (; next < loads_.size() && loads_[next].clock == s.clock().cycles(); ++next) {
    if (on_load) on_load();
    s.begin(loads_[next].in);
  }
  return next;
}

std::vector<const HostLoad*> TimeMachine::step() {
  inst_.top->step_clock();
  std::vector<const HostLoad*> made;
  const std::size_t from = applied_;
  applied_ = apply_due(*inst_.top, applied_);
  for (std::size_t i = from; i < applied_; ++i) made.push_back(&loads_[i]);
  return made;
}

void TimeMachine::loaded(schematics::Values in) {
  const std::uint64_t c = clock();
  std::erase_if(loads_, [&](const HostLoad& l) { return l.clock > c; });
  loads_.push_back({c, std::move(in)});
  applied_ = loads_.size();
}

bool TimeMachine::go_to(std::uint64_t c, bool (*stop)()) {
  bool fresh = false;
  if (c < clock()) {
    inst_ = build_();
    inst_.top->begin(loads_[0].in);
    applied_ = apply_due(*inst_.top, 1);
    fresh = true;
  }
  while (clock() < c && !(stop && stop())) step();
  return fresh;
}

schematics::Instance TimeMachine::replay_fresh(std::uint64_t c, const std::function<void(schematics::Bench&)>& attach,
                                               const std::function<void()>& on_load) const {
  schematics::Instance inst = build_();
  schematics::Bench& s = *inst.top;
  s.begin(loads_[0].in);
  if (attach) attach(s);
  std::size_t next = apply_due(s, 1, on_load);
  while (s.clock().cycles() < c) {
    s.step_clock();
    next = apply_due(s, next, on_load);
  }
  return inst;
}

} // namespace hwsim::host::step
