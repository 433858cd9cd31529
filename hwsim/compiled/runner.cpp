// The compiled schedule's clock edges, one at a time: as far as the
// compiled code can take them, with and without tracers (whole untraced
// cycles start in Simulator::run_until).
#include "hwsim/core/clock.hpp"
#include "hwsim/core/simulator.hpp"

namespace hwsim {

bool Simulator::compiled_run(std::uint64_t t_ps) {
  // The clock's edges up to t_ps under the compiled schedule, while it is the
  // one event due and nothing is runnable or pending — none of which the
  // compiled code changes — and no host write waits before a rising edge:
  // the host's writes commit (before a falling edge), and the compiled code
  // runs what the edge or they can change. The clock and the event queue
  // advance as in clock_edge(), and the tracers sample each edge as there.
  // Returns whether it ran an edge.
  if (events_.size() != 1 || n_runnable_ != 0 || static_.any) return false;
  Event& ev = events_.front();
  Clock* const c = ev.p->clock;
  if (c == nullptr || c->stopped_) return false;
  if (!tracers_.empty()) return compiled_run_traced(ev, *c, t_ps);
  // Untraced: the edges, the commits, and the bookkeeping once at the end.
  std::uint64_t* const w = words_.data();
  void* const* const ctx = compiled_.ctx.data();
  std::uint64_t* const clk = c->clk_.cur_;
  const compiled::Fn edge = compiled_.lib.edge;
  const compiled::InputsFn inputs = compiled_.lib.inputs;
  std::uint64_t edges = 0;
  while (ev.time <= t_ps) {
    if (!c->level_) {
      if (updates_.n != 0 || compiled_.hosted_dirty) break; // the generic step takes it
      now_ = ev.time;
      ev.time = c->advance();
      ++edges;
      *clk = 1;
      edge(w, ctx);
      continue;
    }
    now_ = ev.time;
    ev.time = c->advance();
    ++edges;
    *clk = 0;
    const bool queued = updates_.n != 0 && commit_host_writes();
    if (compiled_.hosted_dirty || queued) {
      compiled_.hosted_dirty = 0;
      inputs(w, ctx, queued);
    }
  }
  if (edges == 0) return false;
  ev.seq = seq_ + edges - 1; // as if each edge had taken the next number
  seq_ += edges;
  direct_edges_ += edges;
  deltas_ += edges;
  return true;
}

bool Simulator::compiled_run_traced(Event& ev, Clock& clock, std::uint64_t t_ps) {
  // compiled_run() with tracers: each edge lists what it may have changed and
  // samples, as clock_edge<true>() does.
  Clock* const c = &clock;
  std::uint64_t* const w = words_.data();
  void* const* const ctx = compiled_.ctx.data();
  std::uint64_t* const clk = c->clk_.cur_;
  if (compiled_.traced_lists_dirty) {
    const auto marked = [](const std::vector<Signal*>& from, std::vector<Signal*>& to) {
      to.clear();
      for (Signal* s : from)
        if (s->traced_) to.push_back(s);
    };
    marked(compiled_.edge_writes, compiled_.traced_edge);
    marked(compiled_.input_writes, compiled_.traced_inputs);
    compiled_.seen.resize(signals_.size());
    compiled_.traced_lists_dirty = false;
    compiled_.seen_stale = true;
  }
  // The compiled code does not say which words it changed: of the marked
  // signals it could change, those whose word differs from the one seen at
  // the last sample are listed for the tracers, each once — all of them
  // after a sample it did not make, when both lists' words are seen afresh.
  // Added to what the list holds already (a settle() since the last sample
  // lists its changes as the update phase does), each signal once a sample.
  std::uint64_t* const seen = compiled_.seen.data();
  const auto list = [&](const std::vector<Signal*>& v) {
    for (Signal* s : v) {
      const std::uint64_t now = *s->cur_;
      if (now != seen[s->index_] || compiled_.seen_stale) {
        seen[s->index_] = now;
        list_change(*s);
      }
    }
  };
  const auto refresh = [&] {
    if (!compiled_.seen_stale) return;
    for (const auto* v : {&compiled_.traced_edge, &compiled_.traced_inputs})
      for (Signal* s : *v) seen[s->index_] = *s->cur_;
    compiled_.seen_stale = false;
  };
  // The tracers' sample, which this edge made: the words seen stay fresh.
  const auto sample = [&] {
    sample_tracers();
    compiled_.seen_stale = false;
  };
  bool ran = false;
  while (ev.time <= t_ps) {
    const bool rising = !c->level_;
    if (!rising) queue_hosted();                               // (listed below with the host's other writes)
    else if (updates_.n != 0 || compiled_.hosted_dirty) break; // the generic step takes it
    now_ = ev.time;
    ev.time = c->advance();
    ev.seq = seq_++;
    ++direct_edges_;
    ++deltas_;
    ran = true;
    if (rising) {
      *clk = 1;
      compiled_.lib.edge(w, ctx);
      list(compiled_.traced_edge);
    } else {
      // The clock, the host's marked writes (in neither list), what they reached.
      seen[c->clk_.index_] = 0;
      list_change(c->clk_);
      Signal* const* const items = updates_.items.data();
      for (std::size_t i = 0, n = updates_.n; i < n; ++i) list_change(*items[i]);
      *clk = 0;
      const bool changed = commit_host_writes();
      if (changed) compiled_.lib.inputs(w, ctx, 1);
      if (changed || compiled_.seen_stale) list(compiled_.traced_inputs);
    }
    refresh();
    sample();
  }
  return ran;
}

} // namespace hwsim
