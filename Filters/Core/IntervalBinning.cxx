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
  const double total = histogram.Total;
  const double vmin = histogram.Min, vmax = histogram.Max;
  if (total <= 0.0 || !(vmax > vmin) || static_cast<int>(histogram.Counts.size()) != Histogram::Bins)
  {
    // No values, or all equal (a constant volume): nothing to separate.
    return Uniform(lo, hi, count);
  }
  return QuantileEdges(histogram.Counts, total, lo, hi, count);
}

double IntervalBinning::BinCentre(const Histogram& histogram, int bin)
{
  return histogram.Lo + (bin + 0.5) * (histogram.Hi - histogram.Lo) / Histogram::Bins;
}

namespace
{
/// `mass` spread evenly over [b - radius, b + radius] (clipped to [0, n), so mass is conserved),
/// in O(n) with a difference array.
std::vector<double> SpreadBox(const std::vector<double>& mass, int radius)
{
  const int n = static_cast<int>(mass.size());
  std::vector<double> delta(n + 1, 0.0);
  for (int b = 0; b < n; ++b)
  {
    if (mass[b] != 0.0)
    {
      const int first = std::max(0, b - radius), last = std::min(n - 1, b + radius);
      const double share = mass[b] / (last - first + 1);
      delta[first] += share;
      delta[last + 1] -= share;
    }
  }
  std::vector<double> out(n);
  double running = 0.0;
  for (int b = 0; b < n; ++b)
  {
    running += delta[b];
    out[b] = std::max(0.0, running); // no negative round-off
  }
  return out;
}

/// `mass` smoothed by about a Gaussian of `sigma` bins: three box spreads of width 2r + 1 with
/// 3 ((2r + 1)^2 - 1) / 12 = sigma^2 (about 2 ms for 2^14 dense bins, where the direct Gaussian
/// took tens).
std::vector<double> SmoothMass(const std::vector<double>& mass, double sigma)
{
  const double width = std::sqrt(4.0 * sigma * sigma + 1.0); // 2r + 1
  const int radius = std::max(1, static_cast<int>(std::lround(0.5 * (width - 1.0))));
  std::vector<double> out = SpreadBox(SpreadBox(SpreadBox(mass, radius), radius), radius);
  // The running sums leave round-off (about 1e-16 of the mass) where no mass arrived; raised to a
  // small exponent it would weigh: clear it.
  const double floor = 1e-12 * *std::max_element(out.begin(), out.end());
  for (double& m : out)
  {
    m = m > floor ? m : 0.0;
  }
  return out;
}
} // namespace

IntervalBinning IntervalBinning::WeightedQuantilesFromHistogram(const Histogram& histogram,
  const std::vector<double>& binWeights, const Weighting& weighting, int count, bool* weighed)
{
  count = std::max(1, count);
  const int bins = Histogram::Bins;
  const double lo = histogram.Lo, hi = histogram.Hi;
  if (weighed)
  {
    *weighed = false;
  }
  if (histogram.Total <= 0.0 || !(histogram.Max > histogram.Min) ||
    static_cast<int>(histogram.Counts.size()) != bins || static_cast<int>(binWeights.size()) != bins)
  {
    return Uniform(lo, hi, count);
  }
  std::vector<double> mass(bins);
  double weighted = 0.0;
  for (int b = 0; b < bins; ++b)
  {
    const double w = binWeights[b];
    mass[b] = std::isfinite(w) && w > 0.0 ? histogram.Counts[b] * w : 0.0;
    weighted += mass[b];
  }
  if (!(weighted > 0.0) || !std::isfinite(weighted))
  {
    return Uniform(lo, hi, count); // nothing weighs: an all-transparent map
  }
  const double exponent = std::isfinite(weighting.Exponent)
    ? std::min(std::max(weighting.Exponent, 1e-3), 1.0) : 1.0;
  if (exponent < 1.0)
  {
    mass = SmoothMass(mass, bins / 256.0);
    weighted = 0.0;
    for (double& m : mass)
    {
      m = m > 0.0 ? std::pow(m, exponent) : 0.0;
      weighted += m;
    }
  }
  // The uniform share: spread evenly over the bins [Min, Max] covers (fractions at its ends).
  const double share = std::isfinite(weighting.UniformShare)
    ? std::min(std::max(weighting.UniformShare, 0.0), 0.999) : 0.0;
  if (share > 0.0)
  {
    const double scale = bins / (hi - lo);
    const double a = (histogram.Min - lo) * scale, z = (histogram.Max - lo) * scale;
    const double spread = share / (1.0 - share) * weighted / std::max(z - a, 1e-12);
    for (int b = std::max(0, static_cast<int>(a)); b < bins && b < z; ++b)
    {
      const double covered = std::min<double>(b + 1, z) - std::max<double>(b, a);
      mass[b] += spread * std::max(0.0, covered);
    }
  }
  double total = 0.0;
  for (double m : mass)
  {
    total += m;
  }
  if (!(total > 0.0) || !std::isfinite(total))
  {
    return Uniform(lo, hi, count);
  }
  if (weighed)
  {
    *weighed = true;
  }
  return QuantileEdges(mass, total, lo, hi, count);
}

IntervalBinning IntervalBinning::QuantileEdges(
  const std::vector<double>& hist, double total, double lo, double hi, int count)
{
  const int bins = Histogram::Bins;
  const double scale = bins / (hi - lo);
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
