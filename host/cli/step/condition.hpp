// The conditions of a step session's `break`, `watch` and `expect`: a small
// language of its own (the tool's command language, not a data format), so
// a hand-written parser.
//
//   condition := and { '||' and }
//   and       := unary { '&&' unary }
//   unary     := '!' unary | '(' condition ')' | SIGNAL [OP VALUE | 'changed']
//   OP        := == != < <= > >=
//   VALUE     := a decimal (1.57, -0.25, 3), raw bits (0x191ec, 0b101)
//                or a microcode label (loop) for an address signal (SEQ.uPC)
//
// A signal alone means "≠ 0". A decimal is rounded to the nearest word of
// the signal's format (half to even, as inputs are) and compared as a
// number; raw bits are the word itself, read in the signal's format (so
// 0x1ffffff is −1 in an s9.16 word). The comparison is exact either way: a
// decimal beyond the format's range compares as the number it is.
#pragma once

#include "hwsim/core/signal.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hwsim::host::step {

/// A signal a condition names.
struct NamedSignal {
  std::size_t index = 0; ///< in the simulator's signal list (stable across identical builds)
  Format format;
  std::string name; ///< as the session shows it (PSm.q)
  /// Microcode labels and their addresses, for a signal holding an address
  /// (SEQ.uPC, SEQ.addr); null otherwise.
  const std::map<std::string, int>* labels = nullptr;
  std::string labels_file; ///< the microprogram the labels are from, for errors
};

/// Resolves a name as the user wrote it; throws std::invalid_argument.
using Resolve = std::function<NamedSignal(const std::string&)>;

class Condition {
public:
  /// Parses `text`; throws std::invalid_argument naming the problem and
  /// the column it is at.
  static Condition parse(std::string_view text, const Resolve& resolve);

  /// Holds now? `now` are the signals by index, `before` their words one
  /// clock earlier (for `changed`).
  bool eval(std::span<Signal* const> now, std::span<const std::uint64_t> before) const;
  /// Has a `changed` term: an event, not a level.
  bool has_change() const { return has_change_; }
  const std::string& text() const { return text_; }
  /// The signals it reads, each once, in the order written.
  const std::vector<NamedSignal>& signals() const { return signals_; }

private:
  enum class Op : std::uint8_t { eq, ne, lt, le, gt, ge, changed, nonzero, and_, or_, not_ };
  struct Node {
    Op op;
    std::size_t sig = 0; ///< index into the simulator's signals (comparisons)
    Format format;
    i128 rhs = 0;       ///< the value compared with, as a raw integer of `format`
    int a = -1, b = -1; ///< operands (and, or, not)
  };
  class Parser;
  bool eval(int node, std::span<Signal* const> now, std::span<const std::uint64_t> before) const;

  std::vector<Node> nodes_;
  int root_ = -1;
  bool has_change_ = false;
  std::string text_;
  std::vector<NamedSignal> signals_;
};

/// A decimal `text` as a raw integer of `f`, rounded half to even, exact
/// beyond the format's range (clamped at ±2^100); false if not a decimal.
bool decimal_raw(std::string_view text, Format f, i128& raw);

} // namespace hwsim::host::step
