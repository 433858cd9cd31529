// The compiled schedule at elaboration: whether the netlist can take it,
// what a rising edge and the host's inputs reach, the C++ of it, and the
// library built from that.
#include "hwsim/compiled/emit.hpp"
#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"

#include <fmt/format.h>

namespace hwsim {

// Writes the netlist's processes as C++ in the order the levelised schedule
// runs them and loads the library the compiler makes of it; or says why not
// (ScheduleStats::compiled_off). A rising edge runs the clocked processes in
// their edge order, each output committed as written (so the netlist must
// commit every one at the edge), then every static process a clocked output
// reaches; the host's inputs (the signals no process drives) run the static
// processes they reach. A static process neither reaches has no input that
// changes after elaboration, as under the levelised schedule, which runs it
// only then.
compiled::Plan Simulator::compiled_plan() const {
  compiled::Plan plan;
  const auto off = [&](std::string why) {
    plan.off = std::move(why);
    return plan;
  };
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
    if (p.call == nullptr) return off(fmt::format("{} has no compiled form", process_label(p)));
    if (p.kind == ProcessKind::clocked) ++clocked;
  }
  if (clocked != clk.n_on_rise_) return off(fmt::format("a clocked process does not rise on {}", clk.path()));

  // What the edge and the inputs reach, in the static order.
  std::vector<Process*> order(static_.calls.size());
  for (const Process& p : processes_)
    if (p.static_pos != Process::kNotStatic) order[p.static_pos] = const_cast<Process*>(&p);
  std::vector<char> driven(signals_.size(), 0), from_edge(signals_.size(), 0), from_inputs(signals_.size(), 0);
  for (const Process& p : processes_)
    for (const Signal* o : p.outputs) {
      driven[o->index_] = 1;
      if (p.kind == ProcessKind::clocked) from_edge[o->index_] = 1;
    }
  for (std::size_t i = 0; i < signals_.size(); ++i) from_inputs[i] = !driven[i];
  plan.clk = &clk;
  for (std::uint32_t i = 0; i < clk.n_on_rise_; ++i) plan.rise.push_back(clk.on_rise_[i]);
  for (Process* const q : order) {
    compiled::Plan::Static st{q, false, false};
    const auto see = [&](const Signal& s) {
      st.edge |= from_edge[s.index_] != 0;
      st.inputs |= from_inputs[s.index_] != 0;
    };
    for (const In* in : q->sens_in) see(in->signal());
    for (const Signal* s : q->sens_sig) see(*s);
    for (const Signal* o : q->outputs) {
      from_edge[o->index_] |= st.edge;
      from_inputs[o->index_] |= st.inputs;
    }
    if (st.edge || st.inputs) plan.statics.push_back(st);
  }
  for (Signal* s : signals_)
    if (!driven[s->index_] && s->n_on_change_ == 0 && s->n_on_rise_ == 0) plan.hosted.push_back(s);
  return plan;
}

// Writes the netlist's processes as C++ in the order the levelised schedule
// runs them (compiled_plan) and loads the library the compiler makes of it;
// or says why not (ScheduleStats::compiled_off).
void Simulator::compile_schedule() {
  const compiled::Plan plan = compiled_plan();
  if (!plan.off.empty()) {
    stats_.compiled_off = plan.off;
    return;
  }
  const Signal& clk = *plan.clk;
  Emitter e;
  std::string rise_code, static_code[2]; // [0] the edge's, [1] the inputs'
  compiled_.edge_writes.assign(1, const_cast<Signal*>(&clk));
  compiled_.input_writes.clear();
  for (const Process* p : plan.rise) {
    rise_code += e.process(*p);
    compiled_.edge_writes.insert(compiled_.edge_writes.end(), p->outputs.begin(), p->outputs.end());
  }
  for (const compiled::Plan::Static& st : plan.statics) {
    const std::string c = e.process(*st.p);
    const auto& outs = st.p->outputs;
    if (st.edge)
      static_code[0] += c, ++stats_.compiled_edge,
          compiled_.edge_writes.insert(compiled_.edge_writes.end(), outs.begin(), outs.end());
    if (st.inputs)
      static_code[1] += c, ++stats_.compiled_inputs,
          compiled_.input_writes.insert(compiled_.input_writes.end(), outs.begin(), outs.end());
  }
  if (!e.declined().empty()) {
    stats_.compiled_off = e.declined();
    return;
  }
  stats_.compiled_edge += clk.n_on_rise_;

  // The hosted inputs: the undriven signals no delta-scheduled process reads.
  // The host's writes wait in their next_; hwsim_inputs commits them all.
  std::string commit;
  for (Signal* s : plan.hosted) {
    compiled_.hosted.push_back(s);
    commit += fmt::format("  nx = *{}; ch |= nx ^ {}; {} = nx; // {}\n", e.pointer(&s->next_, "const u64*"), e.word(*s),
                          e.word(*s), s->path());
  }

  // hwsim_cycle: a falling edge and the rising edge after it, in one call.
  std::string src = compiled::prelude() + e.preamble();
  src += "\n#define HWSIM_INLINE static inline __attribute__((always_inline))\n";
  src += "HWSIM_INLINE void edge(u64* __restrict w, void* const* ctx) {\n" + rise_code + static_code[0] + "}\n";
  src += "\nHWSIM_INLINE void inputs(u64* __restrict w, void* const* ctx, int force) {\n  u64 ch = 0, nx;\n" + commit +
         "  if (!ch && !force) return;\n" + static_code[1] + "}\n";
  // Flattened: every op function inlined into the entry points, where its
  // constants fold, whatever the size of the netlist (without it the
  // compiler stops inlining in a large one and calls each op through the PLT).
  src += "\n#define HWSIM_ENTRY extern \"C\" __attribute__((flatten)) void\n";
  src += "HWSIM_ENTRY hwsim_edge(u64* __restrict w, void* const* ctx);\n";
  src += "HWSIM_ENTRY hwsim_inputs(u64* __restrict w, void* const* ctx, int force);\n";
  src += "HWSIM_ENTRY hwsim_cycle(u64* __restrict w, void* const* ctx, int written);\n";
  src += "extern \"C\" void hwsim_edge(u64* __restrict w, void* const* ctx) { edge(w, ctx); }\n";
  src += "extern \"C\" void hwsim_inputs(u64* __restrict w, void* const* ctx, int force) { inputs(w, ctx, force); }\n";
  src += fmt::format("extern \"C\" void hwsim_cycle(u64* __restrict w, void* const* ctx, int written) {{\n"
                     "  if (written) inputs(w, ctx, 0);\n"
                     "  {} = 1; // {}\n  edge(w, ctx);\n}}\n",
                     e.word(clk), clk.path());
  compiled_.lib = compiled::load(src); // (a compiler that fails is no netlist problem: std::runtime_error)
  stats_.compiled_hosted = compiled_.hosted.size();
  for (const void* p : e.pointers()) compiled_.ctx.push_back(const_cast<void*>(p));
  for (Signal* s : compiled_.hosted) {
    s->hosted_ = true;
    s->hosted_dirty_ = &compiled_.hosted_dirty;
    if (!s->queued_) s->next_ = *s->cur_; // (a queued write commits from the list)
  }
  stats_.compiled_library = compiled_.lib.path;
  stats_.compiled_built = compiled_.lib.built;
  stats_.compiled_source = std::move(src);
}

} // namespace hwsim
