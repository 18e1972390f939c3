#pragma once
// The kernels' bodies, one template for every instruction set (gaussian.hpp). Included only by
// the translation units that instantiate them, each compiled for its own instruction set.

#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <array>

#include "gaussian.hpp"

namespace forage::simd {

struct GaussianKernel {
  template <class Arch>
  void operator()(Arch, const double* px, const double* py, std::size_t n, const Discs& discs, const GaussianTerms& t,
                  double* out) const;
};

struct SinCosKernel {
  template <class Arch>
  void operator()(Arch, const double* a, std::size_t n, double* s, double* c) const;
};

template <class Arch>
void GaussianKernel::operator()(Arch, const double* px, const double* py, std::size_t n, const Discs& discs,
                                const GaussianTerms& t, double* out) const {
  using B = xsimd::batch<double, Arch>;
  constexpr std::size_t L = B::size;
  const std::size_t m = discs.size();
  const double* dx = discs.x.data();
  const double* dy = discs.y.data();
  const double* dr = discs.r.data();
  const B zero(0.0), h(t.h), w(t.w), cutoff2(t.cutoff2);
  auto lanes = [&](B x, B y) {
    B sum = zero;
    for (std::size_t i = 0; i < m; ++i) {
      const B ex = x - B(dx[i]);
      const B ey = y - B(dy[i]);
      const B d = xsimd::sqrt(ex * ex + ey * ey) - B(dr[i]);
      const B dc = xsimd::max(d, zero);
      const auto far = (d > zero) & (d * d > cutoff2);
      sum += xsimd::select(far, zero, h * xsimd::exp(-(w * dc) * dc));
    }
    if (t.h_goal != 0.0) {
      const B gx = x - B(t.goal_x);
      const B gy = y - B(t.goal_y);
      sum = sum - B(t.h_goal) * xsimd::exp(-B(t.w_goal) * (gx * gx + gy * gy));
    }
    return sum;
  };
  std::size_t k = 0;
  for (; k + L <= n; k += L) lanes(B::load_unaligned(px + k), B::load_unaligned(py + k)).store_unaligned(out + k);
  if (k < n) {
    // The last, partial batch: the lanes past the end repeat the last point.
    alignas(64) std::array<double, L> x{}, y{}, r{};
    for (std::size_t j = 0; j < L; ++j) {
      x[j] = px[std::min(k + j, n - 1)];
      y[j] = py[std::min(k + j, n - 1)];
    }
    lanes(B::load_unaligned(x.data()), B::load_unaligned(y.data())).store_unaligned(r.data());
    std::copy(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(n - k), out + k);
  }
}

template <class Arch>
void SinCosKernel::operator()(Arch, const double* a, std::size_t n, double* s, double* c) const {
  using B = xsimd::batch<double, Arch>;
  constexpr std::size_t L = B::size;
  std::size_t k = 0;
  for (; k + L <= n; k += L) {
    const auto [sv, cv] = xsimd::sincos(B::load_unaligned(a + k));
    sv.store_unaligned(s + k);
    cv.store_unaligned(c + k);
  }
  if (k < n) {
    alignas(64) std::array<double, L> x{}, sv{}, cv{};
    for (std::size_t j = 0; j < L; ++j) x[j] = a[std::min(k + j, n - 1)];
    const auto [bs, bc] = xsimd::sincos(B::load_unaligned(x.data()));
    bs.store_unaligned(sv.data());
    bc.store_unaligned(cv.data());
    std::copy(sv.begin(), sv.begin() + static_cast<std::ptrdiff_t>(n - k), s + k);
    std::copy(cv.begin(), cv.begin() + static_cast<std::ptrdiff_t>(n - k), c + k);
  }
}

// Each instruction set's instantiation lives in its own translation unit.
extern template void GaussianKernel::operator()<xsimd::sse2>(xsimd::sse2, const double*, const double*, std::size_t,
                                                             const Discs&, const GaussianTerms&, double*) const;
extern template void GaussianKernel::operator()<xsimd::avx2>(xsimd::avx2, const double*, const double*, std::size_t,
                                                             const Discs&, const GaussianTerms&, double*) const;
extern template void SinCosKernel::operator()<xsimd::sse2>(xsimd::sse2, const double*, std::size_t, double*,
                                                           double*) const;
extern template void SinCosKernel::operator()<xsimd::avx2>(xsimd::avx2, const double*, std::size_t, double*,
                                                           double*) const;

}  // namespace forage::simd
