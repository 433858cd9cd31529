// The schematics not yet split into a device and a bench.
#include "blocks/figures/ch3/fig3_2.hpp"
#include "blocks/figures/ch3/fig3_3.hpp"
#include "blocks/figures/ch3/fig3_5.hpp"
#include "blocks/figures/ch3/cosn.hpp"
#include "blocks/figures/ch3/fig3_6.hpp"
#include "blocks/figures/ch3/schlick.hpp"
#include "blocks/figures/ch3/baseline_specular.hpp"
#include "blocks/figures/ch4/fig4_10.hpp"

namespace hwsim::schematics {

std::unique_ptr<Schematic> make_fig3_2(Simulator&, const Params&);
std::unique_ptr<Schematic> make_fig3_3(Simulator&, const Params&);
std::unique_ptr<Schematic> make_fig3_5(Simulator&, const Params&);
std::unique_ptr<Schematic> make_fig3_6(Simulator&, const Params&);
std::unique_ptr<Schematic> make_fig3_7(Simulator&, const Params&);
std::unique_ptr<Schematic> make_cosn(Simulator&, const Params&);
std::unique_ptr<Schematic> make_lyon4(Simulator&, const Params&);
std::unique_ptr<Schematic> make_lyon8(Simulator&, const Params&);
std::unique_ptr<Schematic> make_schlick(Simulator&, const Params&);
std::unique_ptr<Schematic> make_baseline_specular(Simulator&, const Params&);
std::unique_ptr<Schematic> make_fig4_10(Simulator&, const Params&);

namespace legacy {

const std::vector<Entry>& catalogue() {
  static const std::vector<Entry> c{
      {Fig3_2::static_info(), &make_fig3_2},
      {Fig3_3::static_info(), &make_fig3_3},
      {Fig3_5::static_info(), &make_fig3_5},
      {Fig3_6::static_info(Fig3_6::Variant::fig3_6), &make_fig3_6},
      {Fig3_6::static_info(Fig3_6::Variant::fig3_7), &make_fig3_7},
      {Cosn::static_info(), &make_cosn},
      {Fig3_6::static_info(Fig3_6::Variant::lyon4), &make_lyon4},
      {Fig3_6::static_info(Fig3_6::Variant::lyon8), &make_lyon8},
      {Schlick::static_info(), &make_schlick},
      {BaselineSpecular::static_info(), &make_baseline_specular},
      {Fig4_10::static_info(), &make_fig4_10},
  };
  return c;
}

const Entry* find(const std::string& id) {
  for (const auto& e : catalogue())
    if (e.info.id == id) return &e;
  return nullptr;
}

Instance instantiate(const std::string& id, const Params& params) {
  const Entry* e = find(id);
  if (!e) {
    std::string ids;
    for (const auto& c : catalogue()) ids += (ids.empty() ? "" : ", ") + c.info.id;
    throw std::invalid_argument("unknown schematic '" + id + "' (schematics: " + ids + ")");
  }
  Instance inst;
  inst.sim = std::make_unique<Simulator>(1000, params.scheduling);
  inst.top = e->make(*inst.sim, params);
  inst.sim->elaborate();
  return inst;
}

} // namespace legacy

} // namespace hwsim::schematics
