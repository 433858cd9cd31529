// hwsim: parses the command line and hands each subcommand to host/.
#include "host/cli/commands.hpp"
#include "host/cli/version.hpp"
#include "host/hardware/synth_command.hpp"
#include "host/hardware/verilog_command.hpp"
#include "host/io/file_error.hpp"

#include "microcode/assembler.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <iostream>
#include <unistd.h>

using namespace hwsim::host;

namespace {

// What hwsim says on an error: each line of the message, none longer than a
// screenful, whatever a lower layer quoted of the input.
void say(const std::string& prefix, const std::string& msg) {
  std::size_t begin = 0;
  do {
    const std::size_t end = std::min(msg.find('\n', begin), msg.size());
    std::cerr << (begin == 0 ? prefix : "") << clip(std::string_view(msg).substr(begin, end - begin), 1000) << "\n";
    begin = end + 1;
  } while (begin < msg.size());
}

// With `old_window`: `--vcd-window FROM:TO` (picoseconds), the old name of
// --vcd-time (render's --vcd-window is a window of pixels), still taken.
void add_run_options(CLI::App* c, RunOptions& o, bool with_vcd, std::string* old_window = nullptr) {
  c->add_option("schematic", o.id, "schematic id (see `hwsim list`)")->required();
  c->add_option("--in", o.inputs, "input NAME=VALUE; a vector as x,y,z (repeatable)");
  c->add_option("--param", o.params, "schematic parameter NAME=VALUE, e.g. coeffs=fitted (repeatable)");
  c->add_option("--frac-bits", o.frac_bits, "fraction bits of the datapath words")->check(CLI::Range(4, 30));
  c->add_option("--microcode", o.microcode, "run this microprogram file instead of the built-in one")
      ->check(CLI::ExistingFile);
  c->add_option("--scheduling", o.scheduling,
                "levelised (default: combinational logic once per step in a static order), delta (every "
                "process in delta cycles, the reference) or compiled (the levelised order built into C++ by the "
                "system's compiler); the results are the same")
      ->check(CLI::IsMember({"levelised", "delta", "compiled"}));
  if (with_vcd) {
    c->add_option("--vcd", o.vcd.path, "write a value change dump here (and a GTKWave .gtkw beside it)");
    c->add_option("--vcd-signals", o.vcd.globs,
                  "dump only signals matching these globs, e.g. 'PSm.*' (a path below the top, or whole)")
        ->delimiter(',');
    c->add_option("--vcd-time", o.vcd.window, "dump only FROM:TO, each in ps (the default), ns or us: 5ns:25ns");
    if (old_window) c->add_option("--vcd-window", *old_window, "")->group(""); // hidden
    c->add_flag("--vcd-real", o.vcd.reals,
                "also dump fixed-point words as reals; the .gtkw shows the reals in place of the words");
  }
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"hwsim — a cycle-accurate simulator of the Phong-shading hardware of Dembitsky (VNTU, 2025)", "hwsim"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(version_text()), "print the version, the commit and the compiler");
  app.footer("Exit status: 0 success, 1 run-time failure, 2 usage or input error.\n"
             "Run `hwsim COMMAND --help` for a command's options and examples.");

  bool list_json = false;
  auto* list = app.add_subcommand("list", "list every schematic: id, figure, title, clocks per result, components");
  list->add_flag("--json", list_json, "print JSON");
  list->footer("Example:\n  hwsim list");

  bool scenes_json = false;
  auto* scenes = app.add_subcommand("scenes", "list the shipped scenes: name, image size, lights, description");
  scenes->add_flag("--json", scenes_json, "print JSON");
  scenes->footer("A shipped scene renders by its name (hwsim render spheres); scenes/FORMAT.md describes the files.\n"
                 "Example:\n  hwsim scenes");

  std::string desc_id;
  bool dot = false, desc_json = false;
  std::vector<std::string> desc_params;
  int desc_frac = 0;
  std::string desc_mc;
  auto* describe = app.add_subcommand("describe", "ports, components, microprogram, cost and schedule of a schematic");
  describe->add_option("schematic", desc_id, "schematic id")->required();
  auto* dot_flag = describe->add_flag("--dot", dot, "print the netlist as a Graphviz graph");
  describe
      ->add_flag("--json", desc_json,
                 "print ports, formats, parameters, components, cost, microprogram, signals and schedule as JSON")
      ->excludes(dot_flag);
  describe->add_option("--param", desc_params, "schematic parameter NAME=VALUE");
  describe->add_option("--frac-bits", desc_frac, "fraction bits")->check(CLI::Range(4, 30));
  describe->add_option("--microcode", desc_mc, "microprogram file")->check(CLI::ExistingFile);
  bool desc_compiled = false, desc_cpp = false;
  describe->add_flag("--compiled", desc_compiled,
                     "build it under --scheduling compiled and say what the compiled schedule runs, or why it is not "
                     "compiled");
  describe->add_flag("--cpp", desc_cpp, "print only the C++ the compiled schedule builds of it")->excludes(dot_flag);
  describe->footer("Examples:\n  hwsim describe fig3_3\n  hwsim describe fig3_3 --dot | dot -Tsvg > fig3_3.svg\n"
                   "  hwsim describe fig3_2 --json\n  hwsim describe fig3_6 --compiled\n  hwsim describe fig3_6 --cpp");

  RunOptions run_o;
  std::string run_vcd_window_old;
  auto* run = app.add_subcommand("run", "load inputs, run until done, print outputs beside the float reference");
  add_run_options(run, run_o, true, &run_vcd_window_old);
  run->add_flag("--json", run_o.json, "print one JSON object (schema in README)");
  run->add_flag("--blocks", run_o.blocks,
                "also check every multiplier, adder and wired shift against exact arithmetic on its input words");
  run->footer("Examples:\n  hwsim run fig3_3 --in x=0.3\n  hwsim run fig3_3 --in x=0.3 --json\n"
              "  hwsim run fig3_6 --blocks\n"
              "  hwsim run fig3_3 --in x=-0.7 --param coeffs=fitted --vcd waveforms/fig3_3.vcd --vcd-real\n"
              "  hwsim run fig2_4 --in a=0.6,0.8,0 --in b=0,0.6,0.8");

  RunOptions step_o;
  auto* step = app.add_subcommand("step", "step a schematic clock by clock, commands from standard input");
  add_run_options(step, step_o, false);
  step->footer(
      "At a terminal: a prompt with the clock and time, history (arrow keys), tab completion of commands\n"
      "  and signals; Enter repeats step or next; Ctrl-C interrupts a run. From a pipe or file: one command a\n"
      "  line, errors on stderr naming the line, exit status 1 if any command or expect failed.\n"
      "Commands (type help, or help COMMAND): step [N] (s), next [N] (n), run (c), print[/x|b|d|f|all] (p),\n"
      "  display, break COND (b), watch SIGNAL, info breaks|display|signals|inputs|program (i), delete,\n"
      "  disable, enable, expect COND, list, back [N], goto CLOCK, restart, load NAME=VALUE..., result,\n"
      "  blocks, vcd FILE [GLOB...], set quiet on|off, set limit N, help, quit (q).\n"
      "  COND: SEQ.uPC==loop, PSm.q>1 && CT2.q!=0, PSm.q changed (fires when it becomes true).\n"
      "Examples:\n  hwsim step fig3_5\n  printf 'step\\nregs\\nrun\\nprint PSm.q\\nquit\\n' | hwsim step fig3_3 --in x=0.3\n"
      "  printf 'run\\nexpect PSm.q > 1.2\\n' | hwsim step fig3_3 --in x=0.3 && echo held");

  SweepOptions sweep_o;
  auto* sweep = app.add_subcommand("sweep", "drive a schematic over its domain and tabulate its error");
  add_run_options(sweep, sweep_o.run, false);
  sweep->add_option("--samples", sweep_o.samples, "inputs per variant (half a grid, half random)")
      ->check(CLI::Range(1, 100000000));
  sweep->add_option("--seed", sweep_o.seed, "seed of the random inputs");
  sweep->add_flag("--blocks", sweep_o.run.blocks,
                  "also check every multiplier, adder and wired shift against exact arithmetic, over every sample");
  sweep
      ->add_option("--lanes", sweep_o.run.lanes,
                   "simulate this many samples side by side in lock-step lanes of the compiled schedule (the "
                   "results are the same; 1: one at a time)")
      ->check(CLI::Range(1, 64));
  sweep->add_option("--csv", sweep_o.csv, "write every sample's outputs, errors and inputs here");
  sweep->add_flag("--json", sweep_o.run.json, "print JSON");
  sweep->footer(
      "--param NAME=LO:HI narrows what the sweep draws, inside its domain: a scalar input, or\n"
      "where the inputs are set up from a span (fig3_2, fig3_5, the normal paths) the span's\n"
      "angle phi and length m. Any other --param sets the schematic.\n"
      "Without a fixed coefficient set, every set is swept side by side.\n"
      "The CSV has a row per output word, the sample's inputs in its last columns, each as\n"
      "hwsim run --in NAME=VALUE takes it.\n"
      "Examples:\n  hwsim sweep fig3_3 --samples 20000\n  hwsim sweep fig3_3 --param x=0.9:0.96 --param coeffs=fitted\n"
      "  hwsim sweep fig3_2 --param phi=0:0.5 --param m=2:64\n"
      "  hwsim sweep fig2_4 --frac-bits 10 --csv dot.csv");

  ModelsOptions models_o;
  auto* models =
      app.add_subcommand("models", "the specular models side by side: peak error at n = 10/50/100, clocks, cost");
  models->add_flag("--json", models_o.json, "print JSON");
  models->add_option("--samples", models_o.samples, "values of γ per exponent")->check(CLI::Range(2, 1000000));
  models->add_option("--frac-bits", models_o.frac_bits, "fraction bits of the datapath words")
      ->check(CLI::Range(6, 28));
  models->footer("Prints a Markdown table (fig3_6, fig3_7, lyon4, lyon8, cosn, schlick, and variants).\n"
                 "Example:\n  hwsim models\n  hwsim models --json --frac-bits 12");

  ClaimsOptions claims_o;
  auto* claims = app.add_subcommand("claims", "the thesis's claims C1–C11 measured: claimed, measured, how, verdict");
  claims->add_flag("--json", claims_o.json,
                   "print JSON: {\"claims\": [{\"id\", \"claimed\", \"measured\", \"verdict\", \"method\"}]}");
  claims->add_flag("--hardware", claims_o.hardware, "print the hardware cost of each complete method instead");
  claims->add_option("--bench", claims_o.bench,
                     "read CPU timings from this bench/cpu_bench summary (default: time a short loop)");
  claims->add_option("--samples", claims_o.samples, "grid points per interval of the error sweeps")
      ->check(CLI::Range(11, 10000001));
  claims->add_flag("--formulas", claims_o.formulas,
                   "C10's images from the methods' formulas in double, not the simulated hardware (quicker)");
  claims->footer("Examples:\n  hwsim claims\n  hwsim claims --json\n  hwsim claims --hardware\n"
                 "  build/bench/cpu_bench --summary cpu_bench.json && hwsim claims --bench cpu_bench.json");

  ReportOptions report_o;
  auto* report = app.add_subcommand("report", "write the comparison report (HTML and Markdown, SVG plots, images)");
  report->add_option("--out", report_o.out, "output folder (default docs/report)");
  report->add_option("--bench", report_o.bench, "read CPU timings from this bench/cpu_bench summary");
  report->add_option("--samples", report_o.samples, "grid points per interval of the error sweeps")
      ->check(CLI::Range(11, 10000001));
  report->add_flag("--quick", report_o.quick, "fewer samples and smaller images (a quick look)");
  report->add_flag("--formulas", report_o.formulas,
                   "images from the methods' formulas in double, not the simulated hardware");
  report->footer("Examples:\n  hwsim report\n  hwsim report --out /tmp/report --bench cpu_bench.json");

  int sum_chapter = 0;
  std::size_t sum_samples = 400;
  bool sum_md = false, sum_json = false;
  auto* summary = app.add_subcommand("summary", "every scheme of a chapter side by side: error, clocks, cost");
  summary->add_option("--chapter", sum_chapter, "2 (normalisation) or 3 (shading); 0 for all")
      ->check(CLI::IsMember({0, 2, 3}));
  summary->add_option("--samples", sum_samples, "sweep inputs per scheme and variant")->check(CLI::Range(1, 1000000));
  summary->add_flag("--markdown", sum_md, "print a Markdown table");
  summary->add_flag("--json", sum_json, "print JSON");
  summary->footer("Examples:\n  hwsim summary --chapter 2\n  hwsim summary --chapter 3 --markdown");

  BenchOptions bench_o;
  auto* bench = app.add_subcommand(
      "bench", "simulated clocks per second against Verilator, Icarus, SystemC and a hand-written loop");
  bench->add_flag("--json", bench_o.json, "print JSON: {\"rows\": [...]}");
  bench->add_flag("--quick", bench_o.quick, "shorter runs and fewer repeats (under a minute)");
  bench->add_option("--clocks", bench_o.clocks, "clocks per untraced run (traced runs: a tenth)")
      ->check(CLI::Range(1000, 2000000000));
  bench->add_option("--repeats", bench_o.repeats, "runs per row; the median counts")->check(CLI::Range(1, 99));
  bench->add_option("--threads", bench_o.threads, "hwsim instances in parallel for the multi-threaded rows")
      ->check(CLI::Range(1, 256));
  bench->add_option("--schematic", bench_o.only, "bench only this schematic (fig3_2, fig3_6, fig4_10)");
  bench->add_option("--peers", bench_o.peers, "directory of the built peers (default: the build's tests/peers)");
  bench->add_option("--trace-dir", bench_o.trace_dir,
                    "where traced runs write their VCDs (default: a temporary directory)");
  bench
      ->add_option(
          "--engines", bench_o.engines,
          "only these engines: hwsim, hwsim-delta (hwsim with --scheduling delta), hwsim-compiled (with "
          "--scheduling compiled), hwsim-lanes (--lanes instances in lock-step), handwritten, verilator, systemc, icarus")
      ->delimiter(',')
      ->check(CLI::IsMember(
          {"hwsim", "hwsim-delta", "hwsim-compiled", "hwsim-lanes", "handwritten", "verilator", "systemc", "icarus"}));
  bench->add_option("--lanes", bench_o.lanes, "instances in lock-step on the hwsim-lanes rows")
      ->check(CLI::Range(2, 64));
  bench->add_flag("--untraced", bench_o.untraced, "skip the rows with every signal traced");
  bench->add_flag("--render-scaling", bench_o.render_scaling,
                  "instead of the rows: the default render at 320×240 … 1920×1080 on one thread, time against pixels");
  bench->footer(
      "The peers are built by the target `peers`, each when its Debian package is installed: verilator,\n"
      "iverilog, libsystemc-dev (scripts/setup.sh bench does both). A peer's speed counts only when its\n"
      "outputs hash equal to hwsim's. Results and method: docs/PERFORMANCE.md.\n"
      "Examples:\n  hwsim bench --quick\n  hwsim bench --json --schematic fig3_6\n  hwsim bench --render-scaling");

  SynthVerilogOptions synth_o;
  auto* synth_verilog = add_synth_verilog(app, synth_o);
  VerilogOptions verilog_o;
  auto* verilog_cmd = add_verilog(app, verilog_o);
  CosimOptions cosim_o;
  auto* cosim_cmd = add_cosim(app, cosim_o);
  SynthOptions synth_id_o;
  auto* synth_cmd = add_synth(app, synth_id_o);

  RenderCmdOptions render_o;
  auto* render = app.add_subcommand("render", "render a scene through the simulated shading subsystem (Fig. 4.10)");
  render->add_option("scene", render_o.scene,
                     "a shipped scene (default, spheres, teapot, thesis-triangle, …) or a .toml path");
  render->add_option("--method", render_o.method,
                     "normal path: baseline, bisect, quadratic, fwd-diff, angular; software only: gouraud, adaptive");
  render->add_option("--brdf", render_o.brdf,
                     "specular model: phong, blinn (exact cos^n), cq2, cq7, lyon4, lyon8, schlick");
  render
      ->add_option("--width", render_o.width,
                   "image width (default: the scene's): 1…4096 pixels for a screen camera, 1…4095 for a "
                   "perspective one (12-bit screen addresses)")
      ->check(CLI::Range(1, 4096));
  render->add_option("--height", render_o.height, "image height (default: the scene's), the same range")
      ->check(CLI::Range(1, 4096));
  render->add_option("--out", render_o.out, "the method's image (.png)");
  render->add_option("--ref", render_o.ref, "the float reference's image (.png)");
  render->add_option("--ref-exr", render_o.ref_exr, "the reference's linear intensities (.exr, 32-bit float)");
  render->add_option("--diff", render_o.diff, "the difference heat map with its legend (.png)");
  render->add_option("--diff-levels", render_o.diff_levels, "levels of difference at the heat map's top")
      ->check(CLI::Range(1, 255));
  render->add_option("--report", render_o.report, "the report (.json)");
  render->add_option("--vcd", render_o.vcd, "a VCD of the spans touching the window (and its .gtkw)");
  render->add_option("--vcd-window", render_o.vcd_window,
                     "X0,Y0,X1,Y1: the pixels to trace (default: at the brightest highlight)");
  render->add_option("--vcd-signals", render_o.vcd_signals, "dump only signals matching these globs, e.g. 'BVBRDF.*'")
      ->delimiter(',');
  render->add_flag("--vcd-real", render_o.vcd_reals,
                   "also dump fixed-point words as reals; the .gtkw shows the reals in place of the words");
  render
      ->add_flag("--vcd-lane", render_o.vcd_lane,
                 "run the traced spans in one lane of the compiled schedule, shown to the traced instance: the "
                 "same VCD byte for byte (a check of the lanes on this scene), at the cost of a library of its own")
      ->needs("--vcd");
  render
      ->add_option("--scheduling", render_o.scheduling,
                   "the simulator's: levelised, delta or compiled (default: compiled in lanes where a C++ compiler "
                   "is present, else levelised); the pixels are the same")
      ->check(CLI::IsMember({"levelised", "delta", "compiled"}));
  render
      ->add_option("--lanes", render_o.lanes,
                   "under the compiled schedule, spans simulated side by side in lock-step (1: one instance)")
      ->check(CLI::Range(1, 64));
  render->add_option("--threads", render_o.threads, "hardware instances (bands of scanlines); 0: every core");
  render->add_option("--param", render_o.params,
                     "fig4_10 parameter NAME=VALUE: suspend=off, margin=0.05, bvnt.d=0.005, …");
  render->add_option("--ref-interp", render_o.ref_interp, "the reference's normals: linear (classic Phong) or slerp");
  render->add_option("--adaptive-rule", render_o.adaptive_rule,
                     "--method adaptive: corrected or literal (the appendix's code)");
  render->add_option("--point-light", render_o.point_light,
                     "centre: let the angular method hold a point light's L, H per span");
  render->add_flag("--json", render_o.json, "print the report as JSON");
  render->add_flag("--blocks", render_o.blocks,
                   "also check fig4_10's every multiplier, adder and wired shift against exact arithmetic over the "
                   "frame (on one hardware instance, so the counts repeat)");
  render->footer("With no scene: the default scene into out/ (image, reference, diff, report) and a VCD of\n"
                 "the brightest highlight's pixels into waveforms/. With a scene and no output option, the\n"
                 "images and report go to out/NAME*.\n"
                 "Examples:\n  hwsim render\n  hwsim render spheres --method angular --brdf cq2 --report spheres.json\n"
                 "  hwsim render teapot --method quadratic --out teapot.png --diff teapot-diff.png --threads 2\n"
                 "  hwsim render spheres --width 384 --height 128 --vcd w.vcd --vcd-window 100,60,103,61\n"
                 "  hwsim render thesis-triangle --method gouraud --brdf blinn\n"
                 "  hwsim render thesis-triangle --method angular --point-light centre");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    if (auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
    // Point at the help of the command being parsed, if it got that far.
    const auto subs = app.get_subcommands();
    if (subs.empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const CLI::App* c : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + c->get_name();
      std::cerr << "hwsim: unknown command '" << clip(argv[1]) << "' (commands: " << names << ")\n";
      return 2;
    }
    const std::string help = subs.empty() ? "hwsim --help" : "hwsim " + subs.back()->get_name() + " --help";
    std::cerr << "hwsim: " << clip(msg, 1000) << " (see " << help << ")\n";
    return 2;
  }

  if (!run_vcd_window_old.empty()) {
    if (!run_o.vcd.window.empty()) {
      std::cerr << "hwsim: --vcd-window is the old name of --vcd-time: give one of them (see hwsim run --help)\n";
      return 2;
    }
    std::cerr << "hwsim: note: run's --vcd-window is now --vcd-time (render's --vcd-window is a window of pixels)\n";
    run_o.vcd.window = run_vcd_window_old;
    run_o.vcd.window_option = "--vcd-window";
  }

  try {
    if (*list) return cmd_list(list_json);
    if (*scenes) return cmd_scenes(scenes_json);
    if (*describe)
      return cmd_describe(desc_id, dot, desc_json, desc_params, desc_frac, desc_mc, desc_compiled, desc_cpp);
    if (*run) return cmd_run(run_o);
    if (*step) return cmd_step(step_o, std::cin, std::cout, std::cerr, isatty(STDIN_FILENO) != 0);
    if (*sweep) return cmd_sweep(sweep_o);
    if (*summary) return cmd_summary(sum_chapter, sum_samples, sum_md, sum_json);
    if (*models) return cmd_models(models_o);
    if (*render) return cmd_render(render_o);
    if (*claims) return cmd_claims(claims_o);
    if (*report) return cmd_report(report_o);
    if (*bench) return cmd_bench(bench_o);
    if (*synth_verilog) return cmd_synth_verilog(synth_o);
    if (*verilog_cmd) return cmd_verilog(verilog_o);
    if (*cosim_cmd) return cmd_cosim(cosim_o);
    if (*synth_cmd) return cmd_synth(synth_id_o);
  } catch (const UsageError& e) {
    // Several problems (an assembler's list): each on its own line.
    say("hwsim: ", e.what());
    return 2;
  } catch (const hwsim::host::io::FileError& e) {
    // An input or output file that cannot be read or written: the user's to fix.
    say("hwsim: ", e.what());
    return 2;
  } catch (const std::exception& e) {
    say("hwsim: error: ", e.what());
    return 1;
  }
  return 0;
}
