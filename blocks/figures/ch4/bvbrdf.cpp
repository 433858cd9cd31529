// BVBRDF: the model by brdf, and its streaming.
#include "blocks/figures/ch4/bvbrdf.hpp"

namespace hwsim::figures::subsystem {

Distribution::Distribution(Module& parent, std::string name, const Nets& in, Brdf brdf, bool two_pass, const Config& c)
    : Module(parent, std::move(name)) {
  const Signal& clk = *in.clk;
  const char* id = brdf_of(brdf).device;
  if (multi_cycle(brdf)) {
    cosn = std::make_unique<Cosn>(*this, id, clk, std::get<Cosn::Config>(c));
    cosn->cos_stream(*in.cos, *in.brdf_start);
    model_ = cosn.get();
    return;
  }
  // A one-clock model: RG1 takes cos γ (from BVcos, or from CGB in pass 2)
  // on the pipeline's strobe, so the model streams one pixel a clock.
  if (brdf == Brdf::schlick)
    model_ = (schlick = std::make_unique<Schlick>(*this, id, clk, std::get<Schlick::Config>(c))).get();
  else model_ = (quadratic = std::make_unique<Fig3_6>(*this, id, clk, std::get<Fig3_6::Config>(c))).get();
  const Signal* load = in.rd;
  if (!two_pass) {
    gr = std::make_unique<blocks::KeyBlock>(*this, "GR", Format::bit());
    // clang-format off
    gr->d(*in.vs); gr->open(*in.hl);
    load = &gr->y;
  }
  gb = std::make_unique<blocks::KeyBlock>(*this, "GB", Format::bit());
  gb->d(*in.brdf_load); gb->open(*in.hl);
  // clang-format on
  model_->cos_stream(*in.cos, *load);
  model_->start_on(gb->y);
}

const Signal& Distribution::done() const {
  if (cosn) return cosn->unit.seq.done;
  return schlick ? schlick->seq.done : quadratic->seq.done;
}

} // namespace hwsim::figures::subsystem
