// The hardware section (report_hardware.hpp).
#include "host/report/report_hardware.hpp"

#include "hwsim/core/embedded.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <span>

namespace hwsim::host::report {

namespace detail {
std::span<const EmbeddedFile> embedded_synth(); // generated (CMakeLists.txt)
}

const char* embedded_synth_data() {
  const auto files = detail::embedded_synth();
  return files.empty() ? "" : files.front().text;
}

namespace {

using nlohmann::json;

// The field at `path` ("synth.design.luts") of `j`, or the file and the
// field named.
const json& at(const json& j, const std::string& path, const std::string& where) {
  const json* p = &j;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!p->is_object() || !p->contains(key)) throw SynthDataError(fmt::format("{}: no field {}", where, path));
    p = &(*p)[key];
    if (dot == std::string::npos) return *p;
    from = dot + 1;
  }
}
long number(const json& j, const std::string& path, const std::string& where) {
  const json& v = at(j, path, where);
  if (!v.is_number_integer() || v.get<long>() < 0)
    throw SynthDataError(fmt::format("{}: {} is not a count", where, path));
  return v.get<long>();
}
std::string text(const json& j, const std::string& path, const std::string& where) {
  const json& v = at(j, path, where);
  if (!v.is_string()) throw SynthDataError(fmt::format("{}: {} is not a string", where, path));
  return v.get<std::string>();
}

std::string label(const std::string& normals, const std::string& specular) {
  return (normals == "baseline" ? std::string("conventional") : normals) + " + " + specular;
}

std::string ratio(double x) { return fmt::format("{:.2f}×", x); }

// The fit without the pins: the wrapper shifts the pads through a chain when
// they are too many, so only the logic's misfits keep a design off the chip.
std::string fit_text(const SynthMethod& m) {
  if (m.fits) return "fits";
  std::string logic;
  for (std::size_t p = 0; p <= m.fit_reason.size();) {
    std::size_t q = m.fit_reason.find("; ", p);
    if (q == std::string::npos) q = m.fit_reason.size();
    const std::string part = m.fit_reason.substr(p, q - p);
    if (part.rfind("I/O pins", 0) != 0) logic += (logic.empty() ? "" : "; ") + part;
    p = q + 2;
  }
  return logic.empty() ? "fits (pins as a shift chain)" : "no: " + logic;
}

} // namespace

SynthData read_synth_data(const std::string& text_in, const std::string& name) {
  json j;
  try {
    j = json::parse(text_in);
  } catch (const json::parse_error& e) {
    throw SynthDataError(fmt::format("{}: not JSON ({})", name, e.what()));
  }
  SynthData s;
  s.target = text(j, "target", name);
  const json& methods = at(j, "methods", name);
  if (!methods.is_array() || methods.empty()) throw SynthDataError(name + ": methods is not a list of methods");
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const std::string where = fmt::format("{}: methods[{}]", name, i);
    const json& m = methods[i];
    SynthMethod r;
    r.normals = text(m, "normals", where);
    r.specular = text(m, "specular", where);
    r.span_m9 = number(m, "span_clocks.m9", where);
    r.span_m33 = number(m, "span_clocks.m33", where);
    if (r.span_m33 <= r.span_m9) throw SynthDataError(where + ": span_clocks.m33 is not more than m9");
    r.luts = number(m, "synth.design.luts", where);
    r.carries = number(m, "synth.design.carries", where);
    r.flip_flops = number(m, "synth.design.flip_flops", where);
    r.dsps = number(m, "synth.design.dsps", where);
    r.ram_bits = number(m, "synth.design.ram_bits", where);
    const json& fits = at(m, "synth.fits", where);
    if (!fits.is_boolean()) throw SynthDataError(where + ": synth.fits is not true or false");
    r.fits = fits.get<bool>();
    r.fit_reason = text(m, "synth.reason", where);
    const json& f = at(m, "synth.fmax_mhz", where);
    if (f.is_number() && f.get<double>() > 0) r.fmax_mhz = f.get<double>();
    else if (!f.is_null()) throw SynthDataError(where + ": synth.fmax_mhz is neither a clock nor null");
    r.fmax_note = text(m, "synth.fmax_note", where);
    if (m.contains("synth") && m["synth"].contains("fmax_bound")) {
      const json& b = m["synth"]["fmax_bound"];
      const json& bf = at(b, "fmax_mhz", where + ": synth.fmax_bound");
      if (bf.is_number() && bf.get<double>() > 0) {
        r.bound_mhz = bf.get<double>();
        r.bounding_part = text(b, "bounding_part", where + ": synth.fmax_bound");
        r.bounding_target = text(b, "bounding_target", where + ": synth.fmax_bound");
      } else if (!bf.is_null()) {
        throw SynthDataError(where + ": synth.fmax_bound.fmax_mhz is neither a clock nor null");
      }
      const json& parts = at(b, "parts", where + ": synth.fmax_bound");
      if (!parts.is_array()) throw SynthDataError(where + ": synth.fmax_bound.parts is not a list");
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const std::string pw = fmt::format("{}: synth.fmax_bound.parts[{}]", where, k);
        SynthPart p;
        p.path = text(parts[k], "path", pw);
        p.module = text(parts[k], "module", pw);
        const json& t = at(parts[k], "target", pw);
        if (t.is_string()) p.target = t.get<std::string>();
        const json& pf = at(parts[k], "fmax_mhz", pw);
        if (pf.is_number()) p.fmax_mhz = pf.get<double>();
        const json& fb = at(parts[k], "fallback", pw);
        p.fallback = fb.is_boolean() && fb.get<bool>();
        p.luts = number(parts[k], "luts", pw);
        p.dsps = number(parts[k], "dsps", pw);
        if (p.target.empty()) r.unplaced.push_back(p.path);
        r.parts.push_back(p);
      }
    }
    const std::string device = text(m, "synth.device", where), yosys = text(m, "synth.tools.yosys", where);
    const std::string nextpnr = text(m, "synth.tools.nextpnr-ice40", where);
    if (i == 0) {
      s.device = device;
      s.yosys = yosys;
      s.nextpnr = nextpnr;
    } else if (device != s.device || yosys != s.yosys || nextpnr != s.nextpnr) {
      throw SynthDataError(where + ": another device or tool version than methods[0]'s");
    }
    s.methods.push_back(r);
  }
  return s;
}

void hardware_section(Doc& d, const SynthData& s, const std::vector<claims::MethodCost>& costs) {
  d.heading(2, "Hardware on an FPGA", "fpga");
  const auto cost_of = [&](const SynthMethod& m) -> const claims::MethodCost* {
    for (const auto& c : costs)
      if (c.subsystem.available && c.subsystem.params == m.params()) return &c;
    return nullptr;
  };
  bool all_fit = true, any_fmax = false, any_dsp = false, any_bound = false;
  for (const auto& m : s.methods) {
    all_fit = all_fit && m.fits;
    any_fmax = any_fmax || m.fmax_mhz.has_value();
    any_dsp = any_dsp || m.dsps > 0;
    any_bound = any_bound || m.bound_mhz.has_value();
  }
  d.para(fmt::format(
      "The whole Fig. 4.10 subsystem (fig4_10) built for each complete method, exported as Verilog (hwsim verilog) "
      "and synthesised for the {} by Yosys {} (synth_ice40{}), then placed and routed by nextpnr-ice40 {} where it "
      "fits. The counts are the design's own, without the registers the wrapper puts on its pins. Clocks per pixel "
      "are fig4_10's, simulated: the slope of one span's clocks from 9 to 33 pixels, one light. The data are "
      "scripts/synth-ice40.sh's (docs/report/synth-ice40.json, minutes a method); this page does not run "
      "synthesis.",
      s.device, s.yosys,
      any_dsp ? ", multipliers in DSPs"
              : "; the device has no DSPs, so the multipliers are LUTs "
                "and carries and the area is on one scale",
      s.nextpnr));
  if (!all_fit && any_bound)
    d.para("Where a method does not fit the device, the cells are the logic alone as Yosys maps it, not placed. "
           "Its clock is then an Fmax bound (hwsim synth's): each part of the subsystem (the devices the export "
           "writes as sub-modules: the normal path, BVCOS, BVBRDF, BVDS, …) placed and routed alone with registers "
           "on its ports, on the " +
           s.device +
           " or, where that cannot hold it, on the other iCE40, and the least "
           "of their Fmax taken. It is an upper bound: every path of the whole runs through some part's logic, so "
           "none is shorter than the longest inside a part, while the paths between parts and the longer routes "
           "of the whole on one chip are not in it. The pixel rates at the bound are as much as the subsystem "
           "could reach, not what it reaches.");
  else if (!all_fit)
    d.para("Where a method does not fit the device, the numbers are the logic alone as Yosys maps it, not placed, "
           "and there is no Fmax: the rates below are then per clock, each method at the same clock.");

  bool any_ram = false;
  for (const auto& m : s.methods) any_ram = any_ram || m.ram_bits > 0;
  if (!any_ram)
    d.para("No method uses block RAM: the PROMs and the line buffers (CGB, ACC) are read combinationally "
           "(prom.v's and line_buffer.v's address to its word within the clock), which the iCE40's RAM blocks, "
           "read on a clock edge, cannot do, so Yosys builds the PROMs from LUTs and the line buffers' words from "
           "flip-flops: the LUT counts include every PROM, the flip-flop counts every word of the line buffers.");
  std::vector<std::vector<std::string>> rows;
  const SynthMethod* conv = nullptr;
  const SynthMethod* conv_cq2 = nullptr;
  const auto part_name = [](const std::string& paths) {
    // fig4_10.BVCOS → BVCOS; a split part keeps its device: BVNT.N1; a
    // module several parts share names them all ("fig4_10.A.NR1, fig4_10.B.NR1").
    std::string out;
    for (std::size_t from = 0; from <= paths.size();) {
      const std::size_t comma = std::min(paths.find(", ", from), paths.size());
      const std::string path = paths.substr(from, comma - from);
      const auto dot = path.find('.');
      out += (out.empty() ? "" : ", ") + (dot == std::string::npos ? path : path.substr(dot + 1));
      from = comma + 2;
    }
    return out;
  };
  for (const auto& m : s.methods) {
    if (m.normals == "baseline" && m.specular == "blinn") conv = &m;
    if (m.normals == "baseline" && m.specular == "cq2") conv_cq2 = &m;
    const claims::MethodCost* c = cost_of(m);
    const double cpp = m.clocks_per_pixel();
    const auto clk = m.clock_mhz();
    const std::string rate = clk ? fmt::format("{}{:.3g}", m.fmax_mhz ? "" : "≤ ", *clk / cpp) : "—";
    const std::string ge = c ? fmt::format("{:.1f}", c->subsystem.gates.ge / 1000) : "—";
    const std::string per =
        c ? fmt::format("{:.1f}", static_cast<double>(m.luts) / (c->subsystem.gates.ge / 1000)) : "—";
    std::vector<std::string> row{label(m.normals, m.specular),
                                 std::to_string(m.luts),
                                 std::to_string(m.carries),
                                 std::to_string(m.flip_flops),
                                 std::to_string(m.dsps),
                                 std::to_string(m.ram_bits),
                                 fit_text(m),
                                 m.fmax_mhz ? fmt::format("{:.1f}", *m.fmax_mhz) : "not placed"};
    if (any_bound) {
      row.push_back(m.bound_mhz ? fmt::format("≤ {:.1f}", *m.bound_mhz) : "—");
      row.push_back(m.bound_mhz ? part_name(m.bounding_part) + " (" + m.bounding_target + ")" : "—");
    }
    row.insert(row.end(), {fmt::format("{:.2f}", cpp), rate, ge, per});
    rows.push_back(row);
  }
  std::vector<std::string> head{"method", "LUT4",     "carries",          "flip-flops",
                                "DSPs",   "RAM bits", "fits " + s.device, "Fmax MHz"};
  if (any_bound) head.insert(head.end(), {"Fmax bound MHz", "bounded by"});
  head.insert(head.end(), {"clocks/pixel", any_bound ? "Mpixels/s at Fmax or bound" : "Mpixels/s at Fmax",
                           "estimate kGE", "LUT4 per kGE"});
  d.table(head, rows);

  // The parts behind the bounds: each module once, with the methods that use it.
  if (any_bound) {
    struct Row {
      SynthPart p;
      std::vector<std::string> methods;
    };
    std::vector<Row> parts;
    for (const auto& m : s.methods)
      for (const auto& p : m.parts) {
        auto it = std::find_if(parts.begin(), parts.end(), [&](const Row& r) {
          return r.p.module == p.module && r.p.target == p.target && r.p.fmax_mhz == p.fmax_mhz;
        });
        if (it == parts.end()) parts.push_back({p, {label(m.normals, m.specular)}});
        else it->methods.push_back(label(m.normals, m.specular));
      }
    std::vector<std::vector<std::string>> prow;
    for (const auto& r : parts) {
      std::string used;
      for (const auto& x : r.methods) used += (used.empty() ? "" : ", ") + x;
      prow.push_back({part_name(r.p.path), r.p.module,
                      r.p.target.empty() ? "neither" : r.p.target + (r.p.fallback ? " (fallback)" : ""),
                      std::to_string(r.p.luts), std::to_string(r.p.dsps),
                      r.p.fmax_mhz ? fmt::format("{:.1f}", *r.p.fmax_mhz) : "—",
                      r.methods.size() == s.methods.size() ? "all" : used});
    }
    d.para("The parts, each placed and routed alone (a module shared by several methods, the same Verilog, "
           "once); the LUT4s and DSPs are its own as placed, on the device named. A part that fits neither iCE40 "
           "was split into its sub-modules where it has any; one named \"neither\" has none and is not in the "
           "bound.");
    d.table({"part", "module", "placed on", "LUT4", "DSPs", "Fmax MHz", "methods"}, prow);
  }

  // How far the estimate was off: its ratios between methods against the
  // FPGA's, the absolute scale (LUTs per GE) being the cell library's. With
  // DSPs the multipliers leave the LUTs, so the estimate's multipliers are
  // set against the DSPs and the rest of it against the LUTs.
  // Against the conventional normal path with the same specular model, or else the plain conventional.
  const auto ref_for = [&](const SynthMethod& m) { return m.specular == "cq2" && conv_cq2 ? conv_cq2 : conv; };
  const auto off = [](double e, double f) {
    const double pc = std::round(100 * (e / f - 1));
    return fmt::format("{:+.0f} %", pc == 0 ? 0.0 : pc); // never "-0 %"
  };
  const auto over = [](long a, long b) { return static_cast<double>(a) / static_cast<double>(b); };
  if (conv || conv_cq2) {
    std::vector<std::vector<std::string>> est;
    for (const auto& m : s.methods) {
      const SynthMethod* r = ref_for(m);
      if (r == nullptr || &m == r) continue;
      const claims::MethodCost *c = cost_of(m), *cr = cost_of(*r);
      if (!c || !cr) continue;
      const auto& g = c->subsystem.gates;
      const auto& gr = cr->subsystem.gates;
      std::vector<std::string> row{label(m.normals, m.specular), label(r->normals, r->specular)};
      if (any_dsp && r->dsps > 0) {
        const double em = g.ge_multipliers / gr.ge_multipliers, fm = over(m.dsps, r->dsps);
        const double el = (g.ge - g.ge_multipliers) / (gr.ge - gr.ge_multipliers), fl = over(m.luts, r->luts);
        row.insert(row.end(), {ratio(em), ratio(fm), off(em, fm), ratio(el), ratio(fl), off(el, fl)});
      } else {
        const double e = g.ge / gr.ge, f = over(m.luts, r->luts);
        row.insert(row.end(), {ratio(e), ratio(f), off(e, f)});
      }
      est.push_back(row);
    }
    d.para("The gate-equivalent estimate against the FPGA, method to method (each against the conventional "
           "normal path with the same specular model): the estimate's area ratio, the FPGA's, and how far the "
           "estimate was off (+: it overstated the method's area relative to the conventional's)." +
           std::string(any_dsp ? " The multipliers are in DSPs, so the estimate's multiplier GE is set against "
                                 "the DSPs and the rest of its GE against the LUT4s."
                               : ""));
    if (any_dsp)
      d.table({"method", "against", "multipliers, estimate (GE)", "DSPs", "off by", "the rest, estimate (GE)", "LUT4",
               "off by"},
              est);
    else d.table({"method", "against", "area ratio, estimate (GE)", "area ratio, FPGA (LUT4)", "off by"}, est);
  }

  // The speed-up claims as hardware: the rate per area, and the area for a
  // rate, each against the conventional normal path.
  if (conv || conv_cq2) {
    const auto claim_of = [](const std::string& normals) -> std::string {
      if (normals == "bisect") return Doc::link("C3", "claim-C3") + ": 2.4× faster";
      if (normals == "quadratic") return Doc::link("C4", "claim-C4") + ": over 2.5× faster";
      if (normals == "fwd-diff") return Doc::link("C6", "claim-C6") + ": 3.6× faster";
      if (normals == "angular") return Doc::link("C7", "claim-C7") + ": 1.7× faster";
      return "";
    };
    std::vector<std::vector<std::string>> sp;
    for (const auto& m : s.methods) {
      const SynthMethod* r = ref_for(m);
      if (r == nullptr || &m == r || m.normals == "baseline") continue;
      const bool clocked = m.clock_mhz() && r->clock_mhz();
      const bool bounded = clocked && !(m.fmax_mhz && r->fmax_mhz);
      const bool mixed = bounded && (m.fmax_mhz || r->fmax_mhz);
      const double rate_m = (clocked ? *m.clock_mhz() : 1.0) / m.clocks_per_pixel();
      const double rate_r = (clocked ? *r->clock_mhz() : 1.0) / r->clocks_per_pixel();
      const double q = rate_m / rate_r;
      std::vector<std::string> row{label(m.normals, m.specular), claim_of(m.normals), ratio(q)};
      const auto per = [&](long a, long b) {
        if (a == 0 || b == 0) return std::vector<std::string>{"—", "—"};
        return std::vector<std::string>{ratio(q / over(a, b)), ratio(over(a, b) / q)};
      };
      for (const auto& x : per(m.luts, r->luts)) row.push_back(x);
      if (any_dsp)
        for (const auto& x : per(m.dsps, r->dsps)) row.push_back(x);
      row.push_back(!clocked  ? "at one clock for both"
                    : mixed   ? "at one's Fmax, the other's bound"
                    : bounded ? "at each one's Fmax bound"
                              : "at each one's Fmax");
      sp.push_back(row);
    }
    d.para("The thesis's speed-up claims are for software; in hardware every method here makes a pixel a clock "
           "or so, and the question becomes area. Against the conventional normal path with the same specular "
           "model: the rate of one subsystem, the rate at equal area (pixels per second per LUT4" +
           std::string(any_dsp ? ", and per DSP" : "") + ") and the area at equal rate (LUT4s" +
           std::string(any_dsp ? ", DSPs" : "") + " for the same pixels per second; below 1 is smaller)." +
           std::string(any_bound ? " Where the clocks are Fmax bounds the ratios are of bounds: how far each "
                                   "whole subsystem would fall below its bound is not known, and may differ "
                                   "between methods."
                                 : ""));
    std::vector<std::string> head{"method", "thesis's claim (software)", "rate, one subsystem", "rate at equal LUT4s",
                                  "LUT4s at equal rate"};
    if (any_dsp) head.insert(head.end(), {"rate at equal DSPs", "DSPs at equal rate"});
    head.push_back("clock");
    d.table(head, sp);
  }
}

} // namespace hwsim::host::report
