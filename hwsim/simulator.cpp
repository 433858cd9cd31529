// Scheduler, elaboration checks and the hierarchy bookkeeping behind them.
#include "hwsim/simulator.hpp"
#include "hwsim/module.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace hwsim {

// ---- hierarchy ----------------------------------------------------------

Module::Module(Simulator& sim, std::string name) : sim_(&sim), name_(std::move(name)) {
  sim.require_not_elaborated("add a module");
  sim.register_top(*this);
}

Module::Module(Module& parent, std::string name)
    : sim_(parent.sim_), parent_(&parent), name_(std::move(name)) {
  sim_->require_not_elaborated("add a module");
  parent.children_.push_back(this);
}

void Module::adopt(Module& child, std::string name) {
  sim_->require_not_elaborated("adopt a module");
  if (child.sim_ != sim_ || child.parent_ != nullptr)
    throw std::invalid_argument(fmt::format("{}: cannot adopt {}: not a top-level module of this simulator", path(),
                                            child.path()));
  for (const Module* m = this; m != nullptr; m = m->parent_)
    if (m == &child) throw std::invalid_argument(fmt::format("{}: cannot adopt its own ancestor", path()));
  auto& tops = sim_->tops_;
  tops.erase(std::remove(tops.begin(), tops.end(), &child), tops.end());
  child.parent_ = this;
  child.name_ = std::move(name);
  children_.push_back(&child);
}

std::string Module::path() const { return parent_ ? parent_->path() + "." + name_ : name_; }

Signal* Module::find_signal(const std::string& rel) const {
  auto dot = rel.find('.');
  if (dot == std::string::npos) {
    for (Signal* s : signals_)
      if (s->name() == rel) return s;
    return nullptr;
  }
  const std::string head = rel.substr(0, dot);
  for (Module* c : children_)
    if (c->name() == head) return c->find_signal(rel.substr(dot + 1));
  return nullptr;
}

Process& Module::add_process(void (*fn)(void*), void* obj, std::string name, ProcessKind kind) {
  Process& p = sim_->new_process();
  p.fn = fn;
  p.obj = obj;
  p.owner = this;
  p.name = std::move(name);
  p.kind = kind;
  return p;
}

Signal::Signal(Module& owner, std::string name, Format format, std::uint64_t init)
    : cur_(init & format.mask()), next_(init & format.mask()), mask_(format.mask()),
      updates_(&owner.sim().updates_), signed_(format.is_signed),
      sext_(static_cast<std::uint8_t>(format.is_signed && format.width < 64 ? 64 - format.width : 0)),
      format_(format), owner_(&owner), name_(std::move(name)) {
  format.validate();
  owner.signals_.push_back(this);
  owner.sim().register_signal(*this);
}

std::string Signal::path() const { return owner_->path() + "." + name_; }

In::In(Module& owner, std::string name, Format expect)
    : owner_(&owner), name_(std::move(name)), expect_(expect) {
  owner.inputs_.push_back(this);
}

In::In(Module& owner, std::string name, AnyFormat)
    : owner_(&owner), name_(std::move(name)), any_(true) {
  owner.inputs_.push_back(this);
}

std::string In::path() const { return owner_->path() + "." + name_; }

// ---- registry -----------------------------------------------------------

void Simulator::require_not_elaborated(const char* what) const {
  if (elaborated_)
    throw ElaborationError(fmt::format("cannot {} after elaboration", what));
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
  return processes_.emplace_back();
}

Signal* Simulator::find_signal(const std::string& path) const {
  auto dot = path.find('.');
  const std::string head = path.substr(0, dot);
  for (Module* m : tops_)
    if (m->name() == head) return dot == std::string::npos ? nullptr : m->find_signal(path.substr(dot + 1));
  return nullptr;
}

void Simulator::add_tracer(Tracer& t) { tracers_.push_back(&t); }

void Simulator::mark_traced(const Signal& s) {
  Signal& m = const_cast<Signal&>(s);
  m.trace_ |= Signal::kTraced;
  if (trace_dirty_.size() < signals_.size()) trace_dirty_.resize(signals_.size(), nullptr);
}

void Simulator::remove_tracer(Tracer& t) {
  tracers_.erase(std::remove(tracers_.begin(), tracers_.end(), &t), tracers_.end());
  if (tracers_.empty()) {
    for (std::size_t k = 0; k < n_dirty_; ++k) trace_dirty_[k]->trace_ &= ~Signal::kDirty;
    n_dirty_ = 0;
  }
}

// ---- elaboration --------------------------------------------------------

namespace {

void collect(Module& m, std::vector<Module*>& out) {
  out.push_back(&m);
  for (Module* c : m.children()) collect(*c, out);
}

std::string process_label(const Process& p) { return fmt::format("{} (process {})", p.owner->path(), p.name); }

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
        problems.push_back(fmt::format("{}: expects {} but is bound to {} ({})", in->path(),
                                       in->expected().str(), in->signal().path(),
                                       in->signal().format().str()));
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
        problems.push_back(fmt::format("{}: driven by both {} and {}", s->path(),
                                       process_label(*it->second), process_label(p)));
    }
  }
  for (auto& [sig, reader] : first_reader)
    if (!sig->external() && !driver.count(sig))
      problems.push_back(fmt::format("{}: read by {} but has no driver", sig->path(), reader));

  if (!problems.empty()) {
    std::string msg = fmt::format("elaboration failed ({} problem{}):", problems.size(),
                                  problems.size() == 1 ? "" : "s");
    for (auto& p : problems) msg += "\n  " + p;
    throw ElaborationError(msg);
  }

  // Flatten sensitivity into one contiguous array: per signal, its
  // change-sensitive processes then its rising-edge ones.
  std::vector<std::vector<Process*>> change(signals_.size()), rise(signals_.size());
  for (Process& p : processes_) {
    for (const In* in : p.sens_in) change[in->signal().index_].push_back(&p);
    for (const Signal* s : p.sens_sig) change[s->index_].push_back(&p);
    for (const In* in : p.rise_in) rise[in->signal().index_].push_back(&p);
    for (const Signal* s : p.rise_sig) rise[s->index_].push_back(&p);
  }
  std::size_t total = 0;
  for (std::size_t i = 0; i < signals_.size(); ++i) total += change[i].size() + rise[i].size();
  sens_storage_.clear();
  sens_storage_.reserve(total);
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    Signal* s = signals_[i];
    s->on_change_ = sens_storage_.data() + sens_storage_.size();
    s->n_on_change_ = static_cast<std::uint32_t>(change[i].size());
    sens_storage_.insert(sens_storage_.end(), change[i].begin(), change[i].end());
    s->on_rise_ = sens_storage_.data() + sens_storage_.size();
    s->n_on_rise_ = static_cast<std::uint32_t>(rise[i].size());
    sens_storage_.insert(sens_storage_.end(), rise[i].begin(), rise[i].end());
  }
  events_.reserve(64);
  trace_dirty_.resize(signals_.size(), nullptr);
  elaborated_ = true;

  // Initialisation: every combinational and timed process runs once, in
  // declaration order (deterministic), then the netlist settles.
  for (Process& p : processes_)
    if (p.kind != ProcessKind::clocked) make_runnable(&p);
  settle();
}

// ---- scheduler ----------------------------------------------------------

void Simulator::schedule(Process& p, std::uint64_t at_ps) {
  events_.push_back(Event{at_ps < now_ ? now_ : at_ps, seq_++, &p});
  // A lone event (the clock's, most of the time) is a heap already.
  if (events_.size() > 1)
    std::push_heap(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.time != b.time ? a.time > b.time : a.seq > b.seq; });
}

void Simulator::settle() {
  // With no tracer attached the update phase lists nothing: its own copy.
  if (tracers_.empty()) settle_deltas<false>();
  else settle_deltas<true>();
}

template <bool Tracing> void Simulator::settle_deltas() {
  unsigned deltas = 0;
  while (n_runnable_ != 0 || updates_.n != 0) {
    // Evaluate: run every runnable process; writes only queue next values.
    std::swap(runnable_, running_);
    const std::size_t n_run = n_runnable_;
    n_runnable_ = 0;
    Process* const* const running = running_.data();
    for (std::size_t i = 0; i < n_run; ++i) {
      Process* p = running[i];
      p->queued = false;
      p->fn(p->obj);
    }

    // Update: commit next values; keep the ones that really changed at the
    // front of the update list for the notify phase. (The runnable list in
    // locals: a committed word is a uint64_t, which may alias the count.)
    const std::size_t n_upd = updates_.n;
    updates_.n = 0;
    Signal** const items = updates_.items.data();
    Process** const runnable = runnable_.data();
    Signal** const dirty = trace_dirty_.data();
    std::size_t n_next = 0, n_changed = 0, n_dirty = n_dirty_;
    for (std::size_t i = 0; i < n_upd; ++i) {
      Signal* s = items[i];
      s->queued_ = false;
      const std::uint64_t next = s->next_, cur = s->cur_;
      if (next == cur) continue;
      s->cur_ = next;
      if constexpr (Tracing) {
        if (s->trace_ == Signal::kTraced) {
          s->trace_ = Signal::kTraced | Signal::kDirty;
          dirty[n_dirty++] = s;
        }
      }
      // Notify: processes sensitive to the change become runnable in the
      // next delta; rising-edge processes only on a 0→1 change.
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
    if constexpr (Tracing) n_dirty_ = n_dirty;
    ++deltas;
    ++deltas_;
    if (deltas >= delta_limit_ && (n_runnable_ != 0 || updates_.n != 0)) {
      std::vector<std::string> nets;
      for (std::size_t i = 0; i < n_changed; ++i) nets.push_back(updates_.items[i]->path());
      std::sort(nets.begin(), nets.end());
      std::string list;
      for (auto& n : nets) list += (list.empty() ? "" : ", ") + n;
      // Drop the pending processes and their flags, or they stay deaf forever.
      for (std::size_t i = 0; i < n_runnable_; ++i) runnable_[i]->queued = false;
      n_runnable_ = 0;
      throw CombinationalLoopError(
          fmt::format("combinational loop: no settling after {} delta cycles at {} ps; still changing: {}",
                      delta_limit_, now_, list),
          std::move(nets));
    }
  }
}

void Simulator::sample_tracers() {
  for (Tracer* t : tracers_) t->sample(now_);
  for (std::size_t k = 0; k < n_dirty_; ++k) trace_dirty_[k]->trace_ &= ~Signal::kDirty;
  n_dirty_ = 0;
}

void Simulator::run_until(std::uint64_t t_ps) {
  const auto later = [](const Event& a, const Event& b) {
    return a.time != b.time ? a.time > b.time : a.seq > b.seq;
  };
  while (!events_.empty() && events_.front().time <= t_ps) {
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
