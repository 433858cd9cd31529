// Fig. 4.10 netlist and the choices the thesis leaves open.
//
// Reuse. Each method's device is its figure's own device, a member of its
// block built on the subsystem's clock (BVNT.baseline_norm, BVcos.fig3_2,
// BVBRDF.cosn, …), as every block is: its start is a control of fig4_10's
// sequencer (NP.start, or a key block that HL closes), its done a status,
// and its output stream the next block's input. Inside the subsystem each
// keeps its own, unconnected clk and start pins and its input registers,
// which the span's set-up loads — so its waveform reads as the figure's alone.
// The BRDF block's RG1 takes cos γ from BVcos (or from CGB) and loads on the
// pipeline's strobe, so the model streams one pixel a clock; cos^n's
// powering unit takes cos γ through COSN.CW instead.
//
// Passes (microcode/fig4_10.uc). The pass-1 source streams one pixel a
// clock with its strobe VS, and VS drives a three-stage pipeline: stage 0
// (BVIK.RGD1: the diffuse term; BVBRDF.RG1: cos γ; BVSS.ADR1: the address),
// stage 1 (BVSS.RGS: the specular terms; RGD2), stage 2 (ACC[x] ← base +
// diffuse + specular; the 8-bit pixel to FB). A span is then one pass of
// m + 4 clocks (baseline). Two methods need a second pass, through the line
// buffer CGB: the angular method, whose Fig. 3.2 writes cos γ from the span's
// two ends toward the foot of H, and cos^n, which takes several clocks a
// pixel; pass 2 reads CGB in pixel order through the same pipeline (RD for
// VS, the diffuse terms cleared, ACC the base).
//
// Suspension: BVNV's HL gates the model's start (GB), RG1's strobe (GR),
// Fig. 3.2's start (GC), CGB's writes (GW) and the specular terms (BVSS.GS),
// and without it the second pass is skipped — the specular blocks stay idle
// (the thesis's saving).
//
// Several lights. One run is one light: ACC starts from the ambient term on
// the first light (`first`), adds each light's diffuse and specular terms,
// and the last light's run (`last`) writes the saturated 8-bit sums. So a
// frame with k lights runs the subsystem k times per span, summed in ACC
// before rounding — not k images added after it.
//
// Formats (F = frac_bits, default 16):
//   N, L, H, V, cos γ, the dot products       s2.F (formats::unit)
//   LA, ΔL                                     s3.(F+10): 255 additions of a
//                                              rounded ΔL stay within 0.12 LSB
//   kd·I_d, diffuse terms                      u2.F in, u3.F out of MUL
//   ambient, ACC, the sums                     u3.F, saturating: k lights
//                                              add up to below 8
//   the 8-bit pixels                           u8: Q8 = min(255, round(255·I)),
//                                              ties up (the reference's lround)
#include "blocks/figures/ch4/fig4_10.hpp"

#include "blocks/figures/ch4/words.hpp"

namespace hwsim::figures {

using namespace subsystem;

Fig4_10::Fig4_10(Simulator& sim, std::string name, const Config& c)
    : Device(sim, std::move(name)), method_(c.method), brdf_(c.brdf), frac_(c.frac), m1(*this, "m1", addr_f()),
      first(*this, "first", Format::bit()), last(*this, "last", Format::bit()), amb_r(*this, "amb_r", colour_f(frac_)),
      amb_g(*this, "amb_g", colour_f(frac_)), amb_b(*this, "amb_b", colour_f(frac_)), kd_r(*this, "kd_r", kd_f(frac_)),
      kd_g(*this, "kd_g", kd_f(frac_)), kd_b(*this, "kd_b", kd_f(frac_)), cos_max(*this, "cos_max", unit_f(frac_)),
      cos_thr(*this, "cos_thr", unit_f(frac_)), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1), seq(*this, "SEQ", c.program), mxs(*this, "MXS", Format::bit(), 2),
      ctx(*this, "CTX", 8), cmpl(*this, "CMPL", addr_f()), gd(*this, "GD", Format::bit()) {
  for (Signal* s : {&m1, &first, &last, &amb_r, &amb_g, &amb_b, &kd_r, &kd_g, &kd_b, &cos_max, &cos_thr})
    s->set_external();
  const bool phong = brdf_ == Brdf::phong;
  auto bus = [&](const char* name, Format f) {
    auto s = std::make_unique<Signal>(*this, name, f);
    s->set_external();
    return s;
  };
  if (!angular()) {
    la_x = bus("la_x", step_f(frac_));
    la_y = bus("la_y", step_f(frac_));
    la_z = bus("la_z", step_f(frac_));
    dl_x = bus("dl_x", step_f(frac_));
    dl_y = bus("dl_y", step_f(frac_));
    dl_z = bus("dl_z", step_f(frac_));
    v_x = bus("v_x", unit_f(frac_));
    v_y = bus("v_y", unit_f(frac_));
    v_z = bus("v_z", unit_f(frac_));
  } else if (phong) {
    lv = bus("lv", unit_f(frac_));
  }
  const Signal& p2 = seq.control("P2");
  const Signal& rd = seq.control("RD");
  const Signals3 v{v_x.get(), v_y.get(), v_z.get()};

  // The blocks, in the figure's order.
  if (!angular())
    bvn = std::make_unique<VectorH>(*this, "BVN", clk, Signals3{la_x.get(), la_y.get(), la_z.get()},
                                    Signals3{dl_x.get(), dl_y.get(), dl_z.get()}, seq.control("LA.load"), v, frac_);
  bvnv = std::make_unique<HighlightPresence>(*this, "BVNV", cos_max, cos_thr);
  const Signal& hl = bvnv->hl();
  Signals3 n{}, l{}, h{};
  if (!angular()) {
    bvnt = std::make_unique<PointNormals>(*this, "BVNT", clk, seq.control("NP.start"), method_, c.normals);
    for (std::size_t i = 0; i < 3; ++i) n[i] = &bvnt->gen->n(i), l[i] = &bvn->l(i), h[i] = &bvn->h(i);
  }
  CosGamma::Nets cn;
  cn.clk = &clk;
  cn.n = n, cn.l = l, cn.h = h, cn.v = v;
  cn.lv = lv.get();
  cn.ctx = &ctx.q;
  cn.hl = &hl;
  cn.cos_start = &seq.control("COS.start");
  cn.np_start = &seq.control("NP.start");
  cn.one = &one.y;
  const Format ndotl = angular() ? Fig3_5::value_format(c.recurrence.frac) : unit_f(frac_);
  bvcos = std::make_unique<CosGamma>(*this, "BVcos", cn, method_, brdf_, frac_, c.angle, c.cos_recurrence, ndotl);
  bvds = std::make_unique<Diffuse>(*this, "BVDS", clk, angular(), n, l, seq.control("NP.start"), c.recurrence,
                                   Signals3{&kd_r, &kd_g, &kd_b}, frac_);
  // The pass-1 stream: its pixel strobe VS (and on the normal path N).
  const Signal& vs = angular() ? bvds->f35->fb.valid.signal() : bvnt->gen->valid();
  const Signal& np_done = angular() ? bvds->f35->seq.done : bvnt->gen->done();
  if (phong) bvcos->diffuse(bvds->ndotl());
  if (bvcos->gw) bvcos->strobe(vs);
  Distribution::Nets bn;
  bn.clk = &clk;
  bn.cos = &bvcos->out();
  bn.vs = &vs;
  bn.rd = &rd;
  bn.hl = &hl;
  bn.brdf_load = &seq.control("BRDF.load");
  bn.brdf_start = &seq.control("BRDF.start");
  bvbrdf = std::make_unique<Distribution>(*this, "BVBRDF", bn, brdf_, two_pass(), c.model);
  const SpecularModel& model = bvbrdf->model();
  // One pass: the specular terms count where BVNV sees a highlight; two
  // passes: only in pass 2.
  bvss = std::make_unique<Specular>(*this, "BVSS", clk, mxs.y, ctx.q,
                                    Signals3{&model.mul3.p, &model.mul4.p, &model.mul5.p}, two_pass() ? p2 : hl, frac_);
  ColourIntensity::Nets in;
  in.clk = &clk;
  in.first = &first;
  in.last = &last;
  in.ambient = {&amb_r, &amb_g, &amb_b};
  for (std::size_t i = 0; i < 3; ++i) in.diffuse[i] = &(*bvds->mul)[i].p, in.specular[i] = &bvss->rgs[i].q;
  in.s0 = &mxs.y;
  in.p2 = &p2;
  in.emit = &seq.control("EMIT");
  in.v1 = &bvss->v1.q;
  in.v2 = &bvss->v2.q;
  in.address = &bvss->ads.q;
  bvik = std::make_unique<ColourIntensity>(*this, "BVIK", in, frac_);

  // Stage 0's strobe and address.
  // clang-format off
  mxs.in(0)(vs); mxs.in(1)(rd); mxs.sel(p2);
  ctx.clk(clk); ctx.ld(m1); ctx.load(zero.y); ctx.clr(seq.control("CTX.clr")); ctx.en(mxs.y); ctx.up(one.y);
  cmpl.a(ctx.q); cmpl.b(m1);
  // clang-format on
  if (bvn) bvn->step_on(vs); // L(t) steps with the stream
  gd.d(np_done);
  gd.open(bvcos->mcd ? bvcos->mcd->y : one.y);
  seq.status("BRDF.done")(bvbrdf->done());
  seq.status("MULTI")(multi_cycle() ? one.y : zero.y);
  seq.status("TWO")(two_pass() ? hl : zero.y);
  seq.status("P1.done")(gd.y);
  seq.status("CTX.last")(cmpl.eq);
  seq.clk(clk);
  seq.start(start());
}

} // namespace hwsim::figures
