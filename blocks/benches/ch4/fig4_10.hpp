// The bench of Fig. 4.10: a span of one light in (end normals, the light at
// both ends, V, the colours, n), its 8-bit R, G, B pixels against the exact
// shading of the span; the span's set-up (span_setup.hpp) between the two;
// and what the renderer drives span after span (run_span, read_pixels).
#pragma once

#include "blocks/benches/ch4/span_setup.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch4/fig4_10.hpp"

#include <cstdint>

namespace hwsim::schematics {

/// The method and model named on the command line (InputError naming the choices).
figures::Method parse_method(const std::string& s);
figures::Brdf parse_brdf(const std::string& s);

class Fig4_10Bench final : public FigureBench<Fig4_10Bench> {
public:
  using SpanInput = subsystem::SpanInput;
  static constexpr int max_m = figures::Fig4_10::max_m;

  Fig4_10Bench(Simulator& sim, ParamReader r);
  static constexpr About about{
      "fig4_10", "Fig. 4.10",
      "the shading subsystem: one span of one light a run, method and specular model by parameter"};
  /// The device's configuration from method, brdf, frac_bits, n_bits and the
  /// blocks' bvnt.NAME, bvcos.NAME, bvds.NAME, bvbrdf.NAME (their figures'
  /// own parameters); `n_bits` receives n_bits.
  static figures::Fig4_10::Config config(ParamReader& r, int* n_bits);
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override {
    return scalar_dimensions({"m"});
  } // the rest set up from random spans and a light

  /// The span's set-up and the load of every block's input words. Throws
  /// InputError for a span the blocks cannot take.
  void load_span(const SpanInput& s);
  /// load_span and the run loop; returns the clocks.
  std::uint64_t run_span(const SpanInput& s);
  /// After a last-light run: pixel i's R, G, B (0–255) into out[3i…3i+2];
  /// false if some pixel was not written exactly once.
  bool read_pixels(std::uint8_t* out) const { return read_pixels(out, m_); }
  /// The same for a span of `m` pixels loaded earlier (spans run in lanes:
  /// the bench has loaded others since).
  bool read_pixels(std::uint8_t* out, int m) const;
  /// Whether the last load found a highlight (BVNV's output).
  bool highlight() const { return hl_; }
  const subsystem::SpanSetup& setup() const { return setup_; }

protected:
  std::string overrun() const override;

private:
  int nbits_ = 8;
  figures::Fig4_10::Config cfg_;
  bool suspend_;
  double margin_;
  subsystem::SpanSetup setup_;
  bool hl_ = true;
  int m_ = 0;

public:
  figures::Fig4_10 dev;
};

} // namespace hwsim::schematics
