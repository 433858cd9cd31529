// Lock-step proof of a Verilog module against the hwsim primitive it models:
// each case is one parameterisation, its hwsim block in a small netlist
// driven through external signals. Clock by clock the harness draws every
// input, records every output before and after the rising edge, writes the
// words to files, generates one Icarus testbench per case (the module with
// the same parameters, the same timing), and runs them all in one vvp; a case
// passes when every output word agreed at every clock. Verilator then lints
// every case's parameterisation.
#pragma once

#include "hwsim/core/clock.hpp"
#include "hwsim/core/module.hpp"
#include "hwsim/core/simulator.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace hwsim::testing {

using Rng = std::mt19937_64;

/// How an input's word is drawn each clock.
struct Draw {
  /// Random words biased to the corners of the format: 0, ±1, the extremes,
  /// powers of two, small magnitudes, words whose low bits are all zero
  /// (ties when a block drops them).
  static Draw word() { return {}; }
  /// A bit that is 1 with probability p.
  static Draw bit(double p) {
    Draw d;
    d.fn = [p](Rng& r, const Format&) { return std::uint64_t{std::bernoulli_distribution(p)(r)}; };
    return d;
  }
  /// Anything else: a function of the generator and the input's format.
  static Draw custom(std::function<std::uint64_t(Rng&, const Format&)> f) {
    Draw d;
    d.fn = std::move(f);
    return d;
  }
  std::function<std::uint64_t(Rng&, const Format&)> fn; // empty: word()
};

/// The corner-biased word of `f` (Draw::word()).
std::uint64_t corner_word(Rng& r, const Format& f);

/// One parameterisation: the netlist that holds the hwsim block, and the
/// Verilog module's name, parameters and port map.
class LockStepCase final : public Module {
public:
  LockStepCase(Simulator& sim, std::string label, std::string module);

  /// A stimulus: a new external signal of format `f`, appended to Verilog
  /// input port `port` (a port of several parts is their concatenation,
  /// the first part in the low bits).
  Signal& input(const std::string& port, Format f, Draw draw = Draw::word());
  /// Appends `s` to Verilog output port `port`.
  void output(const std::string& port, const Signal& s);
  /// The module has a clk port, tied to this netlist's clock.
  void clocked() { clocked_ = true; }
  /// A parameter, as a Verilog literal (a number, "8'hA5", "\"x.hex\"").
  void param(const std::string& name, const std::string& literal) { params_.emplace_back(name, literal); }
  void param(const std::string& name, long long value) { param(name, std::to_string(value)); }
  /// A file written beside the testbench (a $readmemh image).
  void file(const std::string& name, std::string contents) { files_.emplace_back(name, std::move(contents)); }

  /// The block under test, a child of this netlist.
  template <class B, class... A> B& add(A&&... args) {
    auto b = std::make_unique<B>(*this, std::forward<A>(args)...);
    B& ref = *b;
    blocks_.push_back(std::move(b));
    return ref;
  }

  const std::string& label() const { return label_; }
  Signal clk{*this, "clk", Format::bit()};
  Clock gen{*this, clk};

private:
  friend class LockStep;
  struct Port {
    std::string name;
    std::vector<const Signal*> parts;
    int width = 0;
  };
  struct Stimulus {
    Signal* signal;
    Draw draw;
  };
  static Port& port(std::vector<Port>& ports, const std::string& name);

  std::string label_, module_;
  bool clocked_ = false;
  std::vector<std::pair<std::string, std::string>> params_, files_;
  std::vector<Port> in_, out_;
  std::vector<Stimulus> stimuli_;
  std::vector<std::unique_ptr<Signal>> inputs_;
  std::vector<std::unique_ptr<Module>> blocks_;
};

/// What Icarus said of one case.
struct CaseResult {
  bool pass = false;
  long vectors = 0;    ///< clocks applied
  long words = 0;      ///< output words compared (every port, before and after each edge)
  long mismatches = 0; ///< words that differed
  std::string first;   ///< the first mismatch, as the testbench printed it
};

/// The outcome of a run: `error` says why nothing could be compared
/// (iverilog missing, a compile error); otherwise one result per case label.
struct LockStepReport {
  std::string error;
  std::map<std::string, CaseResult> cases;
  std::string log; ///< iverilog's and vvp's output
  /// Verilator's lint of every case's parameterisation at once (one wrapper
  /// instantiating them all): empty when clean; lint_error says why it did
  /// not run (verilator missing).
  std::string lint, lint_error;
};

/// A set of cases proved together: one testbench file, one iverilog, one vvp.
class LockStep {
public:
  /// Files go to HWSIM_TEST_OUT/verilog_primitives/<name>.
  explicit LockStep(const std::string& name);
  LockStepCase& add(const std::string& label, const std::string& module);
  /// Elaborates every case, runs `vectors` clocks of each from `seed`, and
  /// compares under Icarus. `sources` are the module files to compile.
  LockStepReport run(long vectors, std::uint64_t seed, const std::vector<std::string>& sources);
  std::size_t size() const { return cases_.size(); }

private:
  struct Entry {
    std::unique_ptr<Simulator> sim;
    std::unique_ptr<LockStepCase> bench;
  };
  void record(std::size_t k, long vectors, std::uint64_t seed);
  std::string testbench(std::size_t k, const Entry& e, long vectors) const;
  std::string lint_wrapper() const;
  std::filesystem::path dir_;
  std::vector<Entry> cases_;
};

/// A sized Verilog literal of `words`, each `width` bits (≤ 128, two's
/// complement), the first in the low bits: "18'h0a5ff".
std::string verilog_hex(const std::vector<i128>& words, int width);

/// The folder of the Verilog library, blocks/primitives/verilog.
std::filesystem::path verilog_dir();
/// Runs `command` through the shell in `dir`; returns its exit status and
/// fills `output` with what it printed (stdout and stderr).
int run_in(const std::filesystem::path& dir, const std::string& command, std::string& output);
/// Whether `tool` is on PATH.
bool have_tool(const std::string& tool);

} // namespace hwsim::testing
