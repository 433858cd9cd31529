// BVNT, Fig. 4.10's point-normals block (normali tochok), normal path only:
// the method's normal generator from chapter 2, streaming one pixel normal a
// clock with its strobe VS.
#pragma once

#include "blocks/figures/ch2/baseline_norm.hpp"
#include "blocks/figures/ch2/fig2_7.hpp"
#include "blocks/figures/ch2/quad_span.hpp"
#include "blocks/figures/ch4/methods.hpp"

#include <memory>
#include <variant>

namespace hwsim::figures::subsystem {

class PointNormals final : public Module {
public:
  /// The generator's configuration: the baseline's, Fig. 2.7's, or the
  /// quadratic schemes' (Fig. 2.9a for quadratic, Fig. 2.10 for fwd-diff).
  using Config = std::variant<BaselineNorm::Config, Fig2_7::Config, QuadraticSpan::Config>;

  /// The generator of `method` (not angular) on `clk`, started by `start`,
  /// named by its figure's id.
  PointNormals(Module& parent, std::string name, const Signal& clk, const Signal& start, Method method,
               const Config& c);

  std::unique_ptr<SpanNormals> gen; // the generator
};

} // namespace hwsim::figures::subsystem
