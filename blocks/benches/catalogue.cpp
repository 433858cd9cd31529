// The list of benches the host knows, in figure order.
#include "blocks/benches/catalogue.hpp"

#include "blocks/benches/ch2/baseline_norm.hpp"
#include "blocks/benches/ch2/fig2_10.hpp"
#include "blocks/benches/ch2/fig2_4.hpp"
#include "blocks/benches/ch2/fig2_5.hpp"
#include "blocks/benches/ch2/fig2_6.hpp"
#include "blocks/benches/ch2/fig2_7.hpp"
#include "blocks/benches/ch2/fig2_8.hpp"
#include "blocks/benches/ch2/fig2_9a.hpp"
#include "blocks/benches/ch2/fig2_9b.hpp"
#include "blocks/benches/ch2/h.hpp"
#include "blocks/benches/ch3/baseline_specular.hpp"
#include "blocks/benches/ch3/cosn.hpp"
#include "blocks/benches/ch3/fig3_2.hpp"
#include "blocks/benches/ch3/fig3_3.hpp"
#include "blocks/benches/ch3/fig3_5.hpp"
#include "blocks/benches/ch3/fig3_6.hpp"
#include "blocks/benches/ch3/schlick.hpp"
#include "blocks/benches/ch4/fig4_10.hpp"

#include <type_traits>

namespace hwsim::schematics {

namespace {
// A bench reads its parameters from a reader named by its id (messages say
// "fig2_4 has no parameter …"); the specular ones keep the Params too.
template <class B> std::unique_ptr<Bench> make(Simulator& sim, const Params& p) {
  if constexpr (std::is_constructible_v<B, Simulator&, ParamReader>)
    return std::make_unique<B>(sim, ParamReader(p, B::static_info().id));
  else
    return std::make_unique<B>(sim, p);
}
template <Fig3_6Bench::Variant V> std::unique_ptr<Bench> make_variant(Simulator& sim, const Params& p) {
  return std::make_unique<Fig3_6Bench>(sim, p, V);
}
using V = Fig3_6Bench::Variant;
} // namespace

const std::vector<Entry>& catalogue() {
  static const std::vector<Entry> c{
      {Fig2_4Bench::static_info(), &make<Fig2_4Bench>},
      {Fig2_5Bench::static_info(), &make<Fig2_5Bench>},
      {Fig2_6Bench::static_info(), &make<Fig2_6Bench>},
      {Fig2_7Bench::static_info(), &make<Fig2_7Bench>},
      {BaselineNormBench::static_info(), &make<BaselineNormBench>},
      {HBench::static_info(), &make<HBench>},
      {Fig2_8Bench::static_info(), &make<Fig2_8Bench>},
      {Fig2_9aBench::static_info(), &make<Fig2_9aBench>},
      {Fig2_9bBench::static_info(), &make<Fig2_9bBench>},
      {Fig2_10Bench::static_info(), &make<Fig2_10Bench>},
      {Fig3_2Bench::static_info(), &make<Fig3_2Bench>},
      {Fig3_3Bench::static_info(), &make<Fig3_3Bench>},
      {Fig3_5Bench::static_info(), &make<Fig3_5Bench>},
      {Fig3_6Bench::static_info(V::fig3_6), &make_variant<V::fig3_6>},
      {Fig3_6Bench::static_info(V::fig3_7), &make_variant<V::fig3_7>},
      {CosnBench::static_info(), &make<CosnBench>},
      {Fig3_6Bench::static_info(V::lyon4), &make_variant<V::lyon4>},
      {Fig3_6Bench::static_info(V::lyon8), &make_variant<V::lyon8>},
      {SchlickBench::static_info(), &make<SchlickBench>},
      {BaselineSpecularBench::static_info(), &make<BaselineSpecularBench>},
      {Fig4_10Bench::static_info(), &make<Fig4_10Bench>},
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

} // namespace hwsim::schematics
