// The software normalisation methods of the thesis as plain, optimised C++
// on a CPU (single precision, as a renderer would run them), for the speed
// claims C3, C4, C6, C7 and C11: `bench/cpu_bench.cpp` times them with Google
// Benchmark and `hwsim claims` with a short loop of its own, on the same code.
//
// Every kernel fills the m unit normals of one span, pixel i at t = i/(m − 1)
// (ends included, docs/THESIS.md §5.6), from the span's unit end normals. Header
// only and inline, so a caller's loop over spans sees the whole kernel.
//
// The kernels whose pixels are independent read the span into locals before
// their loop: `out` is a V3* and the span a const SpanIn&, so otherwise the
// compiler must assume a store to out[i] may change the span, reloads N_a
// and m after every pixel and gives up vectorising. That cost fell on some
// kernels and not others — read through the reference, lerp_rsqrt ran
// scalar at 43 instructions a pixel (callgrind) and lost to lerp_sqrt; from
// locals it runs four pixels at a time, 27 instructions a pixel, 1.7× faster
// on the Fig. 4.9 triangle. (Fields, not a copy of the struct: a struct
// copied through the stack and read back in other widths stalls store
// forwarding once a span, 15 % on the teapot's five-pixel spans.) std::sqrt
// stays scalar whatever the loop: without -fno-math-errno the compiler keeps
// a call to sqrtf for a negative argument, to set errno, so it cannot use
// sqrtps. Forward differences cannot be vectorised either: each pixel's
// normal is the previous one plus W, one float add's latency a pixel, where
// direct evaluation's pixels are independent and go four at a time.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace hwsim::cpu {

struct V3 {
  float x = 0, y = 0, z = 0;
};

inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// One span: unit end normals and the pixel count (m ≥ 2).
struct SpanIn {
  V3 na, nb;
  int m = 2;
};

/// The thesis's printed polynomials (docs/THESIS.md §3.1, §3.2).
inline float inv_sqrt_2pz_thesis2(float z) { return (0.014f * z - 0.119f) * z + 0.681f; }
inline float h_thesis3(float r) { return ((-0.059f * r + 0.193f) * r - 0.341f) * r + 0.707f; }
/// A second-order h(r) (the thesis's is illegible): the minimax-absolute fit
/// of blocks/numerics/approx.cpp, to the digits it reports.
inline float h_minimax2(float r) { return (0.10706366f * r - 0.310336969f) * r + 0.705190045f; }

/// The classic fast reciprocal square root: a bit-level seed and one
/// Newton–Raphson step (relative error ≤ 1.8·10⁻³).
inline float rsqrt_fast(float x) {
  const std::uint32_t i = 0x5f375a86u - (std::bit_cast<std::uint32_t>(x) >> 1);
  const float y = std::bit_cast<float>(i);
  return y * (1.5f - 0.5f * x * y * y);
}

// ---------------------------------------------------- per-pixel normalisation

/// The conventional way: v = N_a + t(N_b − N_a) interpolated linearly, then
/// `unit(v)`. v is formed from t, not accumulated, so the compiler can
/// vectorise the loop: the best plain C++ baseline.
template <class Unit> inline void lerp_then(const SpanIn& s, V3* out, Unit unit) {
  const V3 na = s.na, nb = s.nb;
  const int m = s.m;
  const float dt = 1.0f / static_cast<float>(m - 1);
  const V3 d = nb - na;
  for (int i = 0; i < m; ++i) out[i] = unit(na + d * (static_cast<float>(i) * dt));
}

/// v/|v| with std::sqrt and a division.
inline void lerp_sqrt(const SpanIn& s, V3* out) {
  lerp_then(s, out, [](const V3& v) {
    const float len = std::sqrt(dot(v, v));
    return V3{v.x / len, v.y / len, v.z / len};
  });
}

/// The same with the fast reciprocal square root.
inline void lerp_rsqrt(const SpanIn& s, V3* out) {
  lerp_then(s, out, [](const V3& v) { return v * rsqrt_fast(dot(v, v)); });
}

// ----------------------------------------------------------- binary bisection

/// Binary angle division (§2.1) for a span with m − 1 = 2^K: level by level
/// the midpoint of each pair is (a + b)·y, y = 1/sqrt(2 + z) by the thesis's
/// second-order polynomial, z = 2cos of the pair's angle; every pair of a
/// level spans the same angle, so one y per level, and the next level's
/// z' = sqrt(2 + z) = (2 + z)·y. The first halving of a pair wider than 45°
/// (z < √2, outside the polynomial's domain) takes one exact 1/sqrt.
inline void bisect(const SpanIn& s, V3* out) {
  const int last = s.m - 1;
  out[0] = s.na;
  out[last] = s.nb;
  float z = 2.0f * dot(s.na, s.nb);
  for (int stride = last / 2; stride >= 1; stride /= 2) {
    const float y = z >= 1.41421356f ? inv_sqrt_2pz_thesis2(z) : 1.0f / std::sqrt(2.0f + z);
    for (int i = stride; i < last; i += 2 * stride) out[i] = (out[i - stride] + out[i + stride]) * y;
    z = (2.0f + z) * y;
  }
}

// ------------------------------------------------------ quadratic interpolation

/// The span's G, P, Q (§2.2) with the centre normal h(r)·(N_l + N_p).
struct Quadratic {
  V3 g, p, q;
};
inline Quadratic quadratic_setup(const SpanIn& s) {
  const V3 sum = s.na + s.nb;
  const V3 nc = sum * h_thesis3(dot(s.na, s.nb));
  const V3 g = sum * 2.0f - nc * 4.0f;
  return {g, (s.nb - s.na) - g, s.na};
}

/// Direct evaluation N = (G t + P) t + Q per pixel (Horner, Fig. 2.9b's form).
inline void quad_direct(const SpanIn& s, V3* out) {
  const Quadratic c = quadratic_setup(s);
  const int m = s.m;
  const float dt = 1.0f / static_cast<float>(m - 1);
  for (int i = 0; i < m; ++i) {
    const float t = static_cast<float>(i) * dt;
    out[i] = (c.g * t + c.p) * t + c.q;
  }
}

/// Forward differences (the thesis's iterative algorithm, Fig. 2.10):
/// N += W, W += 2GΔt², W_0 = Δt(GΔt + P) — additions only per pixel.
inline void quad_fwd(const SpanIn& s, V3* out) {
  const Quadratic c = quadratic_setup(s);
  const int m = s.m;
  const float dt = 1.0f / static_cast<float>(m - 1);
  V3 w = (c.g * dt + c.p) * dt;
  const V3 d = c.g * (2.0f * dt * dt);
  V3 n = c.q;
  for (int i = 0; i < m; ++i) {
    out[i] = n;
    n = n + w;
    w = w + d;
  }
}

// ---------------------------------------------------- spherical-angular recurrence

/// N(t+1) = 2cos θ·N(t) − N(t−1), θ = φ/(m − 1) (§3.3): per span an acos,
/// a cos and two sines for N(1); per pixel three multiply–subtracts.
inline void angular(const SpanIn& s, V3* out) {
  const float c = std::fmin(1.0f, std::fmax(-1.0f, dot(s.na, s.nb)));
  const float phi = std::acos(c);
  const float theta = phi / static_cast<float>(s.m - 1);
  const float sphi = std::sin(phi);
  out[0] = s.na;
  // N(1) on the great circle; almost parallel ends: the chord point.
  out[1] = sphi > 1e-6f ? (s.na * std::sin(phi - theta) + s.nb * std::sin(theta)) * (1.0f / sphi)
                        : s.na + (s.nb - s.na) * (1.0f / static_cast<float>(s.m - 1));
  const float c2 = 2.0f * std::cos(theta);
  for (int i = 2; i < s.m; ++i) out[i] = out[i - 1] * c2 - out[i - 2];
}

// ------------------------------------------------------------- centre normal

/// N_c = (N_l + N_p)/|N_l + N_p| the conventional way.
inline V3 centre_sqrt(V3 a, V3 b) {
  const V3 s = a + b;
  return s * (1.0f / std::sqrt(dot(s, s)));
}
/// N_c = h(N_l·N_p)·(N_l + N_p) with a second-order h (C4).
inline V3 centre_poly(V3 a, V3 b) { return (a + b) * h_minimax2(dot(a, b)); }

} // namespace hwsim::cpu
