// The subcommands; main.cpp only parses options and calls these.
#pragma once

#include "host/cli/cli_support.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace hwsim::host {

struct RunOptions {
  std::string id;
  std::vector<std::string> inputs;
  std::vector<std::string> params;
  int frac_bits = 0;
  std::string microcode;
  VcdRequest vcd;
  bool json = false;
  std::string scheduling = "levelised"; ///< levelised | delta
  bool blocks = false;                  ///< run: every arithmetic block against exact arithmetic on its inputs
  int lanes = 1;                        ///< sweep: samples simulated side by side in lock-step lanes (compiled::Lanes)
};

struct SweepOptions {
  RunOptions run;
  std::size_t samples = 2000;
  std::uint64_t seed = 1;
  std::string csv;
};

int cmd_list(bool json);
/// `hwsim scenes`: the shipped scenes with their descriptions.
int cmd_scenes(bool json);
int cmd_sweep(const SweepOptions& o);
int cmd_summary(int chapter, std::size_t samples, bool markdown, bool json);
/// `compiled`: built under the compiled schedule, whose section it adds;
/// `cpp`: prints only the C++ the compiled schedule built.
int cmd_describe(const std::string& id, bool dot, bool json, const std::vector<std::string>& params, int frac_bits,
                 const std::string& microcode, bool compiled = false, bool cpp = false);
int cmd_run(const RunOptions& o);
/// `terminal`: the commands come from a person at a terminal (libedit reads
/// them, Ctrl-C interrupts a run); otherwise from `in`, a script whose
/// failed commands and expectations make the exit status 1.
int cmd_step(const RunOptions& o, std::istream& in, std::ostream& out, std::ostream& err, bool terminal);

struct ModelsOptions {
  bool json = false;
  std::size_t samples = 2000; ///< values of γ per exponent
  int frac_bits = 0;          ///< 0: each model's default
};
int cmd_models(const ModelsOptions& o);

struct RenderCmdOptions {
  std::string scene;               ///< name or path; empty: the default job
  std::string method = "baseline"; ///< baseline|bisect|quadratic|fwd-diff|angular (hardware), gouraud|adaptive
  std::string brdf = "blinn";      ///< phong|blinn|cq2|cq7|lyon4|lyon8|schlick
  int width = 0, height = 0;       ///< 0: the scene's
  std::string out, ref, diff, report, ref_exr, vcd, vcd_window;
  std::vector<std::string> vcd_signals;
  bool vcd_reals = false;
  bool vcd_lane = false;           ///< the traced pass in one lane of the compiled schedule (BenchLanes::show)
  int threads = 0;                 ///< 0: every core
  std::vector<std::string> params; ///< fig4_10 parameters NAME=VALUE
  std::string ref_interp = "linear";
  std::string adaptive_rule = "corrected";
  std::string point_light; ///< "centre": the angular method holds a point light's L, H per span
  bool blocks = false;     ///< check every arithmetic block of fig4_10 over the frame
  int diff_levels = 8;     ///< the heat map's full scale, 8-bit levels
  /// The simulator's: levelised | delta | compiled; empty: compiled in lanes
  /// where a C++ compiler builds the netlist, else levelised.
  std::string scheduling;
  int lanes = 8; ///< under the compiled schedule: instances in lock-step (1: one instance, as before)
  bool json = false;
};
int cmd_render(const RenderCmdOptions& o);

struct ClaimsOptions {
  bool json = false;
  bool hardware = false; ///< the cost of each complete method instead of the claims
  std::string bench;     ///< a bench/cpu_bench summary to read; empty: time a short loop here
  int samples = 20001;   ///< dense grid points per interval for the error claims
  bool formulas = false; ///< C10's images from the methods' formulas only (quicker than the hardware)
};
int cmd_claims(const ClaimsOptions& o);

struct ReportOptions {
  std::string out = "docs/report"; ///< the folder the report is written to
  std::string bench;               ///< as ClaimsOptions::bench
  int samples = 20001;             ///< as ClaimsOptions::samples
  bool quick = false;              ///< fewer samples and smaller images (tests)
  bool formulas = false;           ///< images from the methods' formulas only, not the simulated hardware
};
int cmd_report(const ReportOptions& o);

struct BenchOptions {
  bool json = false;
  bool quick = false;               ///< shorter runs, fewer repeats: under a minute
  std::uint64_t clocks = 0;         ///< 0: each schematic's default
  unsigned repeats = 0;             ///< 0: 5 (3 with --quick)
  unsigned threads = 0;             ///< hwsim's multi-threaded rows; 0: the machine's cores
  std::string only;                 ///< one schematic id; empty: all
  std::string peers;                ///< the peers' build directory; empty: the one built with hwsim
  std::string trace_dir;            ///< where traced runs write their VCDs; empty: a temporary directory
  std::vector<std::string> engines; ///< hwsim, hwsim-delta, handwritten, verilator, systemc, icarus; empty: all
  bool untraced = false;            ///< skip the traced rows
  int lanes = 8;                    ///< the hwsim-lanes rows' instances in lock-step
  bool render_scaling = false;      ///< the default render's time against its size instead of the rows
};
int cmd_bench(const BenchOptions& o);
int cmd_render_scaling(const BenchOptions& o);

} // namespace hwsim::host
