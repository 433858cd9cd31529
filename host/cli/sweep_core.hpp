// The sweep engine shared by `hwsim sweep` and `hwsim summary`.
#pragma once

#include "host/cli/block_check.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/progress.hpp"

#include <map>
#include <string>
#include <vector>

namespace hwsim::host {

struct OutputStats {
  std::string name;
  bool vector = false;    ///< three values a result (x, y, z or R, G, B)
  bool direction = false; ///< a geometric vector: its angle and length are compared too
  double max_abs = 0, sum_abs = 0, max_rel = 0, max_lsb = 0;
  double max_angle_deg = 0, max_len_err = 0;
  std::size_t count = 0;
  std::string worst;              ///< the inputs of the worst absolute error, 4 digits
  schematics::Values worst_inputs; ///< the same in full
};

struct VariantResult {
  std::string variant;
  std::vector<OutputStats> outputs;
  std::size_t runs = 0, outside = 0;
  std::uint64_t clocks = 0, results = 0;
  std::vector<BlockStats> blocks; ///< with RunOptions::blocks: the block check over every sample
};

/// What a sweep runs: schematic parameters, input ranges, and the variants
/// (the schematic's comparison parameter's values, unless the user fixed it).
struct SweepPlan {
  std::vector<std::string> params;
  std::map<std::string, schematics::Range> ranges;
  std::vector<std::vector<std::string>> variant_params;
  std::vector<std::string> variant_names;
};

SweepPlan plan_sweep(const RunOptions& run);
/// Runs one variant over `samples` inputs; appends CSV rows when `csv` is
/// given; ticks `progress` once a sample.
VariantResult sweep_variant(const RunOptions& run, const std::vector<std::string>& params, const std::string& name,
                            std::size_t samples, std::uint64_t seed,
                            const std::map<std::string, schematics::Range>& ranges, std::string* csv,
                            Progress* progress = nullptr);

} // namespace hwsim::host
