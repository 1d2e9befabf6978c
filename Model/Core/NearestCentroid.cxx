#include "NearestCentroid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace proxyimages
{

void NearestCentroid::Build(
  const float* centroids, int k, int dim, const std::vector<double>& weights)
{
  this->K = std::max(0, k);
  this->Dim = std::max(0, dim);
  this->U.assign(this->Dim, 0.0f);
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
  this->Sorted.resize(static_cast<std::size_t>(k) * dim);
  this->Proj.resize(k);
  for (int s = 0; s < k; ++s)
  {
    const int c = this->Original[s];
    this->Proj[s] = proj[c];
    std::copy(centroids + c * dim, centroids + (c + 1) * dim, this->Sorted.begin() + s * dim);
  }
}

int NearestCentroid::Find(const float* a, float* dist2, long long* evaluations) const
{
  const int k = this->K, dim = this->Dim;
  if (k == 0)
  {
    return -1;
  }
  float q = 0.0f;
  for (int d = 0; d < dim; ++d)
  {
    q += this->U[d] * a[d];
  }
  // Rounding of the projections: the bound (q - p)^2 <= |a - c|^2 is exact in real numbers;
  // a small slack keeps the pruning from dropping a centroid that float rounding put at the
  // boundary.
  const float slack = 1e-6f;
  int hi = static_cast<int>(std::lower_bound(this->Proj.begin(), this->Proj.end(), q) - this->Proj.begin());
  int lo = hi - 1;
  float best = std::numeric_limits<float>::infinity();
  int bestIndex = -1;
  long long evals = 0;
  auto consider = [&](int s) {
    ++evals;
    const float* c = this->Sorted.data() + static_cast<std::size_t>(s) * dim;
    float d2 = 0.0f;
    for (int d = 0; d < dim; ++d)
    {
      const float e = a[d] - c[d];
      d2 += e * e;
      if (d2 > best)
      {
        return;
      }
    }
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
      const float g = this->Proj[hi] - q;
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
      const float g = q - this->Proj[lo];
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

int NearestCentroid::FindByScan(const float* a, float* dist2) const
{
  float best = std::numeric_limits<float>::infinity();
  int bestIndex = -1;
  for (int s = 0; s < this->K; ++s)
  {
    const float* c = this->Sorted.data() + static_cast<std::size_t>(s) * this->Dim;
    float d2 = 0.0f;
    for (int d = 0; d < this->Dim; ++d)
    {
      const float e = a[d] - c[d];
      d2 += e * e;
    }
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
