// The base of the objects that stand for something held while they live
// (a signal handler, a hold on signals, a loading thread) and give it back
// when they end: neither copied nor moved, so it is given back once.
#pragma once

namespace hwsim::host::io {

struct Scoped {
  Scoped() = default;
  Scoped(const Scoped&) = delete;
  Scoped& operator=(const Scoped&) = delete;
};

} // namespace hwsim::host::io
