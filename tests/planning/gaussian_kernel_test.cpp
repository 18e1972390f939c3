// Issue 14.2: the vector kernels of the foraging cost give what the scalar formulas give, to
// the last few bits, and the same bits on every instruction set the build dispatches to.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "forage/planning/bfo.hpp"
#include "simd/gaussian.hpp"

namespace forage {
namespace {

using simd::Isa;

struct Case {
  std::vector<double> x, y;
  simd::Discs discs;
  simd::GaussianTerms terms;
};

/// Points round a robot among discs, some points inside discs, some discs past the cut-off.
Case random_case(std::uint64_t seed, std::size_t points, std::size_t discs) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> at(-20.0, 20.0), radius(0.1, 3.0);
  Case c;
  for (std::size_t k = 0; k < points; ++k) {
    c.x.push_back(at(rng));
    c.y.push_back(at(rng));
  }
  for (std::size_t i = 0; i < discs; ++i) c.discs.add(at(rng), at(rng), radius(rng));
  c.terms = {.h = 1.0, .w = 0.25, .cutoff2 = 69.0 / 0.25, .goal_x = 100.0, .goal_y = -40.0, .h_goal = 5.0, .w_goal = 1e-4};
  return c;
}

/// The cost as bfo_cost computes it, term by term.
double scalar_cost(const Case& c, std::size_t k) {
  double j = 0.0;
  for (std::size_t i = 0; i < c.discs.size(); ++i) {
    const double d = std::hypot(c.x[k] - c.discs.x[i], c.y[k] - c.discs.y[i]) - c.discs.r[i];
    if (d > 0.0 && d * d > c.terms.cutoff2) continue;
    j += bfo_obstacle_cost(d, c.terms.h, c.terms.w);
  }
  const double gx = c.x[k] - c.terms.goal_x, gy = c.y[k] - c.terms.goal_y;
  return j - c.terms.h_goal * std::exp(-c.terms.w_goal * (gx * gx + gy * gy));
}

std::vector<Isa> built_isas() {
  std::vector<Isa> out{Isa::Sse2};
  if (simd::isa_available(Isa::Avx2)) out.push_back(Isa::Avx2);
  return out;
}

TEST(GaussianKernel, EqualsTheScalarCostToTheLastBits) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    // Lengths that leave partial batches, and no discs at all.
    const Case c = random_case(seed, 97 + seed % 5, seed % 7 == 0 ? 0 : 3 * seed);
    for (const Isa isa : built_isas()) {
      std::vector<double> out(c.x.size(), std::nan(""));
      simd::gaussian_costs(isa, c.x, c.y, c.discs, c.terms, out);
      for (std::size_t k = 0; k < c.x.size(); ++k) {
        const double want = scalar_cost(c, k);
        EXPECT_NEAR(out[k], want, 1e-13 * (1.0 + std::abs(want))) << simd::isa_name(isa) << " seed " << seed << " k " << k;
      }
    }
  }
}

TEST(GaussianKernel, GivesTheSameBitsOnEveryInstructionSet) {
  if (built_isas().size() < 2) GTEST_SKIP() << "this CPU has one instruction set of those built";
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Case c = random_case(seed, 101, 2 * seed);
    std::vector<double> base(c.x.size()), s0(c.x.size()), c0(c.x.size());
    simd::gaussian_costs(Isa::Sse2, c.x, c.y, c.discs, c.terms, base);
    simd::sincos(Isa::Sse2, c.x, s0, c0);
    for (const Isa isa : built_isas()) {
      std::vector<double> out(c.x.size()), s1(c.x.size()), c1(c.x.size());
      simd::gaussian_costs(isa, c.x, c.y, c.discs, c.terms, out);
      simd::sincos(isa, c.x, s1, c1);
      for (std::size_t k = 0; k < out.size(); ++k) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k]), std::bit_cast<std::uint64_t>(base[k]))
            << simd::isa_name(isa) << " seed " << seed << " k " << k;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(s1[k]), std::bit_cast<std::uint64_t>(s0[k])) << simd::isa_name(isa);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(c1[k]), std::bit_cast<std::uint64_t>(c0[k])) << simd::isa_name(isa);
      }
    }
  }
}

TEST(GaussianKernel, SinCosEqualsTheLibrarysToAnUlpOrTwo) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::vector<double> a(203);
  for (double& x : a) x = angle(rng);
  a[0] = 0.0;
  a[1] = M_PI / 2;
  for (const Isa isa : built_isas()) {
    std::vector<double> s(a.size()), c(a.size());
    simd::sincos(isa, a, s, c);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(s[k], std::sin(a[k]), 4e-16) << simd::isa_name(isa) << " " << a[k];
      EXPECT_NEAR(c[k], std::cos(a[k]), 4e-16) << simd::isa_name(isa) << " " << a[k];
    }
  }
}

}  // namespace
}  // namespace forage
