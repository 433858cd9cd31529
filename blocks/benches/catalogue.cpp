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
#include "blocks/benches/legacy.hpp"

namespace hwsim::schematics {

namespace {
template <class B> std::unique_ptr<Bench> make(Simulator& sim, const Params& p) { return std::make_unique<B>(sim, p); }

template <const char* Id> std::unique_ptr<Bench> make_legacy(Simulator& sim, const Params& p) {
  return std::make_unique<LegacyBench>(legacy::find(Id)->make(sim, p));
}
Info info_of(const char* id) { return legacy::find(id)->info; }

#define HWSIM_LEGACY(name) constexpr char name##_id[] = #name;
HWSIM_LEGACY(fig3_2)
HWSIM_LEGACY(fig3_3)
HWSIM_LEGACY(fig3_5)
HWSIM_LEGACY(fig3_6)
HWSIM_LEGACY(fig3_7)
HWSIM_LEGACY(cosn)
HWSIM_LEGACY(lyon4)
HWSIM_LEGACY(lyon8)
HWSIM_LEGACY(schlick)
HWSIM_LEGACY(baseline_specular)
HWSIM_LEGACY(fig4_10)
#undef HWSIM_LEGACY
#define HWSIM_LEGACY(name) {info_of(name##_id), &make_legacy<name##_id>}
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
      HWSIM_LEGACY(fig3_2),
      HWSIM_LEGACY(fig3_3),
      HWSIM_LEGACY(fig3_5),
      HWSIM_LEGACY(fig3_6),
      HWSIM_LEGACY(fig3_7),
      HWSIM_LEGACY(cosn),
      HWSIM_LEGACY(lyon4),
      HWSIM_LEGACY(lyon8),
      HWSIM_LEGACY(schlick),
      HWSIM_LEGACY(baseline_specular),
      HWSIM_LEGACY(fig4_10),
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
