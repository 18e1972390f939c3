#pragma once
// The vectorised kernels of the foraging planners' scoring (issue 14.2): a bacterium's Gaussian
// costs against many discs at once, and the sines and cosines that place the bacteria. xsimd
// (Debian's libxsimd-dev) supplies the vector exp, sqrt and sincos. It is header-only, so the
// core library still links nothing (../shared/STYLE.md), and its functions are written once
// for every instruction set. Each instruction set has its own translation unit, compiled with
// its flags (gaussian_avx2.cpp with -mavx2); the dispatch picks the best one this CPU has at
// run time, so the one binary runs on any x86-64.
//
// The lanes are the points scored: each point's sum runs over the discs in their order on
// every instruction set, and no FMA is used, so a result has the same bits whichever set runs
// it, and a run the same bytes on any x86-64 (tests/planning/gaussian_kernel_test.cpp). That is
// why AVX-512 is not among them: xsimd's AVX-512 exp fuses its multiply-adds, which moves the
// last bit of some results.

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace forage::simd {

/// Circles as structure of arrays: centres and radii.
struct Discs {
  std::vector<double> x, y, r;
  void clear() {
    x.clear();
    y.clear();
    r.clear();
  }
  void add(double cx, double cy, double radius) {
    x.push_back(cx);
    y.push_back(cy);
    r.push_back(radius);
  }
  std::size_t size() const { return x.size(); }
};

/// The terms of a foraging cost at a point p: for each disc, h exp(-w d^2) with d the distance
/// from p to the disc, at least 0; none when d > 0 and d^2 > cutoff2. Then the goal's
/// -h_goal exp(-w_goal |p - goal|^2), if h_goal is not 0.
struct GaussianTerms {
  double h = 0.0, w = 0.0, cutoff2 = 0.0;
  double goal_x = 0.0, goal_y = 0.0, h_goal = 0.0, w_goal = 0.0;
};

/// The instruction sets this build can dispatch to.
enum class Isa { Sse2, Avx2 };

/// The best instruction set of this CPU among those built.
Isa best_isa();
std::string_view isa_name(Isa isa);
/// True when this CPU can run isa.
bool isa_available(Isa isa);

/// out[k] = the cost at (px[k], py[k]), for every k; the spans have one length.
void gaussian_costs(Isa isa, std::span<const double> px, std::span<const double> py, const Discs& discs,
                    const GaussianTerms& terms, std::span<double> out);
inline void gaussian_costs(std::span<const double> px, std::span<const double> py, const Discs& discs,
                           const GaussianTerms& terms, std::span<double> out) {
  gaussian_costs(best_isa(), px, py, discs, terms, out);
}

/// s[k] = sin(a[k]), c[k] = cos(a[k]).
void sincos(Isa isa, std::span<const double> a, std::span<double> s, std::span<double> c);
inline void sincos(std::span<const double> a, std::span<double> s, std::span<double> c) {
  sincos(best_isa(), a, s, c);
}

}  // namespace forage::simd
