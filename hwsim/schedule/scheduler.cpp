// The scheduler's loops: timed events, delta cycles in three phases, the
// static pass, and clock edges run inline. The compiled schedule's whole
// cycles start here too (run_until); its other edges are in
// hwsim/compiled/runner.cpp.
#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace hwsim {

namespace {

#ifndef NDEBUG
// The process a delta or an edge runs, for the debug build's check of what a
// clocked process declared it reads (detail::ReadAudit).
struct AuditScope {
  explicit AuditScope(const Process& p) {
    detail::read_audit.proc = p.reads_declared ? &p : nullptr;
    detail::read_audit.written.clear();
  }
  ~AuditScope() { detail::read_audit.proc = nullptr; }
  AuditScope(const AuditScope&) = delete;
  AuditScope& operator=(const AuditScope&) = delete;
};
#define HWSIM_AUDIT_SCOPE(p) const AuditScope audit_scope_(p)
#else
#define HWSIM_AUDIT_SCOPE(p) ((void)0)
#endif

} // namespace

#ifndef NDEBUG
void detail::audit_read(const Signal& s) {
  const Process& p = *read_audit.proc;
  const auto& w = read_audit.written;
  if (std::find(w.begin(), w.end(), &s) != w.end())
    throw std::logic_error(fmt::format("{} reads {} after writing it on the same edge (it declares its reads, "
                                       "so it must read each before writing it)",
                                       process_label(p), s.path()));
  if (!std::binary_search(p.read_set.begin(), p.read_set.end(), s.index()))
    throw std::logic_error(
        fmt::format("{} reads {} without declaring it (Process::reads)", process_label(p), s.path()));
}
#endif

bool schedule::StaticPass::run() {
  if (!any) return false;
  std::uint8_t* const mark = pending.data();
  std::uint8_t* const grp = group.data();
  const Call* const c = calls.data();
  const std::size_t n = calls.size(), ng = group.size();
  bool ran = false;
  for (std::size_t g = 0; g < ng; ++g) {
    if (!grp[g]) continue;
    for (std::size_t i = g << 3, end = std::min(i + 8, n); i < end; ++i) {
      if (!mark[i]) continue;
      mark[i] = 0;
      c[i].fn(c[i].obj);
      ran = true;
    }
    grp[g] = 0;
  }
  any = 0;
  return ran;
}

void Simulator::schedule(Process& p, std::uint64_t at_ps) {
  events_.push_back(Event{at_ps < now_ ? now_ : at_ps, seq_++, &p});
  // A lone event (the clock's, most of the time) is a heap already.
  if (events_.size() > 1)
    std::push_heap(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.time != b.time ? a.time > b.time : a.seq > b.seq; });
}

void Simulator::settle() {
  queue_hosted();
  // What changes now is listed for the next sample, but a compiled edge's
  // words seen (seen_) no longer say what the tracers will have seen.
  compiled_.seen_stale = true;
  // With no tracer attached the update phase lists nothing: its own copy.
  if (tracers_.empty()) settle_deltas<false>(0);
  else settle_deltas<true>(0);
}

template <bool Tracing> void Simulator::settle_deltas(unsigned deltas) {
  // Delta cycles for what is not in the static order (the clock, the
  // registers, the host's inputs, loops — everything under
  // Scheduling::delta), then one static pass for what they changed; again
  // while the pass woke delta-scheduled readers. With no static order the
  // pass finds nothing and this is plain delta cycles. `deltas`: the ones
  // this time step has had already (a clock edge run inline).
  for (;;) {
    while (n_runnable_ != 0 || updates_.n != 0) {
      const std::size_t n_changed = delta_step<Tracing>();
      if (++deltas >= delta_limit_) check_delta_limit(n_changed);
    }
    if (!static_.run()) return;
    ++deltas_;
    ++deltas;
    if (n_runnable_ == 0 && updates_.n == 0) return;
    if (deltas >= delta_limit_) check_delta_limit(0);
  }
}

template <bool Tracing> std::size_t Simulator::delta_step() {
  // Evaluate: run every runnable process; writes only queue next values.
  std::swap(runnable_, running_);
  const std::size_t n_run = n_runnable_;
  n_runnable_ = 0;
  Process* const* const running = running_.data();
  for (std::size_t i = 0; i < n_run; ++i) {
    Process* p = running[i];
    p->queued = false;
    HWSIM_AUDIT_SCOPE(*p);
    p->fn(p->obj);
  }

  // Update: commit next values; keep the ones that really changed at the
  // front of the update list for the notify phase. (The runnable list in
  // locals: a committed word is a uint64_t, which may alias the count.)
  const std::size_t n_upd = updates_.n;
  updates_.n = 0;
  Signal** const items = updates_.items.data();
  Process** const runnable = runnable_.data();
  Signal** const dirty = updates_.traced.data();
  const std::uint64_t sample = updates_.sample;
  std::size_t n_next = 0, n_changed = 0, n_dirty = updates_.n_traced;
  for (std::size_t i = 0; i < n_upd; ++i) {
    Signal* s = items[i];
    s->queued_ = false;
    const std::uint64_t next = s->next_, cur = *s->cur_;
    if (next == cur) continue;
    *s->cur_ = next;
    if constexpr (Tracing) {
      if (s->traced_ && s->listed_ != sample) {
        s->listed_ = sample;
        dirty[n_dirty++] = s;
      }
    }
    // Notify: statically scheduled readers become pending for the next
    // static pass; delta-scheduled ones runnable in the next delta;
    // rising-edge processes only on a 0→1 change.
    for (const detail::Wake *w = s->wake_, *end = w + s->n_wake_; w != end; ++w) *w->mark = *w->group = 1;
    *s->any_wake_ = 1;
    Process* const* on = s->on_change_;
    for (std::uint32_t k = 0, n = s->n_on_change_; k < n; ++k) {
      Process* p = on[k];
      if (!p->queued) {
        p->queued = true;
        runnable[n_next++] = p;
      }
    }
    // (Only clocks have rising-edge readers: test the count first.)
    if (s->n_on_rise_ != 0 && !(cur & 1) && (next & 1)) {
      on = s->on_rise_;
      for (std::uint32_t k = 0, n = s->n_on_rise_; k < n; ++k) {
        Process* p = on[k];
        if (!p->queued) {
          p->queued = true;
          runnable[n_next++] = p;
        }
      }
    }
    items[n_changed++] = s;
  }
  n_runnable_ = n_next;
  if constexpr (Tracing) updates_.n_traced = n_dirty;
  ++deltas_;
  return n_changed;
}

void Simulator::check_delta_limit(std::size_t n_changed) {
  if (n_runnable_ == 0 && updates_.n == 0) return;
  // The nets that changed in the last delta (after a static pass: the ones
  // it left queued).
  std::vector<std::string> nets;
  if (n_changed == 0)
    for (std::size_t i = 0; i < updates_.n; ++i) nets.push_back(updates_.items[i]->path());
  for (std::size_t i = 0; i < n_changed; ++i) nets.push_back(updates_.items[i]->path());
  std::sort(nets.begin(), nets.end());
  std::string list;
  for (auto& n : nets) list += (list.empty() ? "" : ", ") + n;
  // Drop the pending processes and their flags, or they stay deaf forever.
  for (std::size_t i = 0; i < n_runnable_; ++i) runnable_[i]->queued = false;
  n_runnable_ = 0;
  for (std::size_t i = 0; i < updates_.n; ++i) updates_.items[i]->queued_ = false;
  updates_.n = 0;
  throw CombinationalLoopError(
      fmt::format("combinational loop: no settling after {} delta cycles at {} ps; still changing: {}", delta_limit_,
                  now_, list),
      std::move(nets));
}

void Signal::committed_slow(std::uint64_t old) {
  if (slow_ == kListOnly) {
    // Traced, read by no delta-scheduled process: no need of the simulator.
    detail::UpdateList& u = *updates_;
    if (u.tracing && listed_ != u.sample) {
      listed_ = u.sample;
      u.traced[u.n_traced++] = this;
    }
    return;
  }
  // With delta-scheduled readers (traced or not).
  Simulator& sim = owner_->sim();
  if (!sim.tracers_.empty()) sim.list_change(*this);
  for (std::uint32_t k = 0; k < n_on_change_; ++k) sim.make_runnable(on_change_[k]);
  if (n_on_rise_ != 0 && !(old & 1) && (*cur_ & 1))
    for (std::uint32_t k = 0; k < n_on_rise_; ++k) sim.make_runnable(on_rise_[k]);
}

void Simulator::sample_tracers() {
  compiled_.seen_stale = true; // (a compiled edge's own sample clears it after)
  for (Tracer* t : tracers_) t->sample(now_);
  // The next sample's list starts empty: a signal listed for an earlier
  // sample is listed again (no flags to clear).
  updates_.n_traced = 0;
  ++updates_.sample;
}

template <bool Tracing> void Simulator::clock_edge(Process& gen) {
  // The clock's event, run inline: what the generic step would do with the
  // clock's process as the one runnable process, without the event queue's
  // round trip and the call. The next edge replaces this one in the queue
  // (with the sequence number the generic step's schedule would take).
  Clock& c = *gen.clock;
  now_ = events_.front().time;
  const std::uint64_t next = c.advance();
  events_.front() = Event{next, seq_++, &gen};
  Signal& clk = c.clk_;
  const std::uint64_t level = c.level_ ? 1 : 0;
  if (!gen.direct_edge || delta_limit_ < 3 || (level && updates_.n != 0)) {
    // The clock's other readers (or the host's writes before a rising
    // edge) need the generic delta: its write queues after the host's, as
    // the process's would. So does a delta limit under 3, which the generic
    // step checks within the clock's and the registers' deltas.
    clk.write(level);
    settle_deltas<Tracing>(0);
  } else {
    // The clock's delta. Its word commits last, after any of the host's
    // writes (before a falling edge, which wakes no process); it wakes only
    // its rising-edge readers, and their delta runs them in the order the
    // generic one would have listed them.
    ++direct_edges_;
    if (updates_.n != 0) delta_step<Tracing>();
    else ++deltas_;
    *clk.cur_ = level;
    if constexpr (Tracing) list_change(clk);
    if (level) {
      for (Process *const *p = clk.on_rise_, *const *end = p + clk.n_on_rise_; p != end; ++p) {
        HWSIM_AUDIT_SCOPE(**p);
        (*p)->fn((*p)->obj);
      }
      // Their delta: commits their two-phase writes (with every output
      // committed at the edge, none; the delta is counted all the same).
      if (updates_.n != 0 || n_runnable_ != 0) delta_step<Tracing>();
      else ++deltas_;
      settle_deltas<Tracing>(2);
    } else {
      settle_deltas<Tracing>(1);
    }
  }
  if constexpr (Tracing) sample_tracers();
}

void Simulator::run_until(std::uint64_t t_ps) {
  // The compiled schedule's usual step, untraced: whole clock cycles while
  // compiled_cycles_ready() (Clock::step() runs one inline, without this
  // call). compiled_run() below takes the rest.
  if (compiled_cycles_ready()) {
    Event& ev = events_.front();
    Clock& c = *ev.p->clock; // (a compiled netlist's one timed process is its running clock)
    while (c.level_ && c.next_rise_ <= t_ps) compiled_cycle(ev, c);
    if (ev.time > t_ps) {
      if (t_ps > now_) now_ = t_ps;
      return;
    }
  }
  const auto later = [](const Event& a, const Event& b) { return a.time != b.time ? a.time > b.time : a.seq > b.seq; };
  while (!events_.empty() && events_.front().time <= t_ps) {
    if (compiled_.lib.edge != nullptr) {
      if (compiled_run(t_ps)) continue;
      queue_hosted();
    }
    // A clock's edge with nothing else due or runnable: inline.
    Process* const first = events_.front().p;
    if (first->clock != nullptr && inline_edges_ && !first->clock->stopped_ && events_.size() == 1 &&
        n_runnable_ == 0) {
      if (tracers_.empty()) clock_edge<false>(*first);
      else clock_edge<true>(*first);
      continue;
    }
    now_ = events_.front().time;
    // Every event due now becomes runnable in the first delta of this step.
    while (!events_.empty() && events_.front().time == now_) {
      if (events_.size() > 1) std::pop_heap(events_.begin(), events_.end(), later);
      make_runnable(events_.back().p);
      events_.pop_back();
    }
    settle();
    if (!tracers_.empty()) sample_tracers();
  }
  if (t_ps > now_) now_ = t_ps;
}

} // namespace hwsim
