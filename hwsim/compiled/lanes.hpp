// Lanes: L instances of one netlist simulated in lock-step by the compiled
// schedule (issue: many spans at once). The same walk over the netlist's
// cells as the single-instance compiled schedule (hwsim/compiled/emit.hpp),
// with every signal an array of L words — signal i of lane l at
// w[i·L + l], so the words one call reads in every lane lie side by side —
// and every call a loop over the lanes the compiler can vectorise. A cell's
// state (a pipeline, a memory, a sink's record) has one copy per lane.
//
// The host drives a lane through the simulator it was built from (its
// template): put() gives lane l the template's state — its words and its
// cells' state, after the host's loads have settled there — and get() gives
// the template lane l's, so a bench loads inputs and reads outputs as it
// does for one instance. Between the two, the lanes run clock cycles
// together; a lane's host writes (start lowered after the first clock) run
// the static processes the inputs reach in that lane only, as a single
// instance runs them only when its own inputs change.
#pragma once

#include "hwsim/compiled/compiled.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hwsim {
class Signal;
class Simulator;
} // namespace hwsim

namespace hwsim::compiled {

class Lanes {
public:
  /// The lanes of `sim`'s netlist (elaborated; levelised or compiled). Every
  /// lane starts in the state the simulator holds now. Throws
  /// std::invalid_argument saying why the netlist has no compiled form (the
  /// reason ScheduleStats::compiled_off gives), and std::runtime_error if the
  /// compiler fails.
  Lanes(Simulator& sim, int lanes);
  Lanes(const Lanes&) = delete;
  Lanes& operator=(const Lanes&) = delete;

  int size() const { return n_; }
  /// Lane `l` takes the template's state (its words, its cells' state).
  void put(int l);
  /// The template takes lane `l`'s state; its clock keeps its own.
  void get(int l);
  /// The cheaper pair, for a host that reads only its cells' state (a
  /// sink's record) and writes only inputs: begin() commits the template's
  /// pending host writes and gives lane `l` its inputs' words (the signals
  /// no process drives) and its cells' state, lane l keeping its other
  /// words; the inputs' readers run in that lane at the next cycle(), as a
  /// settle of the template would have run them. end() gives the template
  /// lane l's inputs and cells' state. Between the two the template's other
  /// words are stale: what it settles or reads after them is not lane l's
  /// until a get().
  void begin(int l);
  void end(int l);
  std::uint64_t word(const Signal& s, int l) const;
  /// A host write to lane `l`'s word of an input (masked to its format): its
  /// readers in that lane run at the next settle() or cycle().
  void write(const Signal& s, int l, std::uint64_t v);
  /// Lane 0's word of `s`, lane l's at [l]: for a host that writes every
  /// lane's input at once (each word within its format's mask), then says
  /// so with written(), or reads every lane's output.
  std::uint64_t* words(const Signal& s);
  /// Every lane's inputs written (through words()).
  void written();
  /// The static processes the written lanes' inputs reach, in those lanes.
  void settle();
  /// One clock cycle in every lane: the written lanes' inputs settle, then
  /// the rising edge (the clocked processes and their static readers).
  void cycle();
  /// cycle() in its two halves, for a host that looks at the lanes between
  /// them (a traced lane's falling edge): the clock low and the written
  /// lanes' inputs settled; then the rising edge.
  void fall();
  void rise();

  /// Tracing (issue: lanes that can be traced): simulator `to`, of the same
  /// netlist, takes lane `l`'s words — every signal's — with the changes of
  /// its marked signals listed for its tracers, and its time stands at
  /// `t_ps`; then its tracers sample, as after a time step of its own. Its
  /// tracers (a VcdWriter, say) so see what a single instance would show
  /// them at that point, without a line of tracing code of the lanes'.
  /// `since`: what ran in the lane since `to` last took its words — only
  /// the words that can have changed are compared: put(l) (every word; none
  /// when `to` is the template, which put() copied), fall() (the clock, and
  /// what the inputs reach if it settled any), rise() (what the edge
  /// writes), a settle() of a host write to lane l (what inputs reach), or
  /// anything (all: every word).
  enum class Since { put, fall, rise, settle, all };
  void show(int l, Simulator& to, std::uint64_t t_ps, Since since = Since::put) const;

  /// The library: its path and whether this run compiled it.
  const Library& library() const { return lib_; }
  /// Seconds spent building (or finding and loading) the library.
  double build_seconds() const { return build_s_; }
  const std::string& source() const { return source_; }

private:
  struct Store {
    std::vector<std::uint64_t>* of = nullptr; // the template's
    bool grows = false;
    std::size_t n = 0;                              // a fixed array's words
    std::vector<std::uint64_t> words;               // n per lane, lane after lane
    std::vector<std::vector<std::uint64_t>> record; // one per lane
  };
  int how_written() const;
  Simulator& sim_;
  int n_;
  std::uint32_t clk_ = 0;
  std::vector<std::uint64_t> w_;
  std::vector<unsigned char> dirty_;
  bool any_dirty_ = false;
  std::vector<Store> stores_;
  std::vector<Signal*> inputs_; // the undriven signals
  // The words a rising edge writes (the clock's among them), and those the
  // inputs' settle writes (the inputs' among them): what show() compares.
  std::vector<std::uint32_t> edge_words_, input_words_;
  bool fall_settled_ = false; // the last fall() ran the inputs' readers
  std::vector<void*> ctx_;
  Library lib_;
  std::string source_;
  double build_s_ = 0;
};

} // namespace hwsim::compiled
