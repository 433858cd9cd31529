// The schematics not yet split into a device and a bench, as benches: each
// call goes to the schematic, which is still device and bench in one.
#pragma once

#include "blocks/benches/bench.hpp"

#include <memory>

namespace hwsim::schematics {

class LegacyBench final : public Bench {
public:
  explicit LegacyBench(std::unique_ptr<Schematic> s) : s_(std::move(s)) { attach(*s_, s_->start, s_->clock); }
  const Info& info() const override { return s_->info(); }
  std::vector<PortSpec> ports() const override { return s_->ports(); }
  void load(const Values& in) override { s_->load(in); }
  Values outputs() const override { return s_->outputs(); }
  Values reference(const Values& in) const override { return s_->reference(in); }
  microcode::Sequencer* sequencer() override { return s_->sequencer(); }
  std::map<std::string, std::string> parameters() const override { return s_->parameters(); }
  std::vector<const Signal*> registers() const override { return s_->registers(); }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override {
    return s_->sweep_inputs(samples, seed, ranges);
  }
  std::vector<SweepDimension> sweep_dimensions() const override { return s_->sweep_dimensions(); }
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override { return s_->sweep_variants(); }
  std::vector<Table> sweep_analysis(std::size_t samples) override { return s_->sweep_analysis(samples); }
  std::vector<std::string> domain_warnings(const Values& in) const override { return s_->domain_warnings(in); }
  Schematic& schematic() const { return *s_; }

private:
  std::unique_ptr<Schematic> s_;
};

/// The schematic behind a bench that is one (a bench built from a device throws).
template <class S> S& legacy_schematic(Bench& b) { return dynamic_cast<S&>(dynamic_cast<LegacyBench&>(b).schematic()); }

} // namespace hwsim::schematics
