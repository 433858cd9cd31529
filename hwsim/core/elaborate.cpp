// Elaboration: the netlist's checks, its words in one array, the static
// order and the sensitivity flattened for the scheduler.
#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"
#include "hwsim/schedule/levelise.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace hwsim {

namespace {

void collect(Module& m, std::vector<Module*>& out) {
  out.push_back(&m);
  for (Module* c : m.children()) collect(*c, out);
}

} // namespace

void Simulator::elaborate() {
  require_not_elaborated("elaborate");
  std::vector<std::string> problems;

  std::vector<Module*> modules;
  for (Module* t : tops_) collect(*t, modules);

  // Inputs: bound, and to a signal of the expected format.
  std::map<const Signal*, std::string> first_reader;
  for (Module* m : modules) {
    for (In* in : m->inputs()) {
      if (!in->bound()) {
        problems.push_back(fmt::format("{}: input is not bound", in->path()));
        continue;
      }
      if (!in->any_format() && !(in->signal().format() == in->expected()))
        problems.push_back(fmt::format("{}: expects {} but is bound to {} ({})", in->path(), in->expected().str(),
                                       in->signal().path(), in->signal().format().str()));
      first_reader.emplace(&in->signal(), in->path());
    }
  }

  // Drivers: exactly one per signal that anything reads.
  std::map<const Signal*, const Process*> driver;
  for (const Process& p : processes_) {
    for (Signal* s : p.outputs) {
      if (s->external()) {
        problems.push_back(fmt::format("{}: driven both from outside and by {}", s->path(), process_label(p)));
        continue;
      }
      auto [it, fresh] = driver.emplace(s, &p);
      if (!fresh && it->second != &p)
        problems.push_back(
            fmt::format("{}: driven by both {} and {}", s->path(), process_label(*it->second), process_label(p)));
    }
  }
  for (auto& [sig, reader] : first_reader)
    if (!sig->external() && !driver.count(sig))
      problems.push_back(fmt::format("{}: read by {} but has no driver", sig->path(), reader));

  if (!problems.empty()) {
    std::string msg =
        fmt::format("elaboration failed ({} problem{}):", problems.size(), problems.size() == 1 ? "" : "s");
    for (auto& p : problems) msg += "\n  " + p;
    throw ElaborationError(msg);
  }

  // Every signal's word into one contiguous array, and every input pointed
  // at its signal's word there: the words a clock reads share a few lines.
  words_.assign(signals_.size(), 0);
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    words_[i] = *signals_[i]->cur_;
    signals_[i]->cur_ = &words_[i];
  }
  for (Module* m : modules)
    for (In* in : m->inputs()) in->word_ = in->sig_->cur_;

  if (levelised()) levelise();
  lay_out_calls();
  for (Process& p : processes_) {
    p.read_set.clear();
    for (const In* in : p.read_in) p.read_set.push_back(in->signal().index_);
    for (const Signal* s : p.read_sig) p.read_set.push_back(s->index_);
    std::sort(p.read_set.begin(), p.read_set.end());
  }

  flatten_sensitivity();
  use_direct_calls();
  events_.reserve(64);
  updates_.traced.resize(signals_.size(), nullptr);
  if (scheduling_ == Scheduling::compiled) compile_schedule();
  elaborated_ = true;

  // Initialisation: every combinational and timed process runs once, in
  // declaration order (deterministic; the static ones in their order), then
  // the netlist settles.
  for (Process& p : processes_) {
    if (p.static_pos != Process::kNotStatic) static_.mark(p.static_pos);
    else if (p.kind != ProcessKind::clocked) make_runnable(&p);
  }
  settle();
}

void Simulator::flatten_sensitivity() {
  // Sensitivity into contiguous arrays: per signal, its
  // delta-scheduled change readers, then its rising-edge readers; and the
  // static order's positions of its statically scheduled readers.
  std::vector<std::vector<Process*>> change(signals_.size()), rise(signals_.size());
  std::vector<std::vector<detail::Wake>> wake(signals_.size());
  const auto reads = [&](std::uint32_t sig, Process& p) {
    if (p.static_pos != Process::kNotStatic)
      wake[sig].push_back({&static_.pending[p.static_pos], &static_.group[p.static_pos >> 3]});
    else change[sig].push_back(&p);
  };
  for (Process& p : processes_) {
    for (const In* in : p.sens_in) reads(in->signal().index_, p);
    for (const Signal* s : p.sens_sig) reads(s->index_, p);
    for (const In* in : p.rise_in) rise[in->signal().index_].push_back(&p);
    for (const Signal* s : p.rise_sig) rise[s->index_].push_back(&p);
  }
  schedule::EdgePlan plan;
  if (levelised() && edge_commits_) plan = schedule::plan_edge_commits(processes_, signals_.size(), change, rise);
  stats_.edge_commits_off = std::move(plan.off);
  const std::vector<Signal*>& at_edge = plan.at_edge;
  std::size_t total = 0, total_wake = 0;
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    total += change[i].size() + rise[i].size();
    total_wake += wake[i].size();
  }
  sens_storage_.clear();
  sens_storage_.reserve(total);
  static_.wake_storage.clear();
  static_.wake_storage.reserve(total_wake);
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    Signal* s = signals_[i];
    s->on_change_ = sens_storage_.data() + sens_storage_.size();
    s->n_on_change_ = static_cast<std::uint32_t>(change[i].size());
    sens_storage_.insert(sens_storage_.end(), change[i].begin(), change[i].end());
    s->on_rise_ = sens_storage_.data() + sens_storage_.size();
    s->n_on_rise_ = static_cast<std::uint32_t>(rise[i].size());
    sens_storage_.insert(sens_storage_.end(), rise[i].begin(), rise[i].end());
    s->wake_ = static_.wake_storage.data() + static_.wake_storage.size();
    s->n_wake_ = static_cast<std::uint32_t>(wake[i].size());
    s->any_wake_ = wake[i].empty() ? &static_.scratch : &static_.any;
    static_.wake_storage.insert(static_.wake_storage.end(), wake[i].begin(), wake[i].end());
  }
  // A statically driven signal commits as it is written; what the commit
  // cannot do inline (wake a delta-scheduled reader, list a change for the
  // tracers) takes the slow path.
  for (const Process& p : processes_)
    if (p.static_pos != Process::kNotStatic)
      for (Signal* s : p.outputs) {
        s->direct_ = true;
        s->slow_ = s->n_on_change_ != 0 || s->n_on_rise_ != 0 ? Signal::kCall : s->traced_ ? Signal::kListOnly : 0;
      }
  // A clocked output no later process of its edge reads commits as written
  // too; none of its readers is delta-scheduled.
  for (Signal* s : at_edge) {
    s->direct_ = true;
    s->slow_ = s->traced_ ? Signal::kListOnly : 0;
  }
  // A clock's edge can skip its delta when nothing but rising-edge
  // processes reads the clock, each once (the runnable list would have held
  // each once, in this order).
  for (Process& p : processes_) {
    if (p.clock == nullptr) continue;
    const Signal& clk = p.clock->signal();
    bool once = true;
    for (std::uint32_t i = 0; i < clk.n_on_rise_ && once; ++i)
      for (std::uint32_t j = 0; j < i && once; ++j) once = clk.on_rise_[i] != clk.on_rise_[j];
    p.direct_edge = once && clk.n_on_change_ == 0 && clk.n_wake_ == 0 && !clk.direct_;
    if (p.clock->stopped_) continue;
    auto& c = stats_.clocks.emplace_back(
        ScheduleStats::ClockEdges{clk.path(), clk.n_on_rise_, inline_edges_ && p.direct_edge});
    for (std::uint32_t i = 0; i < clk.n_on_rise_; ++i)
      for (const Signal* s : clk.on_rise_[i]->outputs) ++(s->direct_ ? c.edge_committed : c.two_phase);
  }
}

// The static order (schedule/levelise.cpp) as the pass runs it: each
// process's position, its call, and its pending flags.
void Simulator::levelise() {
  schedule::StaticOrder o = schedule::levelise(processes_, signals_.size());
  static_.calls.clear();
  for (Process* p : o.order) {
    p->static_pos = static_cast<std::uint32_t>(static_.calls.size());
    static_.calls.push_back({p->fn, p->obj});
  }
  static_.pending.assign(o.order.size(), 0);
  static_.group.assign((o.order.size() + 7) / 8, 0);
  stats_.static_processes = o.order.size();
  stats_.delta_processes = processes_.size() - o.order.size();
  stats_.levels = o.levels;
  stats_.in_loops = std::move(o.in_loops);
}

// The cells' calls as the interpreter runs them (detail::call_thunk): one
// frame each, side by side in one array in the order they run — the static
// order, then the rest in declaration order — so a pass reads its calls'
// words one after another.
void Simulator::lay_out_calls() {
  std::vector<Process*> order(static_.calls.size());
  for (Process& p : processes_)
    if (p.static_pos != Process::kNotStatic) order[p.static_pos] = &p;
  for (Process& p : processes_)
    if (p.call != nullptr && p.static_pos == Process::kNotStatic) order.push_back(&p);
  std::size_t slots = 0, scratch = 0;
  for (const Process* p : order)
    if (p->call != nullptr) {
      slots += detail::slot_words + p->call->in.size() + p->call->out.size();
      scratch += p->call->in.size() + p->call->out.size();
    }
  frames_.assign(slots, nullptr);
  call_scratch_.assign(scratch, 0);
  std::size_t at = 0, sc = 0;
  for (Process* p : order) {
    const CellCall* c = p->call;
    if (c == nullptr) continue;
    void** const f = frames_.data() + at;
    f[detail::slot_op] = const_cast<void*>(c->cell->op);
    f[detail::slot_state] = c->state;
    f[detail::slot_scratch] = call_scratch_.data() + sc;
    f[detail::slot_counts] = reinterpret_cast<void*>(static_cast<std::uintptr_t>(c->in.size()) |
                                                     static_cast<std::uintptr_t>(c->out.size()) << 32);
    void** w = f + detail::slot_words;
    for (const Wire& in : c->in) *w++ = in.signal().cur_;
    for (Signal* out : c->out) *w++ = out;
    at = static_cast<std::size_t>(w - frames_.data());
    sc += c->in.size() + c->out.size();
    p->obj = f;
    if (p->static_pos != Process::kNotStatic) static_.calls[p->static_pos].obj = f;
  }
}

// A call whose outputs all commit as written runs the process that writes
// them so (detail::call_thunk's Commit::direct), here and in the static
// pass; one whose outputs all commit in the update phase (none direct; a
// call's output is never a hosted input, which nothing drives) the one
// that queues them (Commit::queued).
void Simulator::use_direct_calls() {
  for (Process& p : processes_) {
    if (p.direct_fn == nullptr) continue;
    bool direct = true, queued = true;
    for (const Signal* s : p.outputs) {
      direct = direct && s->direct_;
      queued = queued && !s->direct_ && !s->hosted_;
    }
    if (direct) p.fn = p.direct_fn;
    else if (queued) p.fn = p.queued_fn;
    else continue;
    if (p.static_pos != Process::kNotStatic) static_.calls[p.static_pos].fn = p.fn;
  }
}

} // namespace hwsim
