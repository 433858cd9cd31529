#include "host/cli/trace.hpp"

#include "blocks/primitives/constant.hpp"
#include "hwsim/trace/gtkw.hpp"

#include <filesystem>

#include <fmt/format.h>

namespace hwsim::host {

std::string gtkw_path_for(const std::string& vcd_path) {
  const auto dot = vcd_path.rfind('.');
  const auto slash = vcd_path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return vcd_path + ".gtkw";
  return vcd_path.substr(0, dot) + ".gtkw";
}

Trace::Files Trace::open_files(const std::string& path, const std::string& what) {
  Files f;
  f.vcd = std::make_unique<io::OutputFile>(what, path);
  if (!f.vcd->in_place()) f.gtkw = std::make_unique<io::OutputFile>(what, gtkw_path_for(path));
  return f;
}

Trace::Trace(schematics::Schematic& s, const VcdRequest& r, const std::string& what, Files files)
    : s_(s), path_(r.path), reals_(r.reals), files_(std::move(files)) {
  VcdOptions opt;
  opt.globs = r.globs;
  opt.reals = r.reals;
  if (!r.window.empty()) {
    const auto colon = r.window.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("");
      std::size_t u1 = 0, u2 = 0;
      const std::string a = r.window.substr(0, colon), b = r.window.substr(colon + 1);
      opt.begin_ps = std::stoull(a, &u1);
      opt.end_ps = std::stoull(b, &u2);
      if (u1 != a.size() || u2 != b.size() || opt.end_ps < opt.begin_ps) throw std::invalid_argument("");
    } catch (...) {
      throw UsageError(fmt::format("--vcd-window '{}': expected FROM:TO picoseconds, FROM ≤ TO", clip(r.window)));
    }
  }
  // Both files are opened now (if not ahead), so that one that cannot be
  // written fails the command before it runs; neither is in place before
  // close() or the command's commit.
  if (!files_.vcd) files_ = open_files(r.path, what);
  if (files_.gtkw) gtkw_path_ = files_.gtkw->path();
  as_usage_error(fmt::format("{} {}:", what, r.path),
                 [&] { vcd_ = std::make_unique<VcdWriter>(s.sim(), files_.vcd->stream(), r.path, opt); });
}

void Trace::finish() {
  if (!vcd_) return;
  try {
    vcd_->close();
  } catch (const std::runtime_error& e) {
    vcd_.reset();
    throw files_.vcd->error(e.what());
  }
  files_.vcd->finish();
  if (files_.gtkw) {
    GtkwOptions g;
    g.reals = reals_;
    // The save file shows every dumped signal but the tie-offs (constants).
    std::vector<const Signal*> shown;
    for (const auto& v : vcd_->vars())
      if (!dynamic_cast<const blocks::Constant*>(&v.sig->owner())) shown.push_back(v.sig);
    // Absolute paths, with [savefile]: GTKWave then finds the dump from any
    // directory, and relocates it if both files move together.
    namespace fs = std::filesystem;
    g.save_path = fs::absolute(gtkw_path_).lexically_normal().string();
    files_.gtkw->write(gtkw_text(s_, fs::absolute(path_).lexically_normal().string(), shown, g));
    files_.gtkw->finish();
  }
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
