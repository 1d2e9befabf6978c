/**
 * IntervalBinning: uniform edges, clamping, the closed last interval; equal-count (adaptive)
 * intervals on known distributions hold about equal counts (measured); edges stay strictly
 * increasing for a spike distribution (most values equal, like the zero background of an MRI)
 * and a constant array (which falls back to uniform intervals); NaN and Inf are ignored.
 */
#include "IntervalBinning.h"
#include "TestHelpers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
bool StrictlyIncreasing(const std::vector<double>& e)
{
  for (std::size_t k = 1; k < e.size(); ++k)
  {
    if (!(e[k] > e[k - 1]) || !std::isfinite(e[k]))
    {
      return false;
    }
  }
  return !e.empty() && std::isfinite(e[0]);
}

std::vector<long long> Counts(const IntervalBinning& b, const std::vector<float>& v)
{
  std::vector<long long> c(b.Count(), 0);
  for (float x : v)
  {
    if (std::isfinite(x))
    {
      ++c[b.Bin(x)];
    }
  }
  return c;
}

/// Max relative deviation of the counts from n / L.
double CountDeviation(const std::vector<long long>& c)
{
  long long n = 0;
  for (long long x : c)
  {
    n += x;
  }
  const double expected = static_cast<double>(n) / c.size();
  double dev = 0.0;
  for (long long x : c)
  {
    dev = std::max(dev, std::fabs(x - expected) / expected);
  }
  return dev;
}

/// Bin() agrees with the definition: [e_k, e_k+1), last closed, clamped outside.
void CheckBinDefinition(const IntervalBinning& b, std::mt19937& rng)
{
  const std::vector<double>& e = b.Edges();
  const int L = b.Count();
  CHECK(static_cast<int>(e.size()) == L + 1);
  CHECK(b.Bin(e.front() - 1.0) == 0);
  CHECK(b.Bin(e.front() - 1e30) == 0);
  CHECK(b.Bin(e.front()) == 0);
  CHECK(b.Bin(e.back()) == L - 1); // the last edge belongs to the last interval
  CHECK(b.Bin(e.back() + 1.0) == L - 1);
  CHECK(b.Bin(e.back() + 1e30) == L - 1);
  for (int k = 0; k < L; ++k)
  {
    // Exactly on an inner edge: the interval that starts there.
    CHECK(b.Bin(e[k]) == k);
    // Just inside both sides.
    const double w = e[k + 1] - e[k];
    CHECK(b.Bin(e[k] + 0.25 * w) == k);
    CHECK(b.Bin(e[k] + 0.75 * w) == k);
  }
  std::uniform_real_distribution<double> u(e.front(), e.back());
  int wrong = 0;
  for (int n = 0; n < 20000; ++n)
  {
    const double x = u(rng);
    const int k = b.Bin(x);
    if (k < 0 || k >= L || x < e[k] || (k < L - 1 && !(x < e[k + 1])) || x > e[k + 1])
    {
      ++wrong;
    }
  }
  CHECK(wrong == 0);
}
}

int main()
{
  std::mt19937 rng(42);

  // ---- Uniform --------------------------------------------------------------------------------
  {
    const IntervalBinning b = IntervalBinning::Uniform(0.0, 10.0, 5);
    CHECK(b.Count() == 5);
    const double expected[6] = { 0, 2, 4, 6, 8, 10 };
    for (int k = 0; k <= 5; ++k)
    {
      CHECK_NEAR(b.Edges()[k], expected[k], 1e-12);
    }
    CHECK(b.Edges().back() == 10.0); // the last edge is exactly hi
    CHECK(b.Bin(-3.0) == 0);
    CHECK(b.Bin(0.0) == 0);
    CHECK(b.Bin(1.999999) == 0);
    CHECK(b.Bin(2.0) == 1);
    CHECK(b.Bin(5.0) == 2);
    CHECK(b.Bin(9.999) == 4);
    CHECK(b.Bin(10.0) == 4);
    CHECK(b.Bin(1e9) == 4);
    CheckBinDefinition(b, rng);
  }
  for (int L : { 1, 2, 3, 7, 16, 64 })
  {
    const IntervalBinning b = IntervalBinning::Uniform(-3.5, 1234.25, L);
    CHECK(b.Count() == L);
    CHECK(StrictlyIncreasing(b.Edges()));
    CHECK(b.Edges().front() == -3.5 && b.Edges().back() == 1234.25);
    CheckBinDefinition(b, rng);
    // The same intervals through explicit edges (binary search) bin identically.
    const IntervalBinning e = IntervalBinning::FromEdges(b.Edges());
    std::uniform_real_distribution<double> u(-10.0, 1240.0);
    int differ = 0;
    for (int n = 0; n < 10000; ++n)
    {
      const double x = u(rng);
      // Away from the edges, where the two formulas may round differently.
      const int k = b.Bin(x);
      const double margin = 1e-9 * 1240.0;
      if (std::fabs(x - b.Edges()[k]) < margin || std::fabs(x - b.Edges()[k + 1]) < margin)
      {
        continue;
      }
      differ += (e.Bin(x) != k);
    }
    CHECK(differ == 0);
  }
  {
    // Inverted and zero-width ranges are made usable.
    const IntervalBinning inv = IntervalBinning::Uniform(5.0, 1.0, 4);
    CHECK(StrictlyIncreasing(inv.Edges()));
    CHECK_NEAR(inv.Edges().front(), 1.0, 1e-12);
    CHECK_NEAR(inv.Edges().back(), 5.0, 1e-12);
    const IntervalBinning zero = IntervalBinning::Uniform(3.0, 3.0, 4);
    CHECK(StrictlyIncreasing(zero.Edges()));
    CHECK(zero.Edges().front() < 3.0 && zero.Edges().back() > 3.0);
    const IntervalBinning big = IntervalBinning::Uniform(1e6, 1e6, 8);
    CHECK(StrictlyIncreasing(big.Edges()));
    CHECK(IntervalBinning::Uniform(0.0, 1.0, 0).Count() == 1); // count clamped to >= 1
  }
  {
    // Non-uniform explicit edges.
    const IntervalBinning b = IntervalBinning::FromEdges({ -1.0, 0.0, 0.5, 3.0, 100.0 });
    CHECK(b.Count() == 4);
    CHECK(b.Bin(-5.0) == 0);
    CHECK(b.Bin(-0.5) == 0);
    CHECK(b.Bin(0.0) == 1);
    CHECK(b.Bin(0.49) == 1);
    CHECK(b.Bin(0.5) == 2);
    CHECK(b.Bin(3.0) == 3);
    CHECK(b.Bin(100.0) == 3);
    CHECK(b.Bin(1e5) == 3);
    CheckBinDefinition(b, rng);
  }

  // ---- Equal count on known distributions ------------------------------------------------------
  const std::size_t n = 200000;
  struct Dist
  {
    const char* Name;
    std::vector<float> Values;
  };
  std::vector<Dist> dists;
  {
    Dist d{ "uniform", {} };
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i)
      d.Values.push_back(u(rng));
    dists.push_back(d);
  }
  {
    Dist d{ "normal", {} };
    std::normal_distribution<float> g(100.0f, 15.0f);
    for (std::size_t i = 0; i < n; ++i)
      d.Values.push_back(g(rng));
    dists.push_back(d);
  }
  {
    Dist d{ "exponential", {} };
    std::exponential_distribution<float> x(0.5f);
    for (std::size_t i = 0; i < n; ++i)
      d.Values.push_back(x(rng));
    dists.push_back(d);
  }
  {
    Dist d{ "bimodal", {} };
    std::normal_distribution<float> a(-5.0f, 0.5f), b(20.0f, 3.0f);
    for (std::size_t i = 0; i < n; ++i)
      d.Values.push_back(i % 3 ? b(rng) : a(rng));
    dists.push_back(d);
  }
  for (const Dist& d : dists)
  {
    const auto mm = std::minmax_element(d.Values.begin(), d.Values.end());
    for (int L : { 4, 8, 16, 32 })
    {
      const IntervalBinning b =
        IntervalBinning::EqualCount(d.Values.data(), d.Values.size(), *mm.first, *mm.second, L);
      CHECK(b.Count() == L);
      CHECK(StrictlyIncreasing(b.Edges()));
      CHECK(b.Edges().front() == static_cast<double>(*mm.first));
      CHECK(b.Edges().back() == static_cast<double>(*mm.second));
      const std::vector<long long> c = Counts(b, d.Values);
      const double dev = CountDeviation(c);
      const auto cm = std::minmax_element(c.begin(), c.end());
      std::cout << "EqualCount " << d.Name << " L=" << L << ": counts min " << *cm.first
                << " max " << *cm.second << " (ideal " << n / L << "), max rel deviation " << dev
                << std::endl;
      // A 2^14-bin histogram with linear interpolation inside bins: the residual is a
      // fraction of one histogram bin's count, far below 2% of n / L at these sizes.
      CHECK(dev < 0.02);
      // Uniform intervals on a skewed distribution are far from equal counts: the adaptive
      // intervals are doing something.
      if (std::string(d.Name) == "exponential")
      {
        const double devUniform =
          CountDeviation(Counts(IntervalBinning::Uniform(*mm.first, *mm.second, L), d.Values));
        CHECK(devUniform > 10 * dev);
      }
    }
  }

  // ---- Range narrower than the data: values outside [lo, hi] are not counted -------------------
  {
    const std::vector<float>& v = dists[0].Values; // uniform [0, 1)
    const IntervalBinning b = IntervalBinning::EqualCount(v.data(), v.size(), 0.25, 0.75, 5);
    CHECK(StrictlyIncreasing(b.Edges()));
    CHECK(b.Edges().front() == 0.25 && b.Edges().back() == 0.75);
    double maxEdgeErr = 0.0;
    for (int k = 0; k <= 5; ++k)
    {
      maxEdgeErr = std::max(maxEdgeErr, std::fabs(b.Edges()[k] - (0.25 + 0.1 * k)));
    }
    std::cout << "EqualCount uniform data in [0.25, 0.75]: max edge error " << maxEdgeErr
              << std::endl;
    CHECK(maxEdgeErr < 0.01); // sampling noise of 200000 values
  }

  // ---- Spike: most values equal (MRI background zeros) ------------------------------------------
  {
    std::vector<float> v;
    std::uniform_real_distribution<float> u(0.0f, 1000.0f);
    for (std::size_t i = 0; i < n; ++i)
      v.push_back(i % 10 < 8 ? 0.0f : u(rng)); // 80% exact zeros
    for (int L : { 4, 16, 64 })
    {
      const IntervalBinning b = IntervalBinning::EqualCount(v.data(), v.size(), 0.0, 1000.0, L);
      CHECK(b.Count() == L);
      CHECK(StrictlyIncreasing(b.Edges()));
      CHECK(b.Edges().front() == 0.0 && b.Edges().back() == 1000.0);
      const std::vector<long long> c = Counts(b, v);
      long long total = 0;
      for (long long x : c)
        total += x;
      CHECK(total == static_cast<long long>(n));
      // The spike lands in one interval and holds every zero.
      const int k0 = b.Bin(0.0);
      CHECK(c[k0] >= static_cast<long long>(0.8 * n));
      // The non-spike part is still split at its own quantiles: the upper 20% of the values
      // (uniform on (0, 1000)) spread over the intervals the spike leaves (~20% of L).
      int nonEmpty = 0;
      for (long long x : c)
        nonEmpty += x > 0;
      std::cout << "EqualCount spike L=" << L << ": spike interval " << k0 << " holds " << c[k0]
                << ", non-empty intervals " << nonEmpty << ", first inner edge "
                << b.Edges()[1] << ", last inner edge " << b.Edges()[L - 1] << std::endl;
      CHECK(nonEmpty >= std::max(2, L / 5));
    }
  }

  // ---- Constant array: falls back to uniform intervals ------------------------------------------
  {
    std::vector<float> v(5000, 7.0f);
    double lo = 7.0, hi = 7.0;
    WidenDegenerateRange(lo, hi);
    CHECK(hi > lo);
    CHECK(lo < 7.0 && hi > 7.0);
    for (int L : { 1, 3, 16 })
    {
      const IntervalBinning b = IntervalBinning::EqualCount(v.data(), v.size(), 7.0, 7.0, L);
      CHECK(b.Count() == L);
      CHECK(StrictlyIncreasing(b.Edges()));
      const IntervalBinning u = IntervalBinning::Uniform(7.0, 7.0, L);
      double maxDiff = 0.0;
      for (int k = 0; k <= L; ++k)
      {
        maxDiff = std::max(maxDiff, std::fabs(b.Edges()[k] - u.Edges()[k]));
      }
      std::cout << "EqualCount constant L=" << L << ": edges [" << b.Edges().front() << ", "
                << b.Edges().back() << "], max difference from uniform " << maxDiff << std::endl;
      CHECK(maxDiff <= 1e-12 * (hi - lo) + 1e-12);
      const int k = b.Bin(7.0);
      CHECK(k >= 0 && k < L);
    }
    // Also when the given range is wider than the (constant) values.
    const IntervalBinning w = IntervalBinning::EqualCount(v.data(), v.size(), 0.0, 10.0, 5);
    CHECK(StrictlyIncreasing(w.Edges()));
    CHECK(w.Edges().front() == 0.0 && w.Edges().back() == 10.0);
  }

  // ---- Empty input and values all outside the range: uniform --------------------------------
  {
    const IntervalBinning e = IntervalBinning::EqualCount(nullptr, 0, 0.0, 1.0, 4);
    CHECK(StrictlyIncreasing(e.Edges()));
    CHECK(e.Count() == 4);
    const std::vector<float> outside = { -5.0f, 9.0f, 12.0f };
    const IntervalBinning o = IntervalBinning::EqualCount(outside.data(), 3, 0.0, 1.0, 4);
    CHECK(StrictlyIncreasing(o.Edges()));
    CHECK_NEAR(o.Edges()[2], 0.5, 1e-12);
  }

  // ---- NaN and Inf are ignored -------------------------------------------------------------------
  {
    const std::vector<float>& clean = dists[1].Values; // normal
    std::vector<float> dirty = clean;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < 30000; ++i)
    {
      dirty.push_back(i % 3 == 0 ? nan : (i % 3 == 1 ? inf : -inf));
    }
    std::shuffle(dirty.begin(), dirty.end(), rng);
    const auto mm = std::minmax_element(clean.begin(), clean.end());
    const IntervalBinning a = IntervalBinning::EqualCount(clean.data(), clean.size(), *mm.first, *mm.second, 12);
    const IntervalBinning b = IntervalBinning::EqualCount(dirty.data(), dirty.size(), *mm.first, *mm.second, 12);
    CHECK(StrictlyIncreasing(b.Edges()));
    double maxDiff = 0.0;
    for (int k = 0; k <= 12; ++k)
    {
      maxDiff = std::max(maxDiff, std::fabs(a.Edges()[k] - b.Edges()[k]));
    }
    std::cout << "EqualCount with 30000 NaN/Inf added: max edge change " << maxDiff << std::endl;
    CHECK(maxDiff <= 1e-9 * (*mm.second - *mm.first));
    // Only non-finite values: uniform over the range.
    std::vector<float> bad = { nan, inf, -inf, nan };
    const IntervalBinning c = IntervalBinning::EqualCount(bad.data(), bad.size(), 0.0, 8.0, 4);
    CHECK(StrictlyIncreasing(c.Edges()));
    CHECK_NEAR(c.Edges()[1], 2.0, 1e-12);
  }
  return testing::Finish("TestCoreIntervalBinning");
}
