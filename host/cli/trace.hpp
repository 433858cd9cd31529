// A VCD of a schematic as the host asks for it, with its GTKWave save file:
// opened zoomed to the whole dump, with markers where start rose and where
// the computation was last done.
#pragma once

#include "blocks/benches/catalogue.hpp"
#include "host/cli/cli_support.hpp"
#include "host/io/output.hpp"
#include "hwsim/trace/gtkw.hpp"
#include "hwsim/trace/vcd.hpp"

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace hwsim::host {

class Trace {
public:
  /// The VCD's file and its save file's (none for a VCD written in place).
  struct Files {
    std::unique_ptr<io::OutputFile> vcd, gtkw;
  };
  /// Opens them ahead of the trace, for a command that checks every output
  /// before it starts work.
  static Files open_files(const std::string& path, const std::string& what);
  /// Starts dumping now into a temporary (or in place, for a device or a
  /// FIFO), into `files` if opened ahead; throws UsageError for a bad window
  /// or glob and io::OutputError for a file that cannot be written, the
  /// message opening with `what` (the option or command that asked).
  Trace(schematics::Bench& s, const VcdRequest& r, const std::string& what = "--vcd", Files files = {});
  ~Trace();
  /// Ends the dump and writes the save file beside it, both still in their
  /// temporaries: for a command that commits them with its other outputs.
  /// Throws io::OutputError naming why a write failed.
  void finish();
  /// finish(), then both renamed into place (their folders made).
  void close();
  /// The files to commit after finish().
  std::vector<io::OutputFile*> outputs();
  const std::string& path() const { return path_; }
  /// The save file's path; empty when there is none (a VCD written to a
  /// device or a FIFO has no file for GTKWave to open).
  const std::string& gtkw_path() const { return gtkw_path_; }

private:
  class Marks;
  schematics::Bench& s_;
  std::string path_, gtkw_path_;
  bool reals_;
  std::uint64_t begin_ps_ = 0, end_ps_ = UINT64_MAX; // the window asked for
  Files files_;
  std::unique_ptr<VcdWriter> vcd_;
  std::unique_ptr<Marks> marks_;
};

/// `x.vcd` → `x.gtkw`.
std::string gtkw_path_for(const std::string& vcd_path);

/// "FROM:TO", each a time in ps, ns or us ("5ns:45ns", "5000:45000" in ps),
/// as picoseconds; throws UsageError naming `option`.
std::pair<std::uint64_t, std::uint64_t> parse_time_window(const std::string& text, const std::string& option);

} // namespace hwsim::host
