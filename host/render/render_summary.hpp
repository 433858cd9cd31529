// What `hwsim render` says about a render once it has run: the report
// (--report, --json) and the text summary, both from one record of the
// render's figures, so that the two cannot disagree.
#pragma once

#include "host/cli/commands.hpp"
#include "host/image/image.hpp"
#include "host/render/hardware_shader.hpp"
#include "host/render/render_support.hpp"
#include "host/render/scene.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hwsim::host {

/// One stage's wall time: the report's time.KEY_s, and on the text's
/// "time:" line under `label` if `in_text`.
struct RenderLap {
  const char* key;
  const char* label;
  double s;
  bool in_text;
};

/// What a finished render produced and measured (borrowed: it lives in the
/// command's frame).
struct RenderSummary {
  const RenderCmdOptions& o;
  const render::Scene& scene;
  bool hardware;                        ///< a hardware method (else software)
  const render::Frame& method;          ///< the method's frame (its triangles and spans)
  const render::Metrics& metrics;       ///< the method against the reference, over covered pixels
  const render::HardwareStats& stats;   ///< the hardware's counts
  const render::AdaptiveCounts& counts; ///< the adaptive method's spans by kind
  const std::vector<BlockStats>& blocks;
  double reference_s = 0, wall = 0, cpu = 0;
  unsigned threads_used = 1;
  std::string schedule;      ///< compiled | delta | levelised
  int lanes = 0;             ///< instances in lock-step (0 or 1: one a thread)
  double build_s = 0;        ///< the lanes' library: built (or loaded from the cache) in
  bool built = false;        ///< built now (else from the cache)
  std::string schedule_note; ///< why the compiled schedule did not run, if it did not
  std::vector<RenderLap> laps;
  std::string out, ref, diff, report, vcd, gtkw; ///< the outputs written ("" where none)
  bool traced = false;                           ///< a traced pass wrote the VCD
  bool traced_in_lane = false;                   ///< that pass ran in a lane (HardwareOptions::traced_lane)
  double traced_build_s = 0;                     ///< building or finding that lane's library (in the pass)
  bool traced_built = false;                     ///< built by this run
  render::Window window;                         ///< the traced pass's
  std::size_t traced_spans = 0;
};

/// The report, as --report writes it and --json prints it.
nlohmann::json render_report(const RenderSummary& s);
/// The text summary `hwsim render` prints; `report` is render_report(s).
std::string render_text(const RenderSummary& s, const nlohmann::json& report);

} // namespace hwsim::host
