#include "ColorModel.h"

#include "KMeans.h"
#include "ParallelFor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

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
  // ---- Validate and gather the visible pixels ---------------------------------------------
  const float tol = 1e-5f;
  std::vector<std::pair<int, std::size_t>> visible;
  for (std::size_t im = 0; im < images.size(); ++im)
  {
    const TrainingImage& t = images[im];
    if (!t.Attenuation || !t.Color || t.ColorStride < 3 || t.Pixels == 0)
    {
      return fail("training image " + std::to_string(im) + " is empty");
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
          return fail(os.str());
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
          return fail(os.str());
        }
        A += a[k];
      }
      if (A > 1.0 + 1e-3)
      {
        std::ostringstream os;
        os << "training image " << im << ", pixel " << p << ": attenuation sums to " << A << " > 1";
        return fail(os.str());
      }
      if (A > BackgroundOpacity)
      {
        visible.emplace_back(static_cast<int>(im), p);
      }
      else
      {
        ++rep.BackgroundPixels;
      }
    }
  }
  rep.TrainingPixels = static_cast<long long>(visible.size());
  if (visible.empty())
  {
    return fail("no visible training pixel (every attenuation is zero)");
  }
  const std::size_t n = visible.size();
  auto attOf = [&](std::size_t i) {
    return images[visible[i].first].Attenuation + visible[i].second * Ln;
  };
  auto colOf = [&](std::size_t i) {
    const TrainingImage& t = images[visible[i].first];
    return t.Color + visible[i].second * t.ColorStride;
  };

  // ---- k-means on a deterministic sample ----------------------------------------------------
  const auto tK = Clock::now();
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
    std::copy(attOf(sample[s]), attOf(sample[s]) + Ln, pts.begin() + s * Ln);
  }
  KMeans km;
  km.Seed = options.Seed;
  km.MaxIterations = std::max(1, options.MaxIterations);
  KMeans::Result res = km.Run(pts.data(), sample.size(), Ln, options.Clusters);
  rep.Iterations = res.Iterations;
  rep.Reseeded = res.Reseeded;
  rep.Dropped = res.Dropped;
  rep.KMeansSeconds = Since(tK);

  // ---- Assign every pixel; means; centred regression ---------------------------------------
  const auto tR = Clock::now();
  int Kc = res.K;
  NearestCentroid search;
  search.Build(res.Centroids.data(), Kc, Ln);
  std::vector<int> label(n);
  const int chunks = ParallelChunks(n);
  std::vector<std::vector<double>> pSumA(chunks), pSumC(chunks);
  std::vector<std::vector<long long>> pCount(chunks);
  ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
    pSumA[ch].assign(static_cast<std::size_t>(Kc) * Ln, 0.0);
    pSumC[ch].assign(static_cast<std::size_t>(Kc) * 3, 0.0);
    pCount[ch].assign(Kc, 0);
    for (std::size_t i = b; i < e; ++i)
    {
      const float* a = attOf(i);
      const float* c = colOf(i);
      const int l = search.Find(a);
      label[i] = l;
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
  std::vector<double> meanA(static_cast<std::size_t>(Kc) * Ln, 0.0), meanC(static_cast<std::size_t>(Kc) * 3, 0.0);
  std::vector<long long> count(Kc, 0);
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
  // Centred second moments: upper triangle of C (L x L) and X (L x 3) per cluster.
  const std::size_t cSize = static_cast<std::size_t>(Ln) * Ln, xSize = static_cast<std::size_t>(Ln) * 3;
  std::vector<std::vector<double>> pC(chunks), pX(chunks);
  ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
    pC[ch].assign(Kc * cSize, 0.0);
    pX[ch].assign(Kc * xSize, 0.0);
    std::vector<double> d(Ln);
    for (std::size_t i = b; i < e; ++i)
    {
      const int l = label[i];
      const float* a = attOf(i);
      const float* c = colOf(i);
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
  this->L = Ln;
  this->K = Kc;
  this->Data.assign(static_cast<std::size_t>(Kc) * this->Stride(), 0.0f);
  for (int l = 0; l < Kc; ++l)
  {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(Ln, Ln);
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(Ln, 3);
    for (int ch = 0; ch < chunks; ++ch)
    {
      const double* Cp = pC[ch].data() + l * cSize;
      const double* Xp = pX[ch].data() + l * xSize;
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
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(Ln, 3);
    if (count[l] > 1)
    {
      const double inv = 1.0 / count[l];
      for (int r = 0; r < Ln; ++r)
      {
        for (int s = r + 1; s < Ln; ++s)
        {
          C(s, r) = C(r, s);
        }
      }
      C *= inv;
      X *= inv;
      const double lambda = options.Ridge * C.trace() / Ln + 1e-10;
      C.diagonal().array() += lambda;
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(C);
      J = qr.solve(X);
      if (!J.allFinite())
      {
        J.setZero();
      }
    }
    float* row = this->Data.data() + static_cast<std::size_t>(l) * this->Stride();
    for (int k = 0; k < Ln; ++k)
    {
      row[k] = static_cast<float>(meanA[l * Ln + k]);
    }
    for (int r = 0; r < 3; ++r)
    {
      row[Ln + r] = static_cast<float>(meanC[l * 3 + r]);
      for (int k = 0; k < Ln; ++k)
      {
        row[Ln + 3 + r * Ln + k] = static_cast<float>(J(k, r));
      }
    }
  }
  this->BuildIndex();
  rep.Clusters = Kc;
  rep.ClusterSizes = count;
  rep.RegressionSeconds = Since(tR);
  rep.TotalSeconds = Since(tStart);
  return true;
}

void ColorModel::BuildIndex()
{
  std::vector<float> cent(static_cast<std::size_t>(this->K) * this->L);
  for (int k = 0; k < this->K; ++k)
  {
    std::copy(this->Centroid(k), this->Centroid(k) + this->L, cent.begin() + k * this->L);
  }
  this->Index.Build(cent.data(), this->K, this->L);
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
  float A = 0.0f;
  for (int k = 0; k < this->L; ++k)
  {
    A += ap[k];
  }
  if (clamped)
  {
    *clamped = false;
  }
  if (!(A > BackgroundOpacity) || this->K == 0)
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
    return;
  }
  const int l = pruned ? this->Index.Find(ap, nullptr, evaluations) : this->Index.FindByScan(ap);
  const float* a0 = this->Centroid(l);
  const float* c0 = this->Colour(l);
  const float* J = this->Jacobian(l);
  bool cl = false;
  for (int r = 0; r < 3; ++r)
  {
    float c = c0[r];
    const float* Jr = J + r * this->L;
    for (int k = 0; k < this->L; ++k)
    {
      c += Jr[k] * (ap[k] - a0[k]);
    }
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
  const AttenuationPropagation* propagation, float* rgba, PredictionStats* stats, bool pruned) const
{
  const auto t0 = Clock::now();
  const bool identity = !propagation || propagation->IsIdentity();
  const int chunks = ParallelChunks(n, 2048);
  std::vector<long long> bg(chunks, 0), cl(chunks, 0), ev(chunks, 0);
  ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
    std::vector<float> ap(this->L);
    for (std::size_t i = b; i < e; ++i)
    {
      const float* a = attenuation + i * this->L;
      if (!identity)
      {
        propagation->Propagate(a, ap.data());
        a = ap.data();
      }
      bool c = false;
      this->PredictPixel(a, rgba + 4 * i, &c, &ev[ch], pruned);
      if (rgba[4 * i + 3] == 0.0f)
      {
        ++bg[ch];
      }
      cl[ch] += c ? 1 : 0;
    }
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
