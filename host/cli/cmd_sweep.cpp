// `hwsim sweep`: drive a schematic over its documented domain and tabulate
// its error against the float reference.
#include "blocks/benches/bench_lanes.hpp"
#include "host/cli/sweep_core.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace hwsim::host {

namespace {

std::string describe_inputs(const schematics::Values& in) {
  std::string s;
  for (const auto& [k, v] : in) {
    if (!s.empty()) s += " ";
    s += k + "=";
    for (std::size_t i = 0; i < v.size() && i < 3; ++i) s += (i ? "," : "") + fmt::format("{:.4g}", v[i]);
    if (v.size() > 3) s += ",…";
  }
  return s;
}

/// A sample's inputs as CSV cells in the inputs' port order, in full
/// precision: each cell is what `hwsim run --in NAME=` takes (a vector
/// quoted, "x,y,z"; an input the sample leaves out empty).
std::string csv_inputs(const std::vector<schematics::PortSpec>& specs, const schematics::Values& in) {
  std::string s;
  for (const auto& p : specs) {
    if (!p.input) continue;
    s += ',';
    const auto it = in.find(p.name);
    if (it == in.end()) continue;
    const auto& v = it->second;
    if (v.size() > 1) s += '"';
    for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.17g}", i ? "," : "", v[i]);
    if (v.size() > 1) s += '"';
  }
  return s;
}

std::string table_text(const schematics::Table& t) {
  std::vector<std::size_t> w(t.columns.size());
  for (std::size_t c = 0; c < t.columns.size(); ++c) w[c] = t.columns[c].size();
  for (const auto& r : t.rows)
    for (std::size_t c = 0; c < r.size() && c < w.size(); ++c) w[c] = std::max(w[c], r[c].size());
  std::string out = "\n" + t.title + "\n";
  auto line = [&](const std::vector<std::string>& cells) {
    std::string l;
    for (std::size_t c = 0; c < cells.size() && c < w.size(); ++c)
      l += fmt::format("{}{:>{}}", c ? "  " : "", cells[c], w[c]);
    out += l + "\n";
  };
  line(t.columns);
  for (const auto& r : t.rows) line(r);
  return out;
}

nlohmann::json table_json(const schematics::Table& t) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : t.rows) {
    nlohmann::json o;
    for (std::size_t c = 0; c < r.size() && c < t.columns.size(); ++c) o[t.columns[c]] = r[c];
    rows.push_back(o);
  }
  return {{"title", t.title}, {"rows", rows}};
}

} // namespace

SweepPlan plan_sweep(const RunOptions& run) {
  SweepPlan plan;
  auto& params = plan.params;
  auto& ranges = plan.ranges;
  auto& variant_params = plan.variant_params;
  auto& variant_names = plan.variant_names;
  // Split --param into input ranges (NAME=LO:HI on an input or on what the
  // sweep draws, such as a span's angle) and schematic parameters (anything
  // else). The ranges are checked against the schematic the parameters make.
  std::map<std::string, std::string> range_items; // name → the --param item
  {
    auto probe = build(run.id, make_params({}, 0, ""));
    const auto dims = probe.top->sweep_dimensions();
    for (const auto& item : run.params) {
      const auto eq = item.find('=');
      const std::string name = eq == std::string::npos ? item : item.substr(0, eq);
      bool is_range = false;
      for (const auto& p : probe.top->ports()) is_range |= p.input && p.name == name;
      for (const auto& d : dims) is_range |= d.name == name;
      if (!is_range) {
        params.push_back(item);
        continue;
      }
      range_items[name] = item;
      const std::string v = item.substr(eq + 1);
      const auto colon = v.find(':');
      try {
        if (colon == std::string::npos) throw std::invalid_argument("");
        std::size_t u1 = 0, u2 = 0;
        const double lo = std::stod(v.substr(0, colon), &u1), hi = std::stod(v.substr(colon + 1), &u2);
        if (u1 != colon || u2 != v.size() - colon - 1 || !(lo <= hi)) throw std::invalid_argument("");
        ranges[name] = {lo, hi};
      } catch (...) {
        throw UsageError(fmt::format("--param {}: an input range is LO:HI with LO ≤ HI", item));
      }
    }
  }

  // Variants: the schematic's comparison parameter, unless the user fixed it.
  {
    auto probe = build(run.id, make_params(params, run.frac_bits, run.microcode, run.scheduling));
    const auto dims = probe.top->sweep_dimensions();
    for (const auto& [name, r] : ranges) {
      const std::string& item = range_items.at(name);
      const auto d = std::find_if(dims.begin(), dims.end(),
                                  [&n = name](const schematics::SweepDimension& x) { return x.name == n; });
      if (d == dims.end()) {
        std::string names;
        for (const auto& x : dims) names += (names.empty() ? "" : ", ") + x.name;
        throw UsageError(fmt::format("--param {}: {}'s sweep takes no range on {}; it takes one on {}", item, run.id,
                                     name, names.empty() ? "nothing" : names));
      }
      if (d->lo < d->hi && (r.lo < d->lo || r.hi > d->hi))
        throw UsageError(fmt::format("--param {}: outside {}'s domain {}", item, name, d->domain));
    }
    auto [pname, values] = probe.top->sweep_variants();
    bool fixed = pname.empty();
    for (auto& p : params) fixed |= p.rfind(pname + "=", 0) == 0;
    if (fixed) {
      variant_params.push_back(params);
      variant_names.push_back("");
    } else {
      for (auto& v : values) {
        auto ps = params;
        ps.push_back(pname + "=" + v);
        variant_params.push_back(ps);
        variant_names.push_back(pname + "=" + v);
      }
    }
  }

  return plan;
}

VariantResult sweep_variant(const RunOptions& run, const std::vector<std::string>& params, const std::string& name,
                            std::size_t samples, std::uint64_t seed,
                            const std::map<std::string, schematics::Range>& ranges, CsvStream* csv,
                            Progress* progress) {
  auto inst = build(run.id, make_params(params, run.frac_bits, run.microcode, run.scheduling));
  auto& s = *inst.top;
  VariantResult r;
  r.variant = name;
  const auto specs = s.ports();
  r.ports = specs;
  for (const auto& p : specs)
    if (!p.input) {
      OutputStats st;
      st.name = p.name;
      st.err = ReferenceError(p.format.lsb());
      st.vector = p.shape == schematics::Shape::vector3 || p.shape == schematics::Shape::vector_span;
      st.direction = st.vector && !p.colour;
      r.outputs.push_back(std::move(st));
    }
  if (csv != nullptr && !csv->header_written) {
    csv->buffer += "variant,sample,output,index,hardware,reference,abs_err";
    for (const auto& p : specs)
      if (p.input) csv->buffer += "," + p.name;
    csv->buffer += '\n';
    csv->header_written = true;
  }
  std::unique_ptr<BlockCheck> check;
  if (run.blocks) check = std::make_unique<BlockCheck>(s);
  const auto inputs = s.sweep_inputs(samples, seed, ranges);
  // In lanes, every sample's outputs and clocks first; a sample the
  // lanes refuse (bad input) and everything after it run one at a time
  // below, so its error is the one a sweep without lanes gives.
  std::vector<schematics::Values> laned;
  std::vector<std::uint64_t> laned_clocks;
  if (run.lanes > 1 && !check && !inputs.empty()) {
    try {
      schematics::BenchLanes lanes(s, run.lanes);
      laned.resize(inputs.size());
      laned_clocks.resize(inputs.size());
      std::vector<char> ok(inputs.size(), 0);
      try {
        lanes.run(
            inputs.size(),
            [&](std::size_t j, int step, schematics::Bench& b, bool) {
              if (step > 0) return false;
              b.load(inputs[j]);
              return true;
            },
            [&](std::size_t j, int, schematics::Bench& b, std::uint64_t c) {
              laned[j] = b.outputs();
              laned_clocks[j] = c;
              ok[j] = 1;
            });
      } catch (const std::exception&) {}
      std::size_t n = 0;
      while (n < inputs.size() && ok[n]) ++n;
      laned.resize(n);
      // The bench is left as the last sample's run left it, for what follows.
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("--lanes: {}", e.what()));
    }
  }
  std::size_t k = 0;
  for (const auto& in : inputs) {
    const std::string in_cells = csv != nullptr ? csv_inputs(specs, in) : std::string();
    if (!s.domain_warnings(in).empty()) ++r.outside;
    std::uint64_t clocks;
    const bool from_lanes = k < laned.size();
    try {
      clocks = from_lanes ? laned_clocks[k] : s.run(in);
    } catch (const schematics::InputError& e) {
      throw UsageError(e.what());
    }
    if (check) check->finish();
    if (progress) progress->tick();
    ++r.runs;
    r.clocks += clocks;
    const auto hw = from_lanes ? std::move(laned[k]) : s.outputs();
    ++k;
    const auto ref = s.reference(in);
    std::size_t oi = 0;
    for (const auto& p : specs) {
      if (p.input) continue;
      auto& st = r.outputs[oi++];
      const auto& h = hw.at(p.name);
      const auto& f = ref.at(p.name);
      const std::size_t stride = st.vector ? 3 : 1;
      if (oi == 1) r.results += h.size() / stride;
      for (std::size_t i = 0; i < h.size(); ++i) {
        const double before = st.err.max_abs().value_or(-1);
        st.err.add(h[i], f[i]);
        if (st.err.max_abs().value_or(-1) > before) {
          st.worst = describe_inputs(in);
          st.worst_inputs = in;
        }
      }
      if (st.direction)
        for (std::size_t i = 0; i + 2 < h.size(); i += 3) {
          bool finite = true;
          for (std::size_t k = i; k < i + 3; ++k) finite = finite && std::isfinite(h[k]) && std::isfinite(f[k]);
          if (!finite) continue;
          const double hn = std::sqrt(h[i] * h[i] + h[i + 1] * h[i + 1] + h[i + 2] * h[i + 2]);
          const double fn = std::sqrt(f[i] * f[i] + f[i + 1] * f[i + 1] + f[i + 2] * f[i + 2]);
          if (hn > 0 && fn > 0) {
            const double c =
                std::clamp((h[i] * f[i] + h[i + 1] * f[i + 1] + h[i + 2] * f[i + 2]) / (hn * fn), -1.0, 1.0);
            st.max_angle_deg = std::max(st.max_angle_deg, std::acos(c) * 180 / M_PI);
          }
          st.max_len_err = std::max(st.max_len_err, std::fabs(hn - fn));
        }
      if (csv)
        for (std::size_t i = 0; i < h.size(); ++i)
          fmt::format_to(std::back_inserter(csv->buffer), "{},{},{},{},{:.17g},{:.17g},{:.6e}{}\n", r.variant,
                         r.runs - 1, p.name, i, h[i], f[i], std::fabs(h[i] - f[i]), in_cells);
    }
    if (csv && csv->buffer.size() >= (std::size_t{1} << 16)) csv->flush();
  }
  if (check) r.blocks = check->stats();
  return r;
}

std::vector<std::string> sweep_warnings(const VariantResult& r, const std::string& who) {
  std::vector<std::string> out;
  if (r.outside) out.push_back(fmt::format("{}{} of {} samples outside the documented domain", who, r.outside, r.runs));
  for (const auto& st : r.outputs) {
    if (st.err.no_reference())
      out.push_back(fmt::format("{}{}: {} of {} elements have no finite reference, left out of the errors", who,
                                st.name, st.err.no_reference(), st.err.elements()));
    if (st.err.rel_skipped())
      out.push_back(fmt::format("{}{}: {} of {} elements have a reference below one output LSB ({}), left out of "
                                "max rel",
                                who, st.name, st.err.rel_skipped(), st.err.elements(), lsb_text(st.err.lsb())));
  }
  return out;
}

int cmd_sweep(const SweepOptions& o) {
  const SweepPlan plan = plan_sweep(o.run);
  const auto& params = plan.params;
  // The CSV is opened before the sweep (a file that cannot be written fails
  // it at once) and committed after it.
  std::unique_ptr<io::OutputFile> csv_file;
  if (!o.csv.empty()) csv_file = std::make_unique<io::OutputFile>("--csv", o.csv);
  CsvStream csv;
  csv.file = csv_file.get();
  std::vector<VariantResult> results;
  Progress progress("sweep", plan.variant_params.size() * o.samples);
  for (std::size_t vi = 0; vi < plan.variant_params.size(); ++vi)
    results.push_back(sweep_variant(o.run, plan.variant_params[vi], plan.variant_names[vi], o.samples, o.seed,
                                    plan.ranges, csv_file ? &csv : nullptr, &progress));
  progress.stop();
  if (csv_file) {
    csv.flush();
    io::commit(*csv_file);
  }

  std::vector<schematics::Table> analyses;
  {
    auto inst = build(o.run.id, make_params(params, o.run.frac_bits, o.run.microcode, o.run.scheduling));
    analyses = inst.top->sweep_analysis(o.samples);
  }
  // What a reader of the table must know about its numbers: samples outside
  // the domain, elements without a reference or a relative error.
  std::vector<std::string> warnings;
  for (const auto& r : results)
    for (auto& w : sweep_warnings(r, r.variant.empty() ? "" : r.variant + ": ")) warnings.push_back(std::move(w));

  if (o.run.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : results)
      for (const auto& st : r.outputs) {
        // clang-format off
        nlohmann::json row{{"variant", r.variant},
                           {"output", st.name},
                           {"samples", r.runs},
                           {"elements", st.err.elements()},
                           {"max_abs", json_or_null(st.err.max_abs())},
                           {"mean_abs", json_or_null(st.err.mean_abs())},
                           {"max_rel", json_or_null(st.err.max_rel())},
                           {"max_lsb", json_or_null(st.err.max_lsb())},
                           {"no_reference", st.err.no_reference()},
                           {"rel_skipped", st.err.rel_skipped()},
                           {"worst_at", st.worst},
                           {"clocks_per_output", r.results ? double(r.clocks) / double(r.results) : 0.0},
                           {"outside_domain", r.outside}};
        // clang-format on
        if (!st.err.max_abs()) row["max_abs_reason"] = st.err.abs_reason();
        if (!st.err.max_rel()) row["max_rel_reason"] = st.err.rel_reason();
        // The worst sample's inputs as `hwsim run --in` takes them, shaped like the data.
        nlohmann::json worst = nlohmann::json::object();
        for (const auto& [k, v] : st.worst_inputs)
          for (const auto& p : r.ports)
            if (p.input && p.name == k) worst[k] = shaped_json(p, v);
        row["worst_inputs"] = worst;
        if (st.direction) {
          row["max_angle_deg"] = st.max_angle_deg;
          row["max_length_err"] = st.max_len_err;
        }
        rows.push_back(row);
      }
    nlohmann::json an = nlohmann::json::array();
    for (const auto& t : analyses) an.push_back(table_json(t));
    nlohmann::json j{{"schematic", o.run.id}, {"seed", o.seed}, {"rows", rows}, {"analyses", an}};
    if (!warnings.empty()) j["warnings"] = warnings;
    if (o.run.blocks) {
      nlohmann::json b = nlohmann::json::array();
      for (const auto& r : results) b.push_back({{"variant", r.variant}, {"blocks", block_json(r.blocks)}});
      j["blocks"] = b;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::string text = fmt::format("{} sweep: {} samples per variant, seed {}\n", o.run.id, o.samples, o.seed);
  // The first two columns as wide as their longest entries.
  std::size_t wv = 16, wo = 6;
  for (const auto& r : results) {
    wv = std::max(wv, r.variant.size());
    for (const auto& st : r.outputs) wo = std::max(wo, st.name.size());
  }
  text += fmt::format("{:<{}} {:<{}} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>8}  {}\n", "variant", wv, "output", wo,
                      "max abs", "mean abs", "max rel", "max LSB", "max angle", "len err", "clk/out", "worst at");
  for (const auto& r : results)
    for (const auto& st : r.outputs)
      text += fmt::format("{:<{}} {:<{}} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>8.2f}  {}\n",
                          r.variant.empty() ? "-" : r.variant, wv, st.name, wo,
                          text_or_dash(st.err.max_abs(), "{:.3e}"), text_or_dash(st.err.mean_abs(), "{:.3e}"),
                          text_or_dash(st.err.max_rel(), "{:.3e}"), text_or_dash(st.err.max_lsb(), "{:.1f}"),
                          st.direction ? fmt::format("{:.4f}°", st.max_angle_deg) : "-",
                          st.direction ? fmt::format("{:.2e}", st.max_len_err) : "-",
                          r.results ? double(r.clocks) / double(r.results) : 0.0, st.worst);
  for (const auto& w : warnings) text += "  (" + w + ")\n";
  if (o.run.blocks)
    for (const auto& r : results)
      text +=
          "\n" + (r.variant.empty() ? std::string() : r.variant + " — ") + block_table(r.blocks, BlockWhere::sample);
  for (const auto& t : analyses) text += table_text(t);
  if (!o.csv.empty()) text += fmt::format("csv: {}\n", o.csv);
  std::cout << text;
  return 0;
}

} // namespace hwsim::host
