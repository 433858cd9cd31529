// Module hierarchy: the parent names the child, and the names make every
// signal's full path (`fig3_3.PSm.q`) and every VCD scope.
#pragma once

#include "hwsim/compiled/emit.hpp"
#include "hwsim/core/process.hpp"
#include "hwsim/core/signal.hpp"

#include <string>
#include <vector>

namespace hwsim {

class Simulator;

class Module {
public:
  /// A top-level module.
  Module(Simulator& sim, std::string name);
  /// A child of `parent`, named by it (the instance label of the figure).
  Module(Module& parent, std::string name);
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

private:
  friend class Signal;
  friend class In;
  Process& add_process(void (*fn)(void*), void* obj, std::string name, ProcessKind kind);

  Simulator* sim_;
  Module* parent_ = nullptr;
  std::string name_;
  std::vector<Module*> children_;
  std::vector<Signal*> signals_;
  std::vector<In*> inputs_;
};

} // namespace hwsim
