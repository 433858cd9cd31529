// The Fmax bound over a design's parts (synth_parts.hpp).
#include "host/hardware/synth_parts.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

namespace hwsim::hardware {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::uint64_t fnv1a(const std::string& s, std::uint64_t h) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string stem(const std::string& file) {
  const auto dot = file.rfind('.');
  return dot == std::string::npos ? file : file.substr(0, dot);
}

const SourceFile* file_of(const std::vector<SourceFile>& files, const std::string& name) {
  for (const auto& f : files)
    if (f.name == name) return &f;
  return nullptr;
}

// Every module instance in `text` (primitives' too), by module name.
std::vector<std::string> instantiated(const std::string& text) {
  static const std::regex inst(R"(^  ([A-Za-z_][A-Za-z0-9_$]*) (?:#\(|[A-Za-z_\\][^ ]* \())");
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, inst)) out.push_back(m[1]);
  return out;
}

} // namespace

std::vector<SubInstance> sub_instances(const std::string& text, const std::vector<std::string>& modules) {
  static const std::regex inst(R"(^  ([A-Za-z_][A-Za-z0-9_$]*) ([A-Za-z_][A-Za-z0-9_$]*|\\[^ ]+ ) \($)");
  std::vector<SubInstance> out;
  std::istringstream in(text);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, inst) && std::find(modules.begin(), modules.end(), m[1].str()) != modules.end())
      out.push_back({m[1], m[2]});
  return out;
}

std::uint64_t module_hash(const std::vector<SourceFile>& files, const std::string& top) {
  static const std::regex image("\"([^\"]+\\.hex)\"");
  std::set<std::string> seen;
  std::vector<std::string> todo{top};
  std::uint64_t h = 0xcbf29ce484222325ull;
  while (!todo.empty()) {
    const std::string m = todo.back();
    todo.pop_back();
    if (!seen.insert(m).second) continue;
    const SourceFile* f = file_of(files, m + ".v");
    if (f == nullptr) continue;
    h = fnv1a(f->text, fnv1a(f->name, h));
    for (auto it = std::sregex_iterator(f->text.begin(), f->text.end(), image); it != std::sregex_iterator(); ++it)
      if (const SourceFile* img = file_of(files, (*it)[1].str())) h = fnv1a(img->text, fnv1a(img->name, h));
    for (const auto& sub : instantiated(f->text)) todo.push_back(sub);
  }
  return h;
}

std::string fallback_target(const std::string& target) {
  if (target == "ice40-up5k") return "ice40-hx8k";
  if (target == "ice40-hx8k") return "ice40-up5k";
  return "";
}

FmaxBound bound_of(std::vector<PartResult> parts) {
  FmaxBound b;
  b.parts = std::move(parts);
  for (const auto& p : b.parts) {
    if (p.target.empty()) b.unplaced.push_back(p.path);
    if (p.fmax_mhz && (!b.fmax_mhz || *p.fmax_mhz < *b.fmax_mhz)) {
      b.fmax_mhz = p.fmax_mhz;
      b.bounding_path = p.path;
      b.bounding_module = p.module;
      b.bounding_target = p.target;
    }
  }
  return b;
}

std::string FmaxBound::note() const {
  std::string s =
      "an upper bound: each part was placed and routed alone with registers on its ports, so the paths between "
      "parts, and the longer routes of the whole on one chip, are not in it; no path of the whole is shorter than "
      "the longest inside one part, so the whole runs no faster";
  if (!unplaced.empty()) {
    std::string names;
    for (const auto& u : unplaced) names += (names.empty() ? "" : "; ") + u;
    s += fmt::format(", and {} fit{} neither iCE40 (the logic alone, not in the bound): {}",
                     unplaced.size() == 1 ? "one part" : fmt::format("{} parts", unplaced.size()),
                     unplaced.size() == 1 ? "s" : "", names);
  }
  return s;
}

namespace {

json part_json(const PartResult& p) {
  // clang-format off
  return {{"path", p.path},
          {"module", p.module},
          {"target", p.target.empty() ? json(nullptr) : json(p.target)},
          {"fallback", p.fallback},
          {"fmax_mhz", p.fmax_mhz ? json(*p.fmax_mhz) : json(nullptr)},
          {"luts", p.luts},
          {"carries", p.carries},
          {"flip_flops", p.flip_flops},
          {"dsps", p.dsps},
          {"logic_cells", p.logic_cells},
          {"note", p.note}};
  // clang-format on
}

// A part's result on one device, as kept in the cache: placed or not, and
// the cells either way.
struct Attempt {
  bool placed = false;
  std::optional<double> fmax_mhz;
  long luts = 0, carries = 0, flip_flops = 0, dsps = 0, logic_cells = 0;
  std::string note;
};

// The cells `a` mapped the part to, LUTs to DSPs, as the part's.
void take_cells(PartResult& res, const Attempt& a) {
  res.luts = a.luts;
  res.carries = a.carries;
  res.flip_flops = a.flip_flops;
  res.dsps = a.dsps;
}

json attempt_json(const Attempt& a) {
  // clang-format off
  return {{"placed", a.placed},         {"fmax_mhz", a.fmax_mhz ? json(*a.fmax_mhz) : json(nullptr)},
          {"luts", a.luts},             {"carries", a.carries},
          {"flip_flops", a.flip_flops}, {"dsps", a.dsps},
          {"logic_cells", a.logic_cells}, {"note", a.note}};
  // clang-format on
}

std::optional<Attempt> read_attempt(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    Attempt a;
    a.placed = j.at("placed").get<bool>();
    if (j.at("fmax_mhz").is_number()) a.fmax_mhz = j.at("fmax_mhz").get<double>();
    a.luts = j.at("luts").get<long>();
    a.carries = j.at("carries").get<long>();
    a.flip_flops = j.at("flip_flops").get<long>();
    a.dsps = j.at("dsps").get<long>();
    a.logic_cells = j.at("logic_cells").get<long>();
    a.note = j.at("note").get<std::string>();
    return a;
  } catch (const json::exception&) {
    return std::nullopt; // a damaged entry: placed again
  }
}

class Walk {
public:
  Walk(const PartsRequest& r, const PlaceFn& place) : r_(r), place_(place) {
    for (const auto& f : r.files)
      if (f.name.size() > 2 && f.name.ends_with(".v") &&
          std::find(r.library.begin(), r.library.end(), f.name) == r.library.end())
        modules_.push_back(stem(f.name));
  }

  std::vector<PartResult> run() {
    const SourceFile* top = file_of(r_.files, r_.top + ".v");
    if (top == nullptr) throw SynthInputError(fmt::format("no module {} in the design", r_.top));
    const std::string path = r_.top_path.empty() ? r_.top : r_.top_path;
    // A top without sub-modules is its one part: on the other device, then.
    if (sub_instances(top->text, modules_).empty()) part(r_.top, path);
    else split(top->text, path);
    std::vector<PartResult> out;
    for (const auto& m : order_) out.push_back(results_.at(m));
    return out;
  }

private:
  // The parts of a module: its device instances, each placed or split.
  void split(const std::string& text, const std::string& path) {
    for (const auto& i : sub_instances(text, modules_)) part(i.module, path + "." + i.name);
  }

  void part(const std::string& module, const std::string& path) {
    if (auto it = results_.find(module); it != results_.end()) {
      it->second.path += ", " + path; // the same logic again: placed once
      return;
    }
    const std::uint64_t h = fnv1a(r_.cache_key, module_hash(r_.files, module));
    PartResult res;
    res.path = path;
    res.module = module;
    std::string why;
    bool cached_all = true;
    std::optional<Attempt> first;
    for (const std::string& t : {r_.target, fallback_target(r_.target)}) {
      bool cached = false;
      // The UP5K's cells, its multipliers in DSPs, are fewer than the
      // HX8K's would be (no DSPs): past its logic cells, it is not tried.
      const Target* tt = find_target(t);
      const long least = first ? std::max({first->luts, first->carries, first->flip_flops}) : 0;
      const bool hopeless = first && t == "ice40-hx8k" && tt && least > tt->logic_cells;
      const Attempt a = hopeless ? Attempt{false,
                                           std::nullopt,
                                           0,
                                           0,
                                           0,
                                           0,
                                           0,
                                           fmt::format("{} not tried: {} cells on {} (multipliers in DSPs) are "
                                                       "already more than its {} logic cells",
                                                       t, least, r_.target, tt->logic_cells)}
                                 : attempt(module, t, h, cached);
      if (!first) first = a;
      cached_all = cached_all && (cached || hopeless);
      if (a.placed) {
        res.target = t;
        res.fallback = t != r_.target;
        res.fmax_mhz = a.fmax_mhz;
        take_cells(res, a);
        res.logic_cells = a.logic_cells;
        res.note = res.fallback ? fmt::format("on {}: {}; ", r_.target, why) + a.note : a.note;
        res.cached = cached;
        break;
      }
      why += (why.empty() ? "" : "; ") + a.note;
      if (t == r_.target) take_cells(res, a); // the cells as the chosen device maps them
    }
    if (res.target.empty()) {
      const SourceFile* f = file_of(r_.files, module + ".v");
      const auto subs = f ? sub_instances(f->text, modules_) : std::vector<SubInstance>{};
      if (!subs.empty()) { // split: its sub-modules are the parts
        split(f->text, path);
        return;
      }
      res.note = "fits neither iCE40, and has no sub-module to split it into: " + why;
      res.cached = cached_all;
    }
    order_.push_back(module);
    results_.emplace(module, res);
  }

  Attempt attempt(const std::string& module, const std::string& target, std::uint64_t h, bool& cached) {
    fs::path entry;
    if (!r_.cache.empty()) {
      entry = r_.cache / fmt::format("{:016x}-{}.json", h, target);
      if (auto a = read_attempt(entry)) {
        cached = true;
        return *a;
      }
    }
    Attempt a;
    try {
      const SynthReport rep = place_(module, target);
      a.placed = rep.placed;
      a.fmax_mhz = rep.fmax_mhz;
      a.luts = rep.design.luts;
      a.carries = rep.design.carries;
      a.flip_flops = rep.design.flip_flops;
      a.dsps = rep.design.dsps;
      a.logic_cells = rep.logic_cells_used;
      if (rep.placed) a.note = rep.fmax_note;
      else {
        std::string logic;
        for (const Misfit& m : rep.misfits)
          if (m.resource != "I/O pins")
            logic += fmt::format("{}{}: {} needed, {} available", logic.empty() ? "" : ", ", m.resource, m.needed,
                                 m.available);
        a.note = fmt::format("{} does not hold it ({})", target, logic.empty() ? rep.fmax_note : logic);
      }
    } catch (const SynthInputError& e) {
      a.note = fmt::format("{}: not synthesised ({})", target, e.what());
    }
    if (!entry.empty()) {
      std::error_code ec;
      fs::create_directories(entry.parent_path(), ec);
      const fs::path tmp = entry.string() + ".tmp";
      {
        std::ofstream out(tmp);
        out << attempt_json(a).dump(2) << "\n";
      }
      fs::rename(tmp, entry, ec);
    }
    return a;
  }

  const PartsRequest& r_;
  const PlaceFn& place_;
  std::vector<std::string> modules_;
  std::vector<std::string> order_;
  std::map<std::string, PartResult> results_;
};

} // namespace

FmaxBound fmax_bound(const PartsRequest& r, const PlaceFn& place) {
  if (fallback_target(r.target).empty())
    throw SynthInputError(
        fmt::format("an Fmax bound needs an iCE40 target (ice40-up5k or ice40-hx8k), not '{}'", r.target));
  return bound_of(Walk(r, place).run());
}

json to_json(const FmaxBound& b) {
  json j;
  j["fmax_mhz"] = b.fmax_mhz ? json(*b.fmax_mhz) : json(nullptr);
  j["bounding_part"] = b.fmax_mhz ? json(b.bounding_path) : json(nullptr);
  j["bounding_module"] = b.fmax_mhz ? json(b.bounding_module) : json(nullptr);
  j["bounding_target"] = b.fmax_mhz ? json(b.bounding_target) : json(nullptr);
  j["upper_bound"] = true;
  j["note"] = b.note();
  j["unplaced"] = b.unplaced;
  j["parts"] = json::array();
  for (const auto& p : b.parts) j["parts"].push_back(part_json(p));
  return j;
}

std::string to_text(const FmaxBound& b) {
  std::string s = "  Fmax bound, part by part (each placed and routed alone, its ports registered):\n";
  const auto name = [](const PartResult& p) { return fmt::format("{} ({})", p.path, p.module); };
  std::size_t w = 32; // the name column: the longest name and two spaces
  for (const auto& p : b.parts) w = std::max(w, name(p).size());
  s += fmt::format("    {:<{}}{:<12}{:>7}{:>6}{:>7}{:>10}\n", "part (module)", w + 2, "device", "LUT4", "DSPs", "LCs",
                   "Fmax MHz");
  for (const auto& p : b.parts) {
    s += fmt::format("    {:<{}}{:<12}{:>7}{:>6}{:>7}{:>10}\n", name(p), w + 2,
                     p.target.empty() ? "neither" : p.target + (p.fallback ? "*" : ""), p.luts, p.dsps,
                     p.target.empty() ? std::string("—") : std::to_string(p.logic_cells),
                     p.fmax_mhz ? fmt::format("{:.2f}", *p.fmax_mhz) : std::string("—"));
  }
  bool any_fallback = false;
  for (const auto& p : b.parts) any_fallback = any_fallback || p.fallback;
  if (any_fallback) s += "    (* the chosen device does not hold it: placed on the other iCE40)\n";
  if (b.fmax_mhz)
    s += fmt::format("  Fmax bound {:.2f} MHz, set by {} ({} on {})\n", *b.fmax_mhz, b.bounding_path, b.bounding_module,
                     b.bounding_target);
  else s += "  Fmax bound: none (no part was placed)\n";
  s += fmt::format("  ({})\n", b.note());
  return s;
}

} // namespace hwsim::hardware
