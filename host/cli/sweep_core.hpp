// The sweep engine shared by `hwsim sweep` and `hwsim summary`.
#pragma once

#include "host/cli/block_check.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"
#include "host/cli/reference_error.hpp"
#include "host/io/output.hpp"

#include <map>
#include <string>
#include <vector>

namespace hwsim::host {

struct OutputStats {
  std::string name;
  bool vector = false;     ///< three values a result (x, y, z or R, G, B)
  bool direction = false;  ///< a geometric vector: its angle and length are compared too
  ReferenceError err{1.0}; ///< every element against the reference, in LSBs of the output word
  double max_angle_deg = 0, max_len_err = 0;
  std::string worst;               ///< the inputs of the worst absolute error, 4 digits
  schematics::Values worst_inputs; ///< the same in full
};

struct VariantResult {
  std::string variant;
  std::vector<OutputStats> outputs;
  std::size_t runs = 0, outside = 0;
  std::uint64_t clocks = 0, results = 0;
  std::vector<BlockStats> blocks;          ///< with RunOptions::blocks: the block check over every sample
  std::vector<schematics::PortSpec> ports; ///< the variant's ports (a variant may have inputs the others lack)
};

/// What a sweep runs: schematic parameters, input ranges, and the variants
/// (the schematic's comparison parameter's values, unless the user fixed it).
struct SweepPlan {
  std::vector<std::string> params;
  std::map<std::string, schematics::Range> ranges;
  std::vector<std::vector<std::string>> variant_params;
  std::vector<std::string> variant_names;
};

/// Where `sweep --csv` rows go: to the file as they are made, a buffer at a
/// time, so a sweep of any length takes the same memory.
struct CsvStream {
  io::OutputFile* file = nullptr;
  bool header_written = false;
  std::string buffer;
  void flush() {
    file->write(buffer);
    buffer.clear();
  }
};

SweepPlan plan_sweep(const RunOptions& run);
/// What a reader of a variant's numbers must know, each prefixed by `who`:
/// samples outside the domain, elements without a finite reference,
/// elements left out of the relative error (a reference below one LSB).
std::vector<std::string> sweep_warnings(const VariantResult& r, const std::string& who);
/// Runs one variant over `samples` inputs; streams CSV rows when `csv` is
/// given; ticks `progress` once a sample.
VariantResult sweep_variant(const RunOptions& run, const std::vector<std::string>& params, const std::string& name,
                            std::size_t samples, std::uint64_t seed,
                            const std::map<std::string, schematics::Range>& ranges, CsvStream* csv,
                            Progress* progress = nullptr);

} // namespace hwsim::host
