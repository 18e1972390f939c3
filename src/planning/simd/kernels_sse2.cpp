// The kernels for SSE2: this file alone is compiled with that instruction set's flags.
#include "kernels.hpp"

namespace forage::simd {

template void GaussianKernel::operator()<xsimd::sse2>(xsimd::sse2, const double*, const double*, std::size_t,
                                                       const Discs&, const GaussianTerms&, double*) const;
template void SinCosKernel::operator()<xsimd::sse2>(xsimd::sse2, const double*, std::size_t, double*, double*) const;

}  // namespace forage::simd
