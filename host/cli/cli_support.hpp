// Shared pieces of the hwsim subcommands: input parsing, errors and exit codes.
#pragma once

#include "blocks/benches/catalogue.hpp"

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hwsim::host {

/// A usage or input error: one line, exit status 2.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Runs `f`; a std::runtime_error it throws (a file that cannot be read or
/// written, say) becomes a UsageError — `prefix`, a space, its message — as
/// the fault of the option `prefix` names: one line, exit status 2.
template <class F> void as_usage_error(const std::string& prefix, F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const std::runtime_error& e) {
    throw UsageError(prefix + " " + e.what());
  }
}

/// Parses `NAME=VALUE` pairs (`x=0.3`, `a=0.6,0.8,0`) into values.
schematics::Values parse_inputs(const std::vector<std::string>& items);
/// Parses `NAME=VALUE` parameters; --frac-bits adds frac_bits.
schematics::Params make_params(const std::vector<std::string>& items, int frac_bits, const std::string& microcode_path,
                               const std::string& scheduling = "levelised");
/// --scheduling's value: "levelised" or "delta" (anything else: UsageError).
Scheduling scheduling_of(const std::string& name);
/// Builds the schematic, turning its construction errors into UsageErrors.
schematics::Instance build(const std::string& id, const schematics::Params& p);
/// Fills inputs the user left out with the schematic's documented example;
/// rejects names the schematic has no input for.
void default_inputs(const schematics::Bench& s, schematics::Values& in);

/// Options shared by every command that writes a VCD.
struct VcdRequest {
  std::string path;
  std::vector<std::string> globs;
  std::string window; ///< "FROM:TO" in ps, ns or us, empty for all
  bool reals = false;
  std::string window_option = "--vcd-time"; ///< the option that gave the window, for errors
};

/// Writes `text` to `path` through a temporary file renamed at the end
/// (io::OutputFile: a device written in place, folders made); throws
/// io::OutputError.
void write_file_atomic(const std::string& path, const std::string& text);

/// The length in bytes of the well-formed UTF-8 sequence that `s` starts
/// with (no overlong form, surrogate or code point past U+10FFFF), or 0
/// when it starts with none (or is empty).
std::size_t utf8_length(std::string_view s);
/// What a message quotes of text the user gave: at most `max` characters
/// (whole UTF-8 sequences; a byte that begins none shows as '?' and counts
/// as one), the rest elided as "…", so that a megabyte of input makes a
/// line of a message, not a megabyte of one.
std::string clip(std::string_view text, std::size_t max = 64);
/// `text` with its control characters (a newline, a tab, DEL) shown as '?':
/// a message stays one line whatever the user's text holds.
std::string printable(std::string text);

std::string format_value(double v);

/// A port's values as JSON shaped like the data: a scalar a number, a vector
/// (or colour) `[x, y, z]` (`[r, g, b]`), a span an array of numbers, a span
/// of vectors an array of `[x, y, z]`. A value that is not a finite number is
/// null.
nlohmann::json shaped_json(const schematics::PortSpec& port, const std::vector<double>& v);

/// A schematic's cost as `hwsim list --json` and `hwsim models --json` give
/// it: multipliers, adders, comparators, muxes, registers, register_bits,
/// prom_bits.
nlohmann::json cost_json(const schematics::Cost& c);

/// Columns a UTF-8 string takes on a terminal: one per code point (the
/// figure labels and tables hold Greek and Cyrillic letters, "§", "°", "×",
/// "→", no wide characters).
std::size_t display_width(const std::string& s);
/// `s` padded with spaces on the right to `width` columns.
std::string pad_right(const std::string& s, std::size_t width);

/// The table `hwsim run` prints: a header, then a row per output element —
/// the hardware's value, the float reference's for inputs `in`, the absolute
/// and relative error and the error in units of the output word's last place;
/// "-" where an error cannot be computed (no finite reference) or a relative
/// error means nothing (|reference| below one LSB), with a line saying so.
std::string result_table(const schematics::Bench& s, const schematics::Values& in);

} // namespace hwsim::host
