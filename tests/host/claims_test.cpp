// The claims and the report: `hwsim claims --json` against values this file
// computes on its own (dense maxima of |p − f| written out here, the worked
// example by hand, Table 3.1 at x = 1), the CPU kernels against the exact
// normals, the gate-equivalent model against the netlist's own cost
// listing, the SVG writer's output parsed as XML, and `hwsim report` writing
// a page whose every reference is a file it wrote.
#include "blocks/benches/catalogue.hpp"
#include "blocks/figures/cost.hpp"
#include "host/report/claims.hpp"
#include "host/report/cpu_kernels.hpp"
#include "host/report/plot.hpp"
#include "tests/support/hwsim_json.hpp"
#include "tests/support/hwsim_process.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using hwsim::testing::hwsim_shell;
using hwsim::testing::slurp;

fs::path out_dir(const std::string& test) { return hwsim::testing::test_dir("claims_test", test); }

constexpr int kSamples = 4001; // the grid `hwsim claims` is run with here

/// `hwsim claims --json` once for every test that reads it.
const json& claims_output() {
  static const json j = [] {
    // CTest runs each test case in its own process, several at once: each
    // process gets its own folder.
    const fs::path dir = out_dir("claims_json." + std::to_string(::getpid()));
    // --formulas: C10's images from the methods' formulas (the hardware's take seconds).
    return hwsim::testing::hwsim_json(dir, "claims --json --formulas --samples " + std::to_string(kSamples));
  }();
  return j;
}

const json& claim(const std::string& id) {
  for (const json& c : claims_output()["claims"])
    if (c["id"] == id) return c;
  FAIL("no claim " << id);
  static const json none;
  return none;
}

/// This file's own dense maximum of |p(x) − f(x)| and |p − f|/|f| over n
/// points of [lo, hi], p given by its coefficients written out in the test
/// (evaluated term by term with std::pow, not by Horner).
struct Max {
  double abs = 0, rel = 0;
};
Max dense_max(const std::function<double(double)>& f, const std::vector<double>& a, double lo, double hi, int n) {
  Max m;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (hi - lo) * (static_cast<double>(i) / (n - 1));
    double p = 0;
    for (std::size_t k = 0; k < a.size(); ++k) p += a[k] * std::pow(x, static_cast<double>(k));
    const double e = std::fabs(p - f(x));
    m.abs = std::max(m.abs, e);
    if (f(x) != 0) m.rel = std::max(m.rel, e / std::fabs(f(x)));
  }
  return m;
}

double inv_sqrt(double z) { return 1 / std::sqrt(2 + z); }
double h_of(double r) { return 1 / std::sqrt(2 * (1 + r)); }

// How far a grid maximum can be from the true one: a grid of spacing h
// misses the maximum of |e| by at most (h/2)·max|e'|. For 1/sqrt(2+z) on
// [√2, 2], |f'| = (2+z)^(−3/2)/2 ≤ 0.08 and |p'| ≤ 0.07 + 2·0.014·2 < 0.13,
// so |e'| < 0.21; for h(r) on [0, 1], |h'| ≤ 2^(−5/2)/1 < 0.18 and the cubic's
// |p'| ≤ 0.341 + 2·0.193 + 3·0.059 < 0.91, so |e'| < 1.1. Relative error
// divides by |f| ≥ 0.5.
double grid_slack(double lo, double hi, int n, double max_slope) { return (hi - lo) / (n - 1) / 2 * max_slope; }

// ------------------------------------------------------------ XML checking

/// A small well-formedness check: balanced, properly nested tags with quoted
/// attributes, valid entities, one root. `html`: the void elements (meta,
/// img, br, hr, link, input) need no end tag and a DOCTYPE may lead.
/// Returns "" or the first problem with its offset.
std::string xml_problem(const std::string& s, bool html) {
  static const std::set<std::string> voids{"meta", "img", "br", "hr", "link", "input"};
  std::vector<std::string> stack;
  int roots = 0;
  std::size_t i = 0;
  const auto bad_entity = [&](std::size_t at) {
    static const std::regex ent("^&(amp|lt|gt|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);");
    return !std::regex_search(s.substr(at, 12), ent);
  };
  while (i < s.size()) {
    if (s[i] == '&') {
      if (bad_entity(i)) return "bad entity at " + std::to_string(i);
      ++i;
      continue;
    }
    if (s[i] != '<') {
      if (stack.empty() && !std::isspace(static_cast<unsigned char>(s[i])))
        return "text outside the root at " + std::to_string(i);
      ++i;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const auto e = s.find("-->", i);
      if (e == std::string::npos) return "unclosed comment";
      i = e + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0 || s.compare(i, 2, "<!") == 0) {
      if (!html && s.compare(i, 2, "<!") == 0) return "declaration in SVG at " + std::to_string(i);
      const auto e = s.find('>', i);
      if (e == std::string::npos) return "unclosed declaration";
      i = e + 1;
      continue;
    }
    const bool end = s.compare(i, 2, "</") == 0;
    std::size_t j = i + (end ? 2 : 1);
    const std::size_t name_start = j;
    while (j < s.size() &&
           (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '-' || s[j] == ':' || s[j] == '_'))
      ++j;
    const std::string name = s.substr(name_start, j - name_start);
    if (name.empty()) return "empty tag name at " + std::to_string(i);
    // Attributes: name="value" with no '<' and valid entities.
    bool self_close = false;
    while (j < s.size() && s[j] != '>') {
      if (std::isspace(static_cast<unsigned char>(s[j]))) {
        ++j;
        continue;
      }
      if (s[j] == '/' && j + 1 < s.size() && s[j + 1] == '>') {
        self_close = true;
        ++j;
        continue;
      }
      const std::size_t a = j;
      while (j < s.size() && s[j] != '=' && s[j] != '>' && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      if (j == a || j >= s.size() || s[j] != '=' || end)
        return "bad attribute in <" + name + "> at " + std::to_string(a);
      ++j;
      if (j >= s.size() || s[j] != '"') return "unquoted attribute in <" + name + "> at " + std::to_string(j);
      const auto close = s.find('"', j + 1);
      if (close == std::string::npos) return "unterminated attribute";
      for (std::size_t k = j + 1; k < close; ++k) {
        if (s[k] == '<') return "'<' in an attribute at " + std::to_string(k);
        if (s[k] == '&' && bad_entity(k)) return "bad entity in an attribute at " + std::to_string(k);
      }
      j = close + 1;
    }
    if (j >= s.size()) return "unclosed tag <" + name + ">";
    i = j + 1;
    if (end) {
      if (stack.empty() || stack.back() != name)
        return "</" + name + "> does not close <" + (stack.empty() ? "" : stack.back()) + ">";
      stack.pop_back();
    } else if (!self_close && !(html && voids.count(name))) {
      if (stack.empty()) ++roots;
      stack.push_back(name);
    } else if (stack.empty()) {
      ++roots;
    }
  }
  if (!stack.empty()) return "<" + stack.back() + "> not closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

std::vector<std::string> attribute_values(const std::string& s, const std::string& attr) {
  std::vector<std::string> v;
  const std::regex re(" " + attr + "=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
    v.push_back((*it)[1]);
  return v;
}

} // namespace

TEST_CASE("the XML check itself rejects what it should") {
  CHECK(xml_problem("<a><b x=\"1\"/></a>", false).empty());
  CHECK_FALSE(xml_problem("<a><b></a></b>", false).empty());
  CHECK_FALSE(xml_problem("<a x=1></a>", false).empty());
  CHECK_FALSE(xml_problem("<a>&nbsp;</a>", false).empty());
  CHECK_FALSE(xml_problem("<a>x & y</a>", false).empty());
  CHECK_FALSE(xml_problem("<a></a><b></b>", false).empty());
  CHECK(xml_problem(
            "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"></head><body><img src=\"a.svg\"></body></html>", true)
            .empty());
}

TEST_CASE("the SVG writer escapes text, draws every series and gives well-formed XML") {
  hwsim::plot::Plot p;
  p.title = "errors < 1 & \"quoted\"";
  p.xlabel = "x";
  p.ylabel = "y";
  p.log_y = true;
  hwsim::plot::Series a, b;
  a.label = "a<b";
  b.label = "points";
  b.points = true;
  for (int i = 0; i <= 10; ++i) {
    a.x.push_back(i);
    a.y.push_back(i == 5 ? std::nan("") : std::pow(10.0, -i)); // a gap at 5
    b.x.push_back(i);
    b.y.push_back(0.5);
    b.point_labels.push_back(i % 3 ? "" : "p&" + std::to_string(i));
  }
  p.series = {a, b};
  const std::string svg = hwsim::plot::to_svg(p);
  CAPTURE(svg.substr(0, 400));
  CHECK(xml_problem(svg, false) == "");
  CHECK(svg.find("errors &lt; 1 &amp; &quot;quoted&quot;") != std::string::npos);
  CHECK(svg.find("a&lt;b") != std::string::npos);
  // The NaN splits the line into two subpaths: two "M" commands.
  const std::regex path_re("<path d=\"([^\"]*)\"");
  std::smatch m;
  REQUIRE(std::regex_search(svg, m, path_re));
  CHECK(std::count(m[1].first, m[1].second, 'M') == 2);
  // Eleven markers and four labels (i = 0, 3, 6, 9), in the legend one more marker.
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  CHECK(circles == 12);
  CHECK(svg.find(">p&amp;9<") != std::string::npos);

  hwsim::plot::Series bad;
  bad.x = {1, 2};
  bad.y = {1};
  p.series = {bad};
  CHECK_THROWS_AS(hwsim::plot::to_svg(p), std::invalid_argument);
}

TEST_CASE("nice ticks are round steps of 1, 2, 2.5 or 5 times a power of ten inside the range") {
  for (const auto& [lo, hi] :
       std::vector<std::pair<double, double>>{{0, 1}, {1.414, 2}, {-3, 17}, {1e-5, 3e-5}, {8, 20}}) {
    const auto t = hwsim::plot::nice_ticks(lo, hi);
    CAPTURE(lo);
    CAPTURE(hi);
    REQUIRE(t.size() >= 2);
    const double step = t[1] - t[0];
    const double mant = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    CHECK((std::fabs(mant - 1) < 1e-9 || std::fabs(mant - 2) < 1e-9 || std::fabs(mant - 2.5) < 1e-9 ||
           std::fabs(mant - 5) < 1e-9));
    for (double v : t) {
      CHECK(v >= lo - step * 1e-6);
      CHECK(v <= hi + step * 1e-6);
    }
  }
}

TEST_CASE("hwsim claims --json has eleven rows in the schema claims_json documents") {
  const json& j = claims_output();
  REQUIRE(j.is_object());
  REQUIRE(j.size() == 1);
  REQUIRE(j["claims"].size() == 11);
  for (int i = 0; i < 11; ++i) {
    const json& c = j["claims"][static_cast<std::size_t>(i)];
    CAPTURE(c.dump().substr(0, 200));
    CHECK(c["id"] == "C" + std::to_string(i + 1));
    std::set<std::string> keys;
    for (const auto& [k, v] : c.items()) keys.insert(k);
    CHECK(keys == std::set<std::string>{"id", "claimed", "measured", "verdict", "method"});
    CHECK((c["verdict"] == "holds" || c["verdict"] == "fails" || c["verdict"] == "conditional" ||
           c["verdict"] == "inconclusive"));
    CHECK(c["claimed"].get<std::string>().size() > 20);
    CHECK(c["method"].get<std::string>().size() > 20);
  }
  for (const char* id : {"C1", "C2", "C5", "C8"}) {
    CHECK(claim(id)["measured"].contains("max_abs"));
    CHECK(claim(id)["measured"].contains("max_rel"));
  }
  for (const char* id : {"C3", "C4", "C6", "C7", "C11"}) {
    CAPTURE(id);
    CHECK(claim(id)["measured"]["ratio"].is_number());
    CHECK(claim(id)["measured"]["ratio"].get<double>() > 0);
  }
  for (const char* k : {"ambient", "diffuse", "specular", "total"}) CHECK(claim("C9")["measured"][k].is_number());
  for (const json& iv : claim("C8")["measured"]["intervals"]) {
    std::set<std::string> keys;
    for (const auto& [k, v] : iv.items()) keys.insert(k);
    CHECK(keys == std::set<std::string>{"lo", "hi", "max_abs", "max_rel", "rel_skipped"});
  }
}

TEST_CASE("C1 and C2: the printed 1/sqrt(2+z) sets measured as this test measures them, and both fail") {
  const double lo = std::numbers::sqrt2, hi = 2;
  const int n = 200001;
  const double slack = grid_slack(lo, hi, kSamples, 0.21);
  const Max m1 = dense_max(inv_sqrt, {0.64, -0.07}, lo, hi, n);
  const Max m2 = dense_max(inv_sqrt, {0.681, -0.119, 0.014}, lo, hi, n);
  const json& c1 = claim("C1")["measured"];
  const json& c2 = claim("C2")["measured"];
  CHECK(std::fabs(c1["max_abs"].get<double>() - m1.abs) <= slack);
  CHECK(std::fabs(c1["max_rel"].get<double>() - m1.rel) <= 2 * slack);
  CHECK(std::fabs(c2["max_abs"].get<double>() - m2.abs) <= slack);
  CHECK(std::fabs(c2["max_rel"].get<double>() - m2.rel) <= 2 * slack);
  // The claims: abs ≤ 5e−4 / rel ≤ 0.12 %, abs ≤ 2e−5 / rel ≤ 0.004 %.
  CHECK(m1.abs > 5e-4);
  CHECK(m2.abs > 2e-5);
  CHECK(claim("C1")["verdict"] == "fails");
  CHECK(claim("C2")["verdict"] == "fails");
  // The schematic (fig2_5 at F = 16) adds at most its roundings: three in the
  // Horner chain ≤ 3·2^−21 and the coefficients' quantisation to F + 4
  // fraction bits, ≤ 2^−21·(1 + |z| + z²) ≤ 7·2^−21 (z ≤ 2) — so within
  // 10·2^−21 of the polynomial's own error on the same grid.
  for (const json* c : {&c1, &c2}) {
    const double dbl = (*c)["printed"]["max_abs"].get<double>();
    const double hw = (*c)["printed"]["schematic"]["max_abs"].get<double>();
    CHECK(std::fabs(hw - dbl) <= 10 * std::ldexp(1.0, -21) + slack);
  }
}

TEST_CASE("C4 and C5: h(r) errors agree with this test's dense maxima; the weighted quadratic meets both bounds") {
  const int n = 200001;
  const double slack = grid_slack(0, 1, kSamples, 1.1);
  const Max m5 = dense_max(h_of, {0.707, -0.341, 0.193, -0.059}, 0, 1, n);
  const json& c5 = claim("C5")["measured"];
  CHECK(std::fabs(c5["max_abs"].get<double>() - m5.abs) <= slack);
  CHECK(std::fabs(c5["max_rel"].get<double>() - m5.rel) <= 2 * slack);
  CHECK(m5.abs > 3.8e-4); // the claim
  CHECK(claim("C5")["verdict"] == "fails");

  // C4: the fitted set reported as meeting both bounds does so on this test's grid.
  const json& c4 = claim("C4")["measured"];
  bool found = false;
  for (const json& s : c4["fitted"])
    if (s["name"] == "both-bounds-2") {
      found = true;
      const auto a = s["coefficients"].get<std::vector<double>>();
      REQUIRE(a.size() == 3);
      const Max m = dense_max(h_of, a, 0, 1, n);
      CHECK(m.abs <= 0.002);
      CHECK(m.rel <= 0.0036);
    }
  CHECK(found);
}

TEST_CASE("C8: Table 3.1 per interval as this test computes it, and the last row is 0.174 off at x = 1") {
  struct Row {
    double lo, hi, a0, a1, a2;
  };
  const std::vector<Row> rows{{0, 0.5, 1.57, -0.972, -0.144},
                              {0.5, 0.75, 1.439, -0.447, -0.677},
                              {0.75, 0.9, 0.454, 2.154, -2.397},
                              {0.9, 0.96, -5.529, 15.47, -9.806},
                              {0.96, 1, -33.838, 74.547, -40.535}};
  const json& iv = claim("C8")["measured"]["intervals"];
  REQUIRE(iv.size() == 5);
  const auto acos_f = [](double x) { return std::acos(x); };
  for (std::size_t i = 0; i < 4; ++i) {
    const Row& r = rows[i];
    CAPTURE(i);
    const Max m = dense_max(acos_f, {r.a0, r.a1, r.a2}, r.lo, r.hi, 100001);
    // |e'| ≤ |B + 2Ax| + |acos'| ≤ 30 + 1/sqrt(1 − 0.96²) < 34 on rows 1–4.
    const double slack = grid_slack(r.lo, r.hi, kSamples, 34);
    CHECK(iv[i]["lo"].get<double>() == r.lo);
    CHECK(iv[i]["hi"].get<double>() == r.hi);
    CHECK(std::fabs(iv[i]["max_abs"].get<double>() - m.abs) <= slack);
    CHECK(std::fabs(iv[i]["max_rel"].get<double>() - m.rel) <= slack / std::acos(r.hi));
  }
  // Rows 1 and 2 meet 0.2 %, rows 3 and 4 do not.
  CHECK(iv[0]["max_rel"].get<double>() <= 0.002);
  CHECK(iv[1]["max_rel"].get<double>() <= 0.002);
  CHECK(iv[2]["max_rel"].get<double>() > 0.002);
  CHECK(iv[3]["max_rel"].get<double>() > 0.002);
  // At x = 1, arccos = 0 and the row gives −33.838 + 74.547 − 40.535 = 0.174.
  CHECK(iv[4]["max_abs"].get<double>() == doctest::Approx(0.174).epsilon(1e-9));
  // arccos x < 2⁻¹⁶ (one output LSB) only at x = 1 on this grid: its relative
  // error is left out and counted; the largest of the rest is at the grid's
  // last point before 1, where arccos is smallest.
  CHECK(iv[4]["rel_skipped"] == 1);
  const double x1 = 1 - 0.04 / (kSamples - 1);
  const double p1 = -33.838 + 74.547 * x1 - 40.535 * x1 * x1;
  CHECK(iv[4]["max_rel"].get<double>() == doctest::Approx(std::fabs(p1 - std::acos(x1)) / std::acos(x1)).epsilon(1e-6));
  CHECK(claim("C8")["verdict"] == "fails");
}

TEST_CASE("C9: the worked example recomputed by hand") {
  // N·L = 0.577; R = 2(N·L)N − L = (−0.577, −0.577, 0.577); R·V = 0.577.
  double p = 1;
  for (int i = 0; i < 10; ++i) p *= 0.577;
  const double ambient = 0.1 * 0.2, diffuse = 0.7 * 0.8 * 0.577, specular = 0.5 * p;
  const json& m = claim("C9")["measured"];
  CHECK(m["ambient"].get<double>() == doctest::Approx(ambient).epsilon(1e-12));
  CHECK(m["diffuse"].get<double>() == doctest::Approx(diffuse).epsilon(1e-12));
  CHECK(m["specular"].get<double>() == doctest::Approx(specular).epsilon(1e-12));
  CHECK(m["total"].get<double>() == doctest::Approx(ambient + diffuse + specular).epsilon(1e-12));
  CHECK(p == doctest::Approx(0.0040904).epsilon(1e-4)); // not the thesis's 0.003
  CHECK(claim("C9")["verdict"] == "fails");
  // The exact unit L = (1,1,1)/√3: R·V = 1/√3, (1/√3)^10 = 1/243.
  CHECK(m["exact_l"]["specular"].get<double>() == doctest::Approx(0.5 / 243).epsilon(1e-12));
}

TEST_CASE("C10 compares each method's image of the Fig. 4.9 triangle, the exact method giving MNSE 0") {
  const json& m = claim("C10")["measured"];
  REQUIRE(m["methods"].is_array());
  CHECK(m["methods"].size() == hwsim::claims::image_methods().size());
  for (const json& r : m["methods"])
    if (r["method"] == "baseline+blinn") {
      // The same formulas as the reference, the same pixels: identical images.
      CHECK(r["max_abs"].get<int>() == 0);
    }
  CHECK(claim("C10")["verdict"] == "conditional");
}

TEST_CASE("the CPU kernels give the normals their method defines") {
  using namespace hwsim::cpu;
  const auto unit = [](double x, double y, double z) {
    const double l = std::sqrt(x * x + y * y + z * z);
    return V3{static_cast<float>(x / l), static_cast<float>(y / l), static_cast<float>(z / l)};
  };
  const SpanIn s{unit(0.1, 0.12, 0.7), unit(-0.13, 0.03, 0.8), 17}; // 18° apart, m − 1 = 16
  const double phi = std::acos(std::clamp(static_cast<double>(dot(s.na, s.nb)), -1.0, 1.0));
  const auto slerp = [&](double t) {
    const double a = std::sin((1 - t) * phi) / std::sin(phi), b = std::sin(t * phi) / std::sin(phi);
    return std::array<double, 3>{a * s.na.x + b * s.nb.x, a * s.na.y + b * s.nb.y, a * s.na.z + b * s.nb.z};
  };
  const auto angle_deg = [](const V3& v, const std::array<double, 3>& w) {
    const double cx = v.y * w[2] - v.z * w[1], cy = v.z * w[0] - v.x * w[2], cz = v.x * w[1] - v.y * w[0];
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), v.x * w[0] + v.y * w[1] + v.z * w[2]) * 180 /
           std::numbers::pi;
  };
  std::vector<V3> a(17), b(17);
  lerp_sqrt(s, a.data());
  for (const V3& v : a) CHECK(std::sqrt(dot(v, v)) == doctest::Approx(1).epsilon(1e-6));
  // The fast rsqrt: the same direction, the length off by its relative
  // error, ≤ 1.8·10⁻³ after one Newton step from the 0x5f375a86 seed.
  lerp_rsqrt(s, b.data());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(angle_deg(b[i], {a[i].x, a[i].y, a[i].z}) < 1e-3);
    CHECK(std::fabs(std::sqrt(dot(b[i], b[i])) - 1) < 1.8e-3);
  }
  // Bisection keeps every point on the great circle (a sum of two points on
  // it); its length is off by the thesis-2 polynomial's relative error,
  // ≤ 0.2 % a level (4 levels here), so ≤ 1.002^4 − 1 < 0.81 %. Two ends of
  // lengths 1 + ε_a, 1 + ε_b put their sum off the bisector by
  // ≈ |ε_a − ε_b|/2·tan(θ/2) ≤ 0.0081/2·tan(9°) = 6.4e−4 rad a level; over
  // four levels ≤ 2.6e−3 rad = 0.15°.
  bisect(s, a.data());
  for (int i = 0; i < 17; ++i) {
    CHECK(angle_deg(a[static_cast<std::size_t>(i)], slerp(i / 16.0)) < 0.15);
    CHECK(std::fabs(std::sqrt(dot(a[static_cast<std::size_t>(i)], a[static_cast<std::size_t>(i)])) - 1) < 0.0081);
  }
  // Forward differences reproduce direct evaluation up to float accumulation.
  quad_direct(s, a.data());
  quad_fwd(s, b.data());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(std::fabs(a[i].x - b[i].x) < 1e-5f);
    CHECK(std::fabs(a[i].z - b[i].z) < 1e-5f);
  }
  // The recurrence follows the slerp (float drift over 16 steps ≪ 0.01°).
  angular(s, a.data());
  for (int i = 0; i < 17; ++i) CHECK(angle_deg(a[static_cast<std::size_t>(i)], slerp(i / 16.0)) < 0.01);
}

TEST_CASE("speed ratios are baseline time over method time, and a summary file round-trips") {
  hwsim::claims::SpeedResults r;
  r.compiler = "test";
  r.flags = "-O2";
  // clang-format off
  r.timings = {{"pow2", "lerp_sqrt", 6.0, 10, {}}, {"pow2", "bisect", 2.5, 10, {}},
               {"triangle", "lerp_sqrt", 4.0, 10, {}}, {"triangle", "angular", 5.0, 10, {}}};
  // clang-format on
  const auto rs = hwsim::claims::speed_ratios(r);
  REQUIRE(rs.size() == 2);
  CHECK(rs[0].claim == "C3");
  CHECK(rs[0].ratio == doctest::Approx(2.4));
  CHECK(rs[1].claim == "C7");
  CHECK(rs[1].ratio == doctest::Approx(0.8));
  const fs::path dir = out_dir("speed");
  {
    std::ofstream f(dir / "s.json");
    f << hwsim::claims::speed_json(r).dump();
  }
  const auto back = hwsim::claims::read_speed((dir / "s.json").string());
  REQUIRE(back.timings.size() == 4);
  CHECK(back.timings[1].ns_per_item == 2.5);
  CHECK(back.compiler == "test");
  {
    std::ofstream f(dir / "bad.json");
    f << "{\"format\": \"something else\"}";
  }
  CHECK_THROWS_WITH_AS(hwsim::claims::read_speed((dir / "bad.json").string()), doctest::Contains("bad.json"),
                       std::runtime_error);
  const hwsim::testing::Exit bad = hwsim_shell(dir, "claims --bench '" + (dir / "bad.json").string() + "'");
  CHECK(bad.status == 2);
  CHECK(bad.out.empty());
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
}

TEST_CASE("gate equivalents follow the documented model from the netlist's own cost listing") {
  // fig2_4: three multipliers "a×b → p" and one three-operand adder "3 operands, n-bit".
  auto inst = hwsim::schematics::instantiate("fig2_4");
  const auto g = hwsim::claims::gate_count(inst.top->device());
  double expected = 0;
  for (const auto& part : g.cost.parts) {
    int a = 0, b = 0, k = 0, n = 0;
    if (part.kind == "multiplier" && std::sscanf(part.detail.c_str(), "%d×%d", &a, &b) == 2) expected += 8.0 * a * b;
    if (part.kind == "adder" && std::sscanf(part.detail.c_str(), "%d operands, %d-bit", &k, &n) == 2)
      expected += 7.0 * (k - 1) * n;
    else if (part.kind == "adder" && std::sscanf(part.detail.c_str(), "%d-bit", &n) == 1) expected += 7.0 * n;
  }
  CHECK(g.cost.multipliers == 3);
  CHECK(expected > 0);
  CHECK(g.ge == doctest::Approx(expected));
}

TEST_CASE("the conventional method's clocks per pixel are cos^n's: 1 + bit length of n = 50") {
  const auto ms = hwsim::claims::method_costs();
  bool seen = false;
  for (const auto& m : ms)
    if (m.name == "conventional") {
      seen = true;
      REQUIRE(m.complete);
      // CosnUnit: 1 + max(2, bit length of n) clocks; 50 = 0b110010, 6 bits.
      CHECK(m.clocks_per_pixel == doctest::Approx(7));
      int mults = 0;
      for (const auto& s : m.stages) mults += s.count * s.gates.cost.multipliers;
      CHECK(m.multipliers == mults);
      CHECK(m.ge > 0);
    }
  CHECK(seen);
}

TEST_CASE("hwsim report writes well-formed HTML and SVG that reference only files it wrote") {
  const fs::path dir = out_dir("report") / "out";
  const hwsim::testing::Exit r = hwsim_shell(dir.parent_path(), "report --quick --out '" + dir.string() + "'");
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const std::string html = slurp(dir / "index.html"), md = slurp(dir / "report.md");
  REQUIRE(!html.empty());
  REQUIRE(!md.empty());
  CHECK(xml_problem(html, true) == "");
  std::set<std::string> referenced;
  for (const char* attr : {"src", "href"})
    for (const std::string& v : attribute_values(html, attr)) referenced.insert(v);
  const std::regex md_link("\\]\\(([^)]*)\\)");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), md_link); it != std::sregex_iterator(); ++it)
    referenced.insert((*it)[1]);
  CHECK(referenced.size() > 20);
  // In-page links: each names an anchor the page has, in both documents.
  const std::set<std::string> html_ids = [&] {
    const auto v = attribute_values(html, "id");
    return std::set<std::string>(v.begin(), v.end());
  }();
  std::size_t anchors = 0;
  for (const std::string& f : referenced) {
    if (f.empty() || f[0] != '#') continue;
    CAPTURE(f);
    ++anchors;
    CHECK(html_ids.count(f.substr(1)) == 1);
    CHECK(md.find("<a id=\"" + f.substr(1) + "\"></a>") != std::string::npos);
  }
  CHECK(anchors > 20); // the contents list, the claims table and the links back to it
  CHECK(html.find("<nav><h2 id=\"contents\">Contents</h2>") != std::string::npos);
  for (const std::string& f : referenced) {
    if (!f.empty() && f[0] == '#') continue;
    CAPTURE(f);
    CHECK(f.find('/') == std::string::npos); // beside the page: no other folder, no URL
    CHECK(f.find(':') == std::string::npos);
    CHECK(fs::is_regular_file(dir / f));
  }
  int svgs = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    CHECK(name.find(".tmp") == std::string::npos); // no half-written file left
    if (e.path().extension() == ".svg") {
      ++svgs;
      CAPTURE(name);
      CHECK(xml_problem(slurp(e.path()), false) == "");
      CHECK(referenced.count(name) == 1);
      // A real SVG renderer draws it (librsvg, which scripts/setup.sh installs).
      if (std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
        const fs::path png = dir.parent_path() / (name + ".png");
        const std::string cmd = "rsvg-convert -o '" + png.string() + "' '" + e.path().string() + "' 2>/dev/null";
        CHECK(std::system(cmd.c_str()) == 0);
        CHECK(slurp(png).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
      }
    }
  }
  CHECK(svgs == 9);
  for (const char* f :
       {"approx_inv_sqrt.svg", "approx_h.svg", "approx_arccos.svg", "specular_n10.svg", "specular_n50.svg",
        "specular_n100.svg", "frac_bits.svg", "cost_spheres.svg", "cost_teapot.svg"})
    CHECK(referenced.count(f) == 1);
  // Every claim row is in both documents.
  for (int i = 1; i <= 11; ++i) {
    const std::string id = "C" + std::to_string(i);
    CHECK(md.find("| [" + id + "](#claim-" + id + ") |") != std::string::npos);
  }
  CHECK(json::parse(slurp(dir / "claims.json"))["claims"].size() == 11);
}

TEST_CASE("hwsim report with a --bench file that does not exist makes no output folder") {
  const fs::path dir = out_dir("report_no_bench");
  const fs::path bench = dir / "nowhere.json";
  const hwsim::testing::Exit r =
      hwsim_shell(dir, "report --quick --bench '" + bench.string() + "' --out '" + (dir / "rep").string() + "'");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find("--bench " + bench.string()) != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "rep"));
}

TEST_CASE("hwsim report into a path that cannot be a folder is a usage error") {
  const fs::path dir = out_dir("report_bad");
  { std::ofstream(dir / "file") << "x"; }
  const hwsim::testing::Exit r = hwsim_shell(dir, "report --quick --out '" + (dir / "file" / "sub").string() + "'");
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}
