// The thesis's claims C1–C11 (docs/THESIS.md §6), measured: the error claims by
// dense sweeps of the formulas in double and, separately, of the schematics
// at their default formats; the worked example recomputed; the Fig. 4.9
// triangle's MNSE; the speed claims on the CPU (host/report/cpu_kernels.hpp); and
// the hardware cost of each complete method (normal path + specular model)
// with a gate-equivalent estimate. `hwsim claims` prints them and
// `hwsim report` publishes them.
#pragma once

#include "blocks/benches/bench.hpp"
#include "host/image/image.hpp"
#include "host/render/reference.hpp"
#include "host/render/render_types.hpp"
#include "host/report/cpu_kernels.hpp"

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hwsim::claims {

/// holds / fails: the measurement settles it; conditional: it holds only
/// under a stated condition (fitted coefficients, one baseline of two);
/// inconclusive: a timed claim whose measured spread reaches both sides of
/// the claimed factor (or lacks a timing), so the numbers do not decide.
enum class Verdict { holds, fails, conditional, inconclusive };
/// "holds", "fails", "conditional", "inconclusive" (the JSON spelling).
const char* verdict_name(Verdict v);

/// One row of the table.
struct Claim {
  std::string id;      ///< "C1"
  std::string where;   ///< "§2.1"
  std::string claimed; ///< what the thesis says
  std::string method;  ///< how this tool measured it
  nlohmann::json measured;
  Verdict verdict = Verdict::fails;
  std::string finding; ///< the result in a sentence: claimed beside measured
};

// ------------------------------------------------------------------ errors ---

/// The relative errors the claims report are taken where the reference is at
/// least this: one LSB of the schematics' output words at their default 16
/// fraction bits, as `run` and `sweep` do (below it a relative error measures
/// the word, not the approximation). The formulas in double use it too, so
/// the two columns compare.
constexpr double kRelFloor = 0x1p-16;

/// Largest errors of an approximation over a grid.
struct ErrorMax {
  double max_abs = 0, at_abs = 0;
  /// Over the points with |reference| ≥ the floor; NaN if there is none.
  double max_rel = 0, at_rel = 0;
  std::size_t rel_skipped = 0;  ///< points with |reference| below the floor
  std::size_t no_reference = 0; ///< points without a finite reference (left out of both)
};
/// {"max_abs", "max_rel", "rel_skipped"} (null for a NaN, with "max_rel_reason").
nlohmann::json error_json(const ErrorMax& e);

/// |p − f| and |p − f|/|f| of the polynomial a0 + a1·x + … on `samples`
/// uniformly spaced points of [lo, hi], both ends included; the relative
/// error where |f| ≥ `rel_floor`.
ErrorMax poly_error(const std::function<double(double)>& f, const std::vector<double>& a, double lo, double hi,
                    int samples, double rel_floor = kRelFloor);

/// One point of a schematic sweep: the input as the hardware holds it, the
/// hardware's output, the float reference and the output word's LSB.
struct Sample {
  double x = 0, hw = 0, ref = 0, lsb = 0;
};
/// A scalar-in, scalar-out schematic at `samples` uniformly spaced points of
/// [lo, hi] (ends included), each rounded to the input port's word first.
std::vector<Sample> schematic_samples(const std::string& id, const std::vector<std::string>& params,
                                      const std::string& in_port, const std::string& out_port, double lo, double hi,
                                      int samples);

/// A scalar-in, scalar-out schematic driven over [lo, hi] (`samples` points,
/// each first rounded to the input port's word, so the reference sees the
/// value the hardware holds) against its own float reference; the relative
/// error where the reference is at least one LSB of the output word.
ErrorMax schematic_error(const std::string& id, const std::vector<std::string>& params, const std::string& in_port,
                         const std::string& out_port, double lo, double hi, int samples);

// ---------------------------------------------------------------- the worked example

/// §4.1's example, recomputed: Phong with R = 2(N·L)N − L.
struct WorkedExample {
  double n_dot_l = 0, r_dot_v = 0, power = 0;
  double ambient = 0, diffuse = 0, specular = 0, total = 0;
};
/// With L as printed (0.577, 0.577, 0.577) or, `exact_l`, the unit (1, 1, 1)/√3.
WorkedExample worked_example(bool exact_l);

// ----------------------------------------------------------------- speed ---

/// One timing: a kernel over a workload, in nanoseconds per result (a pixel
/// normal, or a span's centre normal for the centre kernels).
struct Timing {
  std::string workload, kernel;
  double ns_per_item = 0; ///< the median of `runs`
  std::size_t items = 0;  ///< results per pass over the workload
  /// ns per item of each repeated run, in the order the rounds ran: round k
  /// of every kernel ran between rounds k − 1 and k + 1 of every other, so
  /// runs of two kernels pair by index. One value for a summary without runs.
  std::vector<double> runs;
};

struct SpeedResults {
  std::vector<Timing> timings;
  std::string source;   ///< how the timings were taken: the built-in timing loop, or Google Benchmark (cpu_bench)
  std::string file;     ///< the summary file they were read from (its name), if any
  std::string compiler; ///< e.g. "GCC 12.2.0"
  std::string flags;    ///< optimisation flags as built
  /// nullopt if absent.
  std::optional<double> ns(const std::string& workload, const std::string& kernel) const;
};

/// The workloads, spans with unit end normals:
///   "teapot"   every span of the shipped teapot scene (realistic lengths and angles)
///   "triangle" the Fig. 4.9 triangle's spans (the thesis's mid-size triangle)
///   "pow2"     the teapot's spans with m moved to the nearest 2^K + 1 (K ≥ 1),
///              which pure bisection needs
std::vector<std::string> workload_names();
const std::vector<cpu::SpanIn>& workload(const std::string& name);

/// A kernel by name over a whole workload.
struct Kernel {
  const char* name;
  const char* what;
  bool per_span;  ///< one result per span (centre normals), else one per pixel
  bool pow2_only; ///< needs m − 1 = 2^K
  /// Fills `out` (room for the workload's pixels); returns the results made.
  std::size_t (*run)(const std::vector<cpu::SpanIn>& spans, cpu::V3* out);
};
const std::vector<Kernel>& kernels();
const Kernel& kernel(const std::string& name);
/// Pixels in a workload (the buffer `Kernel::run` needs).
std::size_t pixels_of(const std::vector<cpu::SpanIn>& spans);

/// Times every kernel on every workload it applies to: `repeats` rounds,
/// each running every kernel once for ≥ `min_seconds` in an order shuffled
/// anew each round, so a change in the machine's load falls on all alike.
SpeedResults time_builtin(double min_seconds = 0.005, int repeats = 41);
/// Reads the summary `bench/cpu_bench` writes (--summary FILE).
/// Throws std::runtime_error naming the file and the problem.
SpeedResults read_speed(const std::string& path);
/// The summary JSON (what read_speed reads).
nlohmann::json speed_json(const SpeedResults& r);
/// The compiler and flags this file was built with.
std::string compiler_id();
std::string build_flags();

/// One speed ratio: baseline time ÷ method time on a workload. On a shared
/// machine other work only ever adds time — and unevenly: another process's
/// thread on the same core slows a divider-bound loop less than one that
/// walks memory, so the ratio of two kernels' typical runs moves with the
/// machine's load. The least disturbed runs do not: the estimate is the
/// ratio of each kernel's fastest run, its interval the range of ratios
/// among each kernel's fastest eighth of runs (from the medians alone when a
/// summary has no runs).
struct Ratio {
  std::string claim, workload, baseline, method;
  double ratio = 0; ///< the baseline's fastest run ÷ the method's fastest run
  double lo = 0,
         hi = 0; ///< smallest and largest baseline ÷ method over each one's fastest eighth: the verdict's interval
  double min = 0, max = 0; ///< the same over all runs: the whole spread
  std::size_t runs = 1;    ///< runs of each kernel
};
std::vector<Ratio> speed_ratios(const SpeedResults& r);
/// The fastest eighth of n runs: ⌈n/8⌉ of them, at least 2 (1 of 1).
std::size_t fastest_share(std::size_t n);

/// A speed claim is reproduced against a baseline when the ratio is at least
/// this share of the claimed factor: timings on a shared machine scatter by
/// several per cent. One-sided: the claimed factor is read as "at least this
/// much faster", so faster still reproduces it.
constexpr double kSpeedTolerance = 0.9;
/// Where a ratio's spread lies against kSpeedTolerance × `claimed`.
enum class Side { above, below, straddles };
/// above: the ratio's interval (Ratio::lo, hi) lies at or above the bar;
/// below: it lies under it; straddles otherwise, or when the ratio is missing.
Side side_of(const Ratio* r, double claimed);
/// A claim's verdict from `rule`, which maps whether each ratio meets its bar
/// to a verdict: the rule is tried on every way the straddling ratios could
/// fall, and gives the verdict only if all agree (else inconclusive).
Verdict judge_speed(const std::vector<std::pair<const Ratio*, double>>& ratios_and_claims,
                    const std::function<Verdict(const std::vector<bool>& meets)>& rule);

/// Accuracy of a kernel's normals on a workload, against the exact normal
/// in double: the normalised linear interpolation (Phong's) and the slerp.
struct KernelAccuracy {
  double max_angle_lerp_deg = 0, max_angle_slerp_deg = 0, max_len_err = 0;
};
KernelAccuracy kernel_accuracy(const std::string& kernel, const std::string& workload);

// ----------------------------------------------------------------- images ---

/// A complete method in software: a normal path and a specular model, as
/// `hwsim render --method … --brdf …` names them.
struct MethodSpec {
  std::string normals;  ///< "baseline" (lerp + normalise), "bisect", "quadratic", "fwd-diff", "angular"
  std::string specular; ///< "blinn" (exact cos^n of N·H), "cq2", "cq7", "lyon4", "lyon8", "schlick"
  std::string label() const { return normals + "+" + specular; }
};
std::vector<MethodSpec> image_methods();
/// A specular model W(cos γ, n) by the MethodSpec::specular name:
/// "blinn" max(0, c)^n; "cq2" max(0, 1 − (n/2)(1 − c))² (Fig. 3.6); "cq7"
/// with 7n/16 (Fig. 3.7); "lyon4", "lyon8" max(0, 1 − (n/k)(1 − c))^k;
/// "schlick" c/(n − nc + c). Throws std::invalid_argument for another name.
double specular_model(const std::string& name, double c, double n);

/// Renders `scene` with a method. The default renders the method's formulas
/// in double (FormulaShader below); the hardware render pipeline plugs in
/// here (fig4_10) — a renderer returning nullopt for a method it lacks
/// falls back to the formulas.
using MethodRenderer = std::function<std::optional<render::Image>(const render::Scene&, const MethodSpec&)>;

/// The simulated shading subsystem (fig4_10 through render::HardwareShader)
/// as a MethodRenderer, distant viewer as `hwsim render`; nullopt for a
/// scene the hardware refuses.
MethodRenderer hardware_renderer(int threads);

/// Renders a scene with the method's formulas in double: the method's normal
/// per pixel (not renormalised, as the hardware), Blinn's N·H, the method's
/// specular model, the same L, V and pixels as the reference.
render::Frame render_formulas(const render::Scene& scene, const MethodSpec& method, int threads = 0);
/// The reference: exact per-pixel Blinn–Phong, normals linearly interpolated
/// and normalised (host/render/reference.hpp). All images here have a distant viewer.
render::Frame render_reference(const render::Scene& scene, int threads = 0);

/// One method's image against the reference.
struct ImageResult {
  MethodSpec method;
  std::string source; ///< "formulas in double" or "hardware"
  render::Metrics metrics;
};

// ------------------------------------------------------------------ costs ---

/// The gate-equivalent model (1 GE = one two-input NAND). Documented in
/// claims.cpp; the numbers are those of a generic standard-cell library.
struct GateModel {
  double full_adder = 7.0; ///< per bit of an adder (ripple carry)
  double half_adder = 3.5; ///< per bit of a counter's incrementer
  double flip_flop = 6.0;  ///< per stored bit (D flip-flop)
  double enable = 2.0;     ///< per register bit with a load enable (its 2:1 mux)
  double mult_cell = 8.0;  ///< per cell of an a×b array multiplier (AND + full adder)
  double mux2 = 2.25;      ///< per bit per extra channel of a multiplexer
  double comparator = 3.5; ///< per bit of a magnitude comparator (a carry chain)
  double key = 1.25;       ///< per bit of a key block (an AND gate)
  double prom_bit = 0.25;  ///< per bit of a mask PROM (one transistor), decoder not counted
};

/// A netlist's cost with widths, and its gate equivalents.
struct GateCount {
  schematics::Cost cost;
  double ge = 0;
  double ge_multipliers = 0, ge_adders = 0, ge_registers = 0, ge_other = 0, ge_prom = 0;
  std::vector<std::pair<std::size_t, int>> proms; ///< words × bits of each PROM
};
GateCount gate_count(const Module& top, const GateModel& model = {});

/// One schematic a method uses.
struct Stage {
  std::string id;              ///< catalogue id
  std::string role;            ///< "normals", "N·L", "N·H", "specular", "cos γ", "diffuse"
  int count = 1;               ///< instances (two dot products, …)
  bool available = false;      ///< in the catalogue and runs
  double clocks_per_pixel = 0; ///< throughput (span stages: the slope of clocks over m)
  double latency = 0;          ///< clocks to the first result
  GateCount gates;
  std::string note;
};

/// The whole subsystem of Fig. 4.10 (fig4_10) configured for a method: its
/// own blocks (H, highlight presence, colour) and the method's devices.
struct SubsystemCost {
  bool available = false;
  std::string params;          ///< "method=bisect brdf=cq2"
  double clocks_per_pixel = 0; ///< one light
  double latency = 0;
  GateCount gates;
  std::string note;
};

/// Work a schematic's software set-up does in double for the hardware, per
/// span and light (each run), which no gate count includes: what it is and
/// its operation counts.
struct HostWork {
  std::string what; ///< empty: none counted
  int mul = 0, add = 0, div = 0, sqrt = 0;
  /// "12 mul, 4 add, 2 div, 2 sqrt".
  std::string ops() const;
  /// "12×, 4+, 2÷, 2√" for a narrow table column ("—" for none).
  std::string short_ops() const;
};
/// The host work of schematic `id`'s set-up: for fig4_10 the normalisation
/// of the span's end normals N_a, N_b in double (Fig4_10::load_span), which
/// every method needs — the stage schematics take unit end normals too.
HostWork host_work(const std::string& id);

struct MethodCost {
  std::string name; ///< "conventional", "bisection (Fig. 2.7)", …
  std::string normals, specular;
  std::vector<Stage> stages;
  SubsystemCost subsystem;
  bool complete = false; ///< every stage available
  double clocks_per_pixel = 0, latency = 0;
  int multipliers = 0, adders = 0, registers = 0, muxes = 0, comparators = 0;
  std::size_t register_bits = 0, prom_bits = 0;
  std::string prom_words; ///< e.g. "512×18 + 64×16"
  double ge = 0;
  HostWork host; ///< software work per span and light the gate count leaves out
};

/// The complete methods, each with its stages costed and clocked (the span
/// stages at m = 9 and 33 to separate set-up from per-pixel clocks).
std::vector<MethodCost> method_costs(const GateModel& model = {});

// ------------------------------------------------------------------ claims ---

struct Options {
  int samples = 20001;                 ///< dense grid points per interval (error claims)
  std::size_t span_samples = 150;      ///< sweep inputs for the span schematics (C11)
  const SpeedResults* speed = nullptr; ///< null: run the built-in timing loop
  double timing_seconds = 0.005;       ///< built-in loop: minimum length of one run
  MethodRenderer renderer;             ///< C10: hardware images when wired
  int threads = 0;                     ///< rendering threads (0: all)
};

/// Everything the claims and the report show, measured once.
struct Evaluation {
  std::vector<Claim> claims;
  SpeedResults speed;
  std::vector<ImageResult> c10; ///< the Fig. 4.9 triangle, n = 100, per method
};
Evaluation evaluate(const Options& options);
/// Options with `samples`, the timings read from `bench` into `storage`
/// (empty: the built-in loop runs) and the hardware renderer. Throws
/// std::runtime_error for a bench file that cannot be read.
Options make_options(const std::string& bench, int samples, SpeedResults& storage, bool hardware_images = true);

/// {"claims": [{"id", "claimed", "measured", "verdict", "method"}, …]}
nlohmann::json claims_json(const std::vector<Claim>& claims);

} // namespace hwsim::claims
