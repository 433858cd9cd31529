#include "host/cli/trace.hpp"

#include "blocks/primitives/constant.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace hwsim::host {

std::string gtkw_path_for(const std::string& vcd_path) {
  const auto dot = vcd_path.rfind('.');
  const auto slash = vcd_path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return vcd_path + ".gtkw";
  return vcd_path.substr(0, dot) + ".gtkw";
}

std::pair<std::uint64_t, std::uint64_t> parse_time_window(const std::string& text, const std::string& option) {
  const auto bad = [&] {
    return UsageError(
        fmt::format("{} '{}': expected FROM:TO, each in ps (the default), ns or us, FROM ≤ TO", option, clip(text)));
  };
  const auto time = [&](std::string t) {
    std::uint64_t scale = 1;
    for (const auto& [unit, s] : {std::pair{"ps", 1ull}, {"ns", 1000ull}, {"us", 1000000ull}})
      if (t.size() > 2 && t.compare(t.size() - 2, 2, unit) == 0) {
        scale = s;
        t.resize(t.size() - 2);
      }
    std::size_t used = 0;
    double v = -1;
    try {
      if (!t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '.')) v = std::stod(t, &used);
    } catch (...) {
      used = 0;
    }
    const double ps = v * static_cast<double>(scale);
    if (used == 0 || used != t.size() || !(ps >= 0) || ps > 1.8e19 || ps != std::floor(ps)) throw bad();
    return static_cast<std::uint64_t>(ps);
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw bad();
  const std::uint64_t a = time(text.substr(0, colon)), b = time(text.substr(colon + 1));
  if (b < a) throw bad();
  return {a, b};
}

// Where the markers go: the first time start is seen raised, and the last
// time the sequencer's done rose (a combinational schematic has only start).
class Trace::Marks final : public Tracer {
public:
  explicit Marks(schematics::Bench& s) : s_(s) {
    s_.sim().add_tracer(*this);
    sample(s_.sim().now());
  }
  ~Marks() override { s_.sim().remove_tracer(*this); }
  void sample(std::uint64_t t) override {
    if (!started_ && s_.start().bit()) started_ = true, start_ = t;
    if (auto* seq = s_.sequencer()) {
      const bool d = seq->done.bit();
      if (d && !done_before_ && started_) done_ = t, has_done_ = true;
      done_before_ = d;
    }
  }
  std::vector<GtkwMarker> markers(std::uint64_t from, std::uint64_t to) const {
    std::vector<GtkwMarker> m;
    if (started_ && start_ >= from && start_ <= to) m.push_back({"start", start_});
    if (has_done_ && done_ >= from && done_ <= to) m.push_back({"done", done_});
    return m;
  }

private:
  schematics::Bench& s_;
  bool started_ = false, has_done_ = false, done_before_ = true;
  std::uint64_t start_ = 0, done_ = 0;
};

Trace::Files Trace::open_files(const std::string& path, const std::string& what) {
  Files f;
  f.vcd = std::make_unique<io::OutputFile>(what, path);
  if (!f.vcd->in_place()) f.gtkw = std::make_unique<io::OutputFile>(what, gtkw_path_for(path));
  return f;
}

Trace::Trace(schematics::Bench& s, const VcdRequest& r, const std::string& what, Files files)
    : s_(s), path_(r.path), reals_(r.reals), files_(std::move(files)) {
  VcdOptions opt;
  opt.globs = r.globs;
  opt.reals = r.reals;
  if (!r.window.empty()) {
    std::tie(opt.begin_ps, opt.end_ps) = parse_time_window(r.window, r.window_option);
    begin_ps_ = opt.begin_ps;
    end_ps_ = opt.end_ps;
  }
  // Both files are opened now (if not ahead), so that one that cannot be
  // written fails the command before it runs; neither is in place before
  // close() or the command's commit.
  if (!files_.vcd) files_ = open_files(r.path, what);
  if (files_.gtkw) gtkw_path_ = files_.gtkw->path();
  as_usage_error(fmt::format("{} {}:", what, r.path),
                 [&] { vcd_ = std::make_unique<VcdWriter>(s.sim(), files_.vcd->stream(), r.path, opt); });
  begin_ps_ = std::max(begin_ps_, s.sim().now());
  marks_ = std::make_unique<Marks>(s);
}

Trace::~Trace() = default;

void Trace::finish() {
  if (!vcd_) return;
  try {
    vcd_->close();
  } catch (const std::runtime_error& e) {
    marks_.reset();
    vcd_.reset();
    throw files_.vcd->error(e.what());
  }
  files_.vcd->finish();
  if (files_.gtkw) {
    GtkwOptions g;
    g.reals = reals_;
    // The whole dump, and the markers inside it.
    g.begin = begin_ps_;
    g.end = std::max(begin_ps_, std::min(end_ps_, s_.sim().now()));
    g.markers = marks_->markers(g.begin, g.end);
    // The save file shows every dumped signal but the tie-offs (constants).
    std::vector<const Signal*> shown;
    for (const auto& v : vcd_->vars())
      if (!dynamic_cast<const blocks::Constant*>(&v.sig->owner())) shown.push_back(v.sig);
    // The host's scopes (a render's) above the schematic's.
    std::vector<const Module*> tops;
    for (const Module* m : s_.sim().tops())
      if (m != &s_.device()) tops.push_back(m);
    tops.push_back(&s_.device());
    // Absolute paths, with [savefile]: GTKWave then finds the dump from any
    // directory, and relocates it if both files move together.
    namespace fs = std::filesystem;
    g.save_path = fs::absolute(gtkw_path_).lexically_normal().string();
    files_.gtkw->write(gtkw_text(tops, fs::absolute(path_).lexically_normal().string(), shown, g));
    files_.gtkw->finish();
  }
  marks_.reset();
  vcd_.reset();
}

void Trace::close() {
  finish();
  io::commit(outputs());
}

std::vector<io::OutputFile*> Trace::outputs() {
  std::vector<io::OutputFile*> v{files_.vcd.get()};
  if (files_.gtkw) v.push_back(files_.gtkw.get());
  return v;
}

} // namespace hwsim::host
