// A block as a netlist cell: what every back end walks instead of keeping a
// copy of every block. A cell names its op — a struct of constants with
// pure functions from input words to output words, in a header of its own
// that needs nothing of the kernel (blocks/primitives/ops/) — lists the op's
// constants as the op itself does (Op::visit), its ports and its private
// state; each of its processes is a call of one op function on given words
// (CellCall). The interpreter runs such a call as a process (the thunk
// below: read the words, call the op, write the signals); the compiled
// schedule writes the same call as C++ over the same header's text
// (hwsim/compiled/emit.hpp); a Verilog writer would instantiate one module
// per kind with the constants as parameters, a lanes engine call the op
// once per lane, a snapshot save the registered state (docs/ARCHITECTURE.md).
#pragma once

#include "hwsim/core/embedded.hpp"
#include "hwsim/core/signal.hpp"

#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hwsim {

class Module;
struct Process;

/// One constant of a cell, as its op's visit() lists it: what the compiled
/// schedule writes as a literal and a Verilog writer as a parameter.
struct CellField {
  enum class Kind : std::uint8_t { integer, boolean, format, quant, overflow, words, wide_words };
  const char* name = "";
  Kind kind = Kind::integer;
  i128 value = 0;         ///< integer (signed or not), boolean, quant, overflow
  bool is_signed = false; ///< integer: of a signed type
  Format format{};
  std::span<const std::uint64_t> words; ///< a table of words (a PROM's contents)
  std::span<const i128> wide;           ///< a table of wide constants (comparison boundaries)
};

/// A block's private mutable state — what neither its ports nor its
/// signals hold (a pipeline, a memory, a sink's record) — registered so a
/// back end can reach it (the compiled code, through a pointer) and the
/// simulator could save and restore it.
struct CellState {
  const char* name = "";
  std::vector<std::uint64_t>* words = nullptr;
  /// false: a fixed array, which an op gets as its words; true: a record
  /// that grows, which an op gets as the vector.
  bool grows = false;
};

/// A word a call reads: one of the block's input ports, or a signal of its
/// own (an output read back: a register that holds, a counter).
class Wire {
public:
  Wire(const In& in) : in_(&in) {}
  Wire(const Signal& s) : sig_(&s) {}
  const Signal& signal() const { return in_ != nullptr ? in_->signal() : *sig_; }
  const In* port() const { return in_; } ///< nullptr: a signal of the block's own
  const std::string& name() const { return in_ != nullptr ? in_->name() : sig_->name(); }

private:
  const In* in_ = nullptr;
  const Signal* sig_ = nullptr;
};

/// A signal a call writes.
struct Drive {
  Drive(Signal& s) : signal(&s) {}
  Signal* signal;
};

struct Cell;

/// One process of a cell: its op's function `fn` on the words of `in`, the
/// results written to `out` in order, with the cell's state `state` (or none).
struct CellCall {
  const Cell* cell = nullptr;
  std::string fn; ///< the op's member function ("eval", "tick")
  std::vector<Wire> in;
  std::vector<Signal*> out;
  int state_index = -1;  ///< into cell->state, or −1
  void* state = nullptr; ///< the state as the op takes it (the words, or the record)
  /// How the op takes the state, as C++ ("u64*", "const u64*",
  /// "std::vector<u64>*"; empty: no state).
  const char* state_type = "";
  /// The function returns whether it wrote `out`: a clocked op that holds
  /// (a register not enabled) says so, and its outputs keep their words
  /// unwritten — what its hardware does, and fewer writes.
  bool holds = false;
  /// The op's function called outside a process, on words the caller
  /// holds: for a back end that runs the op itself (a lanes engine, a test);
  /// false: it held (`out` not written).
  bool (*invoke)(const void* op, void* state, const std::uint64_t* in, std::uint64_t* out) = nullptr;
};

/// A block's cell (Module::cell).
struct Cell {
  const Module* module = nullptr;
  const char* kind = "";   ///< the op's name: hwsim::ops::<kind>, the Verilog module's
  const char* header = ""; ///< the op's header, from the repository's root (its kind's file: Module::cell)
  /// Where the op's header and the project headers it includes are
  /// embedded (the kernel's own, hwsim/fixed/, are found without).
  std::span<const EmbeddedFile> sources;
  const void* op = nullptr;
  std::vector<CellField> fields;
  std::vector<CellState> state;
  std::vector<CellCall*> calls;
  /// Signals the calls write that are not ports of the block (a line
  /// buffer's write sequence): a netlist writer keeps them inside.
  std::vector<const Signal*> internal;
  std::vector<std::unique_ptr<CellCall>> call_storage;
};

namespace detail {

// Records an op's constants (Op::visit calls this once per constant).
struct FieldRecorder {
  std::vector<CellField>& out;
  void operator()(const char* n, bool v) const { push(n, CellField::Kind::boolean, v); }
  template <std::integral T> void operator()(const char* n, T v) const {
    push(n, CellField::Kind::integer, v).is_signed = std::is_signed_v<T>;
  }
  void operator()(const char* n, Format f) const { push(n, CellField::Kind::format, 0).format = f; }
  void operator()(const char* n, Quant q) const { push(n, CellField::Kind::quant, static_cast<int>(q)); }
  void operator()(const char* n, Overflow o) const { push(n, CellField::Kind::overflow, static_cast<int>(o)); }
  void operator()(const char* n, std::span<const std::uint64_t> w) const {
    push(n, CellField::Kind::words, 0).words = w;
  }
  void operator()(const char* n, std::span<const i128> w) const { push(n, CellField::Kind::wide_words, 0).wide = w; }

private:
  CellField& push(const char* n, CellField::Kind k, i128 v) const {
    CellField& f = out.emplace_back();
    f.name = n;
    f.kind = k;
    f.value = v;
    return f;
  }
};

// An op function's class and the state it takes (void: none).
template <class F> struct OpFn;
template <class R, class Op> struct OpFn<R (Op::*)(const std::uint64_t*, std::uint64_t*) const> {
  using op = Op;
  using state = void;
  static constexpr bool holds = std::is_same_v<R, bool>;
};
template <class R, class Op, class S> struct OpFn<R (Op::*)(S*, const std::uint64_t*, std::uint64_t*) const> {
  using op = Op;
  using state = S;
  static constexpr bool holds = std::is_same_v<R, bool>;
};

template <class S> constexpr const char* state_type() {
  if constexpr (std::is_void_v<S>) return "";
  else if constexpr (std::is_same_v<S, std::uint64_t>) return "u64*";
  else if constexpr (std::is_same_v<S, const std::uint64_t>) return "const u64*";
  else {
    static_assert(std::is_same_v<S, std::vector<std::uint64_t>>, "an op takes its state as words or a record");
    return "std::vector<u64>*";
  }
}

// The op's function; false: it held (a function returning bool said so).
template <auto Fn> bool invoke(const void* op, void* state, const std::uint64_t* in, std::uint64_t* out) {
  using T = OpFn<decltype(Fn)>;
  const auto& o = *static_cast<const typename T::op*>(op);
  if constexpr (T::holds) {
    if constexpr (std::is_void_v<typename T::state>) return (o.*Fn)(in, out);
    else return (o.*Fn)(static_cast<typename T::state*>(state), in, out);
  } else {
    if constexpr (std::is_void_v<typename T::state>) (o.*Fn)(in, out);
    else (o.*Fn)(static_cast<typename T::state*>(state), in, out);
    return true;
  }
}

inline constexpr std::size_t run_time_arity = ~std::size_t{0};

// A call as the interpreter runs it, laid out at elaboration in one array
// in the order the calls run (Simulator::lay_out_calls): pointer slots —
// the op, its state, the scratch words of a call of run-time arity, the
// counts; then the words read (n_in) and the signals written (n_out); then
// the scratch (n_in + n_out words).
enum CallSlot : std::size_t { slot_op, slot_state, slot_scratch, slot_counts, slot_words };

// The interpreter's process for a call: the words in, the op, the signals
// written in order. With the arity known at compile time every read and
// write is unrolled (a pack, not a loop: GCC keeps a loop over writes, whose
// bodies are large, and passes the words through memory) and the words stay
// in registers. How the outputs commit (Simulator::use_direct_calls):
// `direct`, every one as written (a statically scheduled process, or a
// clocked one whose outputs nothing later in its edge reads), so a write is
// a compare and a commit; `queued`, every one in the update phase (the
// delta schedule's processes, a clocked one whose outputs are read later in
// its edge), so a write is a queueing — either without the tests for the
// other cases; `any`, each as its signal says (Signal::write).
// (Flattened: the op's function inlined whatever its size, so its constants
// load once and its words stay in registers.)
enum class Commit : std::uint8_t { any, direct, queued };
template <Commit C> [[gnu::always_inline]] inline void commit(Signal* s, std::uint64_t bits) {
  if constexpr (C == Commit::direct) s->write_direct(bits);
  else if constexpr (C == Commit::queued) s->write_queued(bits);
  else s->write(bits);
}

template <auto Fn, Commit C, std::size_t NI, std::size_t NO, std::size_t... I, std::size_t... O>
[[gnu::always_inline]] inline void call_fixed(void* const* f, std::index_sequence<I...>, std::index_sequence<O...>) {
  void* const* const words = f + slot_words;
  const std::uint64_t in[NI > 0 ? NI : 1] = {*static_cast<const std::uint64_t*>(words[I])...};
  std::uint64_t out[NO > 0 ? NO : 1];
  if (!invoke<Fn>(f[slot_op], f[slot_state], in, out)) return;
  (commit<C>(static_cast<Signal*>(words[NI + O]), out[O]), ...);
}

template <auto Fn, std::size_t NI, std::size_t NO, Commit C = Commit::any> [[gnu::flatten]] void call_thunk(void* p) {
  void* const* const f = static_cast<void* const*>(p);
  if constexpr (NI == run_time_arity) {
    void* const* const words = f + slot_words;
    const auto counts = reinterpret_cast<std::uintptr_t>(f[slot_counts]);
    const std::size_t n_in = counts & 0xffffffffu, n_out = counts >> 32;
    std::uint64_t* const in = static_cast<std::uint64_t*>(f[slot_scratch]);
    std::uint64_t* const out = in + n_in;
    for (std::size_t k = 0; k < n_in; ++k) in[k] = *static_cast<const std::uint64_t*>(words[k]);
    if (!invoke<Fn>(f[slot_op], f[slot_state], in, out)) return;
    for (std::size_t k = 0; k < n_out; ++k) commit<C>(static_cast<Signal*>(words[n_in + k]), out[k]);
  } else {
    call_fixed<Fn, C, NI, NO>(f, std::make_index_sequence<NI>{}, std::make_index_sequence<NO>{});
  }
}

/// A call's processes: the general one, and those for outputs that all
/// commit as written or all in the update phase (call_thunk's Commit).
struct Thunks {
  void (*general)(void*);
  void (*direct)(void*);
  void (*queued)(void*);
};
template <auto Fn, std::size_t NI, std::size_t NO> constexpr Thunks thunks() {
  return {&call_thunk<Fn, NI, NO, Commit::any>, &call_thunk<Fn, NI, NO, Commit::direct>,
          &call_thunk<Fn, NI, NO, Commit::queued>};
}

} // namespace detail

} // namespace hwsim
