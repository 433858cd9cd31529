// A process is a plain function pointer plus object pointer, built from a
// member function at compile time: no std::function, no virtual call.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim {

class Module;
class Signal;
class In;
class Clock;
struct CellCall;

enum class ProcessKind : std::uint8_t {
  combinational, ///< runs when a signal it is sensitive to changes
  clocked,       ///< runs on the rising edge of its clock
  timed,         ///< runs when a timed event it scheduled comes due
};

struct Process {
  void (*fn)(void*) = nullptr;
  void* obj = nullptr;
  Module* owner = nullptr;
  std::string name;
  ProcessKind kind = ProcessKind::combinational;
  bool queued = false;     // on the runnable list
  std::uint32_t index = 0; // declaration order in the simulator
  /// Position in the static order (levelised scheduling), or kNotStatic.
  std::uint32_t static_pos = kNotStatic;
  static constexpr std::uint32_t kNotStatic = 0xffffffffu;
  /// The clock whose edges this (timed) process makes, or nullptr: the
  /// scheduler runs such an edge inline, without the event and delta for the
  /// clock itself.
  Clock* clock = nullptr;
  /// Set at elaboration: the clock's signal is read only by rising-edge
  /// processes, each once, so an edge can commit it and run them directly.
  bool direct_edge = false;

  /// Sensitivity: declared at construction, resolved at elaboration (ports
  /// are bound by the parent after the child is built).
  // clang-format off
  Process& sensitive(const In& in) { sens_in.push_back(&in); return *this; }
  Process& sensitive(const Signal& s) { sens_sig.push_back(&s); return *this; }
  /// Rising edge of a 1-bit signal (the clock) — for clocked processes.
  Process& on_rise(const In& clk) { rise_in.push_back(&clk); return *this; }
  Process& on_rise(const Signal& clk) { rise_sig.push_back(&clk); return *this; }
  /// Declares that this process writes `s` (its one driver).
  Process& drives(Signal& s) { outputs.push_back(&s); return *this; }
  /// Declares a signal a clocked process reads on its edge. A clocked process
  /// that declares every signal it reads (its own outputs included, each read
  /// before the process writes it) lets the levelised schedule commit the
  /// outputs of the edge's processes as they are written, when nothing that
  /// runs later in the edge reads them (Simulator::set_edge_commits). One that
  /// declares none keeps every output of its clock's edge two-phase. Debug
  /// builds check the declaration as the process runs (detail::ReadAudit).
  Process& reads(const In& in) { read_in.push_back(&in); reads_declared = true; return *this; }
  Process& reads(const Signal& s) { read_sig.push_back(&s); reads_declared = true; return *this; }
  // clang-format on

  std::vector<const In*> sens_in;
  std::vector<const Signal*> sens_sig;
  std::vector<const In*> rise_in;
  std::vector<const Signal*> rise_sig;
  std::vector<Signal*> outputs;
  std::vector<const In*> read_in;
  std::vector<const Signal*> read_sig;
  bool reads_declared = false;
  /// The declared reads' signal indices, sorted (elaboration): what edge
  /// commits plan with, and what the debug build checks (detail::ReadAudit).
  std::vector<std::uint32_t> read_set;

  /// The call of its cell's op the process is (Module::combinational,
  /// Module::clocked): what the compiled schedule writes for it; nullptr for
  /// a process written by hand, which has no compiled form.
  const CellCall* call = nullptr;
  /// The same call for outputs that all commit as written, which
  /// elaboration runs instead when they do (Simulator::use_direct_calls).
  void (*direct_fn)(void*) = nullptr;
  /// And for outputs that all commit in the update phase.
  void (*queued_fn)(void*) = nullptr;

  void run() { fn(obj); }

  template <auto Fn, class T> static void thunk(void* p) { (static_cast<T*>(p)->*Fn)(); }
};

/// "fig3_3.PSm (process tick)": how errors and reports name a process.
std::string process_label(const Process& p);

} // namespace hwsim
