// BVNT: the generator by method.
#include "blocks/figures/ch4/bvnt.hpp"

#include "blocks/figures/ch2/fig2_10.hpp"
#include "blocks/figures/ch2/fig2_9a.hpp"

#include <stdexcept>

namespace hwsim::figures::subsystem {

PointNormals::PointNormals(Module& parent, std::string name, const Signal& clk, const Signal& start, Method method,
                           const Config& c)
    : Module(parent, std::move(name)) {
  const char* id = method_of(method).device;
  switch (method) {
  case Method::baseline:
    gen = std::make_unique<BaselineNorm>(Placement{*this, clk, start}, id, std::get<BaselineNorm::Config>(c));
    break;
  case Method::bisect:
    gen = std::make_unique<Fig2_7>(Placement{*this, clk, start}, id, std::get<Fig2_7::Config>(c));
    break;
  case Method::quadratic:
    gen = std::make_unique<Fig2_9a>(Placement{*this, clk, start}, id, std::get<QuadraticSpan::Config>(c));
    break;
  case Method::fwd_diff:
    gen = std::make_unique<Fig2_10>(Placement{*this, clk, start}, id, std::get<QuadraticSpan::Config>(c));
    break;
  case Method::angular: throw std::logic_error("BVNT: the angular method has no point normals");
  }
}

} // namespace hwsim::figures::subsystem
