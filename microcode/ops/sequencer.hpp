// The sequencer's words (microcode/sequencer.hpp): the CROM's address mux,
// the decode of its word into the control fields, and the micro-program
// counter's next value (a jump when the word's condition holds, the next
// address otherwise, and idle after the `done` bit).
#pragma once

#include <cstdint>
#include <span>

namespace hwsim::ops {

struct Sequencer {
  static constexpr const char* kind = "Sequencer";
  std::span<const std::uint64_t> shift, mask; // per control field: its place in the word, its width's mask
  int sel_shift;                              // the condition select: 0 next, 1 jump, 2 + 2k(+1) status k (inverted)
  std::uint64_t sel_mask;
  int target_shift; // the jump's address
  std::uint64_t target_mask;
  int done_shift;        // the last instruction's bit
  unsigned status;       // status inputs
  std::uint64_t pc_mask; // uPC's width

  template <class V> constexpr void visit(V&& v) const {
    v("shift", shift);
    v("mask", mask);
    v("sel_shift", sel_shift);
    v("sel_mask", sel_mask);
    v("target_shift", target_shift);
    v("target_mask", target_mask);
    v("done_shift", done_shift);
    v("status", status);
    v("pc_mask", pc_mask);
  }

  /// in: busy, upc; out: addr (uPC while running, 0 when starting).
  constexpr void address(const std::uint64_t* in, std::uint64_t* out) const { out[0] = in[0] & 1 ? in[1] : 0; }
  /// in: word, busy, start; out: the controls (all low when idle).
  constexpr void decode(const std::uint64_t* in, std::uint64_t* out) const {
    const bool active = (in[1] | in[2]) & 1;
    for (std::size_t i = 0; i < shift.size(); ++i) out[i] = active ? (in[0] >> shift[i]) & mask[i] : 0;
  }
  /// in: busy, start, word, upc, done, the status inputs; out: upc, busy,
  /// done. False: idle, it holds.
  constexpr bool tick(const std::uint64_t* in, std::uint64_t* out) const {
    const bool busy = in[0] & 1;
    const std::uint64_t word = in[2];
    if (!busy && !(in[1] & 1)) return false;
    if ((word >> done_shift) & 1) {
      out[0] = 0, out[1] = 0, out[2] = 1;
      return true;
    }
    const std::uint64_t sel = (word >> sel_shift) & sel_mask;
    bool taken = sel == 1;
    if (sel >= 2) {
      const std::uint64_t k = (sel - 2) / 2;
      // (A select over the constant count, not an index: compiled, the
      // words stay in registers.)
      bool s = false;
      for (unsigned j = 0; j < status; ++j) s = j == k ? in[5 + j] & 1 : s;
      taken = (sel & 1) ? !s : s;
    }
    const std::uint64_t here = busy ? in[3] : 0;
    out[0] = (taken ? (word >> target_shift) & target_mask : here + 1) & pc_mask;
    out[1] = 1, out[2] = 0;
    return true;
  }
};

} // namespace hwsim::ops
