// Fig. 2.10 netlist: per component SU (Fig. 2.11), Rg1 += D, Rg2 += Rg1;
// and the forward differences' drift table for `hwsim sweep`.
#include "blocks/figures/ch2/fig2_10.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hwsim::schematics {

Fig2_10Lane::Fig2_10Lane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq,
                         const Signal& q_rounded, const Signal& dt, Format fd, Format out)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      su(*this, "SU", clk, gpq.g(), gpq.p(), dt, fd),
      rg1(*this, "Rg1", fd, fd, fd, Overflow::saturate),
      rg2(*this, "Rg2", fd, fd, q_rounded.format(), Overflow::saturate), trn(*this, "TRN", fd, 0, out) {
  rg1.clk(clk); rg1.d(su.d()); rg1.ld(su.w0()); rg1.clr(zero.y); rg1.sub(zero.y);
  rg2.clk(clk); rg2.d(rg1.q); rg2.ld(q_rounded); rg2.clr(zero.y); rg2.sub(zero.y);
  trn.x(rg2.q);
  // SU's Mx.sel, BK.open, RG.en and Rg1/Rg2's load and en come from the sequencer.
}

const Info& Fig2_10::static_info() {
  static const Info i{"fig2_10", "Fig. 2.10",
                      "span normals by forward differences, set-up by Fig. 2.11 (RG, Sm, MUL, BK), microcoded"};
  return i;
}

std::vector<microcode::ControlField> Fig2_10::control_fields() {
  auto f = common_controls();
  f.push_back({"SU.Mx.sel", 1, "SU's adder takes 0 G, 1 RG"});
  f.push_back({"SU.BK.open", 1, "BK passes P (else 0) to SU's adder"});
  f.push_back({"SU.RG.en", 1, "RG ← MUL (Sm·Δt)"});
  f.push_back({"Rg1.load", 1, "Rg1 ← W_0 (SU.MUL)"});
  f.push_back({"Rg1.en", 1, "Rg1 ← Rg1 + D (W_t+Δt)"});
  f.push_back({"Rg2.load", 1, "Rg2 ← Q' (Q with the rounding half LSB)"});
  f.push_back({"Rg2.en", 1, "Rg2 ← Rg2 + Rg1 (N_t+Δt)"});
  return f;
}

// CT is loaded with m − 2, as in Fig. 2.9a: the loop emits m − 1 pixels and
// the last instruction the m-th.
Fig2_10::Fig2_10(Simulator& sim, const Params& p)
    : QuadraticSpan(sim, "fig2_10", p, 2, quad::Formats(quad::frac_bits(p)).F + quad::kFdGuardBits, {}),
      x(*this, "X", clk, gpq.x, qx.y, dt.data, quad::fd_format(formats().F), formats().unit()),
      y(*this, "Y", clk, gpq.y, qy.y, dt.data, quad::fd_format(formats().F), formats().unit()),
      z(*this, "Z", clk, gpq.z, qz.y, dt.data, quad::fd_format(formats().F), formats().unit()),
      seq(*this, "SEQ", program_of(p, "fig2_10", control_fields())) {
  for (Fig2_10Lane* l : {&x, &y, &z}) {
    l->su.mx.sel(seq.control("SU.Mx.sel"));
    l->su.bk.open(seq.control("SU.BK.open"));
    l->su.rg.en(seq.control("SU.RG.en"));
    l->rg1.load(seq.control("Rg1.load"));
    l->rg1.en(seq.control("Rg1.en"));
    l->rg2.load(seq.control("Rg2.load"));
    l->rg2.en(seq.control("Rg2.en"));
  }
  wire_common(seq, {&x.trn.y, &y.trn.y, &z.trn.y});
}

double Fig2_10::accumulated_bound(unsigned i, double dt) const {
  const double u = std::ldexp(1.0, -(formats().F + quad::kFdGuardBits + 1));
  return u * (1 + dt) * static_cast<double>(i) * static_cast<double>(i);
}

std::vector<Table> Fig2_10::scheme_analysis(std::size_t samples) {
  // Rg2 before the output rounding, pixel by pixel, against the exact
  // quadratic at t = iΔ with the hardware's own G, P, Q' (long double holds
  // the Y-bit words and their products exactly enough: 64-bit mantissa).
  Rng rng(20251213);
  const double lsb = formats().unit().lsb();
  const std::size_t per = std::clamp<std::size_t>(samples / 500, 2, 10);
  Table t;
  t.title = "Forward differences: Rg2's accumulated rounding before the output rounding, against the bound "
            "2^−(Y+1)(1 + Δt)(m − 1)² (Y = F + 18), in output LSBs";
  t.columns = {"m", "spans", "max |Rg2 − quadratic(iΔt)|", "bound", "at pixel"};
  const Signal* na[3] = {&nax, &nay, &naz};
  for (int mv : {2, 3, 16, 64, 128, 256, 511}) {
    double worst = 0, dt = 0;
    int at = 0;
    for (std::size_t k = 0; k < per; ++k) {
      const double ang = k == 0 ? 90.0 : rng.uniform(0, 90);
      const quad::Vec a = quad::random_unit(rng), b = quad::at_angle(a, ang, rng);
      begin({{"na", {a[0], a[1], a[2]}}, {"nb", {b[0], b[1], b[2]}}, {"m", {double(mv)}}});
      const auto c = hardware_coeffs();
      const long double dt_hw = dt = delta_t();
      const Signal& valid = seq.control("OUT.valid");
      int i = 0;
      do {
        if (valid.bit()) {
          const long double ti = i * dt_hw;
          for (int j = 0; j < 3; ++j) {
            const auto jj = static_cast<std::size_t>(j);
            const long double q = static_cast<long double>(na[j]->to_double()) + std::ldexp(1.0L, -(formats().F + 1));
            const long double exact = q + c.p[jj] * ti + c.g[jj] * ti * ti;
            const double e = static_cast<double>(std::fabs(lane(j).rg2.q.format().to_long_double(lane(j).rg2.q.read()) - exact)) / lsb;
            if (e > worst) worst = e, at = i;
          }
          ++i;
        }
        step_clock();
      } while (!finished());
    }
    t.rows.push_back({std::to_string(mv), std::to_string(per), fmt::format("{:.4f}", worst),
                      fmt::format("{:.4f}", accumulated_bound(static_cast<unsigned>(mv - 1), dt) / lsb),
                      std::to_string(at)});
  }
  return {t};
}

std::unique_ptr<Schematic> make_fig2_10(Simulator& sim, const Params& p) { return std::make_unique<Fig2_10>(sim, p); }

} // namespace hwsim::schematics
