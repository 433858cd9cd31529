// Export of a catalogue schematic (export.hpp).
#include "host/hardware/export.hpp"

#include "host/io/output.hpp"

#include <cstdlib>
#include <memory>

namespace hwsim::hardware {

Export export_schematic(const std::string& id, const schematics::Params& params) {
  Export e{schematics::instantiate(id, params), {}};
  verilog::Options o;
  o.library = verilog_library();
  if (const char* fault = std::getenv("HWSIM_VERILOG_FAULT")) o.fault = fault;
  e.design = verilog::write(e.bench.top->device(), o);
  return e;
}

void write_design(const verilog::Design& d, const std::string& option, const std::string& dir) {
  std::vector<std::unique_ptr<host::io::OutputFile>> files;
  std::vector<host::io::OutputFile*> set;
  for (const verilog::File& f : d.files) {
    files.push_back(std::make_unique<host::io::OutputFile>(option, dir + "/" + f.name));
    files.back()->write(f.text);
    files.back()->finish();
    set.push_back(files.back().get());
  }
  host::io::commit(set);
}

} // namespace hwsim::hardware
