// Hostile input: what fuzzing found in the readers, each as the
// input that showed it — deep TOML nesting, a huge OBJ face, normals that
// overflow or cancel, a kd the scene check passed and the hardware word
// could not hold, huge keys quoted whole, files that never end — and what
// hwsim must say instead: one line, exit status 2, the file and the line.
#include "host/cli/cli_support.hpp"
#include "host/io/input.hpp"
#include "host/render/hardware_shader.hpp"
#include "host/render/meshes.hpp"
#include "host/render/scene.hpp"
#include "microcode/assembler.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace fs = std::filesystem;
using hwsim::testing::Exit;
using hwsim::testing::run_hwsim;
using hwsim::testing::spit;

namespace {

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("hostile_input", test); }

hwsim::render::SceneError scene_error(const std::string& text, const std::string& file = "t.toml") {
  try {
    (void)hwsim::render::parse_scene(text, file);
  } catch (const hwsim::render::SceneError& e) {
    return e;
  }
  FAIL("the scene loaded");
  return {"", 0, ""};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// An input error as the user sees it: status 2, one line naming the problem.
void check_input_error(const Exit& x, const std::string& says) {
  CAPTURE(x.err);
  CHECK(x.status == 2);
  CHECK(x.out.empty());
  CHECK(std::count(x.err.begin(), x.err.end(), '\n') == 1);
  CHECK(x.err.rfind("hwsim: ", 0) == 0);
  CHECK(contains(x.err, says));
}

// A small screen-space scene, one light, `objects` after it.
std::string screen_scene(const std::string& objects) {
  return "[camera]\nkind = \"screen\"\nwidth = 64\nheight = 64\n"
         "[[light]]\ndirection = [0, 0, 1]\n" +
         objects;
}

} // namespace

// ---------------------------------------------------------- 2. nesting ----

TEST_CASE("a TOML key, table header or array nested 31,000 deep is an error naming the limit, not a crash") {
  // toml++ recursed once a level and overflowed the stack here: SIGSEGV.
  const std::size_t deep = 31000;
  std::string key = "a", header = "[a", arrays = "x = ";
  for (std::size_t i = 0; i < deep; ++i) key += ".b", header += ".b";
  key += " = 1\n", header += "]\n";
  arrays += std::string(deep, '[') + std::string(deep, ']') + "\n";
  for (const std::string& text : {key, header, "\n" + header, arrays}) {
    const auto e = scene_error(text);
    CHECK(e.line == (text[0] == '\n' ? 2 : 1));
    CHECK(contains(e.problem, "deeper than 32 levels, the limit"));
  }
  // Within the limit: parsed (and refused for the key it does not know).
  std::string ok = "a";
  for (int i = 1; i < 32; ++i) ok += ".b";
  CHECK(contains(scene_error(ok + " = 1\n").problem, "unknown key 'a'"));
  // Dots in strings and comments are not levels.
  CHECK(
      contains(scene_error("# " + key + "description = \"" + key.substr(0, 4000) + "\"\n").problem, "has no objects"));
  // Through the command: one line, status 2.
  const fs::path dir = out_dir("deep");
  spit(dir / "deep.toml", key);
  check_input_error(run_hwsim(dir, {"render", "deep.toml", "--out", "a.png"}), "deep.toml:1: a key nests deeper");
}

TEST_CASE("a step condition nested a million deep, or a million terms long, is an error, not a crash") {
  // Found by the step target: the condition parser recursed a level a '('
  // or '!', eval() a level a node — SIGSEGV.
  const fs::path dir = out_dir("step_deep");
  const std::string parens = "break " + std::string(1000000, '(') + "CT.q" + std::string(1000000, ')') + "\n";
  std::string terms = "break CT.q";
  for (int i = 0; i < 300000; ++i) terms += " && CT.q";
  const struct {
    std::string line, says;
  } cases[] = {{parens, "<stdin>:1: error: column 66: '!' and parentheses nest deeper than 64 levels, the limit"},
               {"expect " + std::string(1000000, '!') + "CT.q\n",
                "<stdin>:1: error: column 66: '!' and parentheses nest deeper than 64 levels, the limit"},
               {terms + "\nrun\n", "more than 256 comparisons and operators, the limit of a condition"}};
  for (const auto& c : cases) {
    const Exit x = run_hwsim(dir, {"step", "fig3_5"}, c.line);
    CAPTURE(x.err.substr(0, 300));
    CHECK(x.signal == 0);
    CHECK(x.status == 1); // a script whose command failed
    CHECK(contains(x.err, c.says));
    CHECK(x.err.size() < 1200);
  }
}

// ---------------------------------------------------------- 3. a huge face ----

TEST_CASE("an OBJ face of 64,000 corners is cut into a fan of 63,998 triangles from its first corner") {
  // tinyobjloader's triangulation took 6 s on this face and was quadratic
  // (a 1 MB face, more than 300 s); the fan is linear. A convex polygon, so
  // every triangle has an area: all are kept, each (0, c, c + 1).
  const int n = 64000;
  std::string text;
  std::vector<glm::dvec3> corner; // as read: OBJ values are floats
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    char x[40], y[40];
    std::snprintf(x, sizeof x, "%.9g", 1000 * std::cos(a));
    std::snprintf(y, sizeof y, "%.9g", 1000 * std::sin(a));
    text += std::string("v ") + x + " " + y + " 0\n";
    corner.emplace_back(std::strtof(x, nullptr), std::strtof(y, nullptr), 0);
  }
  text += "vn 0 0 1\nf";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i) + "//1";
  text += "\n";
  const auto m = hwsim::render::read_obj(text, hwsim::render::kMaxTriangles);
  // Each triangle is (corner 0, corner c, corner c + 1), c rising; those the
  // floats round into a line (near corner 0, a handful) have no area and
  // are left out.
  CHECK(m.mesh.triangles.size() <= std::size_t(n - 2));
  CHECK(m.mesh.triangles.size() >= std::size_t(n - 12));
  std::size_t c = 1, wrong = 0;
  for (const glm::uvec3 t : m.mesh.triangles) {
    while (c + 1 < corner.size() && m.mesh.positions[t[1]] != corner[c]) ++c;
    wrong += !(m.mesh.positions[t[0]] == corner[0] && c + 1 < corner.size() && m.mesh.positions[t[2]] == corner[c + 1]);
  }
  CHECK(wrong == 0);
  CHECK(m.lines.front() == n + 2);
  // A face of more than 255 corners keeps them all: tinyobjloader counts
  // a face's corners in a byte, this reader counts them itself.
  CHECK(hwsim::render::read_obj(
            std::string("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf") +
                [] {
                  std::string f;
                  for (int k = 0; k < 300; ++k) f += " " + std::to_string(1 + k % 4);
                  return f;
                }() +
                "\n",
            hwsim::render::kMaxTriangles)
            .lines.size() > 0);
}

TEST_CASE("a scene's meshes may hold at most 2^22 triangles together, the object past it named") {
  std::string text;
  for (int i = 0; i < 3; ++i) text += "[[object]]\nmesh = \"sphere\"\nsegments = 1024\nrings = 1024\n";
  const auto e = scene_error(text);
  CHECK(e.line == 9); // the third sphere: 3 × 2,093,056 > 4,194,304
  CHECK(contains(e.problem, "more than 4194304 triangles, the limit"));
}

// --------------------------------------------- 5. input errors, not run-time ----

TEST_CASE("OBJ normals and coordinates that overflow a double are errors on their lines") {
  const fs::path dir = out_dir("obj_overflow");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  spit(dir / "vn.obj", tri + "vn -1e400 0 1\nf 1//1 2//1 3//1\n");
  // OBJ values are read as float: 1e300 overflows it too.
  spit(dir / "v.obj", "v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n");
  spit(dir / "f.obj", "v 0 0 0\nv 1 0 0\nv 0 1e300 0\nf 1 2 3\n");
  const struct {
    const char* file;
    int line;
    const char* says;
  } cases[] = {{"vn.obj", 4, "the normal is zero or not finite"},
               {"v.obj", 2, "the vertex's coordinates are not finite numbers"},
               {"f.obj", 3, "the vertex's coordinates are not finite numbers"}};
  for (const auto& c : cases) {
    CAPTURE(c.file);
    spit(dir / "s.toml", screen_scene(std::string("[[object]]\nobj = \"") + c.file + "\"\n"));
    const auto e = scene_error(hwsim::testing::slurp(dir / "s.toml"), (dir / "s.toml").string());
    CHECK(e.file == (dir / c.file).string());
    CHECK(e.line == c.line);
    CHECK(contains(e.problem, c.says));
    check_input_error(run_hwsim(dir, {"render", "s.toml", "--out", "a.png"}),
                      std::string(c.file) + ":" + std::to_string(c.line) + ": " + c.says);
  }
}

TEST_CASE("opposite normals on one triangle are an input error on its line, in TOML or OBJ") {
  // The hardware's set-up of a span between opposite normals threw at run
  // time (exit 1, no file named). The corners' normals must keep the origin
  // out of their hull, after the object's transform.
  const fs::path dir = out_dir("opposite");
  const std::string toml = screen_scene("[[object]]\nmesh = \"triangle\"\nvertices = [[10, 10, 0], [50, 10, 0], "
                                        "[30, 50, 0]]\n\nnormals = [[0, 0, 1], [0, 0, -1], [0, 0.1, 1]]\n");
  spit(dir / "t.toml", toml);
  check_input_error(run_hwsim(dir, {"render", "t.toml", "--out", "a.png"}),
                    "t.toml:11: the normals at the triangle's corners cancel inside it");
  spit(dir / "m.obj", "v 10 10 0\nv 50 10 0\nv 30 50 0\nv 30 5 0\nvn 0 0 1\nvn 0.2 0 1\nvn 0 0 -1\n"
                      "f 1//1 2//2 4//1\nf 1//1 2//2 3//3\n");
  spit(dir / "o.toml", screen_scene("[[object]]\nobj = \"m.obj\"\n"));
  check_input_error(run_hwsim(dir, {"render", "o.toml", "--out", "a.png"}),
                    "m.obj:9: the normals at the triangle's corners cancel");
  // Three normals 120° apart in a plane cancel at the centre; tilted out of
  // it, they do not.
  using hwsim::render::normals_cancel;
  const double s = std::sqrt(3.0) / 2;
  CHECK(normals_cancel({1, 0, 0}, {-0.5, s, 0}, {-0.5, -s, 0}));
  CHECK_FALSE(normals_cancel({1, 0, 0.01}, {-0.5, s, 0.01}, {-0.5, -s, 0.01}));
  CHECK(normals_cancel({0, 0, 1}, {0, 0, -1}, {0, 1, 0}));
  CHECK_FALSE(normals_cancel({0, 0, 1}, {0, 1, 0}, {1, 0, 0}));
  CHECK(fs::directory_iterator(dir) != fs::directory_iterator()); // (the inputs)
  CHECK_FALSE(fs::exists(dir / "a.png"));
}

TEST_CASE("the scene check holds a material to what the hardware words hold, rounded as the set-up rounds") {
  // kd·I_d·diffuse goes into BVDS's u2.16 word, rounded to nearest, ties to
  // even: the largest word is (2^18 − 1)/2^16, and a value passes below
  // (2^18 − 1/2)/2^16 = 3.99999237060546875 (the tie rounds up to 2^18, to
  // even, which does not fit). `< 4` passed kd = 3.9999999, which then
  // failed at run time, exit 1.
  using hwsim::render::check_hardware_scene;
  const auto scene_with = [](const std::string& material) {
    return hwsim::render::parse_scene(screen_scene("[[material]]\nname = \"m\"\n" + material +
                                                   "diffuse = [1, 1, 1]\n[[object]]\nmesh = \"triangle\"\n"
                                                   "vertices = [[10, 10, 0], [50, 10, 0], [30, 50, 0]]\n"
                                                   "normals = [[0, 0, 1], [0, 0, 1], [0, 0, 1]]\n"),
                                      "t.toml");
  };
  hwsim::render::HardwareOptions o;
  const double bound = (std::ldexp(1.0, 18) - 0.5) / 65536;
  CHECK_NOTHROW(check_hardware_scene(scene_with("kd = 3.9999923\n"), o)); // just below the bound
  CHECK(3.9999923 < bound);
  CHECK(3.9999924 > bound);
  for (const char* kd : {"kd = 3.9999924\n", "kd = 3.9999999\n"}) {
    CAPTURE(kd);
    try {
      check_hardware_scene(scene_with(kd), o);
      FAIL("passed");
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      CHECK(what.rfind("t.toml:7: material 'm' under light 1: kd·I_d·diffuse = 3.99999", 0) == 0);
      CHECK(contains(what, "u2.16"));
    }
  }
  // ks·I_s·specular = 1 exactly is the specular block's top (its word, u1.16,
  // holds more); 1.0000001 is beyond it.
  CHECK_NOTHROW(check_hardware_scene(scene_with("ks = 1\nspecular = [1, 1, 1]\n"), o));
  CHECK_THROWS_WITH_AS(check_hardware_scene(scene_with("ks = 1.0000001\nspecular = [1, 1, 1]\n"), o),
                       doctest::Contains("t.toml:7: material 'm' under light 1: ks·I_s·specular"),
                       std::invalid_argument);
  // Through the command: status 2, before anything is rendered.
  const fs::path dir = out_dir("kd");
  spit(dir / "t.toml",
       screen_scene("[[material]]\nname = \"m\"\nkd = 3.9999999\ndiffuse = [1, 1, 1]\n"
                    "[[object]]\nmesh = \"triangle\"\nvertices = [[10, 10, 0], [50, 10, 0], [30, 50, 0]]\n"
                    "normals = [[0, 0, 1], [0, 0, 1], [0, 0, 1]]\n"));
  check_input_error(run_hwsim(dir, {"render", "t.toml", "--out", "a.png"}), "t.toml:7: material 'm' under light 1");
  CHECK_FALSE(fs::exists(dir / "a.png"));
}

// ----------------------------------------------------------- 8. messages ----

TEST_CASE("a message quotes at most 64 characters of a key, a value or a token, however long") {
  // An 8 MB unknown key was echoed whole: an 8 MB message, 5 s of "did you
  // mean" over it. Now the file is refused at 1 MiB, and a long key clipped.
  const auto e = scene_error(std::string(900000, 'k') + " = 1\n");
  CHECK(e.problem == "unknown key '" + std::string(64, 'k') + "…' at the top level");
  const auto big = scene_error(std::string(8 << 20, 'k') + " = 1\n");
  CHECK(contains(big.problem, "larger than 1 MiB, the limit for a scene file"));
  // --in, --param and the assembler likewise.
  const std::string huge(100000, '9');
  CHECK_THROWS_WITH_AS((void)hwsim::host::parse_inputs({"x=" + huge}),
                       ("--in x: '" + std::string(64, '9') + "…' is beyond the range of a double").c_str(),
                       hwsim::host::UsageError);
  CHECK_THROWS_WITH_AS((void)hwsim::host::parse_inputs({"x=1z" + huge}),
                       ("--in x: '1z" + std::string(62, '9') + "…' is not a number").c_str(), hwsim::host::UsageError);
  CHECK_THROWS_WITH_AS((void)hwsim::host::parse_inputs({std::string(5000, 'n') + "=1,x"}),
                       ("--in " + std::string(64, 'n') + "…: 'x' is not a number").c_str(), hwsim::host::UsageError);
  try {
    (void)hwsim::microcode::assemble(std::string(5000, 'X') + " done\n", "p.uc", {{"A.en", 1, ""}}, {});
    FAIL("assembled");
  } catch (const hwsim::microcode::AssemblyError& a) {
    REQUIRE(a.messages.size() == 1);
    CHECK(a.messages[0] == "p.uc:1: unknown control '" + std::string(64, 'X') + "…' (controls: A.en)");
  }
  // A microprogram of many mistakes lists the first twenty, then a count.
  std::string bad;
  for (int i = 0; i < 100; ++i) bad += "B.en\n";
  try {
    (void)hwsim::microcode::assemble(bad + "done\n", "p.uc", {{"A.en", 1, ""}}, {});
    FAIL("assembled");
  } catch (const hwsim::microcode::AssemblyError& a) {
    REQUIRE(a.messages.size() == 21);
    CHECK(a.messages[20] == "p.uc: … and 80 more");
  }
}

TEST_CASE("a quote counts characters, not bytes, and shows a byte of no UTF-8 character as '?'") {
  using hwsim::host::clip;
  // "Ж" is two bytes, "€" three, "😀" four: each one character.
  CHECK(clip("ЖЖЖ€😀x", 5) == "ЖЖЖ€😀…");
  CHECK(clip("ЖЖЖ€😀", 5) == "ЖЖЖ€😀");
  // Found by the step target: a quote counted only the bytes that start a
  // character, so a line of 0x80-0xBF bytes (none of which do) was quoted
  // whole. Each such byte, and a sequence cut short, is one '?' now.
  CHECK(clip(std::string(5000, '\xBF'), 64) == std::string(64, '?') + "…");
  CHECK(clip("a\xE2\x82"
             "b\xF0\x9F\x98",
             64) == "a??b???");
  CHECK(clip("tab\there", 64) == "tab?here");
  // Ill-formed though each byte fits the pattern (Unicode, Table 3-7): an
  // overlong NUL, a surrogate (U+D800), a code point past U+10FFFF (F4 90),
  // and a lead byte that never starts a sequence (F5). Each byte is a '?'.
  CHECK(clip("\xC0\x80", 64) == "??");
  CHECK(clip("\xED\xA0\x80", 64) == "???");
  CHECK(clip("\xF4\x90\x80\x80", 64) == "????");
  CHECK(clip("\xF5\x80\x80\x80", 64) == "????");
  // The edges that are well formed: U+0080, U+D7FF, U+E000, U+10FFFF.
  CHECK(clip("\xC2\x80\xED\x9F\xBF\xEE\x80\x80\xF4\x8F\xBF\xBF", 4) ==
        "\xC2\x80\xED\x9F\xBF\xEE\x80\x80\xF4\x8F\xBF\xBF");
}

TEST_CASE("a failed expect quotes at most 1000 characters of its condition") {
  // Found by the step target: an expect's condition, padded with blanks, was
  // quoted whole in its failure.
  const fs::path dir = out_dir("step_expect_long");
  const Exit x = run_hwsim(dir, {"step", "fig3_5"}, "expect CT.q" + std::string(5000, ' ') + "== 99\n");
  CAPTURE(x.err.substr(0, 300));
  CHECK(x.status == 1);
  const std::string first = x.err.substr(0, x.err.find('\n'));
  CHECK(first == "<stdin>:1: expect failed at clock 0: CT.q" + std::string(996, ' ') + "…");
}

TEST_CASE("every hardware-range scene error names its line") {
  // They named the file alone; each now names the line of the material (or
  // the light) to change.
  hwsim::render::HardwareOptions o;
  const std::string obj = "[[object]]\nmesh = \"sphere\"\n";
  const struct {
    std::string text;
    std::string method, starts;
  } cases[] = {
      {"[[light]]\nkind = \"point\"\nposition = [0, 0, 9]\n" + obj, "angular", "t.toml:1: light 1 is a point light"},
      {"[[light]]\ndirection = [0, 0, 1]\n[[material]]\nname = \"m\"\nn = 300\n" + obj, "baseline",
       "t.toml:3: material 'm': n = 300"},
      {"ambient_light = [9, 9, 9]\n[[light]]\ndirection = [0, 0, 1]\n[[material]]\nname = \"m\"\nka = 1\n" + obj,
       "baseline", "t.toml:4: material 'm': ka·I_a·ambient = 9"},
      {"ambient_light = [90, 90, 90]\n" + obj, "baseline", "t.toml:1: material 'default': ka·I_a·ambient = 9"},
      {"[[light]]\ndirection = [0, 0, 1]\ncolour = [9, 1, 1]\n" + obj, "baseline",
       "t.toml:1: material 'default' under light 1: kd·I_d·diffuse"},
      {"[[light]]\ndirection = [0, 0, 1]\n[[material]]\nname = \"m\"\nks = 2\n" + obj, "baseline",
       "t.toml:3: material 'm' under light 1: ks·I_s·specular = 2"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    o.method = c.method;
    CHECK_THROWS_WITH_AS(hwsim::render::check_hardware_scene(hwsim::render::parse_scene(c.text, "t.toml"), o),
                         doctest::Contains(c.starts.c_str()), std::invalid_argument);
  }
}

TEST_CASE("a folder given as the scene is said to be one, not taken for a name") {
  const fs::path dir = out_dir("scene_folder");
  fs::create_directories(dir / "scenes");
  check_input_error(run_hwsim(dir, {"render", "scenes/"}), "scenes/: is a folder, not a regular file");
  check_input_error(run_hwsim(dir, {"render", "scenes/", "--out", "x.png"}), "scenes/: is a folder");
  CHECK(hwsim::testing::files_below(dir).empty());
}

TEST_CASE("a perspective camera's image is at most 4095 wide, a screen camera's 4096, as documented") {
  const fs::path dir = out_dir("width");
  spit(dir / "p.toml", "[[light]]\ndirection = [0, 0, 1]\n[[object]]\nmesh = \"sphere\"\n");
  check_input_error(run_hwsim(dir, {"render", "p.toml", "--width", "4096", "--out", "a.png"}),
                    "--width 4096: a perspective camera's image is 1…4095 pixels");
  CHECK_FALSE(fs::exists(dir / "a.png"));
  CHECK(scene_error("[camera]\nwidth = 4096\n[[object]]\nmesh = \"sphere\"\n").line == 2);
  // A screen camera takes 4096 (one row, so that it is quick).
  spit(dir / "s.toml",
       screen_scene("[[object]]\nmesh = \"triangle\"\nvertices = [[0, 0, 0], [4095, 0, 0], [0, 0.4, 0]]\n"
                    "normals = [[0, 0, 1], [0, 0, 1], [0, 0, 1]]\n"));
  const Exit ok =
      run_hwsim(dir, {"render", "s.toml", "--width", "4096", "--height", "1", "--method", "gouraud", "--out", "s.png"});
  CAPTURE(ok.err);
  CHECK(ok.status == 0);
  CHECK(fs::is_regular_file(dir / "s.png"));
}

// -------------------------------------------------- 9. unbounded input ----

TEST_CASE("a device, a FIFO or a file past its limit is refused as input, before it is read") {
  // `--microcode /dev/zero` and `render /dev/zero` read until memory ran
  // out; a FIFO with no writer blocked forever.
  const fs::path dir = out_dir("inputs");
  check_input_error(run_hwsim(dir, {"run", "fig3_3", "--microcode", "/dev/zero"}),
                    "--microcode /dev/zero: is a character device, not a regular file");
  check_input_error(run_hwsim(dir, {"render", "/dev/zero"}), "/dev/zero: is a character device, not a regular file");
  REQUIRE(::mkfifo((dir / "f.toml").c_str(), 0600) == 0);
  check_input_error(run_hwsim(dir, {"render", "./f.toml"}), "./f.toml: is a FIFO, not a regular file");
  check_input_error(run_hwsim(dir, {"run", "fig3_3", "--microcode", "f.toml"}), "f.toml: is a FIFO");
  // One byte past each limit.
  spit(dir / "big.toml", std::string(hwsim::host::io::kSceneLimit + 1, '#'));
  check_input_error(run_hwsim(dir, {"render", "big.toml"}),
                    "big.toml: is larger than 1 MiB, the limit for a scene file");
  spit(dir / "big.uc", std::string(hwsim::host::io::kMicroprogramLimit + 1, '#'));
  check_input_error(run_hwsim(dir, {"run", "fig3_3", "--microcode", "big.uc"}),
                    "big.uc: is larger than 1 MiB, the limit for a microprogram");
  spit(dir / "big.obj", std::string(hwsim::host::io::kObjLimit + 1, '#'));
  spit(dir / "o.toml", "[[object]]\nobj = \"big.obj\"\n");
  check_input_error(run_hwsim(dir, {"render", "o.toml"}), "is larger than 32 MiB, the limit for an OBJ file");
  // At the limit, read.
  spit(dir / "edge.toml", std::string(hwsim::host::io::kSceneLimit, '#'));
  check_input_error(run_hwsim(dir, {"render", "edge.toml"}), "edge.toml: the scene has no objects");
}
