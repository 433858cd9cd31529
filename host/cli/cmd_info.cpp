// `hwsim list`, `hwsim scenes` and `hwsim describe`.
#include "blocks/benches/bench.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/netlist_dot.hpp"
#include "host/render/scene.hpp"
#include "host/report/claims.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hwsim::host {

namespace {

/// Clocks one result takes, measured on the schematic's example input.
std::uint64_t clocks_per_result(schematics::Bench& s) {
  schematics::Values in;
  default_inputs(s, in);
  return s.run(in);
}

std::string cost_line(const schematics::Cost& c) {
  return fmt::format("{} MUL, {} adder{}, {} register{} ({} bits), {} mux, {} cmp, PROM {} bits", c.multipliers,
                     c.adders, c.adders == 1 ? "" : "s", c.registers, c.registers == 1 ? "" : "s", c.register_bits,
                     c.muxes, c.comparators, c.prom_bits);
}

std::string shape_text(const schematics::PortSpec& p) {
  switch (p.shape) {
  case schematics::Shape::scalar: return "scalar";
  case schematics::Shape::vector3: return "vector";
  case schematics::Shape::span: return "span";
  case schematics::Shape::vector_span: return "vectors";
  }
  return "";
}

} // namespace

int cmd_list(bool json) {
  nlohmann::json rows = nlohmann::json::array();
  // Title last: it is the only free-length column.
  std::size_t idw = 2, figw = 6;
  for (const auto& e : schematics::catalogue()) {
    idw = std::max(idw, e.info.id.size());
    figw = std::max(figw, display_width(e.info.figure));
  }
  const auto row = [&](const std::string& id, const std::string& fig, const std::string& clocks, const std::string& mul,
                       const std::string& add, const std::string& regs, const std::string& mux, const std::string& cmp,
                       const std::string& prom, const std::string& title) {
    return fmt::format("{:<{}}  {}{}  {:>6}  {:>3} {:>3} {:>10} {:>3} {:>3} {:>7}  {}\n", id, idw, fig,
                       std::string(figw - display_width(fig), ' '), clocks, mul, add, regs, mux, cmp, prom, title);
  };
  std::string text = row("id", "figure", "clocks", "MUL", "Sm", "RG (bits)", "MS", "CMP", "PROM b", "title");
  for (const auto& e : schematics::catalogue()) {
    auto inst = build(e.info.id, {});
    const auto clocks = clocks_per_result(*inst.top);
    const auto cost = schematics::cost_of(*inst.top);
    text +=
        row(e.info.id, e.info.figure, std::to_string(clocks), std::to_string(cost.multipliers),
            std::to_string(cost.adders), fmt::format("{} ({})", cost.registers, cost.register_bits),
            std::to_string(cost.muxes), std::to_string(cost.comparators), std::to_string(cost.prom_bits), e.info.title);
    nlohmann::json row = cost_json(cost);
    row.update({{"id", e.info.id}, {"figure", e.info.figure}, {"title", e.info.title}, {"clocks_per_result", clocks}});
    rows.push_back(row);
  }
  if (json) std::cout << nlohmann::json{{"schematics", rows}}.dump(2) << "\n";
  else std::cout << text;
  return 0;
}

int cmd_scenes(bool json) {
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::array<std::string, 4>> table{{"name", "size", "lights", "description"}};
  for (const std::string& name : render::shipped_scenes()) {
    const render::Scene s = render::load_scene(name);
    const std::string size = fmt::format("{}×{}", s.camera.width, s.camera.height);
    table.push_back({name, size, std::to_string(s.lights.size()), s.description});
    // clang-format off
    rows.push_back({{"name", name}, {"width", s.camera.width}, {"height", s.camera.height},
                    {"lights", s.lights.size()}, {"description", s.description}});
    // clang-format on
  }
  if (json) {
    std::cout << nlohmann::json{{"scenes", rows}}.dump(2) << "\n";
    return 0;
  }
  std::size_t w[3] = {0, 0, 0};
  for (const auto& r : table)
    for (std::size_t c = 0; c < 3; ++c) w[c] = std::max(w[c], display_width(r[c]));
  for (const auto& r : table)
    std::cout << pad_right(r[0], w[0] + 2) << pad_right(r[1], w[1] + 2) << pad_right(r[2], w[2] + 2) << r[3] << "\n";
  return 0;
}

namespace {
nlohmann::json format_json(const Format& f) {
  return {{"text", f.str()}, {"width", f.width}, {"frac", f.frac}, {"signed", f.is_signed}};
}

/// `describe --json`: what the text says, for a script or a testbench generator.
nlohmann::json describe_json(schematics::Bench& s, const ScheduleStats& st) {
  nlohmann::json j{{"id", s.info().id}, {"figure", s.info().figure}, {"title", s.info().title}};
  const auto rel = [&](const std::string& path) { return path.substr(s.path().size() + 1); };
  nlohmann::json ports = nlohmann::json::array();
  for (const auto& p : s.ports()) {
    // clang-format off
    nlohmann::json q{{"name", p.name},     {"direction", p.input ? "in" : "out"}, {"shape", shape_text(p)},
                     {"format", format_json(p.format)}, {"meaning", p.meaning}};
    // clang-format on
    if (p.input) {
      q["domain"] = p.domain;
      q["lo"] = p.lo;
      q["hi"] = p.hi;
      q["example"] = shaped_json(p, p.example);
    }
    if (p.colour) q["colour"] = true;
    ports.push_back(q);
  }
  j["ports"] = ports;
  j["parameters"] = s.parameters();
  const auto cost = schematics::cost_of(s);
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& c : cost.parts)
    parts.push_back({{"instance", rel(c.path)}, {"kind", c.kind}, {"detail", c.detail}, {"bits", c.bits}});
  j["components"] = parts;
  j["cost"] = cost_json(cost);
  j["cost"]["ram_bits"] = cost.ram_bits;
  if (const auto hw = claims::host_work(s.info().id); !hw.what.empty())
    // clang-format off
    j["cost"]["host_work"] = {{"what", hw.what}, {"per", "span and light"}, {"multiplications", hw.mul},
                              {"additions", hw.add}, {"divisions", hw.div}, {"square_roots", hw.sqrt},
                              {"in_gate_count", false}};
  // clang-format on
  j["clocks_per_result"] = clocks_per_result(s);
  if (auto* seq = s.sequencer()) {
    const auto& prog = seq->program();
    nlohmann::json controls = nlohmann::json::array(), status = nlohmann::json::array(), code = nlohmann::json::array();
    for (const auto& f : prog.fields)
      controls.push_back({{"name", f.name}, {"width", f.width}, {"meaning", f.meaning}});
    for (const auto& x : prog.status) status.push_back({{"name", x.name}, {"meaning", x.meaning}});
    for (std::size_t pc = 0; pc < prog.code.size(); ++pc)
      code.push_back(
          {{"address", pc}, {"word", prog.encode(pc)}, {"text", prog.code[pc].text}, {"line", prog.code[pc].line}});
    // clang-format off
    j["microprogram"] = {{"file", prog.file},         {"word_bits", prog.word_bits()}, {"controls", controls},
                         {"status", status},          {"code", code}};
    // clang-format on
  }
  nlohmann::json signals = nlohmann::json::array();
  for (const Signal* sig : s.sim().signals())
    signals.push_back({{"name", rel(sig->path())}, {"format", format_json(sig->format())}});
  j["signals"] = signals; // as the VCD names them below the top
  // clang-format off
  j["schedule"] = {{"static_processes", st.static_processes}, {"levels", st.levels},
                   {"delta_processes", st.delta_processes},   {"in_loops", st.in_loops}};
  // clang-format on
  nlohmann::json clocks = nlohmann::json::array();
  for (const auto& c : st.clocks)
    // clang-format off
    clocks.push_back({{"signal", rel(c.signal)}, {"rise_readers", c.rise_readers}, {"direct", c.direct},
                      {"edge_committed", c.edge_committed}, {"two_phase", c.two_phase}});
  // clang-format on
  j["schedule"]["clocks"] = clocks;
  if (!st.edge_commits_off.empty()) j["schedule"]["edge_commits_off"] = st.edge_commits_off;
  if (s.sim().scheduling() == Scheduling::compiled) {
    if (st.compiled_off.empty())
      // clang-format off
      j["schedule"]["compiled"] = {{"edge_processes", st.compiled_edge}, {"input_processes", st.compiled_inputs},
                                   {"hosted_inputs", st.compiled_hosted},
                                   {"library", st.compiled_library}, {"built", st.compiled_built}};
    // clang-format on
    else j["schedule"]["compiled"] = {{"off", st.compiled_off}};
  }
  return j;
}
} // namespace

int cmd_describe(const std::string& id, bool dot, bool json, const std::vector<std::string>& params, int frac_bits,
                 const std::string& microcode, bool compiled, bool cpp) {
  auto inst = build(id, make_params(params, frac_bits, microcode, compiled || cpp ? "compiled" : "levelised"));
  auto& s = *inst.top;
  if (cpp) {
    const ScheduleStats& st = inst.sim->schedule_stats();
    if (!st.compiled_off.empty()) throw UsageError(fmt::format("{}: not compiled: {}", id, st.compiled_off));
    std::cout << st.compiled_source;
    return 0;
  }
  if (dot) {
    std::cout << netlist_dot(s.device(), s.info().figure + " — " + s.info().title);
    return 0;
  }
  if (json) {
    std::cout << describe_json(s, inst.sim->schedule_stats()).dump(2) << "\n";
    return 0;
  }
  std::string out = fmt::format("{} — {}: {}\n\n", s.info().id, s.info().figure, s.info().title);
  out += "Ports\n";
  for (const auto& p : s.ports())
    out += fmt::format("  {:<4} {:<10} {:<7} {:<8} {}{}\n", p.input ? "in" : "out", p.name, shape_text(p),
                       p.format.str(), p.meaning, p.domain.empty() ? "" : "; domain " + p.domain);
  const auto params_now = s.parameters();
  if (!params_now.empty()) {
    out += "\nParameters\n";
    for (const auto& [k, v] : params_now) out += fmt::format("  {} = {}\n", k, v);
  }
  const auto cost = schematics::cost_of(s);
  out += "\nComponents\n";
  std::size_t name_width = 14; // the instance column as wide as its longest name
  for (const auto& c : cost.parts) name_width = std::max(name_width, display_width(c.path.substr(s.path().size() + 1)));
  for (const auto& c : cost.parts)
    out += fmt::format("  {:<{}} {:<12} {}\n", c.path.substr(s.path().size() + 1), name_width, c.kind, c.detail);
  if (auto* seq = s.sequencer()) {
    out += "\nMicroprogram\n";
    const auto& prog = seq->program();
    out += "  controls: ";
    for (std::size_t i = 0; i < prog.fields.size(); ++i)
      out += (i ? ", " : "") + prog.fields[i].name +
             (prog.fields[i].width > 1 ? fmt::format("[{}]", prog.fields[i].width) : "");
    out += "\n  status: ";
    for (std::size_t i = 0; i < prog.status.size(); ++i) out += (i ? ", " : "") + prog.status[i].name;
    out += "\n";
    std::string listing = prog.listing();
    for (std::size_t p = 0, q; p < listing.size(); p = q + 1) {
      q = listing.find('\n', p);
      if (q == std::string::npos) q = listing.size();
      out += "  " + listing.substr(p, q - p) + "\n";
    }
  }
  const auto clocks = clocks_per_result(s);
  out += fmt::format("\nCost\n  {}\n  clocks per result: {}\n", cost_line(cost), clocks);
  if (const auto hw = claims::host_work(s.info().id); !hw.what.empty())
    out += fmt::format("  host work per span and light, in software (not in the counts above): {} — {}\n", hw.what,
                       hw.ops());
  const ScheduleStats& st = inst.sim->schedule_stats();
  out += fmt::format(
      "\nSchedule (levelised)\n  {} combinational processes in a static order of {} levels, each run at most "
      "once a pass;\n  {} in delta cycles (clocked, timed{})\n",
      st.static_processes, st.levels, st.delta_processes, st.in_loops.empty() ? "" : ", in loops");
  for (const auto& p : st.in_loops) out += fmt::format("  in a loop: {}\n", p);
  for (const auto& c : st.clocks)
    out += !c.direct ? fmt::format("  {}: read by combinational logic too; each edge a delta of its own\n", c.signal)
           : c.rise_readers == 0
               ? fmt::format("  {}: read by nothing; each edge commits it directly\n", c.signal)
               : fmt::format("  {}: read only by {} rising-edge process{}; each edge commits it directly\n", c.signal,
                             c.rise_readers, c.rise_readers == 1 ? "" : "es");
  for (const auto& c : st.clocks) {
    const std::size_t n = c.edge_committed + c.two_phase;
    if (n == 0) continue;
    if (c.two_phase == 0)
      out += fmt::format("  {}: the {} output{} of its rising-edge processes commit{} as written (no process later in "
                         "the edge reads them)\n",
                         c.signal, n, n == 1 ? "" : "s", n == 1 ? "s" : "");
    else if (c.edge_committed != 0)
      out += fmt::format("  {}: {} of the {} outputs of its rising-edge processes commit as written; {} stay{} "
                         "two-phase (read around a cycle of clocked processes)\n",
                         c.signal, c.edge_committed, n, c.two_phase, c.two_phase == 1 ? "s" : "");
    else
      out += fmt::format("  {}: the {} output{} of its rising-edge processes stay{} two-phase{}{}\n", c.signal, n,
                         n == 1 ? "" : "s", n == 1 ? "s" : "", st.edge_commits_off.empty() ? "" : ": ",
                         st.edge_commits_off);
  }
  if (inst.sim->scheduling() == Scheduling::compiled) {
    out += "\nCompiled (--scheduling compiled)\n";
    if (!st.compiled_off.empty()) {
      out += fmt::format("  not compiled, levelised instead: {}\n", st.compiled_off);
    } else {
      const std::size_t clocked = st.clocks.empty() ? 0 : st.clocks.front().rise_readers;
      out += fmt::format("  a rising edge runs {} processes ({} clocked, {} combinational); the host's {} inputs "
                         "commit together and run {}\n",
                         st.compiled_edge, clocked, st.compiled_edge - clocked, st.compiled_hosted, st.compiled_inputs);
      out +=
          fmt::format("  library {} ({})\n", st.compiled_library, st.compiled_built ? "built now" : "from the cache");
    }
  }
  std::cout << out;
  return 0;
}

} // namespace hwsim::host
