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

Trace::Trace(schematics::Bench& s, const VcdRequest& r, const std::string& what) : s_(s), path_(r.path), reals_(r.reals) {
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
      throw UsageError(fmt::format("--vcd-window '{}': expected FROM:TO picoseconds, FROM ≤ TO", r.window));
    }
  }
  // The VCD's folder is made if missing, and removed again if the writer
  // cannot start (a glob that matches nothing leaves no empty folder).
  in_parent_folder(what, r.path, [&] {
    as_usage_error(fmt::format("{} {}:", what, r.path), [&] { vcd_ = std::make_unique<VcdWriter>(s.sim(), r.path, opt); });
  });
}

void Trace::close() {
  if (!vcd_) return;
  vcd_->close();
  GtkwOptions g;
  g.reals = reals_;
  // The save file shows every dumped signal but the tie-offs (constants).
  std::vector<const Signal*> shown;
  for (const auto& v : vcd_->vars())
    if (!dynamic_cast<const blocks::Constant*>(&v.sig->owner())) shown.push_back(v.sig);
  // Absolute paths, with [savefile]: GTKWave then finds the dump from any
  // directory, and relocates it if both files move together.
  namespace fs = std::filesystem;
  const std::string gtkw = gtkw_path_for(path_);
  g.save_path = fs::absolute(gtkw).lexically_normal().string();
  write_file_atomic(gtkw, gtkw_text(s_.device(), fs::absolute(path_).lexically_normal().string(), shown, g));
  vcd_.reset();
}

} // namespace hwsim::host
