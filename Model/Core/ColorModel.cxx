#include "ColorModel.h"

#include "KMeans.h"
#include "NearestCentroid.h"
#include "ParallelFor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace proxyimages
{

namespace
{
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}

namespace
{
using Pixel = std::pair<int, std::size_t>; ///< (training image, pixel)

/// The visible training pixels and how to reach their attenuation and colour.
struct TrainingSet
{
  const std::vector<ColorModel::TrainingImage>& Images;
  int L;
  std::vector<Pixel> Visible;
  /// Residual form: c_i - B a_i per visible pixel (3 floats); empty: the colours themselves.
  std::vector<float> Residual;
  const float* Att(std::size_t i) const
  {
    return this->Images[this->Visible[i].first].Attenuation + this->Visible[i].second * this->L;
  }
  const float* Col(std::size_t i) const
  {
    if (!this->Residual.empty())
    {
      return this->Residual.data() + 3 * i;
    }
    const ColorModel::TrainingImage& t = this->Images[this->Visible[i].first];
    return t.Color + this->Visible[i].second * t.ColorStride;
  }
};

/// Residual form: r_i = c_i - B a_i for every visible pixel (B: 3L floats, interval-major RGB).
void ComputeResiduals(TrainingSet& set, const std::vector<float>& base)
{
  const int Ln = set.L;
  const std::size_t n = set.Visible.size();
  set.Residual.assign(3 * n, 0.0f);
  ParallelFor(n, ParallelChunks(n), [&](int, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
    {
      const ColorModel::TrainingImage& t = set.Images[set.Visible[i].first];
      const float* c = t.Color + set.Visible[i].second * t.ColorStride;
      const float* a = set.Att(i);
      for (int r = 0; r < 3; ++r)
      {
        double v = c[r];
        for (int k = 0; k < Ln; ++k)
        {
          v -= static_cast<double>(a[k]) * base[3 * k + r];
        }
        set.Residual[3 * i + r] = static_cast<float>(v);
      }
    }
  });
}

/// Validates one training image and appends its visible pixels; false with `error`.
bool GatherImage(std::size_t im, TrainingSet& set, long long& background, std::string& error)
{
  const float tol = 1e-5f;
  const ColorModel::TrainingImage& t = set.Images[im];
  const int Ln = set.L;
  if (!t.Attenuation || !t.Color || t.ColorStride < 3 || t.Pixels == 0)
  {
    error = "training image " + std::to_string(im) + " is empty";
    return false;
  }
  for (std::size_t p = 0; p < t.Pixels; ++p)
  {
    const float* c = t.Color + p * t.ColorStride;
    for (int ch = 0; ch < 3; ++ch)
    {
      if (!std::isfinite(c[ch]) || c[ch] < -tol || c[ch] > 1.0f + tol)
      {
        std::ostringstream os;
        os << "training image " << im << ", pixel " << p << ": colour channel " << ch << " is "
           << c[ch] << ", outside [0, 1] (the colours must be premultiplied linear RGBA in [0,1])";
        error = os.str();
        return false;
      }
    }
    const float* a = t.Attenuation + p * Ln;
    double A = 0.0;
    for (int k = 0; k < Ln; ++k)
    {
      if (!std::isfinite(a[k]) || a[k] < -tol || a[k] > 1.0f + tol)
      {
        std::ostringstream os;
        os << "training image " << im << ", pixel " << p << ": attenuation " << k << " is "
           << a[k] << ", outside [0, 1]";
        error = os.str();
        return false;
      }
      A += a[k];
    }
    if (A > 1.0 + 1e-3)
    {
      std::ostringstream os;
      os << "training image " << im << ", pixel " << p << ": attenuation sums to " << A << " > 1";
      error = os.str();
      return false;
    }
    if (A > ColorModel::BackgroundOpacity)
    {
      set.Visible.emplace_back(static_cast<int>(im), p);
    }
    else
    {
      ++background;
    }
  }
  return true;
}

/// k-means on a deterministic sample of the visible pixels.
KMeans::Result ClusterSample(const TrainingSet& set, const ColorModel::FitOptions& options)
{
  const int Ln = set.L;
  const std::size_t n = set.Visible.size();
  std::vector<std::size_t> sample(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    sample[i] = i;
  }
  if (options.SampleSize > 0 && n > options.SampleSize)
  {
    std::mt19937 rng(options.Seed ^ 0x9e3779b9u);
    // partial Fisher-Yates: the first SampleSize entries are a uniform sample
    for (std::size_t i = 0; i < options.SampleSize; ++i)
    {
      std::uniform_int_distribution<std::size_t> pick(i, n - 1);
      std::swap(sample[i], sample[pick(rng)]);
    }
    sample.resize(options.SampleSize);
    std::sort(sample.begin(), sample.end());
  }
  std::vector<float> pts(sample.size() * Ln);
  for (std::size_t s = 0; s < sample.size(); ++s)
  {
    std::copy(set.Att(sample[s]), set.Att(sample[s]) + Ln, pts.begin() + s * Ln);
  }
  KMeans km;
  km.Seed = options.Seed;
  km.MaxIterations = std::max(1, options.MaxIterations);
  return km.Run(pts.data(), sample.size(), Ln, options.Clusters);
}

/// Every pixel's cluster, the clusters' sizes and mean attenuation and colour.
struct ClusterMeans
{
  int K = 0;
  int Chunks = 1;
  std::vector<int> Label;
  std::vector<double> MeanA, MeanC;
  std::vector<long long> Count;
};

void AssignAndAverage(const TrainingSet& set, const KMeans::Result& res, ClusterMeans& cm)
{
  const int Ln = set.L;
  const std::size_t n = set.Visible.size();
  const int Kc = res.K;
  cm.K = Kc;
  NearestCentroid search;
  search.Build(res.Centroids.data(), Kc, Ln);
  cm.Label.assign(n, 0);
  const int chunks = ParallelChunks(n);
  cm.Chunks = chunks;
  std::vector<std::vector<double>> pSumA(chunks), pSumC(chunks);
  std::vector<std::vector<long long>> pCount(chunks);
  ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
    pSumA[ch].assign(static_cast<std::size_t>(Kc) * Ln, 0.0);
    pSumC[ch].assign(static_cast<std::size_t>(Kc) * 3, 0.0);
    pCount[ch].assign(Kc, 0);
    for (std::size_t i = b; i < e; ++i)
    {
      const float* a = set.Att(i);
      const float* c = set.Col(i);
      const int l = search.Find(a);
      cm.Label[i] = l;
      ++pCount[ch][l];
      for (int k = 0; k < Ln; ++k)
      {
        pSumA[ch][l * Ln + k] += a[k];
      }
      for (int r = 0; r < 3; ++r)
      {
        pSumC[ch][l * 3 + r] += c[r];
      }
    }
  });
  std::vector<double>& meanA = cm.MeanA;
  std::vector<double>& meanC = cm.MeanC;
  meanA.assign(static_cast<std::size_t>(Kc) * Ln, 0.0);
  meanC.assign(static_cast<std::size_t>(Kc) * 3, 0.0);
  std::vector<long long>& count = cm.Count;
  count.assign(Kc, 0);
  for (int ch = 0; ch < chunks; ++ch)
  {
    for (int l = 0; l < Kc; ++l)
    {
      count[l] += pCount[ch][l];
    }
    for (std::size_t j = 0; j < meanA.size(); ++j)
    {
      meanA[j] += pSumA[ch][j];
    }
    for (std::size_t j = 0; j < meanC.size(); ++j)
    {
      meanC[j] += pSumC[ch][j];
    }
  }
  for (int l = 0; l < Kc; ++l)
  {
    const double inv = count[l] > 0 ? 1.0 / count[l] : 0.0;
    for (int k = 0; k < Ln; ++k)
    {
      meanA[l * Ln + k] = count[l] > 0 ? meanA[l * Ln + k] * inv : res.Centroids[l * Ln + k];
    }
    for (int r = 0; r < 3; ++r)
    {
      meanC[l * 3 + r] *= inv;
    }
  }
}

/// Centred second moments per chunk: upper triangle of C (L x L) and X (L x 3) per cluster.
struct CentredMoments
{
  std::size_t CSize = 0, XSize = 0;
  std::vector<std::vector<double>> C, X;
};

void AccumulateMoments(const TrainingSet& set, const ClusterMeans& cm, CentredMoments& m)
{
  const int Ln = set.L;
  const int Kc = cm.K;
  const std::size_t n = set.Visible.size();
  const int chunks = cm.Chunks;
  const std::size_t cSize = static_cast<std::size_t>(Ln) * Ln, xSize = static_cast<std::size_t>(Ln) * 3;
  m.CSize = cSize;
  m.XSize = xSize;
  m.C.assign(chunks, std::vector<double>());
  m.X.assign(chunks, std::vector<double>());
  std::vector<std::vector<double>>& pC = m.C;
  std::vector<std::vector<double>>& pX = m.X;
  const std::vector<double>& meanA = cm.MeanA;
  const std::vector<double>& meanC = cm.MeanC;
  ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
    pC[ch].assign(Kc * cSize, 0.0);
    pX[ch].assign(Kc * xSize, 0.0);
    std::vector<double> d(Ln);
    for (std::size_t i = b; i < e; ++i)
    {
      const int l = cm.Label[i];
      const float* a = set.Att(i);
      const float* c = set.Col(i);
      for (int k = 0; k < Ln; ++k)
      {
        d[k] = a[k] - meanA[l * Ln + k];
      }
      double* C = pC[ch].data() + l * cSize;
      for (int r = 0; r < Ln; ++r)
      {
        const double dr = d[r];
        if (dr == 0.0)
        {
          continue;
        }
        double* row = C + r * Ln;
        for (int s = r; s < Ln; ++s)
        {
          row[s] += dr * d[s];
        }
      }
      double* X = pX[ch].data() + l * xSize;
      for (int ch3 = 0; ch3 < 3; ++ch3)
      {
        const double dc = c[ch3] - meanC[l * 3 + ch3];
        for (int k = 0; k < Ln; ++k)
        {
          X[k * 3 + ch3] += d[k] * dc;
        }
      }
    }
  });
}

/// Cluster l's covariance C (L x L, full) and cross-covariance X (L x 3), divided by its count.
void ClusterCovariance(int l, int Ln, const ClusterMeans& cm, const CentredMoments& m,
  Eigen::MatrixXd& C, Eigen::MatrixXd& X)
{
  C = Eigen::MatrixXd::Zero(Ln, Ln);
  X = Eigen::MatrixXd::Zero(Ln, 3);
  for (std::size_t ch = 0; ch < m.C.size(); ++ch)
  {
    const double* Cp = m.C[ch].data() + l * m.CSize;
    const double* Xp = m.X[ch].data() + l * m.XSize;
    for (int r = 0; r < Ln; ++r)
    {
      for (int s = r; s < Ln; ++s)
      {
        C(r, s) += Cp[r * Ln + s];
      }
      for (int c3 = 0; c3 < 3; ++c3)
      {
        X(r, c3) += Xp[r * 3 + c3];
      }
    }
  }
  for (int r = 0; r < Ln; ++r)
  {
    for (int s = r + 1; s < Ln; ++s)
    {
      C(s, r) = C(r, s);
    }
  }
  const long long count = cm.Count[l];
  if (count > 0)
  {
    C /= static_cast<double>(count);
    X /= static_cast<double>(count);
  }
}

/// The global fit a cluster is shrunk towards: its regularised covariance C_g + lambda_g I,
/// its slope G (L x 3) and the pseudo-pixel count n0 (0: no shrinkage).
struct ShrinkPrior
{
  Eigen::MatrixXd C;
  Eigen::MatrixXd J;
  double PseudoPixels = 0.0;
};

/// Cluster l's ridge-regularised (and, with a prior, shrunk) slope, solved with
/// ColPivHouseholderQR; packed with its means into `row` ([a_l, c_l, J_l row-major 3 x L]).
/// With a prior, a cluster of fewer than two pixels takes the global slope.
void SolveCluster(int l, int Ln, const ClusterMeans& cm, const CentredMoments& m, double ridge,
  const ShrinkPrior* prior, float* row)
{
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(Ln, 3);
  const long long count = cm.Count[l];
  const bool shrink = prior && prior->PseudoPixels > 0.0;
  if (shrink && count < 2)
  {
    J = prior->J;
  }
  else if (count > 1)
  {
    Eigen::MatrixXd C, X;
    ClusterCovariance(l, Ln, cm, m, C, X);
    const double lambda = ridge * C.trace() / Ln + 1e-10;
    C.diagonal().array() += lambda;
    if (shrink)
    {
      const double w = prior->PseudoPixels / static_cast<double>(count);
      C += w * prior->C;
      X += w * prior->C * prior->J;
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(C);
    J = qr.solve(X);
    if (!J.allFinite())
    {
      J = shrink ? prior->J : Eigen::MatrixXd::Zero(Ln, 3);
    }
  }
  for (int k = 0; k < Ln; ++k)
  {
    row[k] = static_cast<float>(cm.MeanA[l * Ln + k]);
  }
  for (int r = 0; r < 3; ++r)
  {
    row[Ln + r] = static_cast<float>(cm.MeanC[l * 3 + r]);
    for (int k = 0; k < Ln; ++k)
    {
      row[Ln + 3 + r * Ln + k] = static_cast<float>(J(k, r));
    }
  }
}

/// The global (K = 1) fit of the same form as the shrinkage prior, from the clusters' own
/// moments (no further pass over the pixels): with d_l = a_l - a_g, e_l = c_l - c_g,
/// C_g = sum_l n_l (C_l + d_l d_l^T) / N and X_g = sum_l n_l (X_l + d_l e_l^T) / N; its slope
/// solves (C_g + lambda_g I) G = X_g. n0 = shrinkage * N / K.
ShrinkPrior GlobalPrior(int Ln, const ClusterMeans& cm, const CentredMoments& m, double ridge,
  double shrinkage)
{
  ShrinkPrior prior;
  double N = 0.0;
  Eigen::VectorXd ag = Eigen::VectorXd::Zero(Ln);
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();
  for (int l = 0; l < cm.K; ++l)
  {
    const double n = static_cast<double>(cm.Count[l]);
    N += n;
    for (int k = 0; k < Ln; ++k)
    {
      ag(k) += n * cm.MeanA[l * Ln + k];
    }
    for (int r = 0; r < 3; ++r)
    {
      cg(r) += n * cm.MeanC[l * 3 + r];
    }
  }
  prior.C = Eigen::MatrixXd::Zero(Ln, Ln);
  prior.J = Eigen::MatrixXd::Zero(Ln, 3);
  if (!(N > 1.0))
  {
    return prior;
  }
  ag /= N;
  cg /= N;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(Ln, 3);
  for (int l = 0; l < cm.K; ++l)
  {
    const double n = static_cast<double>(cm.Count[l]);
    if (n <= 0.0)
    {
      continue;
    }
    Eigen::MatrixXd Cl, Xl;
    ClusterCovariance(l, Ln, cm, m, Cl, Xl);
    Eigen::VectorXd d(Ln);
    for (int k = 0; k < Ln; ++k)
    {
      d(k) = cm.MeanA[l * Ln + k] - ag(k);
    }
    Eigen::Vector3d e;
    for (int r = 0; r < 3; ++r)
    {
      e(r) = cm.MeanC[l * 3 + r] - cg(r);
    }
    prior.C += n * (Cl + d * d.transpose());
    X += n * (Xl + d * e.transpose());
  }
  prior.C /= N;
  X /= N;
  prior.C.diagonal().array() += ridge * prior.C.trace() / Ln + 1e-10;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(prior.C);
  prior.J = qr.solve(X);
  if (!prior.J.allFinite())
  {
    prior.J.setZero();
  }
  prior.PseudoPixels = shrinkage * N / std::max(1, cm.K);
  return prior;
}

/// Residual form, stored folded: c_k += B^T a_k (the cluster's mean colour), J_k += B^T.
void FoldBaseColors(int Ln, const std::vector<float>& base, float* row)
{
  for (int r = 0; r < 3; ++r)
  {
    double c = row[Ln + r];
    for (int k = 0; k < Ln; ++k)
    {
      c += static_cast<double>(row[k]) * base[3 * k + r];
      row[Ln + 3 + r * Ln + k] += base[3 * k + r];
    }
    row[Ln + r] = static_cast<float>(c);
  }
}
}

bool ColorModel::Fit(
  int nIntervals, const std::vector<TrainingImage>& images, const FitOptions& options, FitReport* report)
{
  FitReport local;
  FitReport& rep = report ? *report : local;
  rep = FitReport();
  rep.Requested = options.Clusters;
  const auto tStart = Clock::now();
  auto fail = [&rep](const std::string& m) {
    rep.Error = m;
    return false;
  };
  if (nIntervals < 1)
  {
    return fail("the attenuation needs at least one interval");
  }
  if (images.empty())
  {
    return fail("no training image");
  }
  if (options.Clusters < 1)
  {
    return fail("NumberOfClusters must be at least 1");
  }
  const int Ln = nIntervals;
  const bool residual = options.ModelForm == Form::Residual;
  if (residual && !options.BaseColors.empty() &&
    options.BaseColors.size() != static_cast<std::size_t>(3 * Ln))
  {
    return fail("the residual form needs 3L = " + std::to_string(3 * Ln) +
      " interval colours, got " + std::to_string(options.BaseColors.size()));
  }
  for (float v : options.BaseColors)
  {
    if (!std::isfinite(v))
    {
      return fail("an interval colour of the residual form is not finite");
    }
  }
  if (!(options.Shrinkage >= 0.0) || !std::isfinite(options.Shrinkage))
  {
    return fail("Shrinkage must be finite and >= 0");
  }
  // ---- Validate and gather the visible pixels ---------------------------------------------
  TrainingSet set{ images, Ln, {} };
  for (std::size_t im = 0; im < images.size(); ++im)
  {
    std::string error;
    if (!GatherImage(im, set, rep.BackgroundPixels, error))
    {
      return fail(error);
    }
  }
  rep.TrainingPixels = static_cast<long long>(set.Visible.size());
  if (set.Visible.empty())
  {
    return fail("no visible training pixel (every attenuation is zero)");
  }

  const std::vector<float> base = residual && !options.BaseColors.empty()
    ? options.BaseColors
    : std::vector<float>(static_cast<std::size_t>(3 * Ln), 0.0f);
  if (residual)
  {
    ComputeResiduals(set, base);
  }

  // ---- k-means on a deterministic sample ----------------------------------------------------
  const auto tK = Clock::now();
  KMeans::Result res = ClusterSample(set, options);
  rep.Iterations = res.Iterations;
  rep.Reseeded = res.Reseeded;
  rep.Dropped = res.Dropped;
  rep.KMeansSeconds = Since(tK);

  // ---- Assign every pixel; means; centred regression ---------------------------------------
  const auto tR = Clock::now();
  ClusterMeans cm;
  AssignAndAverage(set, res, cm);
  CentredMoments moments;
  AccumulateMoments(set, cm, moments);
  const int Kc = cm.K;
  this->L = Ln;
  this->K = Kc;
  this->Data.assign(static_cast<std::size_t>(Kc) * this->Stride(), 0.0f);
  ShrinkPrior prior;
  const bool shrink = residual && options.Shrinkage > 0.0;
  if (shrink)
  {
    prior = GlobalPrior(Ln, cm, moments, options.Ridge, options.Shrinkage);
  }
  for (int l = 0; l < Kc; ++l)
  {
    float* row = this->Data.data() + static_cast<std::size_t>(l) * this->Stride();
    SolveCluster(l, Ln, cm, moments, options.Ridge, shrink ? &prior : nullptr, row);
    if (residual)
    {
      FoldBaseColors(Ln, base, row);
    }
  }
  this->BuildIndex();
  rep.Clusters = Kc;
  rep.ClusterSizes = cm.Count;
  rep.RegressionSeconds = Since(tR);
  rep.TotalSeconds = Since(tStart);
  return true;
}

int ColorModel::ValidateClusters(int nIntervals, const std::vector<TrainingImage>& images,
  const FitOptions& options, const std::vector<int>& candidates, std::vector<double>* heldOutPSNR,
  FitReport* report)
{
  FitReport local;
  FitReport& rep = report ? *report : local;
  rep = FitReport();
  if (images.size() < 2)
  {
    rep.Error = "held-out validation of K needs at least two training images";
    return 0;
  }
  if (candidates.empty())
  {
    rep.Error = "no candidate K to validate";
    return 0;
  }
  std::vector<double> psnr(candidates.size(), 0.0);
  int best = 0;
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    FitOptions o = options;
    o.Clusters = candidates[c];
    double sse = 0.0;
    long long values = 0;
    for (std::size_t out = 0; out < images.size(); ++out)
    {
      std::vector<TrainingImage> rest;
      for (std::size_t i = 0; i < images.size(); ++i)
      {
        if (i != out)
        {
          rest.push_back(images[i]);
        }
      }
      ColorModel m;
      FitReport r;
      if (!m.Fit(nIntervals, rest, o, &r))
      {
        if (r.Error.find("no visible") != std::string::npos)
        {
          continue; // the others are all background: nothing to learn from, nothing to score
        }
        rep.Error = "validation fit (K = " + std::to_string(o.Clusters) + ", image " +
          std::to_string(out) + " held out): " + r.Error;
        return 0;
      }
      const TrainingImage& t = images[out];
      std::vector<float> rgba(4 * t.Pixels);
      m.Predict(t.Attenuation, t.Pixels, nullptr, rgba.data(), nullptr);
      for (std::size_t p = 0; p < t.Pixels; ++p)
      {
        for (int ch = 0; ch < 3; ++ch)
        {
          const double d = static_cast<double>(rgba[4 * p + ch]) - t.Color[p * t.ColorStride + ch];
          sse += d * d;
        }
      }
      values += 3 * static_cast<long long>(t.Pixels);
    }
    const double mse = values > 0 ? sse / static_cast<double>(values) : 0.0;
    psnr[c] = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : 200.0;
    if (psnr[c] > psnr[best] || (psnr[c] == psnr[best] && candidates[c] < candidates[best]))
    {
      best = static_cast<int>(c);
    }
  }
  if (heldOutPSNR)
  {
    *heldOutPSNR = psnr;
  }
  return candidates[best];
}

void ColorModel::BuildIndex()
{
  std::vector<float> cent(static_cast<std::size_t>(this->K) * this->L);
  for (int k = 0; k < this->K; ++k)
  {
    std::copy(this->Centroid(k), this->Centroid(k) + this->L, cent.begin() + k * this->L);
  }
  this->Index.Build(cent.data(), this->K, this->L);
  const int P = NearestCentroid::PaddedSize(this->L), FS = 4 * P + 4;
  this->Fast.assign(static_cast<std::size_t>(this->K) * FS, 0.0f);
  for (int k = 0; k < this->K; ++k)
  {
    float* f = this->Fast.data() + static_cast<std::size_t>(k) * FS;
    std::copy(this->Centroid(k), this->Centroid(k) + this->L, f);
    for (int r = 0; r < 3; ++r)
    {
      std::copy(this->Jacobian(k) + r * this->L, this->Jacobian(k) + (r + 1) * this->L,
        f + (r + 1) * P);
      f[4 * P + r] = this->Colour(k)[r];
    }
  }
}

bool ColorModel::SetPacked(int nIntervals, int nClusters, const std::vector<float>& data, std::string* error)
{
  auto fail = [error](const std::string& m) {
    if (error)
    {
      *error = m;
    }
    return false;
  };
  if (nIntervals < 1 || nClusters < 1)
  {
    return fail("a colour model needs L >= 1 and K >= 1");
  }
  if (data.size() != static_cast<std::size_t>(nClusters) * (4 * nIntervals + 3))
  {
    return fail("the packed colour model has " + std::to_string(data.size()) + " values, expected K (4L+3) = " +
      std::to_string(static_cast<long long>(nClusters) * (4 * nIntervals + 3)));
  }
  for (float v : data)
  {
    if (!std::isfinite(v))
    {
      return fail("the packed colour model holds a non-finite value");
    }
  }
  this->L = nIntervals;
  this->K = nClusters;
  this->Data = data;
  this->BuildIndex();
  return true;
}

void ColorModel::PredictPixel(
  const float* ap, float rgba[4], bool* clamped, long long* evaluations, bool pruned) const
{
  const int P = NearestCentroid::PaddedSize(this->L);
  float small[64];
  std::vector<float> large;
  float* q = small;
  if (P > 64)
  {
    large.resize(P);
    q = large.data();
  }
  float A = 0.0f;
  for (int k = 0; k < this->L; ++k)
  {
    q[k] = ap[k];
    A += ap[k];
  }
  std::fill(q + this->L, q + P, 0.0f);
  this->PredictPadded(q, A, rgba, clamped, evaluations, pruned);
}

void ColorModel::PredictPadded(const float* ap, float A, float rgba[4], bool* clamped,
  long long* evaluations, bool pruned) const
{
  if (clamped)
  {
    *clamped = false;
  }
  if (!(A > BackgroundOpacity) || this->K == 0)
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
    return;
  }
  const int l = pruned ? this->Index.FindPadded(ap, nullptr, evaluations)
                       : this->Index.FindByScanPadded(ap);
  const int P = this->Index.Stride();
  const float* f = this->Fast.data() + static_cast<std::size_t>(l) * (4 * P + 4);
  const float *a0 = f, *J0 = f + P, *J1 = f + 2 * P, *J2 = f + 3 * P, *c0 = f + 4 * P;
  // c_r = c_k,r + sum_j J_r,j (a'_j - a_k,j), accumulated in 4 lanes (as the GLSL pass does).
  float lanes[3][4];
#if defined(__SSE2__)
  __m128 r0 = _mm_setzero_ps(), r1 = _mm_setzero_ps(), r2 = _mm_setzero_ps();
  for (int d = 0; d < P; d += 4)
  {
    const __m128 e = _mm_sub_ps(_mm_loadu_ps(ap + d), _mm_loadu_ps(a0 + d));
    r0 = _mm_add_ps(r0, _mm_mul_ps(_mm_loadu_ps(J0 + d), e));
    r1 = _mm_add_ps(r1, _mm_mul_ps(_mm_loadu_ps(J1 + d), e));
    r2 = _mm_add_ps(r2, _mm_mul_ps(_mm_loadu_ps(J2 + d), e));
  }
  _mm_storeu_ps(lanes[0], r0);
  _mm_storeu_ps(lanes[1], r1);
  _mm_storeu_ps(lanes[2], r2);
#else
  for (auto& row : lanes)
  {
    row[0] = row[1] = row[2] = row[3] = 0.0f;
  }
  for (int d = 0; d < P; d += 4)
  {
    for (int j = 0; j < 4; ++j)
    {
      const float e = ap[d + j] - a0[d + j];
      lanes[0][j] += J0[d + j] * e;
      lanes[1][j] += J1[d + j] * e;
      lanes[2][j] += J2[d + j] * e;
    }
  }
#endif
  bool cl = false;
  for (int r = 0; r < 3; ++r)
  {
    float c = c0[r] + ((lanes[r][0] + lanes[r][1]) + (lanes[r][2] + lanes[r][3]));
    if (c < 0.0f || c > 1.0f || !std::isfinite(c))
    {
      cl = true;
      c = std::isfinite(c) ? std::min(1.0f, std::max(0.0f, c)) : 0.0f;
    }
    rgba[r] = c;
  }
  rgba[3] = std::min(1.0f, A);
  if (clamped)
  {
    *clamped = cl;
  }
}

void ColorModel::Predict(const float* attenuation, std::size_t n,
  const AttenuationPropagation* propagation, float* rgba, PredictionStats* stats, bool pruned,
  bool parallel) const
{
  const auto t0 = Clock::now();
  const bool identity = !propagation || propagation->IsIdentity();
  const int Ln = this->L;
  const int P = NearestCentroid::PaddedSize(Ln);
  // The mixed propagation (the default) inline in float: one log1p, one expm1 a pixel.
  const bool mixed = !identity && propagation->GetMethod() == PropagationMethod::Mixed &&
    propagation->Intervals() == Ln;
  std::vector<float> s(P, 0.0f);
  if (mixed)
  {
    for (int k = 0; k < Ln; ++k)
    {
      s[k] = static_cast<float>(propagation->ExtinctionRatios()[k]);
    }
  }
  const float maxTau = static_cast<float>(AttenuationPropagation::MaxOpticalDepth);
  const int chunks = parallel ? ParallelChunks(n, 2048) : 1;
  std::vector<long long> bg(chunks, 0), cl(chunks, 0), ev(chunks, 0);
  ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
    std::vector<float> ap(P, 0.0f);
    long long nbg = 0, ncl = 0, nev = 0;
    for (std::size_t i = b; i < e; ++i)
    {
      const float* a = attenuation + i * Ln;
      float* out = rgba + 4 * i;
      float A = 0.0f;
      if (identity)
      {
        for (int k = 0; k < Ln; ++k)
        {
          ap[k] = a[k];
          A += a[k];
        }
      }
      else
      {
        // A and S = sum s_k a_k in one pass (a_k >= 0 clamped into ap first).
        float A0 = 0.0f, S = 0.0f;
        for (int k = 0; k < Ln; ++k)
        {
          const float v = a[k] > 0.0f ? a[k] : 0.0f;
          ap[k] = v;
          A0 += v;
          S += s[k] * v;
        }
        if (!(A0 > 0.0f))
        {
          out[0] = out[1] = out[2] = out[3] = 0.0f;
          ++nbg;
          continue;
        }
        if (mixed)
        {
          const float tau = std::min(maxTau, -std::log1p(-std::min(A0, 1.0f)));
          const float f = S > 0.0f ? -std::expm1(-tau * S / A0) / S : 0.0f;
          for (int k = 0; k < Ln; ++k)
          {
            ap[k] = s[k] * ap[k] * f;
            A += ap[k];
          }
        }
        else
        {
          propagation->Propagate(a, ap.data());
          for (int k = 0; k < Ln; ++k)
          {
            A += ap[k];
          }
        }
      }
      bool c = false;
      this->PredictPadded(ap.data(), A, out, &c, &nev, pruned);
      nbg += out[3] == 0.0f ? 1 : 0;
      ncl += c ? 1 : 0;
    }
    bg[ch] = nbg;
    cl[ch] = ncl;
    ev[ch] = nev;
  });
  if (stats)
  {
    *stats = PredictionStats();
    stats->Pixels = static_cast<long long>(n);
    for (int ch = 0; ch < chunks; ++ch)
    {
      stats->Background += bg[ch];
      stats->Clamped += cl[ch];
      stats->DistanceEvaluations += ev[ch];
    }
    stats->Seconds = Since(t0);
  }
}

} // namespace proxyimages
