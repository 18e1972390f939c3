#pragma once
// Transparent huge pages for the few arrays a query reads at random: a world of 10^6 obstacles
// keeps about 130 MB of index and shapes, and with 4 KiB pages nearly every cold read of it also
// misses the TLB. Where the kernel offers huge pages on request (Linux, THP "madvise"), asking for
// them before the array is first written turns most of those page walks into hits. It changes no
// value and no order, only where the pages come from.

#include <cstddef>
#include <vector>

namespace forage::detail {

/// Asks that the whole pages of [p, p + bytes) be backed by huge pages when first touched. A
/// hint only: a no-op off Linux, for arrays under a few huge pages, or where the kernel says no.
void advise_huge_pages(const void* p, std::size_t bytes);

/// Gives v room for n elements, when it has less, and asks for huge pages for the fresh
/// allocation before any of it is written (reserve() does not touch it), so that filling it
/// faults them in. With room enough already, nothing: an array rebuilt in place each tick asks
/// once.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace forage::detail
