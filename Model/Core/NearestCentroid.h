/**
 * @class   NearestCentroid
 * @brief   Exact nearest-centroid search (squared Euclidean distance) that gets cheaper than a
 *          full scan as K grows.
 *
 * The centroids are projected on one unit direction u (their principal axis) and sorted by
 * the projection p_k = u . c_k. For a query a with q = u . a, |q - p_k| <= |a - c_k| (Cauchy-
 * Schwarz), so the search starts at the centroid whose projection is nearest to q, walks
 * outwards on both sides and stops a side as soon as (q - p_k)^2 is not below the best squared
 * distance found. Each distance is also abandoned once its partial sum passes the best. The
 * answer equals a full scan's (ties go to the lower original index); `Evaluations` counts the
 * centroids whose distance was started, so the benchmark can show the saving.
 */
#ifndef ProxyNearestCentroid_h
#define ProxyNearestCentroid_h

#include <vector>

namespace proxyimages
{

class NearestCentroid
{
public:
  /// `centroids` holds k rows of `dim` floats. The principal axis is found from the centroids
  /// weighted by `weights` (k values, or empty for equal weights).
  void Build(const float* centroids, int k, int dim, const std::vector<double>& weights = {});

  int Count() const { return this->K; }
  int Dimension() const { return this->Dim; }

  /// Index of the nearest centroid of `a` (dim floats); `dist2` gets the squared distance.
  /// `evaluations` (optional) is increased by the number of distances started.
  int Find(const float* a, float* dist2 = nullptr, long long* evaluations = nullptr) const;

  /// The same by a full scan (reference for tests and the benchmark).
  int FindByScan(const float* a, float* dist2 = nullptr) const;

  const std::vector<float>& Axis() const { return this->U; }

private:
  int K = 0, Dim = 0;
  std::vector<float> U;        ///< the unit projection axis
  std::vector<float> Sorted;   ///< centroids in projection order, k x dim
  std::vector<float> Proj;     ///< their projections, ascending
  std::vector<int> Original;   ///< original index of each sorted centroid
};

} // namespace proxyimages

#endif
