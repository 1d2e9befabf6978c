/**
 * @class   KMeans
 * @brief   Deterministic k-means (Lloyd) with k-means++ seeding. Plain C++, no VTK.
 *
 * k-means++ draws each new seed with probability proportional to the squared distance to the
 * nearest seed so far, from a std::mt19937 seeded with `Seed`, so a given input and seed give
 * the same centroids on every machine. When fewer than K distinct points exist (all remaining
 * squared distances are 0), seeding stops: the result has fewer clusters, never duplicates.
 * A cluster that becomes empty during the iterations is re-seeded at the point farthest from
 * its centroid; if every point coincides with a centroid it is dropped. No centroid is ever
 * NaN. Assignment uses NearestCentroid (exact, pruned) and runs in parallel.
 */
#ifndef ProxyKMeans_h
#define ProxyKMeans_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace proxyimages
{

class KMeans
{
public:
  struct Result
  {
    int K = 0;                     ///< clusters found (<= requested)
    std::vector<float> Centroids;  ///< K x dim
    std::vector<long long> Counts; ///< points per cluster in the last assignment
    int Iterations = 0;
    int Reseeded = 0;              ///< empty clusters re-seeded
    int Dropped = 0;               ///< clusters dropped (no distinct point left)
  };

  int MaxIterations = 30;
  /// Stop when fewer than this fraction of the points change cluster.
  double Tolerance = 1e-4;
  std::uint32_t Seed = 1;
  /// Optional starting centroids (k x dim) used instead of k-means++ (tests; warm starts).
  std::vector<float> InitialCentroids;

  /// Clusters n points of `dim` floats (row-major).
  Result Run(const float* points, std::size_t n, int dim, int k) const;
};

} // namespace proxyimages

#endif
