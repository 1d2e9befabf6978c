#include "IntervalBinning.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{

void WidenDegenerateRange(double& lo, double& hi)
{
  if (hi < lo)
  {
    std::swap(lo, hi);
  }
  if (hi - lo <= 1e-12 * std::max(1.0, std::max(std::fabs(lo), std::fabs(hi))))
  {
    const double c = 0.5 * (lo + hi);
    const double half = 0.5 * std::max(1.0, std::fabs(c) * 1e-3);
    lo = c - half;
    hi = c + half;
  }
}

IntervalBinning IntervalBinning::Uniform(double lo, double hi, int count)
{
  count = std::max(1, count);
  WidenDegenerateRange(lo, hi);
  IntervalBinning b;
  b.Edges_.resize(count + 1);
  for (int k = 0; k <= count; ++k)
  {
    b.Edges_[k] = lo + (hi - lo) * (static_cast<double>(k) / count);
  }
  b.Edges_[count] = hi;
  b.IsUniform = true;
  b.InvWidth = count / (hi - lo);
  return b;
}

IntervalBinning IntervalBinning::FromEdges(const std::vector<double>& edges)
{
  if (edges.size() < 2)
  {
    return Uniform(0.0, 1.0, 1);
  }
  IntervalBinning b;
  b.Edges_ = edges;
  b.IsUniform = false;
  return b;
}

IntervalBinning::Histogram::Histogram(double lo, double hi)
{
  WidenDegenerateRange(lo, hi);
  this->Lo = lo;
  this->Hi = hi;
  this->Counts.assign(Bins, 0.0);
  this->Min = hi;
  this->Max = lo;
}

void IntervalBinning::Histogram::Add(double v)
{
  if (!std::isfinite(v) || v < this->Lo || v > this->Hi)
  {
    return;
  }
  const double scale = Bins / (this->Hi - this->Lo);
  this->Min = std::min(this->Min, v);
  this->Max = std::max(this->Max, v);
  int k = static_cast<int>((v - this->Lo) * scale);
  k = std::min(std::max(k, 0), Bins - 1);
  this->Counts[k] += 1.0;
  this->Total += 1.0;
}

IntervalBinning IntervalBinning::EqualCount(
  const float* values, std::size_t n, double lo, double hi, int count)
{
  // A fine histogram; quantile edges are interpolated linearly inside its bins.
  Histogram histogram(lo, hi);
  for (std::size_t i = 0; i < n; ++i)
  {
    histogram.Add(values[i]);
  }
  return EqualCountFromHistogram(histogram, count);
}

IntervalBinning IntervalBinning::EqualCountFromHistogram(const Histogram& histogram, int count)
{
  count = std::max(1, count);
  const double lo = histogram.Lo, hi = histogram.Hi;
  const int bins = Histogram::Bins;
  const std::vector<double>& hist = histogram.Counts;
  const double scale = bins / (hi - lo);
  const double total = histogram.Total;
  const double vmin = histogram.Min, vmax = histogram.Max;
  if (total <= 0.0 || !(vmax > vmin) || static_cast<int>(hist.size()) != bins)
  {
    // No values, or all equal (a constant volume): nothing to separate.
    return Uniform(lo, hi, count);
  }
  std::vector<double> edges(count + 1);
  edges[0] = lo;
  edges[count] = hi;
  double cumulative = 0.0;
  int bin = 0;
  for (int k = 1; k < count; ++k)
  {
    const double target = total * k / count;
    while (bin < bins && cumulative + hist[bin] < target)
    {
      cumulative += hist[bin];
      ++bin;
    }
    const double inside = bin < bins && hist[bin] > 0.0 ? (target - cumulative) / hist[bin] : 0.0;
    edges[k] = lo + (bin + inside) / scale;
  }
  // Strictly increasing edges: push duplicates apart by a tiny fraction of the range, then pull
  // back from the top if that overshot it.
  const double gap = (hi - lo) * 1e-6;
  for (int k = 1; k <= count; ++k)
  {
    edges[k] = std::max(edges[k], edges[k - 1] + gap);
  }
  if (edges[count] > hi)
  {
    edges[count] = hi;
    for (int k = count - 1; k >= 1; --k)
    {
      edges[k] = std::min(edges[k], edges[k + 1] - gap);
    }
  }
  return FromEdges(edges);
}

int IntervalBinning::BinSearch(double value) const
{
  const int L = this->Count();
  // upper_bound over the inner edges e_1..e_{L-1}
  auto first = this->Edges_.begin() + 1;
  auto last = this->Edges_.end() - 1;
  const int k = static_cast<int>(std::upper_bound(first, last, value) - first);
  return std::min(std::max(k, 0), L - 1);
}

} // namespace proxyimages
