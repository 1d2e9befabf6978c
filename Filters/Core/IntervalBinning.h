/**
 * @class   IntervalBinning
 * @brief   Maps scalar values to the L intensity intervals of the attenuation proxy.
 *
 * Intervals are half open, [e_k, e_k+1), except the last, which is closed. Values below the
 * first edge go to interval 0 and values above the last edge go to interval L-1, so the
 * attenuation components always sum to the opacity. Edges are strictly increasing.
 * `EqualCount` places the edges at quantiles of a histogram of the volume's finite values
 * inside [lo, hi] (adaptive intervals): each interval holds about the same number of voxels.
 * `WeightedQuantilesFromHistogram` places them at quantiles of the histogram weighted value by
 * value (the generator's Equal Count counts only the voxels its opacity map shows; Equal
 * Attenuation weighs each voxel by the alpha a sample of its value spends).
 */
#ifndef IntervalBinning_h
#define IntervalBinning_h

#include <cstddef>
#include <vector>

namespace proxyimages
{

class IntervalBinning
{
public:
  /// L equal-width intervals over [lo, hi]. A zero-width range is widened symmetrically.
  static IntervalBinning Uniform(double lo, double hi, int count);

  /// L intervals holding about equal numbers of the finite values in [lo, hi].
  /// Falls back to uniform intervals where the values do not separate (e.g. a constant volume).
  static IntervalBinning EqualCount(
    const float* values, std::size_t n, double lo, double hi, int count);

  /// The histogram EqualCount works on: 2^14 bins over [lo, hi] (after WidenDegenerateRange)
  /// of the finite values inside it, with their count, min and max. Histograms of the pieces of
  /// a distributed volume add up (counts and Total summed, Min/Max reduced) to the histogram of
  /// the whole, so EqualCountFromHistogram gives every rank the serial edges.
  struct Histogram
  {
    static constexpr int Bins = 1 << 14;
    double Lo = 0.0, Hi = 1.0;
    std::vector<double> Counts;
    double Total = 0.0;
    double Min = 0.0, Max = 0.0; ///< start as Hi, Lo (empty)
    Histogram(double lo, double hi);
    void Add(double value);
  };
  static IntervalBinning EqualCountFromHistogram(const Histogram& histogram, int count);

  /// Scalar value at the centre of histogram bin `bin` (where per-bin weights are evaluated).
  static double BinCentre(const Histogram& histogram, int bin);

  /// How WeightedQuantilesFromHistogram turns weighted counts into the density it splits.
  struct Weighting
  {
    /// Edges at quantiles of density^Exponent, Exponent in (0, 1]. 1: equal weight per
    /// interval. 1/3: the high-resolution optimum for the squared error of a quantity that
    /// changes smoothly with the value (Panter and Dite 1951): narrow intervals where the weight
    /// is dense, but not so wide elsewhere that the sparse values' error dominates.
    double Exponent = 1.0;
    /// Share in [0, 1) of the total spread evenly over the values present, [Min, Max], so that
    /// about UniformShare * L intervals stay uniform over what the weights hide.
    double UniformShare = 0.0;
  };

  /// Adaptive intervals by weight (Equal Count of visible voxels, Equal Attenuation): bin b of
  /// the histogram counts Counts[b] * binWeights[b] (binWeights: Histogram::Bins finite values
  /// >= 0, e.g. a sample's alpha at each bin's centre). With an Exponent below 1 the weighted
  /// counts are first smoothed (about a Gaussian of sigma Bins / 256, by three box spreads: the
  /// spikes of integer data become a density) and raised to it. Edges are strictly increasing and finite. Falls back to
  /// uniform intervals over [Lo, Hi] where nothing weighs (an all-transparent map, no values)
  /// or the values do not separate (a constant volume); `weighed` (optional) says whether the
  /// weights were used. The same histogram and weights give every rank the same edges, so a
  /// reduced histogram keeps distributed equal to serial.
  static IntervalBinning WeightedQuantilesFromHistogram(const Histogram& histogram,
    const std::vector<double>& binWeights, const Weighting& weighting, int count,
    bool* weighed = nullptr);

  /// Builds from explicit edges (count + 1 of them, strictly increasing).
  static IntervalBinning FromEdges(const std::vector<double>& edges);

  int Count() const { return static_cast<int>(this->Edges_.size()) - 1; }
  const std::vector<double>& Edges() const { return this->Edges_; }

  /// Interval index of a (finite) value, clamped to [0, Count() - 1].
  int Bin(double value) const
  {
    const int L = this->Count();
    if (this->IsUniform)
    {
      const double x = (value - this->Edges_.front()) * this->InvWidth;
      if (!(x > 0.0))
      {
        return 0;
      }
      if (x >= L)
      {
        return L - 1; // also keeps huge values from overflowing the int conversion
      }
      int k = static_cast<int>(x);
      // The product can round across an edge: agree with the stored edges exactly.
      if (k < L - 1 && value >= this->Edges_[k + 1])
      {
        ++k;
      }
      else if (k > 0 && value < this->Edges_[k])
      {
        --k;
      }
      return k;
    }
    return this->BinSearch(value);
  }

  /// Pre-integrated binning: splits the linear scalar run from a to b (either order) at the
  /// interval edges it crosses, and calls part(k, x0, x1) for each part of positive length, in
  /// order from a to b (x0 nearer a), k its interval. A constant run (a == b) is one part,
  /// part(Bin(a), a, a). Values outside the edges belong to the first and last interval, as
  /// in Bin.
  template <typename Part>
  void SplitRun(double a, double b, Part&& part) const
  {
    const int ka = this->Bin(a);
    if (a == b)
    {
      part(ka, a, a);
      return;
    }
    const int kb = this->Bin(b);
    const int step = kb >= ka ? 1 : -1;
    double x0 = a;
    for (int k = ka; k != kb; k += step)
    {
      // Ascending: leave k at its upper edge; descending: at its lower edge.
      const double x1 = this->Edges_[step > 0 ? k + 1 : k];
      if (x1 != x0)
      {
        part(k, x0, x1);
      }
      x0 = x1;
    }
    if (b != x0)
    {
      part(kb, x0, b);
    }
  }

private:
  int BinSearch(double value) const;
  /// Edges at the quantiles of `mass` (Histogram::Bins values over [lo, hi], total > 0).
  static IntervalBinning QuantileEdges(
    const std::vector<double>& mass, double total, double lo, double hi, int count);
  std::vector<double> Edges_;
  bool IsUniform = true;
  double InvWidth = 1.0; // L / (hi - lo)
};

/// Widens a zero-width or inverted range [lo, hi] to a usable one (constant volumes).
void WidenDegenerateRange(double& lo, double& hi);

} // namespace proxyimages

#endif
