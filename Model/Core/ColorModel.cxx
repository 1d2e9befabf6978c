#include "ColorModel.h"

#include "KMeans.h"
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
