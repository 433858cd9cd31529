#include "host/cli/step/time_machine.hpp"

#include <algorithm>

namespace hwsim::host::step {

TimeMachine::TimeMachine(Build build, schematics::Values first, std::uint64_t every, std::size_t keep)
    : build_(std::move(build)), inst_(build_()), every_(std::max<std::uint64_t>(every, 1)),
      keep_(std::max<std::size_t>(keep, 2)) {
  loads_.push_back({0, std::move(first)});
  inst_.top->begin(loads_[0].in);
  applied_ = 1;
  mark();
}

std::size_t TimeMachine::apply_due(schematics::Bench& s, std::size_t next, const std::function<void()>& on_load) const {
  for (; next < loads_.size() && loads_[next].clock == s.clock().cycles(); ++next) {
    if (on_load) on_load();
    s.begin(loads_[next].in);
  }
  return next;
}

// A snapshot here, unless one is already kept for this clock or a later one
// (a history gone back over keeps its own). Past `keep_`, the ones off the
// doubled interval go (never clock 0's).
void TimeMachine::mark() {
  if (!marks_.empty() && marks_.back().clock >= clock()) return;
  marks_.push_back({clock(), applied_, inst_.top->save()});
  while (marks_.size() > keep_) {
    every_ *= 2;
    std::erase_if(marks_, [&](const Mark& m) { return m.clock != 0 && m.clock % every_ != 0; });
  }
}

std::vector<const HostLoad*> TimeMachine::step() {
  inst_.top->step_clock();
  std::vector<const HostLoad*> made;
  const std::size_t from = applied_;
  applied_ = apply_due(*inst_.top, applied_);
  for (std::size_t i = from; i < applied_; ++i) made.push_back(&loads_[i]);
  if (clock() % every_ == 0) mark();
  return made;
}

void TimeMachine::loaded(schematics::Values in) {
  const std::uint64_t c = clock();
  std::erase_if(loads_, [&](const HostLoad& l) { return l.clock > c; });
  std::erase_if(marks_, [&](const Mark& m) { return m.clock > c; });
  loads_.push_back({c, std::move(in)});
  applied_ = loads_.size();
}

void TimeMachine::go_to(std::uint64_t c, bool (*stop)(), bool jump) {
  // The last snapshot at or before c (clock 0's is always kept): back, or
  // forward over a history gone back over when it is ahead of where the
  // session is. The loads recorded at its clock after it was taken are
  // made again.
  auto m =
      std::upper_bound(marks_.begin(), marks_.end(), c, [](std::uint64_t at, const Mark& k) { return at < k.clock; });
  --m;
  if (c < clock() || (jump && m->clock > clock())) {
    inst_.top->restore(m->saved, loads_[m->applied - 1].in);
    applied_ = apply_due(*inst_.top, m->applied);
  }
  while (clock() < c && !(stop && stop())) step();
}

std::vector<std::uint64_t> TimeMachine::snapshot_clocks() const {
  std::vector<std::uint64_t> out;
  for (const Mark& m : marks_) out.push_back(m.clock);
  return out;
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
