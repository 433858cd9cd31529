// The catalogue: every bench the host knows, in figure order, and how to
// build one in a simulator of its own.
#pragma once

#include "blocks/benches/bench.hpp"

#include <memory>
#include <string>
#include <vector>

namespace hwsim::schematics {

struct Entry {
  Info info;
  std::unique_ptr<Bench> (*make)(Simulator&, const Params&);
};
const std::vector<Entry>& catalogue();
const Entry* find(const std::string& id);

/// A simulator with one elaborated bench in it.
struct Instance {
  std::unique_ptr<Simulator> sim;
  std::unique_ptr<Bench> top;
};
/// Builds and elaborates `id`; throws std::invalid_argument for an unknown id.
Instance instantiate(const std::string& id, const Params& params = {});

} // namespace hwsim::schematics
