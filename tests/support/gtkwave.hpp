// Headless GTKWave probe for tests: loads a VCD (and optionally a .gtkw save
// file) in GTKWave under xvfb-run, runs tests/support/gtkwave_probe.tcl and
// returns what GTKWave saw. See tests/support/GTKW_NOTES.md.
//
// GTKWave 3.3.118 facility names (gtkwave::getFacName), for a VCD declaring
//   $scope module top $end $scope module sub $end
//   $var wire 1 ! clk $end            -> "top.clk"      (if clk is in top)
//   $var wire 8 " data [7:0] $end     -> "top.sub.data[7:0]"
//   $var wire 4 # n $end  (no range)  -> "top.sub.n[3:0]" (GTKWave adds [W-1:0])
//   $var wire 4 $ o [8:5] $end        -> "top.sub.o[8:5]"
//   $var wire 1 % one [0:0] $end      -> "top.sub.one[0]"
//   $var real 64 & temp $end          -> "top.sub.temp"  (no range; vtype "real")
//   $var integer 32 ' cnt $end        -> "top.sub.cnt"   (no range; vtype "integer")
// GTKWave sorts the facilities by name. gtkwave_base_name() strips the
// trailing "[...]" so the names compare with VcdVar::path.
//
// Times (min_time, max_time, marker times) are in GTKWave's units: VCD time
// multiplied by the timescale number, in the timescale's unit (a VCD with
// "$timescale 10ps $end" and last "#5" gives max_time 50, time_dimension "p").
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hwsim::testing {

struct GtkwaveTrace {
  std::size_t index = 0;   // row in the wave window (0-based)
  std::uint64_t flags = 0; // TR_* flags as decimal; the .gtkw "@" line is the same value in hex
  std::string name;        // as shown: usually without the hierarchy ("data[7:0]"),
                           // the group/comment text for group and comment rows
};

struct GtkwaveView {
  bool ran = false;              // false if gtkwave, xvfb-run, Xvfb or xauth is not installed
  std::vector<std::string> facs; // gtkwave::getFacName 0..n-1, e.g. "top.sub.data[7:0]"
  std::uint64_t min_time = 0, max_time = 0;
  std::string raw_output; // the probe's stdout

  // Further facts the probe prints.
  std::vector<std::string> fac_types; // gtkwave::getFacVtype, parallel to facs: "wire", "real", ...
  std::string dump_file;              // gtkwave::getDumpFileName
  std::string save_file;              // gtkwave::getSaveFileName ("" without a save file)
  std::string time_dimension;         // gtkwave::getTimeDimension: "n", "p", "u", ...
  std::int64_t marker = -1;           // gtkwave::getMarker after loading (-1: none)
  std::int64_t window_start = 0;      // gtkwave::getWindowStartTime (a save file's [timestart])
  std::int64_t window_end = 0;        // gtkwave::getWindowEndTime (depends on zoom and window size)
  std::vector<GtkwaveTrace> traces;   // every wave-window row (groups and comments included)
  std::vector<std::string> shown;     // gtkwave::getDisplayedSignals: full names of signal rows
  // time -> value of each trace (indexed like `traces`) with the marker at that time,
  // formatted as the trace's flags say ("0C" hex, "12" decimal, "-0.5" fixed point, "2.5" real;
  // "" for group/comment rows and for rows inside a closed group).
  std::map<std::uint64_t, std::vector<std::string>> values;
};

// True if gtkwave, xvfb-run, Xvfb and xauth are all on PATH.
bool gtkwave_available();

// Runs, with a timeout (60 s for GTKWave itself),
//   xvfb-run -a gtkwave -f VCD [-a GTKW] -S HWSIM_SOURCE_DIR/tests/support/gtkwave_probe.tcl
// and parses the probe's output. For each of marker_times (GTKWave units,
// see above) the probe places the marker there and records every trace's
// value in `values`. Returns ran == false (and nothing else) if the tools
// are not installed. Throws std::runtime_error, with GTKWave's output, if the
// tools are installed but the probe did not complete (e.g. GTKWave could not
// load the file), after a few retries against X-server start-up races.
GtkwaveView probe_with_gtkwave(const std::string& vcd_path, const std::string& gtkw_path = "",
                               const std::vector<std::uint64_t>& marker_times = {});

// Whether the probe ran; if not (the tools are not installed), the test's
// log says its GTKWave check is skipped.
bool gtkwave_ran(const GtkwaveView& view);

// "top.sub.data[7:0]" -> "top.sub.data"; "top.one[0]" -> "top.one"; "top.clk" unchanged.
std::string gtkwave_base_name(const std::string& fac);

// gtkwave_base_name of each, sorted (GTKWave's own order is by full name).
std::vector<std::string> gtkwave_base_names(const std::vector<std::string>& facs);

} // namespace hwsim::testing
