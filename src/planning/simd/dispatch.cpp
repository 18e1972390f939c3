// Which instruction set runs the kernels: the best this CPU has, asked once (xsimd's cpuid).
#include <cassert>

#include "kernels.hpp"

namespace forage::simd {

bool isa_available(Isa isa) {
  static const auto have = xsimd::available_architectures();
  switch (isa) {
    case Isa::Avx2: return have.avx2 != 0;
    case Isa::Sse2: return have.sse2 != 0;
  }
  return false;
}

Isa best_isa() {
  static const Isa best = isa_available(Isa::Avx2) ? Isa::Avx2 : Isa::Sse2;
  return best;
}

std::string_view isa_name(Isa isa) {
  switch (isa) {
    case Isa::Avx2: return "avx2";
    case Isa::Sse2: return "sse2";
  }
  return "?";
}

void gaussian_costs(Isa isa, std::span<const double> px, std::span<const double> py, const Discs& discs,
                    const GaussianTerms& terms, std::span<double> out) {
  assert(px.size() == py.size() && px.size() == out.size());
  if (isa == Isa::Avx2) {
    GaussianKernel{}(xsimd::avx2{}, px.data(), py.data(), px.size(), discs, terms, out.data());
  } else {
    GaussianKernel{}(xsimd::sse2{}, px.data(), py.data(), px.size(), discs, terms, out.data());
  }
}

void sincos(Isa isa, std::span<const double> a, std::span<double> s, std::span<double> c) {
  assert(a.size() == s.size() && a.size() == c.size());
  if (isa == Isa::Avx2) {
    SinCosKernel{}(xsimd::avx2{}, a.data(), a.size(), s.data(), c.data());
  } else {
    SinCosKernel{}(xsimd::sse2{}, a.data(), a.size(), s.data(), c.data());
  }
}

}  // namespace forage::simd
