// Scheduler, elaboration checks and the hierarchy bookkeeping behind them.
#include "hwsim/core/simulator.hpp"
#include "hwsim/core/clock.hpp"
#include "hwsim/compiled/emit.hpp"
#include "hwsim/core/module.hpp"

#include <algorithm>
#include <bit>
#include <fmt/format.h>
#include <map>
#include <queue>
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
    : cur_(&own_), next_(init & format.mask()), mask_(format.mask()),
      updates_(&owner.sim().updates_), signed_(format.is_signed),
      sext_(static_cast<std::uint8_t>(format.is_signed && format.width < 64 ? 64 - format.width : 0)),
      format_(format), any_wake_(&owner.sim().wake_scratch_), own_(init & format.mask()), owner_(&owner),
      name_(std::move(name)) {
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

void Simulator::add_tracer(Tracer& t) {
  tracers_.push_back(&t);
  seen_stale_ = true;
  updates_.tracing = true;
}

void Simulator::mark_traced(const Signal& s) {
  Signal& m = const_cast<Signal&>(s);
  m.traced_ = true;
  traced_lists_dirty_ = true;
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

// ---- elaboration --------------------------------------------------------

namespace {

void collect(Module& m, std::vector<Module*>& out) {
  out.push_back(&m);
  for (Module* c : m.children()) collect(*c, out);
}

std::string process_label(const Process& p) { return fmt::format("{} (process {})", p.owner->path(), p.name); }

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
  for (Process& p : processes_) {
    p.read_set.clear();
    for (const In* in : p.read_in) p.read_set.push_back(in->signal().index_);
    for (const Signal* s : p.read_sig) p.read_set.push_back(s->index_);
    std::sort(p.read_set.begin(), p.read_set.end());
  }

  // Flatten sensitivity into contiguous arrays: per signal, its
  // delta-scheduled change readers, then its rising-edge readers; and the
  // static order's positions of its statically scheduled readers.
  std::vector<std::vector<Process*>> change(signals_.size()), rise(signals_.size());
  std::vector<std::vector<detail::Wake>> wake(signals_.size());
  const auto reads = [&](std::uint32_t sig, Process& p) {
    if (p.static_pos != Process::kNotStatic)
      wake[sig].push_back({&pending_[p.static_pos], &pending_group_[p.static_pos >> 3]});
    else change[sig].push_back(&p);
  };
  for (Process& p : processes_) {
    for (const In* in : p.sens_in) reads(in->signal().index_, p);
    for (const Signal* s : p.sens_sig) reads(s->index_, p);
    for (const In* in : p.rise_in) rise[in->signal().index_].push_back(&p);
    for (const Signal* s : p.rise_sig) rise[s->index_].push_back(&p);
  }
  const std::vector<Signal*> at_edge =
      levelised() && edge_commits_ ? plan_edge_commits(change, rise) : std::vector<Signal*>{};
  std::size_t total = 0, total_wake = 0;
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    total += change[i].size() + rise[i].size();
    total_wake += wake[i].size();
  }
  sens_storage_.clear();
  sens_storage_.reserve(total);
  wake_storage_.clear();
  wake_storage_.reserve(total_wake);
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    Signal* s = signals_[i];
    s->on_change_ = sens_storage_.data() + sens_storage_.size();
    s->n_on_change_ = static_cast<std::uint32_t>(change[i].size());
    sens_storage_.insert(sens_storage_.end(), change[i].begin(), change[i].end());
    s->on_rise_ = sens_storage_.data() + sens_storage_.size();
    s->n_on_rise_ = static_cast<std::uint32_t>(rise[i].size());
    sens_storage_.insert(sens_storage_.end(), rise[i].begin(), rise[i].end());
    s->wake_ = wake_storage_.data() + wake_storage_.size();
    s->n_wake_ = static_cast<std::uint32_t>(wake[i].size());
    s->any_wake_ = wake[i].empty() ? &wake_scratch_ : &pending_any_;
    wake_storage_.insert(wake_storage_.end(), wake[i].begin(), wake[i].end());
  }
  // A statically driven signal commits as it is written; what the commit
  // cannot do inline (wake a delta-scheduled reader, list a change for the
  // tracers) takes the slow path.
  for (const Process& p : processes_)
    if (p.static_pos != Process::kNotStatic)
      for (Signal* s : p.outputs) {
        s->direct_ = true;
        s->slow_ = s->n_on_change_ != 0 || s->n_on_rise_ != 0 ? Signal::kCall
                   : s->traced_                             ? Signal::kListOnly
                                                            : 0;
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
    auto& c = stats_.clocks.emplace_back(ScheduleStats::ClockEdges{clk.path(), clk.n_on_rise_, inline_edges_ && p.direct_edge});
    for (std::uint32_t i = 0; i < clk.n_on_rise_; ++i)
      for (const Signal* s : clk.on_rise_[i]->outputs) ++(s->direct_ ? c.edge_committed : c.two_phase);
  }
  events_.reserve(64);
  updates_.traced.resize(signals_.size(), nullptr);
  if (scheduling_ == Scheduling::compiled) compile_schedule();
  elaborated_ = true;

  // Initialisation: every combinational and timed process runs once, in
  // declaration order (deterministic; the static ones in their order), then
  // the netlist settles.
  for (Process& p : processes_) {
    if (p.static_pos != Process::kNotStatic)
      pending_[p.static_pos] = pending_group_[p.static_pos >> 3] = pending_any_ = 1;
    else if (p.kind != ProcessKind::clocked) make_runnable(&p);
  }
  settle();
}

// ---- the static schedule --------------------------------------------------

// Orders the combinational processes (those with no rising-edge input) so
// that every process comes after the drivers of the signals it is sensitive
// to. Processes on a loop of such dependencies (a strongly connected
// component of more than one process, or one reading its own output) cannot
// be ordered and keep delta cycles. The rest run in a topological order that
// keeps declaration order wherever the dependencies allow (of the processes
// whose drivers have all been placed, the earliest declared comes next):
// a block's or a sub-schematic's processes stay side by side, so a change
// rippling through one marks few groups of the pass. Their level (the
// longest chain of drivers before them) is what `describe` reports.
void Simulator::levelise() {
  const std::size_t n = processes_.size();
  std::vector<Process*> procs;
  procs.reserve(n);
  for (Process& p : processes_) procs.push_back(&p);
  const auto candidate = [](const Process& p) {
    return p.kind == ProcessKind::combinational && p.rise_in.empty() && p.rise_sig.empty();
  };
  std::vector<std::uint32_t> driver(signals_.size(), Process::kNotStatic);
  for (const Process* p : procs)
    for (const Signal* s : p->outputs) driver[s->index_] = p->index;

  // Edges driver → reader between candidates.
  std::vector<std::vector<std::uint32_t>> succ(n);
  std::vector<char> self_loop(n, 0);
  for (const Process* p : procs) {
    if (!candidate(*p)) continue;
    const auto edge = [&](const Signal& s) {
      const std::uint32_t d = driver[s.index_];
      if (d == Process::kNotStatic || !candidate(*procs[d])) return;
      if (d == p->index) self_loop[d] = 1;
      else succ[d].push_back(p->index);
    };
    for (const In* in : p->sens_in) edge(in->signal());
    for (const Signal* s : p->sens_sig) edge(*s);
  }

  // Tarjan's strongly connected components, iteratively; components come
  // out readers first, so reversed they are in dependency order.
  constexpr std::uint32_t unvisited = 0xffffffffu;
  std::vector<std::uint32_t> num(n, unvisited), low(n, 0), comp(n, unvisited);
  std::vector<char> on_stack(n, 0);
  std::vector<std::uint32_t> stack;
  std::vector<std::vector<std::uint32_t>> comps;
  std::vector<std::pair<std::uint32_t, std::size_t>> frames; // (node, next successor)
  std::uint32_t counter = 0;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (!candidate(*procs[root]) || num[root] != unvisited) continue;
    frames.push_back({root, 0});
    num[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!frames.empty()) {
      auto& [v, next] = frames.back();
      if (next < succ[v].size()) {
        const std::uint32_t w = succ[v][next++];
        if (num[w] == unvisited) {
          num[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = 1;
          frames.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], num[w]);
        }
        continue;
      }
      const std::uint32_t done = v;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().first] = std::min(low[frames.back().first], low[done]);
      if (low[done] == num[done]) {
        auto& c = comps.emplace_back();
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          comp[w] = static_cast<std::uint32_t>(comps.size() - 1);
          c.push_back(w);
        } while (w != done);
      }
    }
  }

  // Levels over the components in dependency order.
  std::vector<std::uint32_t> level(comps.size(), 0);
  for (std::size_t k = comps.size(); k-- > 0;)
    for (std::uint32_t v : comps[k])
      for (std::uint32_t w : succ[v])
        if (comp[w] != k) level[comp[w]] = std::max(level[comp[w]], level[k] + 1);

  // The order: Kahn's algorithm over the processes outside loops, the ready
  // one declared first taken first. (A loop's processes keep delta cycles;
  // their outputs are not edges here, as a delta-scheduled driver's are not.)
  std::vector<char> ordered(n, 0);
  for (std::size_t k = 0; k < comps.size(); ++k) {
    const auto& c = comps[k];
    if (c.size() == 1 && !self_loop[c[0]]) ordered[c[0]] = 1;
    else
      for (std::uint32_t v : c) stats_.in_loops.push_back(process_label(*procs[v]));
  }
  std::vector<std::uint32_t> waiting(n, 0); // drivers not yet placed (an edge per signal read)
  for (std::uint32_t v = 0; v < n; ++v)
    if (ordered[v])
      for (std::uint32_t w : succ[v])
        if (ordered[w]) ++waiting[w];
  std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> ready;
  for (std::uint32_t v = 0; v < n; ++v)
    if (ordered[v] && waiting[v] == 0) ready.push(v);
  std::vector<std::uint32_t> order;
  while (!ready.empty()) {
    const std::uint32_t v = ready.top();
    ready.pop();
    order.push_back(v);
    for (std::uint32_t w : succ[v])
      if (ordered[w] && --waiting[w] == 0) ready.push(w);
  }
  std::sort(stats_.in_loops.begin(), stats_.in_loops.end());
  static_calls_.clear();
  for (std::uint32_t v : order) {
    procs[v]->static_pos = static_cast<std::uint32_t>(static_calls_.size());
    static_calls_.push_back({procs[v]->fn, procs[v]->obj});
  }
  pending_.assign(order.size(), 0);
  pending_group_.assign((order.size() + 7) / 8, 0);
  stats_.static_processes = order.size();
  stats_.delta_processes = n - order.size();
  for (std::uint32_t v : order) stats_.levels = std::max<std::size_t>(stats_.levels, level[comp[v]] + 1);
}

// ---- edge commits ----------------------------------------------------------

// Under two-phase writes the processes of a rising edge all read the values
// from before it, whatever order they run in. The same holds with an output
// committed as it is written if every process of the edge that reads it
// runs before its driver (and its driver reads it, if at all, before
// writing it), and no delta-scheduled process reads it: those could run in
// the edge's own delta. Its statically scheduled readers run in the pass
// after the edge either way. This needs to know what each clocked process
// reads, so it applies only when every one of them declares it
// (Process::reads) and all rise on one clock, each once, with no timed
// process but the clocks'. Returns the outputs that may commit at the
// edge, and puts the clock's rising-edge readers in an order that allows it:
// Kahn's algorithm over "reads an output of", the earliest declared ready
// process first; an output read around a cycle of such reads stays
// two-phase, and the order is found again without it.
std::vector<Signal*> Simulator::plan_edge_commits(const std::vector<std::vector<Process*>>& change,
                                                  std::vector<std::vector<Process*>>& rise) {
  std::vector<Process*> clocked;
  std::string why; // the first reason not to
  const Signal* clk = nullptr;
  for (Process& p : processes_) {
    if (p.rise_in.empty() && p.rise_sig.empty()) {
      if (p.kind == ProcessKind::timed && p.clock == nullptr && why.empty())
        why = fmt::format("{} is a timed process, whose reads are not declared", process_label(p));
      continue;
    }
    clocked.push_back(&p);
    if (!why.empty()) continue;
    if (!p.reads_declared) why = fmt::format("{} does not declare what it reads", process_label(p));
    else if (p.rise_in.size() + p.rise_sig.size() != 1)
      why = fmt::format("{} is clocked by more than one signal", process_label(p));
    else {
      const Signal* c = p.rise_in.empty() ? p.rise_sig[0] : &p.rise_in[0]->signal();
      if (clk != nullptr && c != clk) why = "the clocked processes rise on more than one clock";
      clk = c;
    }
  }
  if (clocked.empty()) return {};
  if (!why.empty()) {
    stats_.edge_commits_off = std::move(why);
    return {};
  }
  // (Each process rises on clk once, so these are exactly `clocked`, in order.)
  std::vector<Process*>& edge = rise[clk->index_];

  // Candidates: outputs of the edge's processes with no delta-scheduled reader.
  const std::size_t n = clocked.size();
  std::vector<std::uint32_t> driver(signals_.size(), Process::kNotStatic); // position in `clocked`
  std::vector<char> candidate(signals_.size(), 0);
  for (std::uint32_t i = 0; i < n; ++i)
    for (const Signal* s : clocked[i]->outputs) {
      driver[s->index_] = i;
      candidate[s->index_] = !s->external_ && change[s->index_].empty() && rise[s->index_].empty();
    }
  std::vector<std::uint32_t> order;
  for (;;) {
    // Edge reader → driver: the reader runs first.
    std::vector<std::vector<std::uint32_t>> succ(n);
    std::vector<std::uint32_t> waiting(n, 0);
    for (std::uint32_t i = 0; i < n; ++i)
      for (const std::uint32_t r : clocked[i]->read_set) {
        const std::uint32_t d = driver[r];
        if (d == Process::kNotStatic || d == i || !candidate[r]) continue;
        succ[i].push_back(d);
        ++waiting[d];
      }
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, std::greater<>> ready;
    for (std::uint32_t i = 0; i < n; ++i)
      if (waiting[i] == 0) ready.push(i);
    order.clear();
    std::vector<char> placed(n, 0);
    while (!ready.empty()) {
      const std::uint32_t v = ready.top();
      ready.pop();
      order.push_back(v);
      placed[v] = 1;
      for (std::uint32_t w : succ[v])
        if (--waiting[w] == 0) ready.push(w);
    }
    if (order.size() == n) break;
    // A cycle: what the unplaced processes read of each other stays two-phase.
    for (std::uint32_t i = 0; i < n; ++i)
      if (!placed[i])
        for (const std::uint32_t r : clocked[i]->read_set) {
          const std::uint32_t d = driver[r];
          if (d != Process::kNotStatic && d != i && !placed[d]) candidate[r] = 0;
        }
  }
  // The clock's rising-edge readers are `clocked` in declaration order; now in `order`.
  for (std::uint32_t i = 0; i < n; ++i) edge[i] = clocked[order[i]];
  std::vector<Signal*> out;
  for (Process* p : clocked)
    for (Signal* s : p->outputs)
      if (candidate[s->index_]) out.push_back(s);
  return out;
}

// ---- the compiled schedule ---------------------------------------------------

// Writes the netlist's processes as C++ in the order the levelised schedule
// runs them and loads the library the compiler makes of it; or says why not
// (ScheduleStats::compiled_off). A rising edge runs the clocked processes in
// their edge order, each output committed as written (so the netlist must
// commit every one at the edge), then every static process a clocked output
// reaches; the host's inputs (the signals no process drives) run the static
// processes they reach. A static process neither reaches has no input that
// changes after elaboration, as under the levelised schedule, which runs it
// only then.
void Simulator::compile_schedule() {
  const auto off = [&](std::string why) { stats_.compiled_off = std::move(why); };
  if (!stats_.in_loops.empty()) return off(fmt::format("{} is on a combinational loop", stats_.in_loops.front()));
  if (!inline_edges_) return off("clock edges do not run inline (set_inline_clock_edges)");
  if (delta_limit_ < 3) return off("the delta limit is under 3");
  if (!edge_commits_) return off("clocked outputs do not commit at the edge (set_edge_commits)");
  if (!stats_.edge_commits_off.empty()) return off(stats_.edge_commits_off);
  const Process* gen = nullptr;
  for (const Process& p : processes_) {
    if (p.kind != ProcessKind::timed) continue;
    if (p.clock == nullptr) return off(fmt::format("{} is a timed process", process_label(p)));
    if (p.clock->stopped_) continue;
    if (gen != nullptr) return off("more than one clock runs");
    gen = &p;
  }
  if (gen == nullptr) return off("no clock runs");
  const Signal& clk = gen->clock->signal();
  if (!gen->direct_edge) return off(fmt::format("{} is read by more than its rising-edge processes", clk.path()));
  for (const auto& c : stats_.clocks)
    if (c.two_phase != 0) return off(fmt::format("{} outputs of {}'s edge stay two-phase", c.two_phase, c.signal));
  std::size_t clocked = 0;
  for (const Process& p : processes_) {
    if (p.kind == ProcessKind::timed) continue;
    if (p.emit == nullptr) return off(fmt::format("{} has no compiled form", process_label(p)));
    if (p.kind == ProcessKind::clocked) ++clocked;
  }
  if (clocked != clk.n_on_rise_) return off(fmt::format("a clocked process does not rise on {}", clk.path()));

  // What the edge and the inputs reach, in the static order.
  std::vector<Process*> order(static_calls_.size());
  for (Process& p : processes_)
    if (p.static_pos != Process::kNotStatic) order[p.static_pos] = &p;
  std::vector<char> driven(signals_.size(), 0), from_edge(signals_.size(), 0), from_inputs(signals_.size(), 0);
  for (const Process& p : processes_)
    for (const Signal* o : p.outputs) {
      driven[o->index_] = 1;
      if (p.kind == ProcessKind::clocked) from_edge[o->index_] = 1;
    }
  for (std::size_t i = 0; i < signals_.size(); ++i) from_inputs[i] = !driven[i];
  std::vector<char> edge_runs(order.size(), 0), inputs_run(order.size(), 0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Process& p = *order[k];
    const auto see = [&](const Signal& s) {
      edge_runs[k] |= from_edge[s.index_];
      inputs_run[k] |= from_inputs[s.index_];
    };
    for (const In* in : p.sens_in) see(in->signal());
    for (const Signal* s : p.sens_sig) see(*s);
    for (const Signal* o : p.outputs) {
      from_edge[o->index_] |= edge_runs[k];
      from_inputs[o->index_] |= inputs_run[k];
    }
  }

  Emitter e;
  const auto emit = [&](const Process& p) {
    const std::size_t from = e.code().size();
    e.begin(process_label(p));
    p.emit(p.obj, e);
    e.end();
    return e.code().substr(from);
  };
  std::string rise_code, static_code[2]; // [0] the edge's, [1] the inputs'
  edge_writes_.assign(1, const_cast<Signal*>(&clk));
  input_writes_.clear();
  for (std::uint32_t i = 0; i < clk.n_on_rise_; ++i) {
    rise_code += emit(*clk.on_rise_[i]);
    edge_writes_.insert(edge_writes_.end(), clk.on_rise_[i]->outputs.begin(), clk.on_rise_[i]->outputs.end());
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (!edge_runs[k] && !inputs_run[k]) continue;
    const std::string c = emit(*order[k]);
    const auto& outs = order[k]->outputs;
    if (edge_runs[k]) static_code[0] += c, ++stats_.compiled_edge, edge_writes_.insert(edge_writes_.end(), outs.begin(), outs.end());
    if (inputs_run[k]) static_code[1] += c, ++stats_.compiled_inputs, input_writes_.insert(input_writes_.end(), outs.begin(), outs.end());
  }
  if (!e.declined().empty()) return off(e.declined());
  stats_.compiled_edge += clk.n_on_rise_;

  // The hosted inputs: the undriven signals no delta-scheduled process reads.
  // The host's writes wait in their next_; hwsim_inputs commits them all.
  std::string commit;
  for (Signal* s : signals_)
    if (!driven[s->index_] && s->n_on_change_ == 0 && s->n_on_rise_ == 0) {
      hosted_.push_back(s);
      commit += fmt::format("  nx = *{}; ch |= nx ^ {}; {} = nx; // {}\n", e.pointer(&s->next_, "const u64*"),
                            e.word(*s), e.word(*s), s->path());
    }

  // hwsim_cycle: a falling edge and the rising edge after it, in one call.
  std::string src = compiled::prelude();
  src += "\n#define HWSIM_INLINE static inline __attribute__((always_inline))\n";
  src += "HWSIM_INLINE void edge(u64* __restrict w, void* const* ctx) {\n" + rise_code + static_code[0] + "}\n";
  src += "\nHWSIM_INLINE void inputs(u64* __restrict w, void* const* ctx, int force) {\n  u64 ch = 0, nx;\n" + commit +
         "  if (!ch && !force) return;\n" + static_code[1] + "}\n";
  src += "\nextern \"C\" void hwsim_edge(u64* __restrict w, void* const* ctx) { edge(w, ctx); }\n";
  src += "extern \"C\" void hwsim_inputs(u64* __restrict w, void* const* ctx, int force) { inputs(w, ctx, force); }\n";
  src += fmt::format("extern \"C\" void hwsim_cycle(u64* __restrict w, void* const* ctx, int written) {{\n"
                     "  if (written) inputs(w, ctx, 0);\n"
                     "  {} = 1; // {}\n  edge(w, ctx);\n}}\n",
                     e.word(clk), clk.path());
  lib_ = compiled::load(src); // (a compiler that fails is no netlist problem: std::runtime_error)
  stats_.compiled_hosted = hosted_.size();
  for (const void* p : e.pointers()) lib_ctx_.push_back(const_cast<void*>(p));
  for (Signal* s : hosted_) {
    s->hosted_ = true;
    s->hosted_dirty_ = &hosted_dirty_;
    if (!s->queued_) s->next_ = *s->cur_; // (a queued write commits from the list)
  }
  stats_.compiled_library = lib_.path;
  stats_.compiled_built = lib_.built;
  stats_.compiled_source = std::move(src);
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
  queue_hosted();
  // What changes now is listed for the next sample, but a compiled edge's
  // words seen (seen_) no longer say what the tracers will have seen.
  seen_stale_ = true;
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
    if (!static_pass()) return;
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

bool Simulator::static_pass() {
  // Every pending process once, in the static order, group by group. A
  // process only marks processes after it, so a group's flags are read
  // afresh as the scan reaches them, a group is done when the scan leaves
  // it, and nothing is pending after the pass.
  if (!pending_any_) return false;
  std::uint8_t* const mark = pending_.data();
  std::uint8_t* const group = pending_group_.data();
  const StaticCall* const calls = static_calls_.data();
  const std::size_t n = static_calls_.size(), ng = pending_group_.size();
  bool ran = false;
  for (std::size_t g = 0; g < ng; ++g) {
    if (!group[g]) continue;
    for (std::size_t i = g << 3, end = std::min(i + 8, n); i < end; ++i) {
      if (!mark[i]) continue;
      mark[i] = 0;
      calls[i].fn(calls[i].obj);
      ran = true;
    }
    group[g] = 0;
  }
  pending_any_ = 0;
  return ran;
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
      fmt::format("combinational loop: no settling after {} delta cycles at {} ps; still changing: {}",
                  delta_limit_, now_, list),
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
  seen_stale_ = true; // (a compiled edge's own sample clears it after)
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

bool Simulator::compiled_run(std::uint64_t t_ps) {
  // The clock's edges up to t_ps under the compiled schedule, while it is the
  // one event due and nothing is runnable or pending — none of which the
  // compiled code changes — and no host write waits before a rising edge:
  // the host's writes commit (before a falling edge), and the compiled code
  // runs what the edge or they can change. The clock and the event queue
  // advance as in clock_edge(), and the tracers sample each edge as there.
  // Returns whether it ran an edge.
  if (events_.size() != 1 || n_runnable_ != 0 || pending_any_) return false;
  Event& ev = events_.front();
  Clock* const c = ev.p->clock;
  if (c == nullptr || c->stopped_) return false;
  if (!tracers_.empty()) return compiled_run_traced(ev, *c, t_ps);
  // Untraced: the edges, the commits, and the bookkeeping once at the end.
  std::uint64_t* const w = words_.data();
  void* const* const ctx = lib_ctx_.data();
  std::uint64_t* const clk = c->clk_.cur_;
  const compiled::Fn edge = lib_.edge;
  const compiled::InputsFn inputs = lib_.inputs;
  std::uint64_t edges = 0;
  while (ev.time <= t_ps) {
    if (!c->level_) {
      if (updates_.n != 0 || hosted_dirty_) break; // the generic step takes it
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
    if (hosted_dirty_ || queued) {
      hosted_dirty_ = 0;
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
  void* const* const ctx = lib_ctx_.data();
  std::uint64_t* const clk = c->clk_.cur_;
  if (traced_lists_dirty_) {
    const auto marked = [](const std::vector<Signal*>& from, std::vector<Signal*>& to) {
      to.clear();
      for (Signal* s : from)
        if (s->traced_) to.push_back(s);
    };
    marked(edge_writes_, traced_edge_);
    marked(input_writes_, traced_inputs_);
    seen_.resize(signals_.size());
    traced_lists_dirty_ = false;
    seen_stale_ = true;
  }
  // The compiled code does not say which words it changed: of the marked
  // signals it could change, those whose word differs from the one seen at
  // the last sample are listed for the tracers, each once — all of them
  // after a sample it did not make, when both lists' words are seen afresh.
  // Added to what the list holds already (a settle() since the last sample
  // lists its changes as the update phase does), each signal once a sample.
  std::uint64_t* const seen = seen_.data();
  const auto list = [&](const std::vector<Signal*>& v) {
    for (Signal* s : v) {
      const std::uint64_t now = *s->cur_;
      if (now != seen[s->index_] || seen_stale_) {
        seen[s->index_] = now;
        list_change(*s);
      }
    }
  };
  const auto refresh = [&] {
    if (!seen_stale_) return;
    for (const auto* v : {&traced_edge_, &traced_inputs_})
      for (Signal* s : *v) seen[s->index_] = *s->cur_;
    seen_stale_ = false;
  };
  // The tracers' sample, which this edge made: the words seen stay fresh.
  const auto sample = [&] {
    sample_tracers();
    seen_stale_ = false;
  };
  bool ran = false;
  while (ev.time <= t_ps) {
    const bool rising = !c->level_;
    if (!rising) queue_hosted(); // (listed below with the host's other writes)
    else if (updates_.n != 0 || hosted_dirty_) break; // the generic step takes it
    now_ = ev.time;
    ev.time = c->advance();
    ev.seq = seq_++;
    ++direct_edges_;
    ++deltas_;
    ran = true;
    if (rising) {
      *clk = 1;
      lib_.edge(w, ctx);
      list(traced_edge_);
    } else {
      // The clock, the host's marked writes (in neither list), what they reached.
      seen[c->clk_.index_] = 0;
      list_change(c->clk_);
      Signal* const* const items = updates_.items.data();
      for (std::size_t i = 0, n = updates_.n; i < n; ++i) list_change(*items[i]);
      *clk = 0;
      const bool changed = commit_host_writes();
      if (changed) lib_.inputs(w, ctx, 1);
      if (changed || seen_stale_) list(traced_inputs_);
    }
    refresh();
    sample();
  }
  return ran;
}

void Simulator::run_until(std::uint64_t t_ps) {
  // The compiled schedule's usual step, untraced: whole clock cycles — the
  // falling edge, which commits the host's writes, and the rising edge —
  // while the clock is the only event and nothing is runnable, pending or
  // queued (none of which the compiled code changes). compiled_run() below
  // takes the rest.
  if (lib_.cycle != nullptr && tracers_.empty() && events_.size() == 1 && n_runnable_ == 0 && updates_.n == 0 &&
      !pending_any_) {
    Event& ev = events_.front();
    Clock& c = *ev.p->clock; // (a compiled netlist's one timed process is its running clock)
    std::uint64_t* const w = words_.data();
    void* const* const ctx = lib_ctx_.data();
    const compiled::InputsFn cycle = lib_.cycle;
    while (c.level_ && c.next_rise_ <= t_ps) {
      c.advance();
      now_ = c.next_rise_;
      ev.time = c.advance();
      ev.seq = seq_ + 1; // each edge its number, as in clock_edge()
      seq_ += 2;
      direct_edges_ += 2;
      deltas_ += 2;
      const int written = hosted_dirty_;
      hosted_dirty_ = 0;
      cycle(w, ctx, written);
    }
    if (ev.time > t_ps) {
      if (t_ps > now_) now_ = t_ps;
      return;
    }
  }
  const auto later = [](const Event& a, const Event& b) {
    return a.time != b.time ? a.time > b.time : a.seq > b.seq;
  };
  while (!events_.empty() && events_.front().time <= t_ps) {
    if (lib_.edge != nullptr) {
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
