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
 * Forms (FitOptions::ModelForm). Paper (the core's default): the above, eq. 8-9 fitted from
 * scratch. Residual (Color Model's default):
 * the same least squares on the residual r_i = c_i - B a_i, with B (L x RGB) the colours of the
 * intervals (FitOptions::BaseColors, the colour map at each interval's centre): the model is a
 * correction to the model-free interval-colour rebuild sum_k a_k B_k, and whatever the training
 * set cannot determine (directions without variance, the ridge) falls back to that physics
 * instead of to a zero slope. Shrinkage: each cluster's slope is pulled towards the global
 * (K = 1) fit G of the same form, as if n0 = Shrinkage * N / K pseudo-pixels of the global
 * covariance C_g followed it:  (C_k + lambda_k I + w_k (C_g + lambda_g I)) J_k^T =
 * X_k + w_k (C_g + lambda_g I) G^T,  w_k = n0 / n_k. Small clusters (narrow data that would
 * extrapolate wildly on unseen maps) shrink most; Shrinkage 0 is the unshrunk fit.
 * The residual model is stored folded, c_k = mean colour and J_k + B^T, so prediction (CPU and
 * the GLSL pass) evaluates the same packed form for both.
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

  enum class Form
  {
    Paper = 0,    ///< eq. 8-9 from scratch (the paper's model)
    Residual = 1, ///< a correction to the interval-colour rebuild, shrunk towards the global fit
  };

  struct FitOptions
  {
    int Clusters = 24;
    std::uint32_t Seed = 1;
    int MaxIterations = 30;
    std::size_t SampleSize = 65536;
    double Ridge = 1e-4;
    /// The core's default is the paper's form (Color Model's default is Residual).
    Form ModelForm = Form::Paper;
    /// Residual form: 3L floats, RGB of each interval (interval-major); empty means zeros.
    std::vector<float> BaseColors;
    /// Pseudo-pixels of the global fit per cluster, as a fraction of the mean cluster size N/K
    /// (Residual form only; 0: no shrinkage).
    double Shrinkage = 0.2;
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

  /// Held-out validation of K: for each candidate, the model is fitted on all training images
  /// but one and predicts the one left out (its attenuation as given, no propagation), for each
  /// image in turn; `heldOutPSNR` gets the PSNR (peak 1, RGB, over all pixels of the held-out
  /// images together) per candidate. Returns the candidate with the highest PSNR (ties: the
  /// smaller K), or 0 with report->Error on bad input (fewer than two images, or a fit failed).
  static int ValidateClusters(int L, const std::vector<TrainingImage>& images,
    const FitOptions& options, const std::vector<int>& candidates,
    std::vector<double>* heldOutPSNR, FitReport* report);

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
