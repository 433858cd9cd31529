// What a block writes for the compiled schedule (Scheduling::compiled): each
// process of the netlist says, as C++ statements, what it computes, and the
// simulator puts the statements in its static order into two functions, one
// for a clock's rising edge and one for the host's inputs, which the system's
// C++ compiler builds into a shared library (hwsim/compiled/compiled.hpp). Every word
// lives where it does for the event-driven kernel, in the simulator's array
// `w` (Signal::word()), so both schedules see the same state at every edge.
//
// A block's emitter mirrors its process statement by statement — the same
// reads in the same order, the same 64-bit arithmetic, its formats' constants
// written as literals — and declines (decline()) what it has no compiled
// form for (a word too wide for 64-bit arithmetic, say): the simulator then
// keeps the levelised schedule and says why.
#pragma once

#include "hwsim/fixed/requantize.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace hwsim {

class In;
class Signal;
class Requantizer;
struct Cell;
struct CellCall;
struct CellField;
struct EmbeddedFile;

class Emitter {
public:
  // ---- expressions -------------------------------------------------------
  /// The bound signal's word, as a `u64` ("w[12]").
  std::string word(const In& in) const;
  std::string word(const Signal& s) const;
  /// The word as a sign- or zero-extended raw integer, an `i64`.
  std::string raw(const In& in) const;
  std::string raw(const Signal& s) const;
  /// Bit 0 of the word, a `u64` 0 or 1.
  std::string bit(const In& in) const;
  std::string bit(const Signal& s) const;
  /// The word as a raw integer in 128 bits, an `i128` (for any width).
  std::string raw128(const In& in) const;
  /// `r(v)` for a requantiser with fast() (an `i64` expression in, a `u64`
  /// word out).
  static std::string requantize(const Requantizer& r, const std::string& v);
  /// `r.general(v)` (an `i128` expression in, of magnitude under
  /// 2^magnitude_bits; a `u64` word out), in 128-bit arithmetic; declines
  /// what requantize() would take out of 128 bits for.
  std::string requantize_wide(const Requantizer& r, const std::string& v, int magnitude_bits);
  /// An `i64` expression clamped to [lo, hi] and masked, a `u64`.
  static std::string saturate(const std::string& v, std::int64_t lo, std::int64_t hi, std::uint64_t mask);
  static std::string u64(std::uint64_t v);
  static std::string i64(std::int64_t v);

  // ---- statements --------------------------------------------------------
  /// `s` takes the word `expr` (a `u64`), masked to its width.
  void write(const Signal& s, const std::string& expr);
  /// One statement or line of code, as written.
  void line(const std::string& code);
  /// A pointer the compiled code reaches at run time (a block's memory, its
  /// pipeline, a sink's list), as an expression of type `type`.
  std::string pointer(const void* p, const std::string& type);
  /// A fresh local name.
  std::string local();
  /// This process has no compiled form: why, naming what.
  void decline(std::string why);

  // ---- a cell's call -----------------------------------------------------
  /// A process that is a call of its cell's op (CellCall): the words in,
  /// the call, the words out — wiring only; the op's header and the cell's
  /// constants go into the preamble, once each.
  void call(const CellCall& c);
  /// The embedded headers and the cells' constants the calls so far need.
  std::string preamble() const { return headers_ + constants_code_; }

  // ---- for the simulator -------------------------------------------------
  void begin(std::string label);
  void end();
  const std::string& code() const { return code_; }
  const std::string& declined() const { return declined_; }
  const std::vector<const void*>& pointers() const { return pointers_; }

private:
  const std::string& constant(const Cell& c); // the cell's constant's name, written first if new
  void include(const std::string& path, std::span<const EmbeddedFile> sources);
  std::string literal(const CellField& f, const std::string& name);

  std::string code_;
  std::string headers_, constants_code_;
  std::vector<std::string> included_;
  std::vector<std::pair<const Cell*, std::string>> constants_;
  std::string declined_;
  std::string label_;
  std::vector<const void*> pointers_;
  unsigned locals_ = 0;
  unsigned depth_ = 0; // open braces in this process's lines
};

} // namespace hwsim
