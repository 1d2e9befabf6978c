#include "KMeans.h"

#include "NearestCentroid.h"
#include "ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace proxyimages
{

namespace
{
float Dist2(const float* a, const float* b, int dim)
{
  float d2 = 0.0f;
  for (int d = 0; d < dim; ++d)
  {
    const float e = a[d] - b[d];
    d2 += e * e;
  }
  return d2;
}
}

KMeans::Result KMeans::Run(const float* points, std::size_t n, int dim, int k) const
{
  Result r;
  if (n == 0 || dim <= 0 || k <= 0)
  {
    return r;
  }
  std::mt19937 rng(this->Seed);
  // ---- k-means++ seeding -------------------------------------------------------------------
  std::vector<float> c;
  c.reserve(static_cast<std::size_t>(k) * dim);
  std::vector<double> d2(n);
  {
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    const std::size_t first = pick(rng);
    c.insert(c.end(), points + first * dim, points + (first + 1) * dim);
  }
  const int chunks = ParallelChunks(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    d2[i] = Dist2(points + i * dim, c.data(), dim);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (this->InitialCentroids.size() == static_cast<std::size_t>(k) * dim)
  {
    c = this->InitialCentroids;
  }
  while (static_cast<int>(c.size() / dim) < k)
  {
    double total = 0.0;
    for (double v : d2)
    {
      total += v;
    }
    if (!(total > 0.0))
    {
      break; // fewer distinct points than clusters
    }
    double target = unit(rng) * total;
    std::size_t chosen = n - 1;
    for (std::size_t i = 0; i < n; ++i)
    {
      target -= d2[i];
      if (target < 0.0 && d2[i] > 0.0)
      {
        chosen = i;
        break;
      }
    }
    if (!(d2[chosen] > 0.0))
    {
      // rounding at the end of the sum: take the last point with a positive distance
      for (std::size_t i = n; i-- > 0;)
      {
        if (d2[i] > 0.0)
        {
          chosen = i;
          break;
        }
      }
    }
    const float* p = points + chosen * dim;
    c.insert(c.end(), p, p + dim);
    const float* nc = c.data() + c.size() - dim;
    ParallelFor(n, chunks, [&](int, std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i)
      {
        d2[i] = std::min(d2[i], static_cast<double>(Dist2(points + i * dim, nc, dim)));
      }
    });
  }
  int K = static_cast<int>(c.size() / dim);

  // ---- Lloyd iterations --------------------------------------------------------------------
  std::vector<int> label(n, -1);
  std::vector<float> dist(n, 0.0f);
  std::vector<double> sums;
  std::vector<long long> counts;
  for (int it = 0; it < this->MaxIterations; ++it)
  {
    NearestCentroid nc;
    nc.Build(c.data(), K, dim);
    std::vector<long long> changed(chunks, 0);
    std::vector<std::vector<double>> partSums(chunks, std::vector<double>(static_cast<std::size_t>(K) * dim, 0.0));
    std::vector<std::vector<long long>> partCounts(chunks, std::vector<long long>(K, 0));
    ParallelFor(n, chunks, [&](int ch, std::size_t b, std::size_t e) {
      auto& s = partSums[ch];
      auto& cnt = partCounts[ch];
      for (std::size_t i = b; i < e; ++i)
      {
        const float* p = points + i * dim;
        const int l = nc.Find(p, &dist[i]);
        if (l != label[i])
        {
          ++changed[ch];
          label[i] = l;
        }
        ++cnt[l];
        double* si = s.data() + static_cast<std::size_t>(l) * dim;
        for (int d = 0; d < dim; ++d)
        {
          si[d] += p[d];
        }
      }
    });
    sums.assign(static_cast<std::size_t>(K) * dim, 0.0);
    counts.assign(K, 0);
    long long nChanged = 0;
    for (int ch = 0; ch < chunks; ++ch)
    {
      nChanged += changed[ch];
      for (std::size_t j = 0; j < sums.size(); ++j)
      {
        sums[j] += partSums[ch][j];
      }
      for (int l = 0; l < K; ++l)
      {
        counts[l] += partCounts[ch][l];
      }
    }
    r.Iterations = it + 1;
    // Update; re-seed empty clusters at the points farthest from their centroids.
    std::vector<int> empty;
    for (int l = 0; l < K; ++l)
    {
      if (counts[l] == 0)
      {
        empty.push_back(l);
        continue;
      }
      for (int d = 0; d < dim; ++d)
      {
        c[l * dim + d] = static_cast<float>(sums[l * dim + d] / counts[l]);
      }
    }
    std::vector<int> drop;
    for (int l : empty)
    {
      std::size_t far = 0;
      float best = -1.0f;
      for (std::size_t i = 0; i < n; ++i)
      {
        if (dist[i] > best)
        {
          best = dist[i];
          far = i;
        }
      }
      if (best > 0.0f)
      {
        std::copy(points + far * dim, points + (far + 1) * dim, c.begin() + l * dim);
        dist[far] = 0.0f; // the next empty cluster takes another point
        label[far] = -1;
        ++r.Reseeded;
      }
      else
      {
        drop.push_back(l);
      }
    }
    if (!drop.empty())
    {
      std::vector<float> kept;
      for (int l = 0; l < K; ++l)
      {
        if (std::find(drop.begin(), drop.end(), l) == drop.end())
        {
          kept.insert(kept.end(), c.begin() + l * dim, c.begin() + (l + 1) * dim);
        }
      }
      c.swap(kept);
      r.Dropped += static_cast<int>(drop.size());
      K = static_cast<int>(c.size() / dim);
      std::fill(label.begin(), label.end(), -1);
      continue;
    }
    if (empty.empty() && static_cast<double>(nChanged) <= this->Tolerance * static_cast<double>(n))
    {
      break;
    }
  }
  // Final counts for the returned centroids.
  NearestCentroid nc;
  nc.Build(c.data(), K, dim);
  r.Counts.assign(K, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    ++r.Counts[nc.Find(points + i * dim)];
  }
  r.K = K;
  r.Centroids = std::move(c);
  return r;
}

} // namespace proxyimages
