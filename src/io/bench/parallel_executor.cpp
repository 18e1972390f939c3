#include "forage/io/parallel_executor.hpp"

#include <algorithm>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

namespace forage::io {

namespace {

class TbbExecutor final : public Executor {
 public:
  explicit TbbExecutor(int threads)
      : arena_(threads > 0 ? threads : oneapi::tbb::task_arena::automatic) {}

  void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) override {
    arena_.execute([&] {
      // Grains of 16 robots: small enough to balance planning steps of uneven cost, large
      // enough that scheduling stays a small part of a tick. A fleet of a few dozen is split
      // finer, into about eight grains, since one robot's step may cost as much as the rest's.
      const std::size_t grain = std::clamp<std::size_t>(n / 8, 1, 16);
      oneapi::tbb::parallel_for(oneapi::tbb::blocked_range<std::size_t>(0, n, grain),
                                [&](const oneapi::tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
  }

 private:
  oneapi::tbb::task_arena arena_;
};

}  // namespace

std::unique_ptr<Executor> make_parallel_executor(int threads) { return std::make_unique<TbbExecutor>(threads); }

}  // namespace forage::io
