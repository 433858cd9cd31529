// BVNV, Fig. 4.10's highlight-presence block (nayavnosti vidblysku): CMP
// raises HL when the span's bound on cos γ exceeds the threshold below which
// the specular term is zero; without HL the specular blocks stay idle.
#pragma once

#include "blocks/primitives/comparator.hpp"

namespace hwsim::figures::subsystem {

class HighlightPresence final : public Module {
public:
  /// `cos_max`, `cos_thr`: the set-up's two words (s2.F).
  HighlightPresence(Module& parent, std::string name, const Signal& cos_max, const Signal& cos_thr)
      : Module(parent, std::move(name)), cmp(*this, "CMP", cos_max.format()) {
    cmp.a(cos_max);
    cmp.b(cos_thr);
  }
  /// HL: a highlight in this span.
  const Signal& hl() const { return cmp.gt; }

  blocks::Comparator cmp; // CMP: cos_max > cos_thr
};

} // namespace hwsim::figures::subsystem
