// hwsim::approx — polynomial fitting in double: Chebyshev interpolation,
// the Remez exchange for minimax fits (absolute or relative error), and the
// error measurement every coefficient set is judged by. The thesis's sets and
// what these fits find for them: coefficient_sets.cpp.

#include "blocks/numerics/approx.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace hwsim::approx {

namespace {

using ld = long double;
using Poly = std::vector<ld>; // power basis, low order first

constexpr int kMaxDegree = 4;
constexpr int kGridPoints = 20001; // per half of the search grid
constexpr int kMaxIterations = 100;
constexpr double kConvergedSpread = 1e-9;

void check_args(double lo, double hi, int d, const char* who) {
  if (!(d >= 0 && d <= kMaxDegree))
    throw std::invalid_argument(fmt::format("{}: degree {} outside 0..{}", who, d, kMaxDegree));
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument(fmt::format("{}: bad interval [{}, {}]", who, lo, hi));
}

/// Power-basis coefficients (in t) of T_0..T_d.
std::vector<Poly> chebyshev_power(int d) {
  std::vector<Poly> T(static_cast<std::size_t>(d) + 1);
  T[0] = {1.0L};
  if (d >= 1) T[1] = {0.0L, 1.0L};
  for (int k = 2; k <= d; ++k) {
    Poly next(static_cast<std::size_t>(k) + 1, 0.0L);
    const Poly& a = T[static_cast<std::size_t>(k) - 1];
    const Poly& b = T[static_cast<std::size_t>(k) - 2];
    for (std::size_t i = 0; i < a.size(); ++i) next[i + 1] += 2.0L * a[i];
    for (std::size_t i = 0; i < b.size(); ++i) next[i] -= b[i];
    T[static_cast<std::size_t>(k)] = std::move(next);
  }
  return T;
}

/// Σ c_j T_j(t) with t = (2x − (lo+hi))/(hi − lo), as power-basis coefficients in x.
std::vector<double> chebyshev_series_to_power(const std::vector<ld>& c, double lo, double hi) {
  const int d = static_cast<int>(c.size()) - 1;
  const auto T = chebyshev_power(d);
  Poly pt(c.size(), 0.0L); // power basis in t
  for (int j = 0; j <= d; ++j)
    for (std::size_t i = 0; i < T[static_cast<std::size_t>(j)].size(); ++i)
      pt[i] += c[static_cast<std::size_t>(j)] * T[static_cast<std::size_t>(j)][i];
  // t = alpha·x + beta; expand Σ pt_k (alpha x + beta)^k.
  const ld alpha = 2.0L / (static_cast<ld>(hi) - static_cast<ld>(lo));
  const ld beta = -(static_cast<ld>(hi) + static_cast<ld>(lo)) / (static_cast<ld>(hi) - static_cast<ld>(lo));
  Poly px(c.size(), 0.0L);
  Poly power = {1.0L}; // (alpha x + beta)^k
  for (int k = 0; k <= d; ++k) {
    for (std::size_t i = 0; i < power.size(); ++i) px[i] += pt[static_cast<std::size_t>(k)] * power[i];
    Poly next(power.size() + 1, 0.0L);
    for (std::size_t i = 0; i < power.size(); ++i) {
      next[i] += beta * power[i];
      next[i + 1] += alpha * power[i];
    }
    power = std::move(next);
  }
  std::vector<double> out(px.size());
  for (std::size_t i = 0; i < px.size(); ++i) out[i] = static_cast<double>(px[i]);
  return out;
}

/// Clenshaw: Σ c_j T_j(t).
ld clenshaw(const std::vector<ld>& c, ld t) {
  ld b1 = 0, b2 = 0;
  for (std::size_t j = c.size(); j-- > 1;) {
    const ld b0 = 2.0L * t * b1 - b2 + c[j];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

/// Solves A·x = b (n×n, row-major) by Gaussian elimination with partial
/// pivoting. Returns false if the matrix is numerically singular.
bool solve(std::vector<ld>& A, std::vector<ld>& b, int n) {
  auto at = [&](int r, int c) -> ld& { return A[static_cast<std::size_t>(r * n + c)]; };
  ld scale = 0;
  for (const ld v : A) scale = std::max(scale, std::fabs(v));
  for (int col = 0; col < n; ++col) {
    int piv = col;
    for (int r = col + 1; r < n; ++r)
      if (std::fabs(at(r, col)) > std::fabs(at(piv, col))) piv = r;
    if (!(std::fabs(at(piv, col)) > 1e-300L) || std::fabs(at(piv, col)) < 1e-17L * scale) return false;
    if (piv != col) {
      for (int c = 0; c < n; ++c) std::swap(at(col, c), at(piv, c));
      std::swap(b[static_cast<std::size_t>(col)], b[static_cast<std::size_t>(piv)]);
    }
    for (int r = col + 1; r < n; ++r) {
      const ld m = at(r, col) / at(col, col);
      if (m == 0) continue;
      for (int c = col; c < n; ++c) at(r, c) -= m * at(col, c);
      b[static_cast<std::size_t>(r)] -= m * b[static_cast<std::size_t>(col)];
    }
  }
  for (int r = n - 1; r >= 0; --r) {
    ld s = b[static_cast<std::size_t>(r)];
    for (int c = r + 1; c < n; ++c) s -= at(r, c) * b[static_cast<std::size_t>(c)];
    b[static_cast<std::size_t>(r)] = s / at(r, r);
  }
  return true;
}

} // namespace

double eval_poly(const std::vector<double>& a, double x) {
  double s = 0.0;
  for (std::size_t i = a.size(); i-- > 0;) s = s * x + a[i];
  return s;
}

std::vector<double> chebyshev_nodes(double lo, double hi, int n) {
  if (n < 1) throw std::invalid_argument("chebyshev_nodes: n < 1");
  std::vector<double> x(static_cast<std::size_t>(n));
  const ld mid = (static_cast<ld>(lo) + hi) / 2, half = (static_cast<ld>(hi) - lo) / 2;
  for (int k = 0; k < n; ++k) {
    // k-th node from the left: t = −cos((2k+1)π/(2n)).
    const ld t = -std::cos(std::numbers::pi_v<ld> * (2 * k + 1) / (2.0L * n));
    x[static_cast<std::size_t>(k)] = static_cast<double>(mid + half * t);
  }
  return x;
}

std::vector<double> chebyshev_fit(const Func& f, double lo, double hi, int d) {
  check_args(lo, hi, d, "chebyshev_fit");
  const int n = d + 1;
  const ld mid = (static_cast<ld>(lo) + hi) / 2, half = (static_cast<ld>(hi) - lo) / 2;
  std::vector<ld> c(static_cast<std::size_t>(n), 0.0L);
  for (int k = 0; k < n; ++k) {
    const ld theta = std::numbers::pi_v<ld> * (2 * k + 1) / (2.0L * n);
    const ld t = std::cos(theta);
    const ld fx = f(static_cast<double>(mid + half * t));
    for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(j)] += fx * std::cos(j * theta);
  }
  for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(j)] *= 2.0L / n;
  c[0] /= 2;
  return chebyshev_series_to_power(c, lo, hi);
}

MinimaxResult remez(const Func& f, double lo, double hi, int d, ErrorKind kind) {
  check_args(lo, hi, d, "remez");
  const int n = d + 2; // reference size
  const ld mid = (static_cast<ld>(lo) + hi) / 2, half = (static_cast<ld>(hi) - lo) / 2;
  const auto to_t = [&](double x) { return (static_cast<ld>(x) - mid) / half; };
  const auto from_t = [&](ld t) { return std::clamp(static_cast<double>(mid + half * t), lo, hi); };
  const bool rel = kind == ErrorKind::relative;

  // Search grid: uniform plus end-clustered (cosine) points, merged.
  std::vector<double> gx;
  gx.reserve(2 * kGridPoints + 1);
  for (int i = 0; i < kGridPoints; ++i) {
    gx.push_back(static_cast<double>(lo + (static_cast<ld>(hi) - lo) * i / (kGridPoints - 1)));
    gx.push_back(from_t(-std::cos(std::numbers::pi_v<ld> * i / (kGridPoints - 1))));
  }
  gx.push_back(lo);
  gx.push_back(hi);
  for (double& x : gx) x = std::clamp(x, lo, hi);
  std::sort(gx.begin(), gx.end());
  gx.erase(std::unique(gx.begin(), gx.end()), gx.end());
  const std::size_t G = gx.size();
  std::vector<double> gf(G);
  double fscale = 0;
  for (std::size_t i = 0; i < G; ++i) {
    gf[i] = f(gx[i]);
    if (!std::isfinite(gf[i])) throw std::domain_error(fmt::format("remez: f({}) = {} is not finite", gx[i], gf[i]));
    fscale = std::max(fscale, std::fabs(gf[i]));
  }
  if (rel) {
    for (std::size_t i = 0; i < G; ++i)
      if (gf[i] == 0.0 || (i > 0 && std::signbit(gf[i]) != std::signbit(gf[i - 1])))
        throw std::domain_error(
            fmt::format("remez: relative error needs f != 0 on [{}, {}] (f({}) = {}); fit absolute error instead", lo,
                        hi, gx[i], gf[i]));
  }
  const auto weight = [&](double fx) -> ld { return rel ? std::fabs(static_cast<ld>(fx)) : 1.0L; };
  // Weighted errors below this are rounding noise: f is a polynomial of degree ≤ d.
  const double noise = 1e-13 * (rel ? 1.0 : std::max(fscale, 1e-300));

  MinimaxResult best;
  best.max_error = std::numeric_limits<double>::infinity();
  const auto grid_error_of = [&](const std::vector<double>& a) {
    double m = 0;
    for (std::size_t i = 0; i < G; ++i) {
      const double e = std::fabs(eval_poly(a, gx[i]) - gf[i]) / static_cast<double>(weight(gf[i]));
      m = std::max(m, e);
    }
    return m;
  };
  const auto consider = [&](std::vector<double> a, double levelled, const std::vector<double>& ref, int it, bool conv) {
    const double m = grid_error_of(a);
    // A converged iterate wins over an unconverged one of (nearly) the same error.
    if (m < best.max_error * (1 - 1e-12) || (conv && !best.converged && m <= best.max_error * (1 + 1e-6))) {
      best.a = std::move(a);
      best.max_error = m;
      best.levelled_error = levelled;
      best.reference = ref;
      best.iterations = it;
      best.converged = conv;
    }
  };

  // Candidate 0: the Chebyshev interpolant.
  consider(chebyshev_fit(f, lo, hi, d), 0.0, {}, 0, false);
  if (best.max_error <= noise) {
    best.converged = true;
    return best;
  }

  int total_iterations = 0;
  std::vector<ld> c(static_cast<std::size_t>(d) + 1);
  const auto err_at = [&](double x, double fx) -> ld {
    return (clenshaw(c, to_t(x)) - static_cast<ld>(fx)) / weight(fx);
  };

  // One Remez run from a reference; returns true if it converged.
  const auto run = [&](std::vector<double> ref) {
    std::vector<double> rf(ref.size());
    for (int it = 1; it <= kMaxIterations; ++it) {
      ++total_iterations;
      // Solve Σ c_j T_j(t_i) + (−1)^i E w_i = f_i.
      std::vector<ld> A(static_cast<std::size_t>(n * n)), b(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const double xi = ref[static_cast<std::size_t>(i)];
        const double fi = rf[static_cast<std::size_t>(i)] = f(xi);
        const ld t = to_t(xi);
        ld Tm = 1, T = t;
        A[static_cast<std::size_t>(i * n)] = 1.0L;
        for (int j = 1; j <= d; ++j) {
          A[static_cast<std::size_t>(i * n + j)] = T;
          const ld Tn = 2 * t * T - Tm;
          Tm = T;
          T = Tn;
        }
        A[static_cast<std::size_t>(i * n + d + 1)] = ((i % 2) ? -1.0L : 1.0L) * weight(fi);
        b[static_cast<std::size_t>(i)] = fi;
      }
      if (!solve(A, b, n)) return false;
      for (int j = 0; j <= d; ++j) c[static_cast<std::size_t>(j)] = b[static_cast<std::size_t>(j)];
      const double E = static_cast<double>(std::fabs(b[static_cast<std::size_t>(d + 1)]));

      // Weighted error on the grid merged with the reference (so no run of
      // the reference is missed between grid points).
      std::vector<std::pair<double, ld>> scan;
      scan.reserve(G + ref.size());
      {
        std::size_t r = 0;
        for (std::size_t i = 0; i < G; ++i) {
          while (r < ref.size() && ref[r] < gx[i]) {
            scan.emplace_back(ref[r], err_at(ref[r], rf[r]));
            ++r;
          }
          scan.emplace_back(gx[i], err_at(gx[i], gf[i]));
        }
        for (; r < ref.size(); ++r) scan.emplace_back(ref[r], err_at(ref[r], rf[r]));
      }
      ld gmax = 0;
      for (const auto& [x, e] : scan) gmax = std::max(gmax, std::fabs(e));
      if (gmax <= noise) { // exact up to rounding
        consider(chebyshev_series_to_power(c, lo, hi), E, ref, it, true);
        return true;
      }

      // The largest |error| of each run of constant sign (alternating by construction).
      struct Ext {
        std::size_t lo, hi, arg;
        ld v;
      };
      std::vector<Ext> ex;
      for (std::size_t s = 0; s < scan.size();) {
        const bool neg = scan[s].second < 0;
        std::size_t e = s, arg = s;
        while (e < scan.size() && (scan[e].second < 0) == neg) {
          if (std::fabs(scan[e].second) > std::fabs(scan[arg].second)) arg = e;
          ++e;
        }
        ex.push_back({s, e - 1, arg, scan[arg].second});
        s = e;
        if (ex.size() > 4096) break; // noise-like error: no useful alternation
      }
      if (ex.size() > 4096 || static_cast<int>(ex.size()) < n) return false;

      // Reduce to n alternating extrema, dropping the smallest.
      while (static_cast<int>(ex.size()) > n) {
        std::size_t imin = 0;
        for (std::size_t i = 1; i < ex.size(); ++i)
          if (std::fabs(ex[i].v) < std::fabs(ex[imin].v)) imin = i;
        const std::size_t last = ex.size() - 1;
        if (imin == 0 || imin == last || static_cast<int>(ex.size()) - 2 < n) {
          if (imin != 0 && imin != last) // may remove one only: drop the smaller end
            imin = std::fabs(ex.front().v) < std::fabs(ex.back().v) ? 0 : last;
          ex.erase(ex.begin() + static_cast<std::ptrdiff_t>(imin));
        } else {
          // Drop it with its smaller neighbour: the rest still alternates.
          const std::size_t other = std::fabs(ex[imin - 1].v) < std::fabs(ex[imin + 1].v) ? imin - 1 : imin + 1;
          const auto first = static_cast<std::ptrdiff_t>(std::min(imin, other));
          ex.erase(ex.begin() + first, ex.begin() + first + 2);
        }
      }

      // Refine each extremum by golden section between its scan neighbours
      // (within its run).
      std::vector<double> next(static_cast<std::size_t>(n));
      ld emax = 0, emin = std::numeric_limits<ld>::infinity();
      for (std::size_t k = 0; k < ex.size(); ++k) {
        const Ext& x = ex[k];
        double a = scan[x.arg > x.lo ? x.arg - 1 : x.arg].first;
        double bb = scan[x.arg < x.hi ? x.arg + 1 : x.arg].first;
        double xbest = scan[x.arg].first;
        ld vbest = std::fabs(x.v);
        if (bb > a) {
          const auto g = [&](double xx) { return std::fabs(err_at(xx, f(xx))); };
          const double r = (std::sqrt(5.0) - 1) / 2;
          double x1 = bb - r * (bb - a), x2 = a + r * (bb - a);
          ld g1 = g(x1), g2 = g(x2);
          for (int i = 0; i < 60 && bb - a > 1e-15 * std::max(1.0, std::fabs(a)); ++i) {
            if (g1 > g2) {
              bb = x2;
              x2 = x1;
              g2 = g1;
              x1 = bb - r * (bb - a);
              g1 = g(x1);
            } else {
              a = x1;
              x1 = x2;
              g1 = g2;
              x2 = a + r * (bb - a);
              g2 = g(x2);
            }
          }
          const double xm = g1 > g2 ? x1 : x2;
          const ld vm = std::max(g1, g2);
          if (vm > vbest) {
            vbest = vm;
            xbest = xm;
          }
        }
        next[k] = xbest;
        emax = std::max(emax, vbest);
        emin = std::min(emin, vbest);
      }
      const bool conv = emax - emin <= kConvergedSpread * emax;
      consider(chebyshev_series_to_power(c, lo, hi), E, next, it, conv);
      if (conv) return true;
      // A reference that stopped moving will not improve.
      if (next == ref) return false;
      ref = std::move(next);
    }
    return false;
  };

  // Starts: the Chebyshev alternation points (extrema of T_{d+1}, end points
  // included); then, for symmetric problems where a symmetric reference
  // forces E = 0 (an even f with an even-sized symmetric reference), the
  // zeros of T_{d+2} warped asymmetrically one way and the other.
  for (const double warp : {0.0, 0.15, -0.15}) {
    std::vector<double> ref(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const ld t = warp == 0.0 ? -std::cos(std::numbers::pi_v<ld> * i / (n - 1))
                               : -std::cos(std::numbers::pi_v<ld> * (2 * i + 1) / (2.0L * n));
      ref[static_cast<std::size_t>(i)] = from_t(t + static_cast<ld>(warp) * (1 - t * t));
    }
    if (warp == 0.0) {
      ref.front() = lo;
      ref.back() = hi;
    }
    if (run(std::move(ref))) break;
  }
  best.iterations = total_iterations;
  return best;
}

std::vector<double> minimax_fit(const Func& f, double lo, double hi, int d, ErrorKind kind) {
  return remez(f, lo, hi, d, kind).a;
}

ErrorStats measure(const Func& f, const std::vector<double>& poly, double lo, double hi, int samples) {
  if (samples < 2) throw std::invalid_argument("measure: samples < 2");
  ErrorStats s{0.0, lo, 0.0, lo};
  for (int i = 0; i < samples; ++i) {
    const double x = i == samples - 1 ? hi : static_cast<double>(lo + (static_cast<ld>(hi) - lo) * i / (samples - 1));
    const double fx = f(x), px = eval_poly(poly, x);
    const double ae = std::fabs(px - fx);
    const double re = fx != 0.0 ? ae / std::fabs(fx) : (ae == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
    if (ae > s.max_abs) {
      s.max_abs = ae;
      s.at_abs = x;
    }
    if (re > s.max_rel) {
      s.max_rel = re;
      s.at_rel = x;
    }
  }
  return s;
}

} // namespace hwsim::approx
