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

namespace hwsim::schematics {

namespace {
// A bench reads its parameters from a reader named by its id (messages say
// "fig2_4 has no parameter …").
template <class B> std::unique_ptr<Bench> make(Simulator& sim, const Params& p) {
  return std::make_unique<B>(sim, ParamReader(p, B::static_info().id));
}
template <Fig3_6Bench::Variant V> std::unique_ptr<Bench> make_variant(Simulator& sim, const Params& p) {
  return std::make_unique<Fig3_6Bench>(sim, ParamReader(p, Fig3_6Bench::static_info(V).id), V);
}
template <class B> Entry entry() { return {B::static_info(), &make<B>}; }
template <Fig3_6Bench::Variant V> Entry entry() { return {Fig3_6Bench::static_info(V), &make_variant<V>}; }
using V = Fig3_6Bench::Variant;
} // namespace

const std::vector<Entry>& catalogue() {
  static const std::vector<Entry> c{
      entry<Fig2_4Bench>(),       entry<Fig2_5Bench>(),  entry<Fig2_6Bench>(),  entry<Fig2_7Bench>(),
      entry<BaselineNormBench>(), entry<HBench>(),       entry<Fig2_8Bench>(),  entry<Fig2_9aBench>(),
      entry<Fig2_9bBench>(),      entry<Fig2_10Bench>(), entry<Fig3_2Bench>(),  entry<Fig3_3Bench>(),
      entry<Fig3_5Bench>(),       entry<V::fig3_6>(),    entry<V::fig3_7>(),    entry<CosnBench>(),
      entry<V::lyon4>(),          entry<V::lyon8>(),     entry<SchlickBench>(), entry<BaselineSpecularBench>(),
      entry<Fig4_10Bench>(),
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
