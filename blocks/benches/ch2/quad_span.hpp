// What the benches of the quadratic span devices (Figs. 2.9a, 2.9b, 2.10)
// share: the ports, the two references, the sweep and its analyses, and the
// span's double model (docs/THESIS.md §3.2, §3.3, §5.6).
//
// Two references, and which is which:
//  - reference() — the exact quadratic: G, P, Q in double from N_l, the
//    exact unit centre (N_l + N_p)/|N_l + N_p| and N_p, at t = i/(m − 1).
//    Against it the error table shows the hardware's error: the h
//    polynomial's and the rounding.
//  - sweep_analysis() — that exact quadratic against the unit slerp normal,
//    the method's own error (it grows to 1.6° at 90°: the 0.1° target is met
//    only up to about 32°), and the hardware against the scheme in double
//    (same h polynomial), which isolates the rounding.
#pragma once

#include "blocks/benches/ch2/h.hpp"
#include "blocks/benches/ch2/norm_common.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/quad_span.hpp"

#include <array>

namespace hwsim::schematics {

namespace quad {

using Vec = std::array<double, 3>;

/// G, P, Q of one span.
struct Coeffs {
  Vec g, p, q;
};

// The vector helpers the normalisation benches share.
using normc::angle_deg;
using normc::at_angle;
using normc::dot;
using normc::norm;
using normc::random_unit;
using normc::slerp;
/// G, P, Q from N_l, N_c, N_p (the printed formulas).
Coeffs coeffs(const Vec& nl, const Vec& np, const Vec& nc);
/// Q + P t + G t².
Vec eval(const Coeffs& c, double t);
/// The exact unit centre (N_l + N_p)/|N_l + N_p|.
Vec centre_exact(const Vec& nl, const Vec& np);
/// The scheme's centre h(N_l·N_p)·(N_l + N_p) with the polynomial `a`.
Vec centre_poly(const Vec& nl, const Vec& np, const std::vector<double>& a);

} // namespace quad

class QuadraticSpanBench : public Bench {
public:
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  microcode::Sequencer* sequencer() override { return seq_; }
  std::map<std::string, std::string> parameters() const override { return params_; }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override {
    return scalar_dimensions({"m"});
  } // the end normals are drawn at random
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"coeffs", h_sweep_sets()};
  }
  std::vector<Table> sweep_analysis(std::size_t samples) override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  /// The device's configuration from parameters coeffs and frac_bits, and
  /// the microprogram `id`.
  static figures::QuadraticSpan::Config config(ParamReader& r, const std::string& id);

  /// The device the bench drives.
  figures::QuadraticSpan& span() const { return *dev_; }
  const figures::quad::Formats& formats() const { return dev_->formats(); }
  const approx::CoeffSet& set() const { return *set_; }
  /// The hardware's G, P, Q (after load and settle): exact values of the
  /// set-up words, Q = the quantised N_l.
  quad::Coeffs hardware_coeffs() const;
  /// The hardware's Δt (DT.data) after load.
  double delta_t() const { return dev_->dt.data.to_double(); }
  /// The scheme in double: poly-h centre from the given (quantised) ends,
  /// at t = i/(m − 1).
  std::vector<double> scheme_double(const Values& in) const;

protected:
  /// Reads coeffs, frac_bits and the sweep's angles.
  explicit QuadraticSpanBench(ParamReader& r);
  /// The derived bench's device and its sequencer; attaches the bench.
  void bind(figures::QuadraticSpan& dev, microcode::Sequencer& seq);
  /// Scheme-specific analysis tables after the shared ones.
  virtual std::vector<Table> scheme_analysis(std::size_t samples) {
    (void)samples;
    return {};
  }
  std::string overrun() const override;

private:
  const approx::CoeffSet* set_;
  double angle_lo_ = 0, angle_hi_ = 90; // the sweep's span angles, degrees
  std::map<std::string, std::string> params_;
  figures::QuadraticSpan* dev_ = nullptr;
  microcode::Sequencer* seq_ = nullptr;
  std::size_t m_ = 0;
};

/// The bench of one quadratic span figure `Fig` (its device, with its
/// sequencer `seq`): built from the parameters QuadraticSpanBench reads and
/// the microprogram named by the bench's id.
template <class Self, class Fig> class QuadraticFigureBench : public FigureBench<Self, QuadraticSpanBench> {
public:
  QuadraticFigureBench(Simulator& sim, ParamReader r)
      : FigureBench<Self, QuadraticSpanBench>(r), dev(sim, Self::static_info().id, config(r)) {
    r.finish();
    this->bind(dev, dev.seq);
  }
  static figures::QuadraticSpan::Config config(ParamReader& r) {
    return QuadraticSpanBench::config(r, Self::static_info().id);
  }

  Fig dev;
};

/// The bench of a quadratic span figure that is its device and its Info `A`
/// alone (Figs. 2.9a, 2.9b).
template <class Fig, const About& A> class PlainQuadraticBench final
    : public QuadraticFigureBench<PlainQuadraticBench<Fig, A>, Fig> {
public:
  static constexpr const About& about = A;
  using QuadraticFigureBench<PlainQuadraticBench, Fig>::QuadraticFigureBench;
};

} // namespace hwsim::schematics
