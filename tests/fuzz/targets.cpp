// The invariants each target checks on what a reader returns, and the
// errors it accepts: exactly those the reader documents.
#include "tests/fuzz/targets.hpp"

#include "blocks/benches/catalogue.hpp"
#include "host/cli/cli_support.hpp"
#include "host/cli/step/session.hpp"
#include "host/render/meshes.hpp"
#include "host/render/scene.hpp"
#include "microcode/assembler.hpp"
#include "microcode/sequencer.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>

namespace hwsim::fuzz {

namespace {

std::string g_seeds = ".";

void require(bool ok, const std::string& what) {
  if (!ok) throw Broken(what);
}

// A message is one line, and quotes only so much of the input.
void one_line(const std::string& msg, std::size_t max = 1200) {
  require(msg.find('\n') == std::string::npos, "a message of more than one line: " + msg.substr(0, 200));
  require(msg.size() <= max, "a message of " + std::to_string(msg.size()) + " bytes");
}

bool unit(const glm::dvec3& n) {
  return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) && std::fabs(glm::length(n) - 1) < 1e-9;
}

void check_mesh(const render::Mesh& m) {
  require(m.normals.size() == m.positions.size(), "a normal per position");
  for (const auto& p : m.positions)
    require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "finite positions");
  for (const auto& n : m.normals) require(unit(n), "unit normals");
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) require(t[k] < m.positions.size(), "triangle indices in range");
}

} // namespace

void set_seeds_dir(std::string dir) { g_seeds = std::move(dir); }

void scene(std::string_view text) {
  try {
    const render::Scene s = render::parse_scene(text, g_seeds + "/obj/fuzz.toml");
    require(s.camera.width >= 1 && s.camera.width <= 4096 && s.camera.height >= 1 && s.camera.height <= 4096,
            "the image size within 12-bit addresses");
    require(!s.materials.empty() && !s.objects.empty(), "a material and an object");
    std::size_t triangles = 0;
    for (const auto& o : s.objects) {
      require(o.material >= 0 && static_cast<std::size_t>(o.material) < s.materials.size(), "a defined material");
      check_mesh(o.mesh);
      triangles += o.mesh.triangles.size();
    }
    require(triangles <= render::kMaxTriangles, "the triangle limit");
    for (const auto& l : s.lights) require(l.kind == "point" || unit(l.direction), "unit light directions");
  } catch (const render::SceneError& e) {
    one_line(e.what());
  }
}

void obj(std::string_view text) {
  try {
    const render::ObjMesh m = render::read_obj(text, render::kMaxTriangles);
    check_mesh(m.mesh);
    require(!m.mesh.triangles.empty(), "a face");
    require(m.lines.size() == m.mesh.triangles.size(), "a line per triangle");
    for (const int l : m.lines) require(l >= 1, "lines from 1");
  } catch (const render::ObjError& e) {
    one_line(e.what());
    require(e.line >= 0, "a line from 0");
  }
}

void microprogram(std::string_view text) {
  // Each microcoded schematic's controls and status, built once.
  struct Fields {
    std::vector<microcode::ControlField> fields;
    std::vector<microcode::StatusInput> status;
  };
  static std::map<std::string, Fields> known;
  static std::once_flag once;
  std::call_once(once, [] {
    for (const char* id : {"fig2_5", "fig2_6", "fig2_7", "fig2_9a", "fig2_9b", "fig2_10", "fig3_2", "fig3_3", "fig3_5",
                           "fig3_6", "cosn", "baseline_norm", "baseline_specular", "fig4_10"}) {
      try {
        auto inst = schematics::instantiate(id);
        if (const microcode::Sequencer* q = inst.top->sequencer())
          known[id] = {q->program().fields, q->program().status};
      } catch (const std::exception&) {}
    }
  });
  const auto nl = text.find('\n');
  const std::string id(text.substr(0, nl == std::string_view::npos ? 0 : nl));
  const auto it = known.count(id) ? known.find(id) : known.find("fig3_3");
  require(it != known.end(), "fig3_3 is microcoded");
  const std::string_view program = nl == std::string_view::npos ? text : text.substr(nl + 1);
  try {
    const microcode::Program p = microcode::assemble(program, "fuzz.uc", it->second.fields, it->second.status);
    require(!p.code.empty() && p.code.size() <= microcode::max_instructions, "instructions within the limit");
    require(p.word_bits() <= 64, "a control word of at most 64 bits");
    for (std::size_t pc = 0; pc < p.code.size(); ++pc) {
      (void)p.encode(pc);
      const auto& mi = p.code[pc];
      require(mi.branch == microcode::Branch::next ||
                  (mi.target >= 0 && static_cast<std::size_t>(mi.target) < p.code.size()),
              "branch targets in the program");
    }
    (void)p.listing();
  } catch (const microcode::AssemblyError& e) {
    require(!e.messages.empty() && e.messages.size() <= microcode::max_messages + 1, "a bounded list of mistakes");
    for (const auto& m : e.messages) one_line(m, 2000);
  }
}

void values(std::string_view text) {
  std::vector<std::string> ins, params;
  std::string id = "fig3_3";
  std::istringstream lines{std::string(text)};
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind("in ", 0) == 0) ins.push_back(l.substr(3));
    else if (l.rfind("param ", 0) == 0) params.push_back(l.substr(6));
    else if (l.rfind("id ", 0) == 0) id = l.substr(3);
  }
  // A few schematics: the values are the target, not the netlists. Each is
  // built once with its defaults (fig3_3 fits its coefficients when built:
  // a second under the fuzzer's instrumentation), again for parameters
  // only where that is quick (fig2_4, fig3_6).
  if (id != "fig3_3" && id != "fig2_4" && id != "fig3_6" && id != "fig2_6") id = "fig3_3";
  static std::map<std::string, schematics::Instance> built;
  try {
    schematics::Values in = host::parse_inputs(ins);
    schematics::Params p = host::make_params(params, 0, "");
    p.scheduling = Scheduling::levelised; // never the system's compiler
    schematics::Instance fresh;
    schematics::Bench* s = nullptr;
    if (!params.empty() && (id == "fig2_4" || id == "fig3_6")) {
      fresh = host::build(id, p);
      s = fresh.top.get();
    } else {
      auto it = built.find(id);
      if (it == built.end()) it = built.emplace(id, host::build(id, {})).first;
      s = it->second.top.get();
    }
    host::default_inputs(*s, in);
    try {
      s->load(in);
    } catch (const schematics::InputError& e) {
      one_line(e.what(), 4000);
    }
  } catch (const host::UsageError& e) {
    for (std::string_view m = e.what(); !m.empty();) {
      const auto end = m.find('\n');
      require(m.substr(0, end).size() <= 4000, "a message line of at most 4000 bytes");
      m = end == std::string_view::npos ? std::string_view() : m.substr(end + 1);
    }
  }
}

void step_session(std::string_view text) {
  static const schematics::Values first = [] {
    schematics::Values v;
    auto probe = host::build("fig3_5", {});
    host::default_inputs(*probe.top, v);
    return v;
  }();
  std::ostringstream out, err;
  host::step::Session session([] { return host::build("fig3_5", {}); }, first, out, err, false);
  std::istringstream in{std::string(text)};
  int lines = 0;
  for (std::string line; std::getline(in, line) && lines < 64; ++lines) {
    std::istringstream words(line);
    std::string cmd, arg;
    words >> cmd >> arg;
    if (cmd == "vcd") continue;
    const bool clocks = cmd == "step" || cmd == "s" || cmd == "goto" || cmd == "back" || cmd == "next" || cmd == "n";
    if (clocks && !arg.empty() && arg.find_first_not_of("0123456789") == std::string::npos &&
        (arg.size() > 4 || std::stoul(arg) > (cmd[0] == 'n' ? 16u : 2000u)))
      continue;
    if (!session.command(line)) break;
  }
  session.finish();
  // Its errors: one line each, quoting only so much of the command (at most
  // 1000 characters of it, in well-formed UTF-8).
  std::istringstream said(err.str());
  for (std::string l; std::getline(said, l);) {
    std::size_t chars = 0;
    for (std::size_t at = 0; at < l.size(); ++chars) {
      const std::size_t n = host::utf8_length(std::string_view(l).substr(at));
      require(n > 0, "an error line that is not UTF-8: " + l.substr(0, 200));
      at += n;
    }
    require(chars <= 1100, "an error line of " + std::to_string(chars) + " characters");
  }
}

} // namespace hwsim::fuzz
