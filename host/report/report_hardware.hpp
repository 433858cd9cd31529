// The report's hardware section: the whole Fig. 4.10 subsystem of every
// complete method through Yosys and nextpnr (scripts/synth-ice40.sh writes
// the data, docs/report/synth-ice40.json, built into the binary so that the
// report runs no synthesis), beside the gate-equivalent estimate, and the
// thesis's speed-up claims restated as pixels per second at equal area and
// area at equal rate.
#pragma once

#include "host/report/claims.hpp"
#include "host/report/report_doc.hpp"

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hwsim::host::report {

/// A synthesis data file that is not what scripts/synth-ice40.sh writes:
/// the message names the file and the field.
class SynthDataError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// One part of a subsystem placed alone (hwsim synth's Fmax bound).
struct SynthPart {
  std::string path, module, target; ///< target empty: placed on neither iCE40
  bool fallback = false;            ///< on the other iCE40 than the data's
  std::optional<double> fmax_mhz;
  long luts = 0, dsps = 0;
};

/// One method's subsystem as synthesised (the design alone, without the
/// wrapper's pin registers).
struct SynthMethod {
  std::string normals, specular; ///< fig4_10's method and brdf
  long luts = 0, carries = 0, flip_flops = 0, dsps = 0, ram_bits = 0;
  bool fits = false;
  std::string fit_reason;
  std::optional<double> fmax_mhz;
  std::string fmax_note;
  std::optional<double> bound_mhz; ///< the least Fmax of the parts, each placed alone: an upper bound
  std::string bounding_part, bounding_target;
  std::vector<SynthPart> parts; ///< empty: no bound in the data
  std::vector<std::string> unplaced;
  long span_m9 = 0, span_m33 = 0; ///< clocks of one span of 9 and of 33 pixels
  /// The clock the rates are at: the Fmax when the whole was placed, else the bound.
  std::optional<double> clock_mhz() const { return fmax_mhz ? fmax_mhz : bound_mhz; }
  /// The slope of the span's clocks over its pixels.
  double clocks_per_pixel() const { return static_cast<double>(span_m33 - span_m9) / 24.0; }
  /// "method=bisect brdf=cq2", as claims::SubsystemCost::params.
  std::string params() const { return "method=" + normals + " brdf=" + specular; }
};

struct SynthData {
  std::string target, device, yosys, nextpnr;
  std::vector<SynthMethod> methods;
};

/// Reads the file's text; `name` names it in errors. Throws SynthDataError.
SynthData read_synth_data(const std::string& text, const std::string& name);

/// The committed data file, as built into the binary.
const char* embedded_synth_data();

void hardware_section(Doc& d, const SynthData& s, const std::vector<claims::MethodCost>& costs);

} // namespace hwsim::host::report
