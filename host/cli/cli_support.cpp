#include "host/cli/cli_support.hpp"

#include "host/cli/reference_error.hpp"
#include "host/io/input.hpp"
#include "host/io/output.hpp"
#include "microcode/assembler.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hwsim::host {

namespace {
double parse_number(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::out_of_range&) {
    throw UsageError(fmt::format("{}: '{}' is beyond the range of a double", what, clip(s)));
  } catch (...) {
    throw UsageError(fmt::format("{}: '{}' is not a number", what, clip(s)));
  }
  if (used != s.size()) throw UsageError(fmt::format("{}: '{}' is not a number", what, clip(s)));
  if (!std::isfinite(v)) throw UsageError(fmt::format("{}: '{}' is not a finite number", what, clip(s)));
  return v;
}
} // namespace

schematics::Values parse_inputs(const std::vector<std::string>& items) {
  schematics::Values v;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError(fmt::format("--in '{}': expected NAME=VALUE (a vector as x,y,z)", clip(item)));
    const std::string name = item.substr(0, eq);
    std::vector<double> vals;
    std::stringstream ss(item.substr(eq + 1));
    std::string part;
    while (std::getline(ss, part, ',')) vals.push_back(parse_number(part, "--in " + clip(name)));
    if (vals.empty()) throw UsageError(fmt::format("--in {}: no value", clip(name)));
    if (v.count(name)) throw UsageError(fmt::format("--in {} given twice", clip(name)));
    v[name] = vals;
  }
  return v;
}

Scheduling scheduling_of(const std::string& name) {
  if (name == "levelised") return Scheduling::levelised;
  if (name == "delta") return Scheduling::delta;
  if (name == "compiled") return Scheduling::compiled;
  throw UsageError(fmt::format("--scheduling {}: expected levelised, delta or compiled", clip(name)));
}

schematics::Params make_params(const std::vector<std::string>& items, int frac_bits, const std::string& microcode_path,
                               const std::string& scheduling) {
  schematics::Params p;
  p.scheduling = scheduling_of(scheduling);
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError(fmt::format("--param '{}': expected NAME=VALUE", clip(item)));
    p.values[item.substr(0, eq)] = item.substr(eq + 1);
  }
  if (frac_bits > 0) p.values["frac_bits"] = std::to_string(frac_bits);
  if (!microcode_path.empty()) {
    try {
      p.microcode_text = io::read_input(microcode_path, io::kMicroprogramLimit, "microprogram");
    } catch (const io::InputFileError& e) {
      throw UsageError("--microcode " + std::string(e.what()));
    }
    p.microcode_file = microcode_path;
    if (p.microcode_text.empty()) p.microcode_text = "\n"; // empty file: let the assembler say so
  }
  return p;
}

schematics::Instance build(const std::string& id, const schematics::Params& p) {
  try {
    return schematics::instantiate(id, p);
  } catch (const schematics::InputError& e) {
    throw UsageError(e.what());
  } catch (const microcode::AssemblyError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

void default_inputs(const schematics::Bench& s, schematics::Values& in) {
  for (const auto& p : s.ports())
    if (p.input && !p.example.empty()) in.try_emplace(p.name, p.example);
  for (const auto& [name, v] : in) {
    bool known = false;
    for (const auto& p : s.ports()) known |= p.input && p.name == name;
    if (!known) {
      std::string names;
      for (const auto& p : s.ports())
        if (p.input) names += (names.empty() ? "" : ", ") + p.name;
      throw UsageError(fmt::format("{} has no input '{}' (inputs: {})", s.info().id, clip(name), names));
    }
  }
}

void write_file_atomic(const std::string& path, const std::string& text) { io::write_output("", path, text); }

std::size_t utf8_length(std::string_view s) {
  if (s.empty()) return 0;
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char b = byte(0);
  if (b < 0x80) return 1;
  // The well-formed sequences (Unicode, Table 3-7): the lead byte sets the
  // length and the range of the second byte — no overlong forms, no
  // surrogates, nothing past U+10FFFF — and the rest are 0x80–0xBF.
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
    if (b == 0xE0) lo = 0xA0; // below: overlong
    if (b == 0xED) hi = 0x9F; // above: surrogates
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
    if (b == 0xF0) lo = 0x90; // below: overlong
    if (b == 0xF4) hi = 0x8F; // above: past U+10FFFF
  }
  if (n == 0 || n > s.size() || byte(1) < lo || byte(1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if ((byte(i) & 0xC0) != 0x80) return 0;
  return n;
}

std::string clip(std::string_view text, std::size_t max) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t at = 0; at < text.size(); ++chars) {
    if (chars == max) return printable(out) + "…";
    const std::size_t n = utf8_length(text.substr(at));
    if (n == 0) out += '?';
    else out.append(text.substr(at, n));
    at += n == 0 ? 1 : n;
  }
  return printable(out);
}

std::string printable(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

std::string format_value(double v) { return fmt::format("{:.9g}", v); }

nlohmann::json cost_json(const schematics::Cost& c) {
  // clang-format off
  return {{"multipliers", c.multipliers}, {"adders", c.adders},     {"comparators", c.comparators},
          {"muxes", c.muxes},             {"registers", c.registers}, {"register_bits", c.register_bits},
          {"prom_bits", c.prom_bits}};
  // clang-format on
}

nlohmann::json shaped_json(const schematics::PortSpec& port, const std::vector<double>& v) {
  using schematics::Shape;
  const auto number = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  const auto triple = [&](std::size_t i) {
    return nlohmann::json::array({number(v[i]), number(v[i + 1]), number(v[i + 2])});
  };
  if (port.shape == Shape::scalar && v.size() == 1) return number(v[0]);
  if (port.shape == Shape::vector3 && v.size() == 3) return triple(0);
  nlohmann::json a = nlohmann::json::array();
  if (port.shape == Shape::vector_span && v.size() % 3 == 0) {
    for (std::size_t i = 0; i < v.size(); i += 3) a.push_back(triple(i));
    return a;
  }
  for (double x : v) a.push_back(number(x));
  return a;
}

std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string pad_right(const std::string& s, std::size_t width) {
  const std::size_t w = display_width(s);
  return w >= width ? s : s + std::string(width - w, ' ');
}

std::string result_table(const schematics::Bench& s, const schematics::Values& in) {
  const auto out = s.outputs();
  const auto ref = s.reference(in);
  // A row per element: `name`, a span's `name[i]` (pixel i), a vector's
  // `name.x` (`.r` for a colour), a span of vectors' `name[i].x`; the first
  // column as wide as the longest (8 at least).
  struct Row {
    std::string label;
    double hw, ref, lsb;
  };
  std::vector<Row> rows;
  std::size_t width = 8;
  for (const auto& p : s.ports()) {
    if (p.input) continue;
    const auto& hv = out.at(p.name);
    const auto& rv = ref.at(p.name);
    using schematics::Shape;
    const char* const axes = p.colour ? "rgb" : "xyz";
    for (std::size_t i = 0; i < hv.size(); ++i) {
      std::string label = p.name;
      if (p.shape == Shape::span) label += fmt::format("[{}]", i);
      else if (p.shape == Shape::vector3) label += fmt::format(".{}", axes[i % 3]);
      else if (p.shape == Shape::vector_span) label += fmt::format("[{}].{}", i / 3, axes[i % 3]);
      else if (hv.size() > 1) label += fmt::format("[{}]", i);
      rows.push_back({label, hv[i], rv[i], p.format.lsb()});
      width = std::max(width, rows.back().label.size());
    }
  }
  std::string text = fmt::format("{:<{}} {:>14} {:>14} {:>11} {:>11} {:>8}\n", "output", width, "hardware", "reference",
                                 "abs err", "rel err", "LSBs");
  std::size_t no_ref = 0, below = 0;
  for (const Row& r : rows) {
    ReferenceError e(r.lsb);
    e.add(r.hw, r.ref);
    no_ref += e.no_reference();
    below += e.rel_skipped();
    const auto cell = [](const std::optional<double>& v, const char* spec) { return text_or_dash(v, spec); };
    text += fmt::format("{:<{}} {:>14} {:>14} {:>11} {:>11} {:>8}\n", r.label, width, cell(r.hw, "{:.9f}"),
                        cell(r.ref, "{:.9f}"), cell(e.max_abs(), "{:.3e}"), cell(e.max_rel(), "{:.3e}"),
                        cell(e.max_lsb(), "{:.2f}"));
  }
  if (no_ref)
    text += fmt::format("({} of {} elements have no finite reference: no error; the inputs are outside its domain)\n",
                        no_ref, rows.size());
  if (below)
    text += fmt::format("({} of {} elements have a reference below one output LSB: no relative error)\n", below,
                        rows.size());
  return text;
}

} // namespace hwsim::host
