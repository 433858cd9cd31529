// Yosys's statistics summed over the hierarchy under each module, and
// nextpnr's report and log.
#include "host/hardware/synth_parse.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>

namespace hwsim::hardware::detail {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw SynthToolError("Yosys wrote no " + p.filename().string() + " (in " + p.parent_path().string() + ")");
  // `tee -o` may put a line of the log before the object.
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto b = text.find('{');
  if (b == std::string::npos) throw SynthToolError("no JSON in " + p.string());
  return json::parse(text.substr(b));
}

std::string unescaped(const std::string& name) { return !name.empty() && name[0] == '\\' ? name.substr(1) : name; }

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

void count(Cells& c, const std::string& kind, long n) {
  c.kinds[kind] += n;
  if (kind == "SB_LUT4") c.luts += n;
  else if (kind == "SB_CARRY") c.carries += n;
  else if (starts(kind, "SB_DFF") || (starts(kind, "$_") && kind.find("DFF") != std::string::npos)) c.flip_flops += n;
  else if (kind == "SB_MAC16") c.dsps += n;
  else if (starts(kind, "SB_RAM40_4K")) c.ram_blocks += n;
  if (starts(kind, "$_") && kind.find("DFF") == std::string::npos) c.gates += n;
}

// The module's cells with every submodule's counted in, as many times as it
// is instantiated.
void add_module(const json& modules, const std::string& name, long times, Cells& into) {
  const json& m = modules.at("\\" + name);
  for (auto& [kind, n] : m.at("num_cells_by_type").items()) {
    const std::string k = unescaped(kind);
    if (modules.contains("\\" + k)) add_module(modules, k, times * n.get<long>(), into);
    else count(into, k, times * n.get<long>());
  }
}

// Yosys's module keys: "\name" for named modules, "$paramod..." for derived ones.
json keyed(const json& modules) {
  json out = json::object();
  for (auto& [k, v] : modules.items()) out[k[0] == '\\' ? k : "\\" + k] = v;
  return out;
}

// "3746" or "784+" (a lower bound: some cell had no estimate).
long transistors(const json& stat, bool& exact) {
  if (!stat.contains("estimated_num_transistors")) return 0;
  std::string s = stat["estimated_num_transistors"].is_string() ? stat["estimated_num_transistors"].get<std::string>()
                                                                : stat["estimated_num_transistors"].dump();
  if (!s.empty() && s.back() == '+') {
    exact = false;
    s.pop_back();
  }
  return s.empty() ? 0 : std::stol(s);
}

} // namespace

CellStats read_cell_stats(const fs::path& cells_path, const fs::path& area_path) {
  const json stat = read_json(cells_path);
  const json modules = keyed(stat.at("modules"));
  const std::string top = Wrapper::module;
  CellStats s;
  add_module(modules, top, 1, s.total);
  std::string dut;
  for (auto& [kind, n] : modules.at("\\" + top).at("num_cells_by_type").items()) {
    const std::string k = unescaped(kind);
    if (modules.contains("\\" + k)) dut = k;
    else count(s.wrapper, k, n.get<long>());
  }
  if (dut.empty())
    throw SynthToolError("Yosys's statistics show no design inside the wrapper (" + cells_path.string() + ")");
  add_module(modules, dut, 1, s.design);
  if (!area_path.empty()) {
    const json area = read_json(area_path);
    bool exact = true, wrapper_exact = true;
    s.total.transistors = transistors(area.at("design"), exact);
    // The wrapper's own cells have estimates (flip-flops and XORs); its "+"
    // stands for the design inside it, which the difference counts.
    s.wrapper.transistors = transistors(keyed(area.at("modules")).at("\\" + top), wrapper_exact);
    s.design.transistors = s.total.transistors - s.wrapper.transistors;
    s.transistors_exact = exact;
  }
  return s;
}

PlaceStats read_place_report(const fs::path& report, const std::string& clock) {
  std::ifstream in(report);
  if (!in) throw SynthToolError("nextpnr-ice40 wrote no report (" + report.string() + ")");
  const json r = json::parse(in);
  PlaceStats p;
  // nextpnr names the clock after its net through the pad and the global
  // buffer: "clk$SB_IO_IN_$glb_clk".
  if (r.contains("fmax"))
    for (auto& [name, v] : r["fmax"].items())
      if (name == clock || starts(name, clock + "$")) p.fmax_mhz = v.at("achieved").get<double>();
  if (r.contains("utilization")) {
    const json& u = r["utilization"];
    if (u.contains("ICESTORM_LC")) p.logic_cells = u["ICESTORM_LC"].at("used").get<long>();
    if (u.contains("SB_IO")) p.io = u["SB_IO"].at("used").get<long>();
  }
  return p;
}

std::vector<Misfit> read_overuse(const fs::path& log) {
  // clang-format off
  static const std::map<std::string, std::string> names{{"ICESTORM_LC", "logic cells"},
                                                        {"ICESTORM_RAM", "RAM blocks"},
                                                        {"ICESTORM_DSP", "DSPs"},
                                                        {"SB_IO", "I/O pins"},
                                                        {"SB_GB", "global buffers"}};
  // clang-format on
  static const std::regex row(R"(^Info:\s+(\w+):\s+(\d+)/\s*(\d+)\s+\d+%)");
  std::vector<Misfit> out;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    const long used = std::stol(m[2]), avail = std::stol(m[3]);
    if (used <= avail) continue;
    const auto it = names.find(m[1]);
    out.push_back({it != names.end() ? it->second : m[1].str(), used, avail});
  }
  return out;
}

std::string version_of(const std::string& line) {
  std::smatch m;
  static const std::regex nextpnr(R"(\(Version ([^)]+)\))"), yosys(R"(^Yosys (.+)$)");
  if (std::regex_search(line, m, nextpnr)) return m[1];
  if (std::regex_search(line, m, yosys)) return m[1];
  return line;
}

} // namespace hwsim::hardware::detail
