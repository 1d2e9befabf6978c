/**
 * @class   NearestCentroid
 * @brief   Exact nearest-centroid search (squared Euclidean distance) that gets cheaper than a
 *          full scan as K grows.
 *
 * The centroids are projected on one unit direction u (their principal axis) and sorted by
 * the projection p_k = u . c_k. For a query a with q = u . a, |q - p_k| <= |a - c_k| (Cauchy-
 * Schwarz), so the search starts at the centroid whose projection is nearest to q, walks
 * outwards on both sides and stops a side as soon as (q - p_k)^2 is not below the best squared
 * distance found. The answer equals a full scan's (ties go to the lower original index);
 * `Evaluations` counts the centroids whose distance was computed, so the benchmark can show the
 * saving.
 *
 * Layout for speed: the sorted centroids are stored contiguously with a row stride padded to a
 * multiple of 4 floats (zeros in the padding), and a distance is accumulated in 4 lanes (SSE
 * where available, the same arithmetic in plain C++ otherwise), lane sums added as
 * (l0 + l1) + (l2 + l3). Find and FindByScan use the same distance, so they agree exactly, and
 * the GLSL prediction pass accumulates in the same order (vec4 lanes).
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

  /// Find for a query already padded to Stride() floats (zeros past Dimension()); no copy.
  int FindPadded(const float* a, float* dist2 = nullptr, long long* evaluations = nullptr) const;
  int FindByScanPadded(const float* a, float* dist2 = nullptr) const;

  /// Row stride of the padded layout: Dimension() rounded up to a multiple of 4.
  int Stride() const { return this->Pad; }
  static int PaddedSize(int dim) { return (dim + 3) / 4 * 4; }
  /// Squared distance of two padded rows of `stride` floats, 4 lanes (see the class notes).
  static float Distance2(const float* a, const float* c, int stride);

  const std::vector<float>& Axis() const { return this->U; }

private:
  int K = 0, Dim = 0, Pad = 0;
  std::vector<float> U;        ///< the unit projection axis (padded with zeros)
  std::vector<float> Sorted;   ///< centroids in projection order, k x Pad (zero padding)
  std::vector<float> Proj;     ///< their projections, ascending
  std::vector<int> Original;   ///< original index of each sorted centroid
};

} // namespace proxyimages

#endif
