#include "NearestCentroid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace proxyimages
{

float NearestCentroid::Distance2(const float* a, const float* c, int stride)
{
#if defined(__SSE2__)
  __m128 acc = _mm_setzero_ps();
  for (int d = 0; d < stride; d += 4)
  {
    const __m128 e = _mm_sub_ps(_mm_loadu_ps(a + d), _mm_loadu_ps(c + d));
    acc = _mm_add_ps(acc, _mm_mul_ps(e, e));
  }
  alignas(16) float l[4];
  _mm_store_ps(l, acc);
#else
  float l[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  for (int d = 0; d < stride; d += 4)
  {
    for (int j = 0; j < 4; ++j)
    {
      const float e = a[d + j] - c[d + j];
      l[j] += e * e;
    }
  }
#endif
  return (l[0] + l[1]) + (l[2] + l[3]);
}

void NearestCentroid::Build(
  const float* centroids, int k, int dim, const std::vector<double>& weights)
{
  this->K = std::max(0, k);
  this->Dim = std::max(0, dim);
  this->Pad = PaddedSize(this->Dim);
  this->U.assign(this->Pad, 0.0f);
  this->Sorted.clear();
  this->Proj.clear();
  this->Original.clear();
  if (this->K == 0 || this->Dim == 0)
  {
    return;
  }
  // Principal axis of the (weighted) centroids by power iteration on their covariance.
  std::vector<double> mean(dim, 0.0);
  double wsum = 0.0;
  for (int c = 0; c < k; ++c)
  {
    const double w = weights.empty() ? 1.0 : std::max(0.0, weights[c]);
    wsum += w;
    for (int d = 0; d < dim; ++d)
    {
      mean[d] += w * centroids[c * dim + d];
    }
  }
  if (wsum <= 0.0)
  {
    wsum = 1.0;
  }
  for (double& m : mean)
  {
    m /= wsum;
  }
  std::vector<double> cov(static_cast<std::size_t>(dim) * dim, 0.0);
  for (int c = 0; c < k; ++c)
  {
    const double w = weights.empty() ? 1.0 : std::max(0.0, weights[c]);
    for (int i = 0; i < dim; ++i)
    {
      const double di = centroids[c * dim + i] - mean[i];
      for (int j = 0; j < dim; ++j)
      {
        cov[i * dim + j] += w * di * (centroids[c * dim + j] - mean[j]);
      }
    }
  }
  // Start from the all-ones direction (total opacity), which is near the principal axis of
  // attenuation distributions, so a handful of iterations suffice.
  std::vector<double> v(dim, 1.0 / std::sqrt(static_cast<double>(dim))), t(dim);
  for (int it = 0; it < 50; ++it)
  {
    double n2 = 0.0;
    for (int i = 0; i < dim; ++i)
    {
      double s = 0.0;
      for (int j = 0; j < dim; ++j)
      {
        s += cov[i * dim + j] * v[j];
      }
      t[i] = s;
      n2 += s * s;
    }
    if (!(n2 > 1e-300))
    {
      break; // all centroids equal: any axis works; keep the current one
    }
    const double inv = 1.0 / std::sqrt(n2);
    double change = 0.0;
    for (int i = 0; i < dim; ++i)
    {
      const double nv = t[i] * inv;
      change += std::fabs(nv - v[i]);
      v[i] = nv;
    }
    if (change < 1e-9)
    {
      break;
    }
  }
  for (int d = 0; d < dim; ++d)
  {
    this->U[d] = static_cast<float>(v[d]);
  }
  std::vector<float> proj(k);
  for (int c = 0; c < k; ++c)
  {
    float p = 0.0f;
    for (int d = 0; d < dim; ++d)
    {
      p += this->U[d] * centroids[c * dim + d];
    }
    proj[c] = p;
  }
  this->Original.resize(k);
  std::iota(this->Original.begin(), this->Original.end(), 0);
  std::stable_sort(this->Original.begin(), this->Original.end(),
    [&proj](int a, int b) { return proj[a] < proj[b]; });
  this->Sorted.assign(static_cast<std::size_t>(k) * this->Pad, 0.0f);
  this->Proj.resize(k);
  for (int s = 0; s < k; ++s)
  {
    const int c = this->Original[s];
    this->Proj[s] = proj[c];
    std::copy(centroids + c * dim, centroids + (c + 1) * dim,
      this->Sorted.begin() + static_cast<std::size_t>(s) * this->Pad);
  }
}

namespace
{
// A query copied into a zero-padded buffer (on the stack up to 64 intervals).
struct PaddedQuery
{
  float Small[64];
  std::vector<float> Large;
  const float* Data;
  PaddedQuery(const float* a, int dim, int pad)
  {
    float* q = Small;
    if (pad > 64)
    {
      Large.assign(pad, 0.0f);
      q = Large.data();
    }
    std::copy(a, a + dim, q);
    std::fill(q + dim, q + pad, 0.0f);
    Data = q;
  }
};
}

int NearestCentroid::Find(const float* a, float* dist2, long long* evaluations) const
{
  const PaddedQuery q(a, this->Dim, this->Pad);
  return this->FindPadded(q.Data, dist2, evaluations);
}

int NearestCentroid::FindByScan(const float* a, float* dist2) const
{
  const PaddedQuery q(a, this->Dim, this->Pad);
  return this->FindByScanPadded(q.Data, dist2);
}

int NearestCentroid::FindPadded(const float* a, float* dist2, long long* evaluations) const
{
  const int k = this->K, pad = this->Pad;
  if (k == 0)
  {
    return -1;
  }
  float ql[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  for (int d = 0; d < pad; d += 4)
  {
    for (int j = 0; j < 4; ++j)
    {
      ql[j] += this->U[d + j] * a[d + j];
    }
  }
  const float q = (ql[0] + ql[1]) + (ql[2] + ql[3]);
  // Rounding of the projections: the bound (q - p)^2 <= |a - c|^2 is exact in real numbers;
  // a small slack keeps the pruning from dropping a centroid that float rounding put at the
  // boundary.
  const float slack = 1e-6f;
  const float* proj = this->Proj.data();
  int hi = static_cast<int>(std::lower_bound(proj, proj + k, q) - proj);
  int lo = hi - 1;
  float best = std::numeric_limits<float>::infinity();
  int bestIndex = -1;
  long long evals = 0;
  auto consider = [&](int s) {
    ++evals;
    const float d2 = Distance2(a, this->Sorted.data() + static_cast<std::size_t>(s) * pad, pad);
    const int orig = this->Original[s];
    if (d2 < best || (d2 == best && orig < bestIndex))
    {
      best = d2;
      bestIndex = orig;
    }
  };
  while (lo >= 0 || hi < k)
  {
    bool progressed = false;
    if (hi < k)
    {
      const float g = proj[hi] - q;
      if (g * g <= best + slack)
      {
        consider(hi++);
        progressed = true;
      }
      else
      {
        hi = k;
      }
    }
    if (lo >= 0)
    {
      const float g = q - proj[lo];
      if (g * g <= best + slack)
      {
        consider(lo--);
        progressed = true;
      }
      else
      {
        lo = -1;
      }
    }
    if (!progressed)
    {
      break;
    }
  }
  if (dist2)
  {
    *dist2 = best;
  }
  if (evaluations)
  {
    *evaluations += evals;
  }
  return bestIndex;
}

int NearestCentroid::FindByScanPadded(const float* a, float* dist2) const
{
  float best = std::numeric_limits<float>::infinity();
  int bestIndex = -1;
  for (int s = 0; s < this->K; ++s)
  {
    const float d2 =
      Distance2(a, this->Sorted.data() + static_cast<std::size_t>(s) * this->Pad, this->Pad);
    const int orig = this->Original[s];
    if (d2 < best || (d2 == best && orig < bestIndex))
    {
      best = d2;
      bestIndex = orig;
    }
  }
  if (dist2)
  {
    *dist2 = best;
  }
  return bestIndex;
}

} // namespace proxyimages
