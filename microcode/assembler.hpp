// Microprograms: text, one microinstruction a line, assembled against the
// control ports and status signals a schematic declares. The text files in
// microcode/ are the source of truth and are built into the binary.
//
// Syntax (one instruction a line; `#` or `;` starts a comment):
//   [label:] {CONTROL | CONTROL=VALUE} [if [!]STATUS goto LABEL | goto LABEL] [done]
// A 1-bit control named alone is asserted; a wider one needs `=VALUE`
// (decimal or 0x hex). Controls not named are 0 during that clock.
//
// The control word is declared in the text, as the definition part of the
// old microassemblers did it (each line anywhere, in order, LSB first):
//   .field  NAME WIDTH "MEANING"     a control field, WIDTH 1 to 64 bits
//   .status NAME "MEANING"           a status signal the program may branch on
// The built-in programs declare the control word their device wires; a
// program for a device (a --microcode file) may leave the declarations out,
// or must declare that same word.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hwsim::microcode {

/// A control port of a schematic that microcode may drive.
struct ControlField {
  std::string name; ///< as written in microcode and shown in the figure: "PSm.en", "MS.sel"
  int width = 1;
  std::string meaning;
};

/// A 1-bit status signal microcode may branch on ("Xneg", "PSm.sign", "CT.tc").
struct StatusInput {
  std::string name;
  std::string meaning;
};

enum class Branch : std::uint8_t { next, always, if_set, if_clear };

struct Microinstruction {
  std::vector<std::uint64_t> values; ///< one per control field, in field order
  Branch branch = Branch::next;
  int status = -1; ///< index into the program's status list for if_set / if_clear
  int target = -1; ///< branch target address
  bool done = false;
  int line = 0;     ///< source line
  std::string text; ///< source text without comment
  std::string label;
};

struct Program {
  std::string file; ///< where it came from (a path, or "builtin:NAME")
  std::vector<ControlField> fields;
  std::vector<StatusInput> status;
  std::vector<Microinstruction> code;
  std::map<std::string, int> labels;

  /// Control-word layout: [done | target | status select | fields…], LSB first
  /// from the fields. Widths in bits.
  int target_bits() const;
  int select_bits() const; ///< encodes next / always / status i set / status i clear
  int word_bits() const;
  /// The control PROM's word for address `pc`.
  std::uint64_t encode(std::size_t pc) const;
  /// Human-readable listing with addresses and control words.
  std::string listing() const;
};

/// Every mistake in a microprogram, one `file:line: message` per line.
class AssemblyError : public std::runtime_error {
public:
  AssemblyError(const std::string& what, std::vector<std::string> lines)
      : std::runtime_error(what), messages(std::move(lines)) {}
  std::vector<std::string> messages;
};

/// The most a microprogram may hold: its text, and its instructions (the
/// control PROM's words). The shipped ones are under 4 KiB and 64 words.
inline constexpr std::size_t max_text_bytes = std::size_t{1} << 20;
inline constexpr std::size_t max_instructions = 4096;
/// The most mistakes an AssemblyError lists (then "… and N more").
inline constexpr std::size_t max_messages = 20;

/// Assembles `text` against the control word it declares; throws
/// AssemblyError listing every problem (up to max_messages), each quoting at
/// most 64 characters of a token.
Program assemble(std::string_view text, std::string file);
/// Assembles `text` against a device's control word: `fields` and `status`
/// (their meanings are what the program keeps). Declarations in `text` are
/// optional; where it has any, they must name the same fields, of the same
/// widths, and the same status signals, in the same order: the first that
/// differs is the error.
Program assemble(std::string_view text, std::string file, std::vector<ControlField> fields,
                 std::vector<StatusInput> status);

/// Text of a built-in microprogram ("fig3_3"); throws std::out_of_range.
std::string_view builtin(std::string_view name);
/// Names of all built-in microprograms.
std::vector<std::string> builtin_names();

} // namespace hwsim::microcode
