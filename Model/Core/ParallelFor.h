/**
 * @brief   A minimal parallel for over [0, n) with std::thread (the colour-model core has no VTK,
 *          so no vtkSMPTools). Chunks are contiguous and fixed by n and the thread count, so the
 *          work each thread does, and any per-chunk partial sums, are deterministic.
 */
#ifndef ProxyParallelFor_h
#define ProxyParallelFor_h

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace proxyimages
{

/// Number of chunks ParallelFor uses for n items (at most the hardware threads, at least 1, and
/// no chunk smaller than `grain`).
inline int ParallelChunks(std::size_t n, std::size_t grain = 4096)
{
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t byGrain = std::max<std::size_t>(1, n / std::max<std::size_t>(1, grain));
  return static_cast<int>(std::min<std::size_t>(hw, byGrain));
}

/// Calls f(chunk, begin, end) for `chunks` contiguous chunks of [0, n), in parallel.
template <typename F>
void ParallelFor(std::size_t n, int chunks, F&& f)
{
  if (chunks <= 1 || n < 2)
  {
    f(0, std::size_t(0), n);
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(chunks - 1);
  for (int c = 1; c < chunks; ++c)
  {
    const std::size_t b = n * c / chunks, e = n * (c + 1) / chunks;
    threads.emplace_back([&f, c, b, e]() { f(c, b, e); });
  }
  f(0, std::size_t(0), n / chunks);
  for (auto& t : threads)
  {
    t.join();
  }
}

} // namespace proxyimages

#endif
