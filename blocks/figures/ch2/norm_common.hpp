// What the normalisation schematics fig2_5, fig2_6, fig2_7 and
// baseline_norm share: vector arithmetic in double for the references,
// parameter parsing, the 1/sqrt(2+z) coefficient sets, input checks, the
// sweeps' inputs (unit pairs at chosen angles, spans of 2–256 pixels at
// 0–90°), and the 1/(m − 1) table that places pixel i at t = i/(m − 1).
#pragma once

#include "blocks/numerics/approx.hpp"
#include "blocks/figures/schematic.hpp"
#include "blocks/primitives/sink.hpp"
#include "microcode/assembler.hpp"

#include <array>
#include <string>
#include <vector>

namespace hwsim::schematics::normc {

using Vec = std::array<double, 3>;

double dot(const Vec& a, const Vec& b);
double norm(const Vec& a);
Vec normalize(const Vec& a);
/// The angle between two non-zero vectors in degrees (atan2 of |a × b| and
/// a·b, accurate at small angles where acos is not).
double angle_deg(const Vec& a, const Vec& b);
/// The unit slerp normal at t between unit a and b (a for a ≈ b).
Vec slerp(const Vec& a, const Vec& b, double t);
/// a + t(b − a), not normalised.
Vec lerp(const Vec& a, const Vec& b, double t);
Vec random_unit(Rng& rng);
/// A unit vector at `deg` degrees from unit `a`, in a random direction.
Vec at_angle(const Vec& a, double deg, Rng& rng);
/// The three values of vector port `name` (InputError if absent or not three).
Vec vec_of(const Values& in, const std::string& name);

/// frac_bits, a whole number 4–30 (default 16); InputError otherwise.
int frac_bits(const Params& p);
/// A real parameter in [lo, hi] (default `dflt`); InputError otherwise.
double real_param(const Params& p, const std::string& name, double dflt, double lo, double hi);
/// A whole-number parameter in [lo, hi] (default `dflt`); InputError otherwise.
int int_param(const Params& p, const std::string& name, int dflt, int lo, int hi);
/// A parameter that takes one of `choices` (the first is the default).
std::string choice_param(const Params& p, const std::string& name, const std::vector<std::string>& choices);

/// approx::inv_sqrt_sets(), fitted once per process.
const std::vector<approx::CoeffSet>& inv_sqrt_sets();
/// The `coeffs` parameter: a set of inv_sqrt_sets() by name (default
/// "thesis-2", the set the thesis builds Fig. 2.6 with); InputError naming
/// the valid ones otherwise.
const approx::CoeffSet& inv_sqrt_set(const Params& p);

/// Assembles the built-in program `id` (microcode/<id>.uc) or the user's.
microcode::Program program_of(const Params& p, const std::string& id, std::vector<microcode::ControlField> fields,
                              std::vector<microcode::StatusInput> status);

/// Warnings for vector inputs that are not unit length (| |v| − 1 | > 1e−3):
/// every scheme here assumes unit end normals.
std::vector<std::string> unit_warnings(const Values& in, std::initializer_list<const char*> names);
/// Warning if the angle between na and nb exceeds `max_deg`.
std::vector<std::string> angle_warnings(const Values& in, double max_deg, const std::string& why);

/// Sweep inputs for a pair schematic: random unit na, nb at angles from 0 to
/// `max_deg` — half a grid of angles (ends included), half random.
std::vector<Values> pair_sweep_inputs(std::size_t samples, std::uint64_t seed, double max_deg);
/// Sweep inputs for a span schematic: the corners (m = 2 and 256 at 0° and
/// 90°), then a grid over (m, angle), then random spans; `ranges` may narrow
/// m ("--param m=LO:HI").
std::vector<Values> span_sweep_inputs(std::size_t samples, std::uint64_t seed,
                                      const std::map<std::string, Range>& ranges, double max_deg = 90);

/// The span length m: a whole number (InputError otherwise).
int span_length(const Values& in);

/// Contents of the Δt PROM addressed by m − 1 (0…255): word k = 1/k rounded
/// to nearest in `f` (u1.T); word 0 (m = 1, outside the domain) holds 1 so
/// the hardware still ends.
std::vector<std::uint64_t> reciprocal_words(Format f);

/// The m pixel normals from three sinks, x y z per pixel; missing words read
/// as 0 so the result always has 3·m values.
std::vector<double> interleave(const blocks::Sink& x, const blocks::Sink& y, const blocks::Sink& z, std::size_t m);

} // namespace hwsim::schematics::normc
