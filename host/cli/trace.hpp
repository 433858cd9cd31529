// A VCD of a schematic as the host asks for it, with its GTKWave save file.
#pragma once

#include "blocks/benches/catalogue.hpp"
#include "host/cli/cli_support.hpp"
#include "hwsim/trace/vcd.hpp"

#include <memory>

namespace hwsim::host {

class Trace {
public:
  /// Starts dumping now, the file's folder made if missing; throws
  /// UsageError for a bad window or glob or a file that cannot be made, its
  /// message opening with `what` (the option or command that asked).
  Trace(schematics::Bench& s, const VcdRequest& r, const std::string& what = "--vcd");
  /// Renames the VCD into place and writes the .gtkw beside it.
  void close();
  const std::string& path() const { return path_; }

private:
  schematics::Bench& s_;
  std::string path_;
  bool reals_;
  std::unique_ptr<VcdWriter> vcd_;
};

/// `x.vcd` → `x.gtkw`.
std::string gtkw_path_for(const std::string& vcd_path);

} // namespace hwsim::host
