// Every arithmetic block of a schematic against exact arithmetic on its own
// input words (`hwsim run --blocks`): where the datapath rounds, by how much,
// and where it overflows. A multiplier's product, an adder's sum and a wired
// shift's word are compared, after each time step from the first clock on, with
// the exact value of what their inputs hold then; the difference is the
// block's own rounding (under an LSB) or, at an LSB or more, a wrap or
// saturation. A wired shift's dropped high wires are a bit field chosen on
// purpose, so it is compared modulo its word: only its dropped low wires
// count. Registers, counters, accumulators and PROMs are not checked. A
// block computes at every clock, used or not: an overflow may sit in a word
// a multiplexer discards (Fig. 2.7's SmS1, s − 1 while s < 1).
#pragma once

#include "blocks/benches/catalogue.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hwsim::host {

struct BlockStats {
  std::string instance;          ///< path below the schematic, as the figure labels it
  std::string kind;              ///< multiplier, adder, wired shift
  std::string formats;           ///< "s2.16 × s2.16 → s2.16"
  std::size_t changes = 0;       ///< time steps at which its inputs held new words
  double max_err_lsb = 0;        ///< max |output − exact| in the output's LSBs
  std::uint64_t worst_clock = 0; ///< the schematic's clock count when it occurred
  std::size_t worst_run = 0;     ///< in which computation (finish() calls before it)
  std::string worst_where;       ///< the caller's word for where it was (set_where), e.g. a render's span
  std::size_t overflows = 0;     ///< changes with |output − exact| ≥ 1 LSB: wrapped or saturated
};

/// What the table's last column says of each worst case: the clock (run),
/// the computation (a sweep's sample), or the caller's place (a render's span).
enum class BlockWhere { clock, sample, place };
/// The table `hwsim run --blocks` prints, and its JSON.
std::string block_table(const std::vector<BlockStats>& stats, BlockWhere where = BlockWhere::clock);
nlohmann::json block_json(const std::vector<BlockStats>& stats);

class BlockCheck final : public Tracer {
public:
  /// Finds the schematic's multipliers (combinational), adders, multi-operand
  /// adders and wired shifts, and attaches to its simulator.
  explicit BlockCheck(schematics::Bench& s);
  ~BlockCheck() override;
  BlockCheck(const BlockCheck&) = delete;
  BlockCheck& operator=(const BlockCheck&) = delete;

  void sample(std::uint64_t time_ps) override;
  /// Checks the settled state if no clock came in this computation yet (a
  /// combinational schematic's computation is that state).
  void settled();
  /// Ends a computation (after settled()): the next one's counts start afresh.
  void finish();
  /// Where the next computations are, for BlockStats::worst_where.
  void set_where(std::string where) { where_ = std::move(where); }
  const std::vector<BlockStats>& stats() const { return stats_; }
  /// The table `hwsim run --blocks` prints.
  std::string table() const { return block_table(stats_); }

private:
  struct Entry;
  void check();
  schematics::Bench& s_;
  std::vector<Entry> entries_;
  std::vector<BlockStats> stats_;
  bool sampled_ = false;
  std::size_t runs_ = 0; // finish() calls
  std::string where_;
  std::uint64_t start_cycles_ = 0; // the clock count the current computation began at
};

} // namespace hwsim::host
