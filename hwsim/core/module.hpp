// Module hierarchy: the parent names the child, and the names make every
// signal's full path (`fig3_3.PSm.q`) and every VCD scope.
#pragma once

#include "hwsim/core/cell.hpp"
#include "hwsim/core/process.hpp"
#include "hwsim/core/signal.hpp"

#include <array>
#include <concepts>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace hwsim {

class Simulator;

class Module {
public:
  /// A top-level module.
  Module(Simulator& sim, std::string name);
  /// A child of `parent`, named by it (the instance label of the figure).
  Module(Module& parent, std::string name);
  /// A child of `parent` if one is given, else a top-level module of `sim`:
  /// for a module whose place its caller chooses (figures::Placement).
  Module(Simulator& sim, Module* parent, std::string name);
  virtual ~Module() = default;
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;

  const std::string& name() const { return name_; }
  std::string path() const;
  Module* parent() const { return parent_; }
  Simulator& sim() const { return *sim_; }

  const std::vector<Module*>& children() const { return children_; }
  const std::vector<Signal*>& signals() const { return signals_; }
  const std::vector<In*>& inputs() const { return inputs_; }

  /// The block's netlist cell (its op, constants, ports, state and calls);
  /// nullptr for a module that declared none (a schematic, the clock).
  const Cell* cell() const { return cell_.get(); }

  /// Finds a descendant signal by relative path ("PSm.q"); nullptr if none.
  Signal* find_signal(const std::string& rel) const;

  /// Takes `child`, a top-level module of the same simulator, in as a child
  /// named `name` (before elaboration): how a composed schematic reuses whole
  /// schematics as its blocks. Paths and VCD scopes follow the new place.
  /// Throws std::invalid_argument if `child` is not a top or is an ancestor.
  void adopt(Module& child, std::string name);

protected:
  /// Registers member function `Fn` of `obj` as a process of this module.
  template <auto Fn, class T>
  Process& process(T* obj, std::string name, ProcessKind kind = ProcessKind::combinational) {
    return add_process(&Process::thunk<Fn, T>, obj, std::move(name), kind);
  }

  /// Declares this block the cell of `op`: its kind and its constants
  /// (Op::kind, Op::visit). `op` stays the block's for the simulator's life;
  /// its header, ops/<kind in snake case>.hpp ("HalfLsbWire":
  /// ops/half_lsb_wire.hpp), and the project headers it includes are among
  /// `sources`. Once per block, before its calls.
  template <class Op> Cell& cell(const Op& op, std::span<const EmbeddedFile> sources) {
    Cell& c = new_cell(Op::kind, sources, &op);
    op.visit(detail::FieldRecorder{c.fields});
    return c;
  }
  /// Registers `words` as the cell's private state `name`: a fixed array
  /// (its size never changes after this), or with `grows` a record. Returns
  /// its number for the calls.
  int state(const char* name, std::vector<std::uint64_t>& words, bool grows = false);

  /// A combinational process calling `Fn`, a function of the cell's op, on
  /// the words of `in` (sensitive to each) and writing `out` in order; named
  /// after the function ("eval"), which takes `state` if it takes any.
  template <auto Fn, std::size_t NI, std::size_t NO>
  Process& combinational(std::string fn, const Wire (&in)[NI], const Drive (&out)[NO], int state = -1) {
    return add_call(detail::thunks<Fn, NI, NO>(), &detail::invoke<Fn>, detail::OpFn<decltype(Fn)>::holds,
                    state_type<Fn>(), std::move(fn), nullptr, in, out, state);
  }
  /// The same with no inputs (a constant: it runs once, at elaboration).
  template <auto Fn, std::size_t NO> Process& combinational(std::string fn, const Drive (&out)[NO]) {
    return add_call(detail::thunks<Fn, 0, NO>(), &detail::invoke<Fn>, detail::OpFn<decltype(Fn)>::holds,
                    state_type<Fn>(), std::move(fn), nullptr, {}, out, -1);
  }
  /// The same with as many words as the block was built with: `in` a
  /// std::vector<Wire> (a braced list takes the overloads above).
  template <auto Fn, class Wires, class Drives>
  requires std::same_as<std::remove_cvref_t<Wires>, std::vector<Wire>> &&
      std::same_as<std::remove_cvref_t<Drives>, std::vector<Drive>>
          Process& combinational(std::string fn, const Wires& in, const Drives& out, int state = -1) {
    return add_call(detail::thunks<Fn, detail::run_time_arity, detail::run_time_arity>(), &detail::invoke<Fn>,
                    detail::OpFn<decltype(Fn)>::holds, state_type<Fn>(), std::move(fn), nullptr, in, out, state);
  }
  /// The same with a fixed number of outputs: the call runs with its arity
  /// a template argument for Min to Min + 12 words in (Min: the fewest the
  /// op takes), unrolled as a braced list's.
  template <auto Fn, std::size_t Min = 0, class Wires, std::size_t NO>
  requires std::same_as<std::remove_cvref_t<Wires>, std::vector<Wire>> Process&
  combinational(std::string fn, const Wires& in, const Drive (&out)[NO], int state = -1) {
    return add_call(thunk_for<Fn, Min, NO>(in.size()), &detail::invoke<Fn>, detail::OpFn<decltype(Fn)>::holds,
                    state_type<Fn>(), std::move(fn), nullptr, in, out, state);
  }
  /// A clocked process: on `clk`'s rising edge, `Fn` on the words of `in`
  /// (its declared reads, Process::reads), writing `out`.
  template <auto Fn, std::size_t NI, std::size_t NO>
  Process& clocked(std::string fn, const In& clk, const Wire (&in)[NI], const Drive (&out)[NO], int state = -1) {
    return add_call(detail::thunks<Fn, NI, NO>(), &detail::invoke<Fn>, detail::OpFn<decltype(Fn)>::holds,
                    state_type<Fn>(), std::move(fn), &clk, in, out, state);
  }
  /// The same writing no signal (a sink: only its state).
  template <auto Fn, std::size_t NI> Process& clocked(std::string fn, const In& clk, const Wire (&in)[NI], int state) {
    return add_call(detail::thunks<Fn, NI, 0>(), &detail::invoke<Fn>, detail::OpFn<decltype(Fn)>::holds,
                    state_type<Fn>(), std::move(fn), &clk, in, {}, state);
  }
  template <auto Fn, class Wires, class Drives>
  requires std::same_as<std::remove_cvref_t<Wires>, std::vector<Wire>> &&
      std::same_as<std::remove_cvref_t<Drives>, std::vector<Drive>>
          Process& clocked(std::string fn, const In& clk, const Wires& in, const Drives& out, int state = -1) {
    return add_call(detail::thunks<Fn, detail::run_time_arity, detail::run_time_arity>(), &detail::invoke<Fn>,
                    detail::OpFn<decltype(Fn)>::holds, state_type<Fn>(), std::move(fn), &clk, in, out, state);
  }

  template <auto Fn, std::size_t Min = 0, class Wires, std::size_t NO>
  requires std::same_as<std::remove_cvref_t<Wires>, std::vector<Wire>> Process&
  clocked(std::string fn, const In& clk, const Wires& in, const Drive (&out)[NO], int state = -1) {
    return add_call(thunk_for<Fn, Min, NO>(in.size()), &detail::invoke<Fn>, detail::OpFn<decltype(Fn)>::holds,
                    state_type<Fn>(), std::move(fn), &clk, in, out, state);
  }

private:
  template <auto Fn, std::size_t Min, std::size_t NO, std::size_t... K>
  static constexpr std::array<detail::Thunks, sizeof...(K)> fixed_thunks(std::index_sequence<K...>) {
    return {detail::thunks<Fn, Min + K, NO>()...};
  }
  template <auto Fn, std::size_t Min, std::size_t NO> static detail::Thunks thunk_for(std::size_t n_in) {
    static constexpr auto fixed = fixed_thunks<Fn, Min, NO>(std::make_index_sequence<13>{});
    return n_in >= Min && n_in - Min < fixed.size()
               ? fixed[n_in - Min]
               : detail::thunks<Fn, detail::run_time_arity, detail::run_time_arity>();
  }
  friend class Signal;
  friend class In;
  Process& add_process(void (*fn)(void*), void* obj, std::string name, ProcessKind kind);
  Cell& new_cell(const char* kind, std::span<const EmbeddedFile> sources, const void* op);
  template <auto Fn> static constexpr const char* state_type() {
    return detail::state_type<typename detail::OpFn<decltype(Fn)>::state>();
  }
  Process& add_call(detail::Thunks thunk, bool (*invoke)(const void*, void*, const std::uint64_t*, std::uint64_t*),
                    bool holds, const char* state_type, std::string fn, const In* clk, std::span<const Wire> in,
                    std::span<const Drive> out, int state);

  Simulator* sim_;
  Module* parent_ = nullptr;
  std::string name_;
  std::vector<Module*> children_;
  std::vector<Signal*> signals_;
  std::vector<In*> inputs_;
  std::unique_ptr<Cell> cell_;
};

} // namespace hwsim
