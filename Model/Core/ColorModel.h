/**
 * @class   ColorModel
 * @brief   The cluster colour model of paper section 6.2: k-means clusters of attenuation
 *          distributions, each with a centroid colour and a 3xL Jacobian, c = c_k + J_k (a - a_k)
 *          (eq. 8-9); and its prediction under a new opacity map (section 6.3). Plain C++.
 *
 * Fit. Training pixels are (attenuation a in R^L, premultiplied colour c in R^3) pairs from one
 * or more training images. Background pixels (sum a <= BackgroundOpacity) are left out: their
 * colour is exactly 0 and prediction gives them 0. k-means (KMeans, k-means++ with a fixed
 * seed) runs on at most `SampleSize` of the remaining pixels, drawn deterministically; every
 * training pixel is then assigned to its nearest centroid, the centroids and colours become
 * the means of their pixels, and each J_k solves the ridge-regularised least squares
 *     min_J  sum_i |c_i - c_k - J (a_i - a_k)|^2 + n_k lambda_k |J|^2,
 *     lambda_k = Ridge * trace(C_k) / L + 1e-10,
 * with C_k the cluster's covariance of a. The normal equations (C_k + lambda_k I) J^T = X_k
 * (X_k the cross-covariance with c) are solved with Eigen's rank-revealing
 * ColPivHouseholderQR. The ridge keeps rank-deficient clusters (one repeated vector, fewer
 * pixels than L, intervals that are always zero) finite: directions with no variance get a
 * zero slope. Accumulation is centred (two passes) in double precision.
 *
 * Storage: (4L+3) floats per cluster, [a_k (L), c_k (RGB), J_k row-major (3 x L)].
 */
#ifndef ProxyColorModel_h
#define ProxyColorModel_h

#include "AttenuationPropagation.h"
#include "NearestCentroid.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace proxyimages
{

class ColorModel
{
public:
  /// One training image: `pixels` attenuation vectors of L floats and colours with a stride of
  /// `colorStride` floats (4 for the Reference RGBA array; RGB is used).
  struct TrainingImage
  {
    const float* Attenuation = nullptr;
    const float* Color = nullptr;
    int ColorStride = 4;
    std::size_t Pixels = 0;
  };

  struct FitOptions
  {
    int Clusters = 24;
    std::uint32_t Seed = 1;
    int MaxIterations = 30;
    std::size_t SampleSize = 65536;
    double Ridge = 1e-4;
  };

  struct FitReport
  {
    int Requested = 0, Clusters = 0, Iterations = 0, Reseeded = 0, Dropped = 0;
    long long TrainingPixels = 0, BackgroundPixels = 0;
    double KMeansSeconds = 0.0, RegressionSeconds = 0.0, TotalSeconds = 0.0;
    std::vector<long long> ClusterSizes; ///< training pixels per cluster
    std::string Error;
  };

  struct PredictionStats
  {
    long long Pixels = 0, Background = 0, Clamped = 0;
    long long DistanceEvaluations = 0;
    double Seconds = 0.0;
    double ClampedFraction() const
    {
      return this->Pixels > this->Background
        ? static_cast<double>(this->Clamped) / static_cast<double>(this->Pixels - this->Background)
        : 0.0;
    }
  };

  /// Pixels whose total attenuation is at most this are background.
  static constexpr float BackgroundOpacity = 1e-6f;

  /// Fits the model; false (with report->Error) on bad input: no image, L < 1, a NaN or
  /// out-of-[0,1] colour or attenuation, or no visible pixel.
  bool Fit(int L, const std::vector<TrainingImage>& images, const FitOptions& options,
    FitReport* report);

  /// Predicts premultiplied RGBA (4 floats a pixel) for n pixels whose attenuation under the
  /// generating map is `attenuation` (L floats each): a' = propagation(a), k = nearest centroid
  /// of a', c = c_k + J_k (a' - a_k), alpha = sum a'. Colours are clamped to [0, 1] and the
  /// clamped pixels counted. `propagation` may be null (a' = a).
  /// `parallel` false runs on the calling thread (a caller that spreads row blocks over its
  /// own threads, e.g. vtkSMPTools in Predict Colors); true splits [0, n) over std::threads.
  void Predict(const float* attenuation, std::size_t n, const AttenuationPropagation* propagation,
    float* rgba, PredictionStats* stats, bool pruned = true, bool parallel = true) const;

  /// One pixel (the executable specification of the GLSL pass; no clamping count).
  void PredictPixel(const float* aPrime, float rgba[4], bool* clamped = nullptr,
    long long* evaluations = nullptr, bool pruned = true) const;

  int Intervals() const { return this->L; }
  int Clusters() const { return this->K; }
  const float* Centroid(int k) const { return this->Data.data() + k * this->Stride(); }
  const float* Colour(int k) const { return this->Centroid(k) + this->L; }
  const float* Jacobian(int k) const { return this->Colour(k) + 3; }
  int Stride() const { return 4 * this->L + 3; }

  /// The packed model, K rows of 4L+3 floats.
  const std::vector<float>& Packed() const { return this->Data; }
  /// Sets a packed model; false (with `error`) when sizes disagree or a value is not finite.
  bool SetPacked(int L, int K, const std::vector<float>& data, std::string* error = nullptr);

  const NearestCentroid& Search() const { return this->Index; }

private:
  void BuildIndex();
  /// PredictPixel on a zero-padded a' (Search().Stride() floats) whose sum is A.
  void PredictPadded(const float* ap, float A, float rgba[4], bool* clamped,
    long long* evaluations, bool pruned) const;
  int L = 0, K = 0;
  std::vector<float> Data;
  NearestCentroid Index;
  /// Prediction layout, per cluster 4P+4 floats (P = L padded to a multiple of 4, zeros in the
  /// padding): a_k, J_k rows R, G, B, then c_k RGB and 0. Contiguous for 4-lane loops.
  std::vector<float> Fast;
};

} // namespace proxyimages

#endif
