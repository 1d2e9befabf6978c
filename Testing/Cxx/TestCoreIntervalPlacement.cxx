/**
 * IntervalBinning::WeightedQuantilesFromHistogram, the edge placement of Equal Count (visible
 * voxels) and Equal Attenuation: on distributions with closed-form quantiles the edges land where
 * they must (weight v on uniform values: edges at sqrt(k/L); the same raised to 1/3 after
 * smoothing: (k/L)^(3/4)); the uniform share gives a hidden range its share of intervals; and the
 * hard cases give L + 1 finite, strictly increasing edges from lo to hi: an all-transparent map
 * (uniform fallback, reported), a constant volume, NaN/Inf voxels (ignored), a map opaque
 * everywhere (the plain equal-count edges), L larger than the number of distinct values, bad
 * weights (NaN, Inf, negative, wrong size). Histograms of two pieces added up give the whole's
 * edges bit for bit (what keeps the distributed generator equal to the serial one).
 */
#include "IntervalBinning.h"
#include "TestHelpers.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
using Histogram = IntervalBinning::Histogram;

/// L + 1 finite, strictly increasing edges from lo to hi.
bool ValidEdges(const IntervalBinning& b, double lo, double hi, int L)
{
  const std::vector<double>& e = b.Edges();
  if (static_cast<int>(e.size()) != L + 1 || e.front() != lo || e.back() != hi)
  {
    return false;
  }
  for (std::size_t k = 0; k < e.size(); ++k)
  {
    if (!std::isfinite(e[k]) || (k > 0 && !(e[k] > e[k - 1])))
    {
      return false;
    }
  }
  return true;
}

std::vector<double> WeightsOf(const Histogram& h, const std::function<double(double)>& w)
{
  std::vector<double> weights(Histogram::Bins);
  for (int b = 0; b < Histogram::Bins; ++b)
  {
    weights[b] = w(IntervalBinning::BinCentre(h, b));
  }
  return weights;
}

IntervalBinning::Weighting Weighting(double exponent, double share)
{
  IntervalBinning::Weighting w;
  w.Exponent = exponent;
  w.UniformShare = share;
  return w;
}

double MaxEdgeError(const IntervalBinning& b, const std::function<double(double)>& expected)
{
  const int L = b.Count();
  double worst = 0.0;
  for (int k = 1; k < L; ++k)
  {
    worst = std::max(worst, std::fabs(b.Edges()[k] - expected(static_cast<double>(k) / L)));
  }
  return worst;
}
} // namespace

int main()
{
  std::mt19937 rng(12);
  // Uniform values in [0, 1].
  Histogram uniform(0.0, 1.0);
  {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 400000; ++i)
    {
      uniform.Add(u(rng));
    }
  }
  const std::vector<double> linear = WeightsOf(uniform, [](double v) { return v; });

  // ---- closed-form quantiles ---------------------------------------------------------------
  {
    const int L = 8;
    bool weighed = false;
    // Weight v on uniform values: mass density 2v, cumulative v^2, edges at sqrt(k/L).
    const IntervalBinning a =
      IntervalBinning::WeightedQuantilesFromHistogram(uniform, linear, Weighting(1.0, 0.0), L, &weighed);
    CHECK(weighed);
    CHECK(ValidEdges(a, 0.0, 1.0, L));
    const double errA = MaxEdgeError(a, [](double q) { return std::sqrt(q); });
    std::cout << "weight v, exponent 1: max edge error " << errA << std::endl;
    CHECK(errA < 0.005); // sampling noise of 400000 values; measured 0.0011
    // Raised to 1/3 after smoothing: density v^(1/3), cumulative v^(4/3), edges (k/L)^(3/4).
    const IntervalBinning c =
      IntervalBinning::WeightedQuantilesFromHistogram(uniform, linear, Weighting(1.0 / 3.0, 0.0), L);
    CHECK(ValidEdges(c, 0.0, 1.0, L));
    const double errC = MaxEdgeError(c, [](double q) { return std::pow(q, 0.75); });
    std::cout << "weight v, exponent 1/3: max edge error " << errC << std::endl;
    CHECK(errC < 0.005);
    // Not vacuous: the two placements differ by far more than the tolerance.
    CHECK(std::fabs(a.Edges()[1] - c.Edges()[1]) > 0.05);
  }

  // ---- the uniform share gives a hidden range its intervals --------------------------------
  {
    const int L = 8;
    const std::vector<double> upper =
      WeightsOf(uniform, [](double v) { return v >= 0.5 ? 1.0 : 0.0; });
    const IntervalBinning none =
      IntervalBinning::WeightedQuantilesFromHistogram(uniform, upper, Weighting(1.0, 0.0), L);
    CHECK(ValidEdges(none, 0.0, 1.0, L));
    CHECK(none.Edges()[1] > 0.5 - 1e-3); // nothing of [0, 0.5) weighs: no edge inside it
    // Share 0.4: [0, 0.5) holds 0.4 * 0.5 = 0.2 of the total, so one edge (quantile 1/8) falls
    // inside it, at 0.125 / 0.2 * 0.5 = 0.3125, and the second beyond 0.5.
    const IntervalBinning guarded =
      IntervalBinning::WeightedQuantilesFromHistogram(uniform, upper, Weighting(1.0, 0.4), L);
    CHECK(ValidEdges(guarded, 0.0, 1.0, L));
    std::cout << "hidden [0, 0.5), share 0.4: first edges " << guarded.Edges()[1] << " "
              << guarded.Edges()[2] << std::endl;
    CHECK_NEAR(guarded.Edges()[1], 0.3125, 0.005);
    CHECK(guarded.Edges()[2] > 0.5);
  }

  // ---- all-transparent map: uniform, and reported -------------------------------------------
  {
    bool weighed = true;
    const std::vector<double> zero(Histogram::Bins, 0.0);
    for (double exponent : { 1.0, 0.25 })
    {
      const IntervalBinning b =
        IntervalBinning::WeightedQuantilesFromHistogram(uniform, zero, Weighting(exponent, 0.2), 4, &weighed);
      CHECK(!weighed);
      CHECK(ValidEdges(b, 0.0, 1.0, 4));
      CHECK_NEAR(b.Edges()[1], 0.25, 1e-12);
    }
  }

  // ---- constant volume ----------------------------------------------------------------------
  {
    double lo = 5.0, hi = 5.0;
    WidenDegenerateRange(lo, hi);
    Histogram h(lo, hi);
    for (int i = 0; i < 1000; ++i)
    {
      h.Add(5.0);
    }
    bool weighed = true;
    const std::vector<double> ones(Histogram::Bins, 1.0);
    const IntervalBinning b =
      IntervalBinning::WeightedQuantilesFromHistogram(h, ones, Weighting(0.25, 0.2), 8, &weighed);
    CHECK(!weighed);
    CHECK(ValidEdges(b, h.Lo, h.Hi, 8));
    CHECK(b.Edges().front() < 5.0 && b.Edges().back() > 5.0);
  }

  // ---- NaN and Inf voxels are ignored; bad weights weigh nothing ------------------------------
  {
    Histogram dirty(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::mt19937 again(12);
    for (int i = 0; i < 400000; ++i)
    {
      dirty.Add(u(again));
      if (i % 7 == 0)
      {
        dirty.Add(i % 2 ? std::numeric_limits<double>::quiet_NaN()
                        : std::numeric_limits<double>::infinity());
      }
    }
    for (double exponent : { 1.0, 0.25 })
    {
      const IntervalBinning a =
        IntervalBinning::WeightedQuantilesFromHistogram(uniform, linear, Weighting(exponent, 0.2), 8);
      const IntervalBinning b =
        IntervalBinning::WeightedQuantilesFromHistogram(dirty, linear, Weighting(exponent, 0.2), 8);
      CHECK(a.Edges() == b.Edges());
    }
    // NaN, Inf and negative weights count as zero.
    std::vector<double> bad = linear;
    std::vector<double> cleaned = linear;
    for (int b = 0; b < Histogram::Bins; b += 5)
    {
      bad[b] = b % 3 == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : (b % 3 == 1 ? std::numeric_limits<double>::infinity() : -2.0);
      cleaned[b] = 0.0;
    }
    const IntervalBinning x =
      IntervalBinning::WeightedQuantilesFromHistogram(uniform, bad, Weighting(0.25, 0.2), 8);
    const IntervalBinning y =
      IntervalBinning::WeightedQuantilesFromHistogram(uniform, cleaned, Weighting(0.25, 0.2), 8);
    CHECK(ValidEdges(x, 0.0, 1.0, 8));
    CHECK(x.Edges() == y.Edges());
    // Weights of the wrong size: uniform.
    bool weighed = true;
    const IntervalBinning z = IntervalBinning::WeightedQuantilesFromHistogram(
      uniform, std::vector<double>(10, 1.0), Weighting(1.0, 0.0), 8, &weighed);
    CHECK(!weighed && ValidEdges(z, 0.0, 1.0, 8));
    // Non-finite or out-of-range settings are clamped, not trusted.
    const IntervalBinning w = IntervalBinning::WeightedQuantilesFromHistogram(uniform, linear,
      Weighting(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()), 8);
    CHECK(ValidEdges(w, 0.0, 1.0, 8));
  }

  // ---- a map opaque everywhere: the plain equal-count edges -----------------------------------
  {
    // A spiky histogram (most values equal, like an MRI background) and a normal bump.
    Histogram h(0.0, 255.0);
    std::normal_distribution<double> n(150.0, 30.0);
    for (int i = 0; i < 200000; ++i)
    {
      h.Add(i % 2 ? 0.0 : std::min(255.0, std::max(0.0, std::round(n(rng)))));
    }
    const std::vector<double> ones(Histogram::Bins, 1.0);
    const IntervalBinning a =
      IntervalBinning::WeightedQuantilesFromHistogram(h, ones, Weighting(1.0, 0.0), 16);
    const IntervalBinning b = IntervalBinning::EqualCountFromHistogram(h, 16);
    CHECK(a.Edges() == b.Edges());
    const IntervalBinning c =
      IntervalBinning::WeightedQuantilesFromHistogram(h, ones, Weighting(0.25, 0.2), 16);
    CHECK(ValidEdges(c, 0.0, 255.0, 16));
  }

  // ---- L larger than the number of distinct values --------------------------------------------
  {
    Histogram h(0.0, 10.0);
    for (int i = 0; i < 3000; ++i)
    {
      h.Add(static_cast<double>(3 * (i % 3) + 1)); // 1, 4, 7
    }
    const std::vector<double> ramp = WeightsOf(h, [](double v) { return 0.1 * v; });
    for (double exponent : { 1.0, 0.25 })
    {
      for (double share : { 0.0, 0.2 })
      {
        const IntervalBinning b =
          IntervalBinning::WeightedQuantilesFromHistogram(h, ramp, Weighting(exponent, share), 64);
        CHECK(ValidEdges(b, 0.0, 10.0, 64));
        // Every value still bins somewhere valid.
        for (double v : { 1.0, 4.0, 7.0 })
        {
          CHECK(b.Bin(v) >= 0 && b.Bin(v) < 64);
        }
        // Without a share, no weight lies beyond the smoothing's reach of the three values (3
        // box spreads of 129 bins: 192 bins, 0.12 here), round-off included: no edge there.
        if (share == 0.0)
        {
          int astray = 0;
          for (int k = 1; k < 64; ++k)
          {
            const double e = b.Edges()[k];
            astray += std::min({ std::fabs(e - 1.0), std::fabs(e - 4.0), std::fabs(e - 7.0) }) > 0.12 ? 1 : 0;
          }
          CHECK(astray == 0);
        }
      }
    }
  }

  // ---- pieces add up to the whole: the same edges bit for bit ---------------------------------
  {
    Histogram whole(-2.0, 3.0), first(-2.0, 3.0), second(-2.0, 3.0);
    std::normal_distribution<double> n(0.5, 0.8);
    for (int i = 0; i < 100000; ++i)
    {
      const double v = n(rng);
      whole.Add(v);
      (i % 3 ? first : second).Add(v);
    }
    Histogram sum = first;
    for (int b = 0; b < Histogram::Bins; ++b)
    {
      sum.Counts[b] += second.Counts[b];
    }
    sum.Total += second.Total;
    sum.Min = std::min(first.Min, second.Min);
    sum.Max = std::max(first.Max, second.Max);
    const std::vector<double> w = WeightsOf(whole, [](double v) { return v > 0.0 ? v * v : 0.0; });
    const IntervalBinning a =
      IntervalBinning::WeightedQuantilesFromHistogram(whole, w, Weighting(0.25, 0.2), 16);
    const IntervalBinning b =
      IntervalBinning::WeightedQuantilesFromHistogram(sum, w, Weighting(0.25, 0.2), 16);
    CHECK(a.Edges() == b.Edges());
    CHECK(ValidEdges(a, -2.0, 3.0, 16));
  }
  return testing::Finish("TestCoreIntervalPlacement");
}
