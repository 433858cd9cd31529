// An Fmax bound for a design no iCE40 holds whole: each of its parts (the
// sub-modules the export writes for a schematic's devices) placed and
// routed alone, its ports registered as the synthesis wrapper does, on the
// chosen device or else the other iCE40, and the bound the least of the
// parts' Fmax. Every path of the whole runs through its parts' logic, so no
// path of the whole is shorter than the longest inside one part: the least
// Fmax of the parts is an upper bound of the whole's (paths between parts,
// and the routing of the whole, are not in it). A part that fits neither
// device is split into its own sub-modules where it has any; one without
// any is reported unplaced, its logic alone. A top without sub-modules is
// its own one part (so it is tried on the other iCE40).
#pragma once

#include "host/hardware/synth.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hwsim::hardware {

/// A Verilog source of a design: its file name (NAME.v, NAME.hex) and text.
struct SourceFile {
  std::string name, text;
};

/// One sub-module instance in a module: `  MODULE NAME (` as the export
/// writes a device's instance (a primitive's, with `#(`, is not one).
struct SubInstance {
  std::string module, name;
};

/// The device instances of the module in `text`, in order, whose module is
/// among `modules` (the design's own modules, not the library's).
std::vector<SubInstance> sub_instances(const std::string& text, const std::vector<std::string>& modules);

/// A stable hash (FNV-1a, 64 bits) of module `top`'s text and of every
/// file it reaches: the modules it instantiates, down to the primitives,
/// and the memory images named in them. Two designs' parts with the same
/// hash are the same logic.
std::uint64_t module_hash(const std::vector<SourceFile>& files, const std::string& top);

/// One part as placed (or not).
struct PartResult {
  std::string path;      ///< its instance path: fig4_10.BVCOS (several, joined by ", ", when it repeats)
  std::string module;    ///< its Verilog module
  std::string target;    ///< where it was placed: ice40-up5k; empty: nowhere
  bool fallback = false; ///< placed on the other iCE40, not the chosen one
  std::optional<double> fmax_mhz;
  long luts = 0, carries = 0, flip_flops = 0, dsps = 0, logic_cells = 0;
  std::string note; ///< why not placed, or what its Fmax leaves out
  bool cached = false;
};

/// The bound over the parts.
struct FmaxBound {
  std::vector<PartResult> parts;
  std::optional<double> fmax_mhz; ///< the least placed part's Fmax; none when no part has one
  std::string bounding_path, bounding_module, bounding_target;
  std::vector<std::string> unplaced; ///< parts placed nowhere (their paths)
  /// Why the number is an upper bound (and what it leaves out).
  std::string note() const;
};

/// The bound of `parts`: the least Fmax of those placed, the part naming it.
FmaxBound bound_of(std::vector<PartResult> parts);

/// The other iCE40 to fall back to: ice40-up5k ↔ ice40-hx8k.
std::string fallback_target(const std::string& target);

/// Synthesises module `top` of the design on `target` and places it where
/// it fits (SynthReport::placed): hwsim_synth in hwsim synth; a test's stub.
using PlaceFn = std::function<SynthReport(const std::string& top, const std::string& target)>;

struct PartsRequest {
  std::vector<SourceFile> files;    ///< every file of the design
  std::vector<std::string> library; ///< the primitives' file names (adder.v): never a part
  std::string top;                  ///< the design's top module
  std::string top_path;             ///< its instance path's first name (the schematic: fig4_10)
  std::string target;               ///< ice40-up5k or ice40-hx8k
  std::filesystem::path cache;      ///< where parts' results are kept by hash; empty: none
  std::string cache_key;            ///< the tools' versions, clock and seed, in the cache's key
};

/// The parts of `r.top` and each one's result (`place` synthesises and
/// places one), split where one fits neither device; then the bound.
FmaxBound fmax_bound(const PartsRequest& r, const PlaceFn& place);

nlohmann::json to_json(const FmaxBound& b);
/// The parts as a table and the bound with what it leaves out.
std::string to_text(const FmaxBound& b);

} // namespace hwsim::hardware
