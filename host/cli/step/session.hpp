// A `hwsim step` session: the commands of help.cpp on one schematic, its
// breakpoints, displays and VCD, and a time machine under it to go back.
#pragma once

#include "host/cli/step/breakpoints.hpp"
#include "host/cli/step/display.hpp"
#include "host/cli/step/time_machine.hpp"
#include "host/cli/trace.hpp"

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace hwsim::host::step {

class Session {
public:
  /// `terminal`: the commands come from a person at a terminal (an empty
  /// line repeats the last step or next); otherwise from a script, whose
  /// errors name their line.
  Session(TimeMachine::Build build, schematics::Values first, std::ostream& out, std::ostream& err, bool terminal);
  ~Session();

  /// Runs one command line; false on quit.
  bool command(const std::string& line);
  /// Ends the session: closes an open VCD.
  void finish();

  /// Candidates for the word at the cursor (see LineReader's Complete).
  std::vector<std::string> complete(const std::string& before, const std::string& word);
  /// "(fig3_3 clock 4, 35 ns) "
  std::string prompt();
  /// Commands that failed and expectations that did not hold.
  std::size_t failures() const { return failures_; }
  schematics::Bench& top() { return tm_.top(); }

private:
  struct Display {
    int number;
    Radix radix;
    std::string text;
    std::vector<std::size_t> sigs;
    std::optional<Condition> cond; // a condition shown as true or false, instead of signals
  };

  void dispatch(const std::string& cmd, const std::string& suffix, const std::vector<std::string>& args,
                const std::string& rest);
  // Stepping (session.cpp).
  bool computing();
  std::vector<const Breakpoint*> clock_once();
  void step(std::uint64_t n);
  void next(std::uint64_t n);
  void run();
  void travel(std::uint64_t clock);
  void load(const std::vector<std::string>& args);
  void blocks();
  void stopped(const std::vector<const Breakpoint*>& fired);
  void report_hits(const std::vector<const Breakpoint*>& fired);
  void detail(const std::string& line);
  void left_out();
  void changes();
  // Names, values and listings (session_info.cpp).
  void bind();
  std::size_t index_of(const Signal& s) const { return index_.at(&s); }
  const Signal* find(const std::string& name);
  NamedSignal resolve(const std::string& name);
  std::vector<std::size_t> lookup_all(const std::string& name);
  std::string rel(const Signal& s);
  std::string show_sig(std::size_t i, Radix r = Radix::f);
  void print(const std::vector<std::string>& args, Radix r);
  void add_display(const std::vector<std::string>& args, const std::string& rest, Radix r);
  void show_display(const Display& d);
  void show_displays();
  void info(const std::vector<std::string>& args);
  std::string listing();
  void expect(const std::string& text);
  void watch(const std::vector<std::string>& args);
  void set(const std::vector<std::string>& args);
  std::vector<int> numbers(const std::vector<std::string>& args) const;

  TimeMachine tm_;
  std::ostream& out_;
  std::ostream& err_;
  bool terminal_;
  std::size_t failures_ = 0;
  std::size_t line_no_ = 0;
  std::string last_step_; // what an empty line repeats at a terminal

  std::vector<Signal*> sigs_; // the simulator's signals, by index
  std::unordered_map<const Signal*, std::size_t> index_;
  std::vector<std::uint64_t> before_; // every word before the last clock
  std::size_t clk_ = 0;               // the clock signal's index (never listed as a change)
  Breakpoints breaks_;
  std::vector<Display> displays_;
  int next_display_ = 1;
  std::unique_ptr<Trace> trace_;

  bool quiet_ = false;
  std::size_t limit_ = 100; // lines of changes per command; 0: no limit
  std::size_t shown_ = 0, hidden_ = 0;
};

} // namespace hwsim::host::step
