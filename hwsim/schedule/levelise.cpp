// The static order of the levelised schedule and the clocked processes'
// edge order: graph algorithms over the netlist's processes, run once at
// elaboration.
#include "hwsim/schedule/levelise.hpp"
#include "hwsim/core/signal.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <queue>

namespace hwsim::schedule {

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
StaticOrder levelise(std::deque<Process>& processes, std::size_t n_signals) {
  StaticOrder out;
  const std::size_t n = processes.size();
  std::vector<Process*> procs;
  procs.reserve(n);
  for (Process& p : processes) procs.push_back(&p);
  const auto candidate = [](const Process& p) {
    return p.kind == ProcessKind::combinational && p.rise_in.empty() && p.rise_sig.empty();
  };
  std::vector<std::uint32_t> driver(n_signals, Process::kNotStatic);
  for (const Process* p : procs)
    for (const Signal* s : p->outputs) driver[s->index()] = p->index;

  // Edges driver → reader between candidates.
  std::vector<std::vector<std::uint32_t>> succ(n);
  std::vector<char> self_loop(n, 0);
  for (const Process* p : procs) {
    if (!candidate(*p)) continue;
    const auto edge = [&](const Signal& s) {
      const std::uint32_t d = driver[s.index()];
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
      for (std::uint32_t v : c) out.in_loops.push_back(process_label(*procs[v]));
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
  std::sort(out.in_loops.begin(), out.in_loops.end());
  for (std::uint32_t v : order) {
    out.order.push_back(procs[v]);
    out.levels = std::max<std::size_t>(out.levels, level[comp[v]] + 1);
  }
  return out;
}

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
EdgePlan plan_edge_commits(std::deque<Process>& processes, std::size_t n_signals,
                           const std::vector<std::vector<Process*>>& change, std::vector<std::vector<Process*>>& rise) {
  std::vector<Process*> clocked;
  std::string why; // the first reason not to
  const Signal* clk = nullptr;
  for (Process& p : processes) {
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
  if (!why.empty()) return {{}, std::move(why)};
  // (Each process rises on clk once, so these are exactly `clocked`, in order.)
  std::vector<Process*>& edge = rise[clk->index()];

  // Candidates: outputs of the edge's processes with no delta-scheduled reader.
  const std::size_t n = clocked.size();
  std::vector<std::uint32_t> driver(n_signals, Process::kNotStatic); // position in `clocked`
  std::vector<char> candidate(n_signals, 0);
  for (std::uint32_t i = 0; i < n; ++i)
    for (const Signal* s : clocked[i]->outputs) {
      driver[s->index()] = i;
      candidate[s->index()] = !s->external() && change[s->index()].empty() && rise[s->index()].empty();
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
  EdgePlan out;
  for (Process* p : clocked)
    for (Signal* s : p->outputs)
      if (candidate[s->index()]) out.at_edge.push_back(s);
  return out;
}

} // namespace hwsim::schedule
