// What the compiled schedule (Scheduling::compiled) writes for a process:
// wiring only. Every process it compiles is a call of its cell's op
// (hwsim/core/cell.hpp), so the C++ for it is the words read, the call of
// the op's function on a constant of the op's type, and the words written;
// the op's header itself, embedded at build time, is pasted into the
// translation unit once, with the constants of every cell that uses it.
// The interpreter calls the very same function, so the two schedules share
// one definition of every block. Every word lives where it does for the
// event-driven kernel, in the simulator's array `w` (Signal::word()), so
// both schedules see the same state at every edge.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace hwsim {

class Signal;
struct Process;
struct Cell;
struct CellCall;
struct CellField;
struct EmbeddedFile;

class Emitter {
public:
  /// The signal's word, a `u64` lvalue ("w[12]").
  std::string word(const Signal& s) const;
  /// A pointer the compiled code reaches at run time (a block's memory, its
  /// pipeline, a sink's record), as an expression of type `type`.
  std::string pointer(const void* p, const std::string& type);
  /// This process has no compiled form: why, naming what.
  void decline(std::string why);
  /// Lanes (hwsim/compiled/lanes.hpp): each signal `lanes` words, lane l's
  /// at w[index·lanes + l]; each call a loop over the lanes (its variable
  /// `l`), each cell state a copy per lane after another.
  void set_lanes(int lanes) { lanes_ = lanes; }
  /// A statement each lane's loop starts with (the lanes to skip), or none.
  void set_guard(std::string guard) { guard_ = std::move(guard); }

  /// A process that is a call of its cell's op (CellCall): the words in,
  /// the call, the words out; the op's header and the cell's constant go
  /// into the preamble, once each.
  void call(const CellCall& c);
  /// The embedded headers and the cells' constants the calls so far need.
  std::string preamble() const { return headers_ + constants_code_; }

  // ---- for the simulator -------------------------------------------------
  /// A block of code for process `p`, a call (Process::call), labelled
  /// with it: appended to code() and returned.
  std::string process(const Process& p);
  const std::string& code() const { return code_; }
  const std::string& declined() const { return declined_; }
  const std::vector<const void*>& pointers() const { return pointers_; }

private:
  const std::string& constant(const Cell& c); // the cell's constant's name, written first if new
  void include(const std::string& path, std::span<const EmbeddedFile> sources);
  std::string literal(const CellField& f, const std::string& name);
  void line(const std::string& code);
  void write(const Signal& s, const std::string& expr);

  std::string code_;
  std::string headers_, constants_code_;
  std::vector<std::string> included_;
  std::vector<std::pair<const Cell*, std::string>> constants_;
  std::string declined_;
  std::string label_;
  std::vector<const void*> pointers_;
  int lanes_ = 0;
  std::string guard_;
};

} // namespace hwsim
