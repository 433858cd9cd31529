// Fig. 4.10's span set-up.
//
// The highlight test (the thesis: "best done in software"). BVNV compares
// two words from the set-up: cos_max, an upper bound of cos γ over the span
// plus a margin (parameter margin, default 0.02) for the normal path's own
// error, and cos_thr, the largest cos γ at which this model's W times the
// largest ks·I_s component is still below a quarter of the products' LSB, so
// its rounded R, G, B products are zero. The bound is exact for the great
// circle N_a…N_b that both the slerp and the normalised linear
// interpolation follow: cos γ(t) = cos β·cos(ψ − tφ), extreme at the ends or
// at the foot of H. For Phong's R·V, with θ the angle of L and V and M the
// largest |N·H|, R·V = 2(N·L)(N·V) − cos θ ≤ (1 + cos θ)M² − cos θ (the
// product of two numbers is at most the square of their mean, and N·L + N·V
// = 2cos(θ/2)·N·H). A point light's H turns over the span: the bound takes
// the worse end and adds the angle between the ends' H. So suspension is
// meant to change no pixel; tests/host/render_hw_test.cpp renders with
// suspend=off beside it and compares.
//
// Point lights. The normal path computes L per pixel: the set-up hands BVN
// the unnormalised light − P at the span's ends (scaled by a common factor
// so the longer is 1), LA steps it linearly — world positions are linear
// along the span, so this is the exact direction — and NORML, NORMH
// normalise L and L + V. The angular method needs L and H constant over the
// span (Fig. 3.2's ψ and β, Fig. 3.5's recurrence): its set-up uses the
// directions at the span's centre (the renderer refuses point lights for it
// unless asked).
//
#include "blocks/benches/ch4/span_setup.hpp"

#include "blocks/benches/ch2/span_io.hpp"
#include "blocks/benches/ch3/angular_setup.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_5.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch3/schlick.hpp"
#include "blocks/benches/ch3/specular.hpp"
#include "blocks/figures/ch4/words.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::schematics::subsystem {

namespace {

constexpr double pi = std::numbers::pi;

/// The extremes of f(x) = cos β·cos x over the arc x ∈ [ψ − φ, ψ] of a span
/// (its ends, and x = kπ inside it).
std::pair<double, double> arc_extremes(const Vec3& na, const Vec3& nb, const Vec3& h, int m) {
  const auto s = angular::span_setup(na, nb, h, m);
  if (s.degenerate) return {s.cos_beta, s.cos_beta};
  const double x0 = s.psi - s.phi, x1 = s.psi;
  double lo = std::min(s.cos_beta * std::cos(x0), s.cos_beta * std::cos(x1));
  double hi = std::max(s.cos_beta * std::cos(x0), s.cos_beta * std::cos(x1));
  for (int k = -2; k <= 2; ++k) {
    const double x = k * pi;
    if (x > x0 && x < x1) {
      lo = std::min(lo, s.cos_beta * std::cos(x));
      hi = std::max(hi, s.cos_beta * std::cos(x));
    }
  }
  return {lo, hi};
}

double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 c{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(vec::norm(c), vec::dot(a, b));
}

} // namespace

double brdf_model(figures::Brdf b, double c, double n) {
  using figures::Brdf;
  switch (b) {
  case Brdf::phong:
  case Brdf::blinn: return specular::phong(c, n);
  case Brdf::cq2: return Fig3_6Bench::model(Fig3_6Bench::Variant::fig3_6, c, n);
  case Brdf::cq7: return Fig3_6Bench::model(Fig3_6Bench::Variant::fig3_7, c, n);
  case Brdf::lyon4: return Fig3_6Bench::model(Fig3_6Bench::Variant::lyon4, c, n);
  case Brdf::lyon8: return Fig3_6Bench::model(Fig3_6Bench::Variant::lyon8, c, n);
  case Brdf::schlick: return SchlickBench::formula(c, n);
  }
  return 0;
}

SpanSetup::SpanSetup(figures::Method method, figures::Brdf brdf, int frac, bool suspend, double margin)
    : method_(method), brdf_(brdf), frac_(frac), suspend_(suspend), margin_(margin) {
  thr_cache_.reserve(64);
}

HighlightTest SpanSetup::highlight_test(const SpanInput& s) const {
  HighlightTest t;
  const double ks_max = std::max({s.ks[0], s.ks[1], s.ks[2]});
  // The threshold: bisection on the monotone W of the model, cached per
  // (n, largest ks·I_s) — a frame has a few materials under a few lights.
  double thr = 0;
  bool cached = false;
  for (const auto& [n, ks, th] : thr_cache_)
    if (n == s.n && ks == ks_max) {
      thr = th;
      cached = true;
      break;
    }
  if (!cached) {
    const double eps = std::ldexp(1.0, -(frac_ + 2)); // a quarter of the products' LSB
    if (!(ks_max > 0) || ks_max * brdf_model(brdf_, 1.0, s.n) < eps) {
      thr = 2; // never a visible specular term
    } else if (ks_max * brdf_model(brdf_, -1.0, s.n) >= eps) {
      thr = -2; // visible everywhere
    } else {
      double lo = -1, hi = 1; // W(lo)·ks < eps ≤ W(hi)·ks
      for (int k = 0; k < 60; ++k) {
        const double mid = (lo + hi) / 2;
        (ks_max * brdf_model(brdf_, mid, s.n) < eps ? lo : hi) = mid;
      }
      thr = lo;
    }
    if (thr_cache_.size() == 64) thr_cache_.clear();
    thr_cache_.push_back({s.n, ks_max, thr});
  }
  t.cos_threshold = thr;
  if (!suspend_) {
    t.cos_max = 2;
    t.cos_threshold = -2;
    return t;
  }
  const Vec3 na = vec::unit(s.na), nb = vec::unit(s.nb);
  const Vec3 la = vec::unit(s.la), lb = vec::unit(s.lb);
  const bool varying = angle_between(la, lb) > 1e-12;
  std::vector<std::pair<Vec3, Vec3>> ends; // (L, H) whose arcs bound the span
  double turn = 0;
  if (method_ == figures::Method::angular && varying) {
    const Vec3 lc = vec::unit(vec::add(la, lb));
    ends.push_back({lc, vec::unit(vec::add(lc, s.v))});
  } else {
    ends.push_back({la, vec::unit(vec::add(la, s.v))});
    if (varying) {
      ends.push_back({lb, vec::unit(vec::add(lb, s.v))});
      turn = angle_between(ends[0].second, ends[1].second) + angle_between(la, lb);
    }
  }
  double bound = -2;
  for (const auto& [l, h] : ends) {
    if (vec::norm(vec::add(l, s.v)) < 1e-6) continue; // L = −V: no halfway vector, no highlight
    const auto [lo, hi] = arc_extremes(na, nb, h, std::max(2, s.m));
    if (brdf_ == figures::Brdf::phong) {
      const double mm = std::max(std::fabs(lo), std::fabs(hi)), c = vec::dot(l, s.v);
      bound = std::max(bound, (1 + c) * mm * mm - c);
    } else {
      bound = std::max(bound, hi);
    }
  }
  if (bound > -2) bound += turn + margin_;
  t.cos_max = bound;
  return t;
}

bool SpanSetup::load(figures::Fig4_10& dev, const SpanInput& s) const {
  constexpr int max_m = figures::Fig4_10::max_m;
  if (s.m < 2 || s.m > max_m)
    throw InputError(fmt::format("input m = {}: a span of the subsystem has 2 to {} pixels", s.m, max_m));
  const Vec3 na = vec::unit(s.na), nb = vec::unit(s.nb);
  if (vec::norm(s.na) == 0 || vec::norm(s.nb) == 0) throw InputError("input na or nb is a zero vector: no normal");
  if (vec::norm(s.la) == 0 || vec::norm(s.lb) == 0)
    throw InputError("input la or lb is a zero vector: no light direction");
  const int m = s.m;
  dev.m1.write(static_cast<std::uint64_t>(m - 1));
  dev.first.write(s.first ? 1 : 0);
  dev.last.write(s.last ? 1 : 0);
  Signal* amb[] = {&dev.amb_r, &dev.amb_g, &dev.amb_b};
  Signal* kd[] = {&dev.kd_r, &dev.kd_g, &dev.kd_b};
  for (int c = 0; c < 3; ++c) {
    Bench::put(*amb[c], "ambient", s.ambient[c]);
    Bench::put(*kd[c], "kd", s.kd[c]);
  }
  // BVNV's words.
  const HighlightTest ht = highlight_test(s);
  const Format fu = figures::subsystem::unit_f(frac_);
  const auto word = [&](double x) {
    return from_double(std::clamp(x, fu.min_value(), fu.max_value()), fu, Quant::round_half_even, Overflow::saturate)
        .bits;
  };
  const std::uint64_t wmax = word(ht.cos_max), wthr = word(ht.cos_threshold);
  dev.cos_max.write(wmax);
  dev.cos_thr.write(wthr);
  const bool hl = fu.raw(wmax) > fu.raw(wthr);

  if (method_ != figures::Method::angular) {
    // BVNT's generator: the end normals.
    auto& g = *dev.bvnt->gen;
    load_ends(g, na, nb, m);
    for (blocks::Sink* k : g.sinks()) k->clear(static_cast<std::size_t>(m) + 1);
    // BVN: L at the ends on a common scale (the longer one unit), its step.
    const double k = 1 / std::max(vec::norm(s.la), vec::norm(s.lb));
    const Vec3 l0 = vec::scaled(s.la, k), l1 = vec::scaled(s.lb, k);
    Signal* la[] = {dev.la_x.get(), dev.la_y.get(), dev.la_z.get()};
    Signal* dl[] = {dev.dl_x.get(), dev.dl_y.get(), dev.dl_z.get()};
    Signal* v[] = {dev.v_x.get(), dev.v_y.get(), dev.v_z.get()};
    const Format fs = figures::subsystem::step_f(frac_);
    for (int i = 0; i < 3; ++i) {
      la[i]->write(from_double(l0[i], fs).bits);
      dl[i]->write(from_double((l1[i] - l0[i]) / (m - 1), fs).bits);
      Bench::put(*v[i], "v", s.v[i]);
    }
  } else {
    // The angular set-up (thesis Fig. 3.1: arccos, division, the geometry of
    // H in software), with L and H at the span's centre for a point light.
    const Vec3 la = vec::unit(s.la), lb = vec::unit(s.lb);
    const Vec3 l = angle_between(la, lb) > 1e-12 ? vec::unit(vec::add(la, lb)) : la;
    Vec3 hv = vec::unit(vec::add(l, s.v));
    if (vec::norm(vec::add(l, s.v)) < 1e-6) hv = s.v; // no halfway vector: HL is 0 anyway
    const double phi = angle_between(na, nb);
    const Vec3 n1 = angular::slerp(na, nb, 1.0 / (m - 1));
    const double cstep = std::cos(phi / (m - 1));
    Fig3_5Bench::load_span(*dev.bvds->f35, vec::dot(na, l), vec::dot(n1, l), cstep, m, "cos_step");
    if (brdf_ == figures::Brdf::phong) {
      Fig3_5Bench::load_span(*dev.bvcos->f35, vec::dot(na, s.v), vec::dot(n1, s.v), cstep, m, "cos_step");
      Bench::put(*dev.lv, "lv", vec::dot(l, s.v));
    } else if (hl) {
      const auto st = angular::span_setup(na, nb, hv, m);
      Fig3_2Bench::load_span(*dev.bvcos->f32, st.dphi, st.cos_beta, st.psi, st.phi, m);
    }
  }
  // BVBRDF's registers RG2–RG5 (cos γ comes from BVcos: its pin stays 0).
  SpecularBench::load_words(dev.bvbrdf->model(), 0, s.n, {s.ks[0], s.ks[1], s.ks[2]});
  dev.bvik->fba.clear(static_cast<std::size_t>(m));
  for (std::size_t c = 0; c < 3; ++c) dev.bvik->fb[c].clear(static_cast<std::size_t>(m));
  return hl;
}

} // namespace hwsim::schematics::subsystem
