// The lanes of a compiled netlist: the C++ of the same walk as the
// single-instance schedule (Simulator::compiled_plan, Emitter) with each
// call a loop over the lanes, the lanes' words and state, and the swaps
// with the template simulator.
#include "hwsim/compiled/lanes.hpp"
#include "hwsim/compiled/emit.hpp"
#include "hwsim/core/cell.hpp"
#include "hwsim/core/process.hpp"
#include "hwsim/core/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>

namespace hwsim::compiled {

namespace {

// The lanes' library is built for this machine's vector unit (its words are
// integers: no floating-point result depends on it), with the loops over
// the lanes vectorised.
const std::vector<std::string>& lane_flags() {
  static const std::vector<std::string> f{"-O3", "-march=native"};
  return f;
}

} // namespace

Lanes::Lanes(Simulator& sim, int lanes) : sim_(sim), n_(lanes) {
  if (!sim.elaborated()) throw std::invalid_argument("lanes: the netlist is not elaborated");
  if (lanes < 1 || lanes > 64) throw std::invalid_argument(fmt::format("lanes: {} lanes (1–64)", lanes));
  if (sim.scheduling() == Scheduling::delta)
    throw std::invalid_argument("lanes: the delta schedule has no static order");
  const Plan plan = sim.compiled_plan();
  if (!plan.off.empty()) throw std::invalid_argument("lanes: " + plan.off);
  clk_ = plan.clk->index();
  inputs_ = plan.hosted;
  {
    std::vector<unsigned char> in_edge(sim.signals().size(), 0), in_inputs(sim.signals().size(), 0);
    const auto add = [](std::vector<std::uint32_t>& to, std::vector<unsigned char>& seen, const Signal* s) {
      if (seen[s->index()] == 0) seen[s->index()] = 1, to.push_back(s->index());
    };
    add(edge_words_, in_edge, plan.clk);
    for (const Process* p : plan.rise)
      for (const Signal* s : p->outputs) add(edge_words_, in_edge, s);
    for (const Signal* s : inputs_) add(input_words_, in_inputs, s);
    for (const Plan::Static& st : plan.statics)
      for (const Signal* s : st.p->outputs) {
        if (st.edge) add(edge_words_, in_edge, s);
        if (st.inputs) add(input_words_, in_inputs, s);
      }
    std::sort(edge_words_.begin(), edge_words_.end());
    std::sort(input_words_.begin(), input_words_.end());
  }
  const std::size_t L = static_cast<std::size_t>(n_);

  Emitter e;
  e.set_lanes(n_);
  (void)e.pointer(&dirty_, "const unsigned char*"); // ctx[0]: the lanes the host wrote
  std::string edge_code, inputs_code, all_inputs_code;
  for (const Process* p : plan.rise) edge_code += e.process(*p);
  for (const Plan::Static& st : plan.statics)
    if (st.edge) edge_code += e.process(*st.p);
  for (const Plan::Static& st : plan.statics)
    if (st.inputs) all_inputs_code += e.process(*st.p);
  e.set_guard("if (!hwsim_written[l]) continue;");
  for (const Plan::Static& st : plan.statics)
    if (st.inputs) inputs_code += e.process(*st.p);
  if (!e.declined().empty()) throw std::invalid_argument("lanes: " + e.declined());

  std::string src = prelude() + e.preamble();
  src += fmt::format("\n// {} lanes: signal i of lane l is w[i·{} + l].\n", L, L);
  src += "#define HWSIM_INLINE static inline __attribute__((always_inline))\n";
  src += fmt::format("HWSIM_INLINE void edge(u64* __restrict w, void* const* ctx) {{\n"
                     "  for (int l = 0; l < {}; ++l) w[{} + l] = 1; // {}\n",
                     L, clk_ * L, plan.clk->path());
  src += edge_code + "}\n";
  src += "\nHWSIM_INLINE void inputs(u64* __restrict w, void* const* ctx) {\n"
         "  const unsigned char* const hwsim_written = static_cast<const unsigned char*>(ctx[0]);\n" +
         inputs_code + "}\n";
  // Every lane written (a stimulus each clock): the loops without the guard,
  // which the compiler vectorises.
  src += "\nHWSIM_INLINE void all_inputs(u64* __restrict w, void* const* ctx) {\n" + all_inputs_code + "}\n";
  src += "#define HWSIM_ENTRY extern \"C\" __attribute__((flatten)) void\n";
  src += "\nHWSIM_ENTRY hwsim_edge(u64* __restrict w, void* const* ctx) { edge(w, ctx); }\n";
  src += "HWSIM_ENTRY hwsim_inputs(u64* __restrict w, void* const* ctx, int all) {\n"
         "  if (all) all_inputs(w, ctx);\n  else inputs(w, ctx);\n}\n";
  src += fmt::format("HWSIM_ENTRY hwsim_cycle(u64* __restrict w, void* const* ctx, int written) {{\n"
                     "  for (int l = 0; l < {}; ++l) w[{} + l] = 0;\n"
                     "  if (written > 1) all_inputs(w, ctx);\n  else if (written) inputs(w, ctx);\n"
                     "  edge(w, ctx);\n}}\n",
                     L, clk_ * L);

  // The lanes' state: one copy of each cell state a call reaches, per lane.
  const auto store_of = [&](const CellCall& c) {
    for (std::size_t k = 0; k < stores_.size(); ++k)
      if (stores_[k].of == c.cell->state[static_cast<std::size_t>(c.state_index)].words) return k;
    const CellState& cs = c.cell->state[static_cast<std::size_t>(c.state_index)];
    Store& s = stores_.emplace_back();
    s.of = cs.words;
    s.grows = cs.grows;
    s.n = cs.words->size();
    if (s.grows) s.record.resize(L);
    else s.words.resize(s.n * L);
    return stores_.size() - 1;
  };
  std::vector<std::pair<const void*, std::size_t>> by_pointer;
  std::vector<const Process*> all(plan.rise.begin(), plan.rise.end());
  for (const Plan::Static& st : plan.statics) all.push_back(st.p);
  for (const Process* p : all)
    if (p->call->state_index >= 0) by_pointer.emplace_back(p->call->state, store_of(*p->call));
  for (const void* p : e.pointers()) {
    if (p == &dirty_) {
      ctx_.push_back(nullptr); // dirty_'s data, below
      continue;
    }
    void* lane = nullptr;
    for (const auto& [ptr, k] : by_pointer)
      if (ptr == p) lane = stores_[k].grows ? static_cast<void*>(stores_[k].record.data()) : stores_[k].words.data();
    if (lane == nullptr) throw std::logic_error("lanes: a pointer of the compiled code is no cell's state");
    ctx_.push_back(lane);
  }
  dirty_.assign(L, 0);
  ctx_[0] = dirty_.data();
  w_.assign(sim.signals().size() * L, 0);

  const auto t0 = std::chrono::steady_clock::now();
  lib_ = load(src, lane_flags());
  build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  source_ = std::move(src);
  for (int l = 0; l < n_; ++l) put(l);
}

void Lanes::put(int l) {
  const std::size_t L = static_cast<std::size_t>(n_), lane = static_cast<std::size_t>(l);
  const std::uint64_t* const from = sim_.words_.data();
  for (std::size_t i = 0, n = sim_.words_.size(); i < n; ++i) w_[i * L + lane] = from[i];
  for (Store& s : stores_) {
    if (s.grows) s.record[lane] = *s.of;
    else if (s.n != 0) std::memcpy(s.words.data() + lane * s.n, s.of->data(), s.n * sizeof(std::uint64_t));
  }
  dirty_[lane] = 0;
}

void Lanes::get(int l) {
  const std::size_t L = static_cast<std::size_t>(n_), lane = static_cast<std::size_t>(l);
  std::uint64_t* const to = sim_.words_.data();
  const std::uint64_t clk = to[clk_]; // the template's clock keeps its level
  for (std::size_t i = 0, n = sim_.words_.size(); i < n; ++i) to[i] = w_[i * L + lane];
  to[clk_] = clk;
  for (Store& s : stores_) {
    if (s.grows) *s.of = s.record[lane];
    else if (s.n != 0) std::memcpy(s.of->data(), s.words.data() + lane * s.n, s.n * sizeof(std::uint64_t));
  }
  // A compiled template's hosted inputs wait for the host's next write in
  // next_: the word they hold now.
  for (Signal* s : sim_.signals_)
    if (s->hosted_ && !s->queued_) s->next_ = *s->cur_;
}

void Lanes::begin(int l) {
  sim_.queue_hosted(); // (a compiled template's waiting writes)
  (void)sim_.commit_host_writes();
  const std::size_t L = static_cast<std::size_t>(n_), lane = static_cast<std::size_t>(l);
  for (const Signal* s : inputs_) w_[s->index_ * L + lane] = *s->cur_;
  for (Store& s : stores_) {
    if (s.grows) s.record[lane] = *s.of;
    else if (s.n != 0) std::memcpy(s.words.data() + lane * s.n, s.of->data(), s.n * sizeof(std::uint64_t));
  }
  dirty_[lane] = 1;
  any_dirty_ = true;
}

void Lanes::end(int l) {
  const std::size_t L = static_cast<std::size_t>(n_), lane = static_cast<std::size_t>(l);
  for (Signal* s : inputs_) {
    *s->cur_ = w_[s->index_ * L + lane];
    if (s->hosted_ && !s->queued_) s->next_ = *s->cur_;
  }
  for (Store& s : stores_) {
    if (s.grows) *s.of = s.record[lane];
    else if (s.n != 0) std::memcpy(s.of->data(), s.words.data() + lane * s.n, s.n * sizeof(std::uint64_t));
  }
}

std::uint64_t Lanes::word(const Signal& s, int l) const {
  return w_[static_cast<std::size_t>(s.index()) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(l)];
}

void Lanes::write(const Signal& s, int l, std::uint64_t v) {
  std::uint64_t& word =
      w_[static_cast<std::size_t>(s.index()) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(l)];
  v &= s.format().mask();
  if (v == word) return; // (a single instance's unchanged write reaches nothing either)
  word = v;
  dirty_[static_cast<std::size_t>(l)] = 1;
  any_dirty_ = true;
}

std::uint64_t* Lanes::words(const Signal& s) {
  return w_.data() + static_cast<std::size_t>(s.index()) * static_cast<std::size_t>(n_);
}

void Lanes::written() {
  std::memset(dirty_.data(), 1, dirty_.size());
  any_dirty_ = true;
}

// 2: every lane written (the inputs' function without its guard), 1: some, 0: none.
int Lanes::how_written() const {
  if (!any_dirty_) return 0;
  for (unsigned char d : dirty_)
    if (d == 0) return 1;
  return 2;
}

void Lanes::settle() {
  if (!any_dirty_) return;
  lib_.inputs(w_.data(), ctx_.data(), how_written() == 2 ? 1 : 0);
  std::memset(dirty_.data(), 0, dirty_.size());
  any_dirty_ = false;
}

void Lanes::cycle() {
  lib_.cycle(w_.data(), ctx_.data(), how_written());
  if (any_dirty_) {
    std::memset(dirty_.data(), 0, dirty_.size());
    any_dirty_ = false;
  }
}

void Lanes::fall() {
  const std::size_t L = static_cast<std::size_t>(n_);
  std::uint64_t* const clk = w_.data() + static_cast<std::size_t>(clk_) * L;
  for (std::size_t l = 0; l < L; ++l) clk[l] = 0;
  fall_settled_ = any_dirty_;
  settle();
}

void Lanes::rise() { lib_.edge(w_.data(), ctx_.data()); }

void Lanes::show(int l, Simulator& to, std::uint64_t t_ps, Since since) const {
  const std::size_t L = static_cast<std::size_t>(n_), n = to.words_.size();
  if (n * L != w_.size()) throw std::invalid_argument("lanes: show() to a simulator of another netlist");
  // Word after word (signal i's word is words_[i]), of those that can have
  // changed, a signal touched only when its word has.
  const std::uint64_t* const from = w_.data() + static_cast<std::size_t>(l);
  std::uint64_t* const words = to.words_.data();
  Signal* const* const sig = to.signals_.data();
  const bool traced = !to.tracers_.empty();
  const auto take = [&](std::size_t i) {
    const std::uint64_t v = from[i * L];
    if (v == words[i]) return;
    words[i] = v;
    if (traced) to.list_change(*sig[i]);
  };
  switch (since) {
  case Since::put:
    if (&to == &sim_) break;
    [[fallthrough]];
  case Since::all:
    for (std::size_t i = 0; i < n; ++i) take(i);
    break;
  case Since::fall:
    take(clk_);
    if (fall_settled_)
      for (std::uint32_t i : input_words_) take(i);
    break;
  case Since::rise:
    for (std::uint32_t i : edge_words_) take(i);
    break;
  case Since::settle:
    for (std::uint32_t i : input_words_) take(i);
    break;
  }
  // A compiled simulator's hosted inputs wait for the host's next write in
  // next_: the word they hold now (as get()).
  for (Signal* s : to.compiled_.hosted)
    if (!s->queued_) s->next_ = *s->cur_;
  to.now_ = t_ps;
  if (traced) to.sample_tracers();
}

} // namespace hwsim::compiled
