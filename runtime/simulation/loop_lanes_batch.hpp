// One instruction set's loop lanes (loop_lanes.hpp): the arithmetic written once over a value type
// V, a double or xsimd::batch<double, Arch>. Included by loop_lanes.cpp (V = double, the fallback)
// and loop_lanes_<set>.cpp, each compiled for its set without fused multiply–adds.
#pragma once

#include "etalon/runtime/simulation/loop_lanes.hpp"

#include <xsimd/xsimd.hpp>

#include <cmath>
#include <limits>

// GCC 12 flags the undefined pass-through operand of AVX-512's masked square root
// (_mm512_undefined_pd in avx512fintrin.h) as maybe uninitialized: silenced for this header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace etalon::lanes {

template <class V>
struct Lane;

template <>
struct Lane<double> {
  static constexpr std::size_t W = 1;
  static double load(const double* p) { return *p; }
  static void store(double* p, double v) { *p = v; }
  static double mask(bool m) { return m ? 1.0 : 0.0; }
  static double choose(bool m, double a, double b) { return m ? a : b; }
  static double root(double v) { return std::sqrt(v); }
  static double magnitude(double v) { return std::fabs(v); }
};

template <class Arch>
struct Lane<xsimd::batch<double, Arch>> {
  using V = xsimd::batch<double, Arch>;
  using M = xsimd::batch_bool<double, Arch>;
  static constexpr std::size_t W = V::size;
  static V load(const double* p) { return V::load_unaligned(p); }
  static void store(double* p, const V& v) { v.store_unaligned(p); }
  static V mask(const M& m) { return xsimd::select(m, V(1.0), V(0.0)); }
  static V choose(const M& m, const V& a, const V& b) { return xsimd::select(m, a, b); }
  static V root(const V& v) { return xsimd::sqrt(v); }
  static V magnitude(const V& v) { return xsimd::abs(v); }
};

template <class V>
struct LoopLanes {
  using L = Lane<V>;
  static constexpr std::size_t W = L::W;
  static_assert(loop_lanes % W == 0, "a pass is whole registers");

  // Eigen's squaredNorm of a quaternion's coefficients (x, y, z, w): (x² + z²) + (y² + w²).
  static V squared_norm(const V& w, const V& x, const V& y, const V& z) { return (x * x + z * z) + (y * y + w * w); }

  static void normalize(std::size_t n, const double (*x)[loop_lanes], double (*lambda)[loop_lanes], double* finite) {
    for (std::size_t l = 0; l < n; l += W) {
      V sum(0.0);
      for (std::size_t i = 0; i < 9; ++i) {
        const V v = L::load(x[i] + l);
        sum = sum + v * v;
      }
      L::store(finite + l, L::mask(sum <= V(std::numeric_limits<double>::max())));
      const V w = L::load(x[0] + l), a = L::load(x[1] + l), b = L::load(x[2] + l), c = L::load(x[3] + l);
      const V z = squared_norm(w, a, b, c);
      // normalized(): n / √z when z > 0, else n itself.
      const auto positive = z > V(0.0);
      const V r = L::root(z);
      L::store(lambda[0] + l, L::choose(positive, w / r, w));
      L::store(lambda[1] + l, L::choose(positive, a / r, a));
      L::store(lambda[2] + l, L::choose(positive, b / r, b));
      L::store(lambda[3] + l, L::choose(positive, c / r, c));
    }
  }

  static void inputs(std::size_t n, const LaneFront& f, double (*in)[loop_lanes], double* ok) {
    const V unit_slack(f.unit_slack), big(std::numeric_limits<double>::max());
    for (std::size_t l = 0; l < n; l += W) {
      V q[4], p[4];
      for (std::size_t i = 0; i < 4; ++i) q[i] = L::load(f.lambda[i] + l), p[i] = L::load(f.program[i] + l);
      const V qq = squared_norm(q[0], q[1], q[2], q[3]), pp = squared_norm(p[0], p[1], p[2], p[3]);
      V sum(0.0);  // ω_X, ω_Z°, ε_Z°, the states and M: finite
      for (std::size_t i = 4; i < 9; ++i) {
        const V v = L::load(f.x[i] + l);
        sum = sum + v * v;
      }
      for (std::size_t i = 4; i < 10; ++i) {
        const V v = L::load(f.program[i] + l);
        sum = sum + v * v;
      }
      for (std::size_t i = 0; i < 3; ++i) {
        const V v = L::load(f.M[i] + l);
        sum = sum + v * v;
      }
      auto good = (sum <= big) & (L::magnitude(qq - V(1.0)) <= unit_slack) & (L::magnitude(pp - V(1.0)) <= unit_slack);
      if (f.regular) good = good & (L::load(f.x[7] + l) > V(0.0));
      if (f.singular) {
        // ν0 = λ°·λ near the margin is left to the scalar check (its sum may round otherwise).
        const V nu0 = (p[1] * q[1] + p[3] * q[3]) + (p[2] * q[2] + p[0] * q[0]);
        good = good & (L::magnitude(nu0) >= L::load(f.margin + l) + V(1e-12));
      }
      L::store(ok + l, L::mask(good));
      // Law's inputs(): the quaternions by one Newton step of 1/√(q·q), n = 1.5 − 0.5 q·q.
      const V nq = V(1.5) - V(0.5) * qq, np = V(1.5) - V(0.5) * pp;
      for (std::size_t i = 0; i < 4; ++i) L::store(in[i] + l, q[i] * nq);
      for (std::size_t i = 0; i < 3; ++i) L::store(in[4 + i] + l, L::load(f.x[4 + i] + l));
      for (std::size_t i = 0; i < 4; ++i) L::store(in[7 + i] + l, p[i] * np);
      for (std::size_t i = 0; i < 6; ++i) L::store(in[11 + i] + l, L::load(f.program[4 + i] + l));
      for (std::size_t i = 0; i < 6; ++i) L::store(in[17 + i] + l, L::load(f.J[i] + l));
      for (std::size_t i = 0; i < 3; ++i) L::store(in[23 + i] + l, L::load(f.M[i] + l));
    }
  }

  // Eigen's 3×3 by 3-vector product (column-major m): rows 0 and 1 as (a + b) + c, row 2 as
  // a + (b + c), a, b, c the row's three products.
  static void product(const V* m, const V* v, V* out) {
    for (std::size_t i = 0; i < 2; ++i) out[i] = (m[i] * v[0] + m[3 + i] * v[1]) + m[6 + i] * v[2];
    out[2] = m[2] * v[0] + (m[5] * v[1] + m[8] * v[2]);
  }

  static void rates(std::size_t n, const LaneBack& b, double (*xdot)[loop_lanes], double* ok) {
    const V big(std::numeric_limits<double>::max());
    for (std::size_t l = 0; l < n; l += W) {
      V sum(0.0);
      for (std::size_t i = 0; i < 8; ++i) {
        const V v = L::load(b.out[i] + l);
        sum = sum + v * v;
      }
      L::store(ok + l, L::mask(sum <= big));
      const V aw = L::load(b.x[0] + l), ax = L::load(b.x[1] + l), ay = L::load(b.x[2] + l), az = L::load(b.x[3] + l);
      const V w[3] = {L::load(b.x[4] + l), L::load(b.x[5] + l), L::load(b.x[6] + l)};
      // (5.1): ½ λ∘(0, ω_X) as Eigen's SSE quaternion product forms it (b = (ω, 0)).
      const V bx = w[0], by = w[1], bz = w[2], bw(0.0);
      const V rx = (aw * bx + ay * bz) - (az * by - ax * bw);
      const V ry = (aw * by + ay * bw) + (az * bx - ax * bz);
      const V rz = (aw * bz - ay * bx) + (az * bw + ax * by);
      const V rw = (aw * bw - ay * by) - (az * bz + ax * bx);
      L::store(xdot[0] + l, V(0.5) * rw);
      L::store(xdot[1] + l, V(0.5) * rx);
      L::store(xdot[2] + l, V(0.5) * ry);
      L::store(xdot[3] + l, V(0.5) * rz);
      // Euler's equations: ω̇ = J⁻¹ ((U + M) − ω × J ω).
      V J[9], Ji[9], Jw[3], rhs[3], wd[3];
      for (std::size_t i = 0; i < 9; ++i) J[i] = L::load(b.J[i] + l), Ji[i] = L::load(b.J_inverse[i] + l);
      product(J, w, Jw);
      const V g[3] = {w[1] * Jw[2] - w[2] * Jw[1], w[2] * Jw[0] - w[0] * Jw[2], w[0] * Jw[1] - w[1] * Jw[0]};
      for (std::size_t i = 0; i < 3; ++i) rhs[i] = (L::load(b.torque[i] + l) + L::load(b.M_plant[i] + l)) - g[i];
      product(Ji, rhs, wd);
      for (std::size_t i = 0; i < 3; ++i) L::store(xdot[4 + i] + l, wd[i]);
      L::store(xdot[7] + l, b.regular ? L::load(b.out[6] + l) : V(0.0));
      L::store(xdot[8] + l, b.regular ? L::load(b.out[7] + l) : V(0.0));
    }
  }

  static void combine(std::size_t n, const double (*x)[loop_lanes], const double* dt, const double* coef,
                      std::size_t count, const double (*const* k)[loop_lanes], double (*y)[loop_lanes]) {
    for (std::size_t l = 0; l < n; l += W) {
      const V h = L::load(dt + l);
      V alpha[13];
      for (std::size_t m = 0; m < count; ++m) alpha[m] = V(coef[m]) * h;
      for (std::size_t i = 0; i < 9; ++i) {
        V sum = x ? V(1.0) * L::load(x[i] + l) : alpha[0] * L::load(k[0][i] + l);
        for (std::size_t m = x ? 0 : 1; m < count; ++m) sum = sum + alpha[m] * L::load(k[m][i] + l);
        L::store(y[i] + l, sum);
      }
    }
  }

  static constexpr LoopLaneFunctions functions{&normalize, &inputs, &rates, &combine};
};

}  // namespace etalon::lanes

#pragma GCC diagnostic pop
