// Test-side reader and strict validator for Value Change Dump files
// (IEEE 1364-2001 section 18, four-state VCD).
//
// parse_vcd() accepts only what a conforming writer may produce and, in a few
// places, only what this project's writer is meant to produce (full-width
// vectors, one identifier code per variable, every variable initialised once
// by a single `$dumpvars` at `#0`). Any violation throws std::runtime_error
// whose message starts with "line N: " (N is 1-based; errors found at the end
// of the input name the last line).
//
// Declaration section:
//   * `$date`, `$version`, `$comment` ... `$end`: optional, at most one `$date`
//     and one `$version`; `$comment` may appear any number of times anywhere.
//   * `$timescale N UNIT $end`: required, exactly once; N is 1, 10 or 100 and
//     UNIT one of s ms us ns ps fs ("1ns" and "1 ns" are both accepted).
//   * `$scope TYPE NAME $end` (TYPE: module task function begin fork) and
//     `$upscope $end` must balance by `$enddefinitions`.
//   * `$var TYPE WIDTH ID REFERENCE $end`: TYPE one of event integer parameter
//     real reg supply0 supply1 time tri triand trior trireg tri0 tri1 wand
//     wire wor; WIDTH a decimal >= 1; ID made of printable ASCII 33..126 and
//     not declared before; REFERENCE is NAME, optionally followed (as a
//     separate token or attached) by `[msb:lsb]` (|msb-lsb|+1 must equal
//     WIDTH) or `[index]` (WIDTH must be 1). Two variables with the same full
//     path are an error.
//   * `$enddefinitions $end`: required.
// Simulation section:
//   * `#T` (decimal, fits in 64 bits) strictly increasing.
//   * exactly one `$dumpvars ... $end`, at time 0 (so `#0` must precede it),
//     before any other value change, setting every declared variable exactly
//     once.
//   * value changes: `0id` `1id` `xid` `zid` (X/Z accepted, stored lowercase)
//     only for width-1 non-real variables; `b<bits> id` only for non-real
//     variables of width >= 2 with exactly WIDTH bits of 0 1 x z; `r<real> id`
//     only for `real` variables, <real> a decimal number such as 1.25, -3,
//     6.02e23 (no inf/nan). Unknown ids and changes before the first `#T`
//     are errors.
//   * `$dumpoff` / `$dumpon` / `$dumpall` ... `$end` blocks hold value changes
//     (recorded in `changes`); `$comment` blocks are skipped.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hwsim::testing {

struct VcdVar {
  std::string type;      // "wire", "reg", "real", "integer", ...
  int width = 0;         // declared size
  std::string id;        // identifier code
  std::string path;      // scopes + name, dotted, without any range: "fig3_3.PSm.q"
  std::string reference; // reference as written, tokens joined by one space:
                         // "q", "data [7:0]", "data[7:0]"
};

struct VcdChange {
  std::uint64_t time = 0;
  std::string id;
  // Width-1 vars: "0", "1", "x" or "z". Vectors: the bits as written
  // (exactly `width` characters of 0 1 x z, msb first), e.g. "00001100".
  // Reals: "r" followed by the number as written, e.g. "r1.25".
  std::string value;
};

struct VcdFile {
  std::string timescale;                      // normalised, no space: "1ns", "10ps", "100us"
  std::vector<VcdVar> vars;                   // in declaration order
  std::vector<VcdChange> changes;             // value changes AFTER $dumpvars, in file order
  std::map<std::string, std::string> initial; // id -> value from $dumpvars (time 0)
  std::uint64_t end_time = 0;                 // last #T
};

// Parses and validates; throws std::runtime_error("line N: message").
VcdFile parse_vcd(const std::string& text);

// Reads the whole file and parses it; throws std::runtime_error if the file
// cannot be read (message names the path) or on any violation.
VcdFile read_vcd_file(const std::string& path);

// The variable with that full dotted path (e.g. "top.sub.data"); nullptr if none.
const VcdVar* find_var(const VcdFile& file, const std::string& path);

// The full dotted paths of its variables, sorted.
std::vector<std::string> var_paths(const VcdFile& file);

// Value of the variable with that full dotted path at time t: the latest
// change at or before t, else its $dumpvars value. Throws std::runtime_error
// if the path is unknown.
std::string value_at(const VcdFile& file, const std::string& path, std::uint64_t t);

// Number of femtoseconds per VCD time unit for a normalised timescale
// ("10ps" -> 10000). Throws std::runtime_error if it is not valid.
std::uint64_t timescale_fs(const std::string& timescale);

} // namespace hwsim::testing
