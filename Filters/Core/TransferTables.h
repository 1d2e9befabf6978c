/**
 * @class   TransferTables
 * @brief   Tabulated colour and opacity maps, with ParaView's opacity-unit-distance correction.
 *
 * The opacity map gives opacity per `UnitDistance` (ParaView's ScalarOpacityUnitDistance). A
 * sample of length ds gets alpha = 1 - (1 - a)^(ds / unit). The table for the full sample
 * length is corrected once, as VTK's GPU ray caster does; samples of another length (the first
 * and last piece of a ray) are corrected exactly.
 *
 * Pre-integration (RayIntegrator's segments). Along a ray segment of length len whose scalar
 * runs linearly from v_a to v_b, the optical depth is len / UnitDistance times the mean of the
 * extinction tau(v) over [v_a, v_b], with tau = -ln(1 - opacity) per unit distance. Tau is
 * tabulated at the table's entries (capped at TauMax for opaque entries) and interpolated
 * linearly, so TauIntegral(x) = the integral of tau from Lo to x is exact in closed form
 * (piecewise quadratic), and so is the colour weight ColorTauIntegral(x) = the integral of
 * rgb(v) tau(v) (piecewise cubic). Both are cumulative double tables: a segment costs two
 * look-ups whatever its scalar range, and a transparent range gives exactly zero.
 */
#ifndef TransferTables_h
#define TransferTables_h

#include <vector>

namespace proxyimages
{

class TransferTables
{
public:
  /// `opacity` holds n values over [lo, hi] and `rgb` 3n values, as vtkPiecewiseFunction::GetTable
  /// and vtkColorTransferFunction::GetTable return them. Opacities are clamped to [0, 1].
  void Set(double lo, double hi, const std::vector<float>& opacity, const std::vector<float>& rgb,
    double unitDistance, double sampleDistance);

  double Lo() const { return this->Lo_; }
  double Hi() const { return this->Hi_; }
  int Size() const { return static_cast<int>(this->Opacity_.size()); }

  /// Opacity per unit distance at a scalar value (linear interpolation, clamped at the ends).
  float Opacity(double s) const { return this->Lerp(this->Opacity_.data(), s); }
  /// Alpha of a sample of the full sample distance.
  float AlphaFull(double s) const { return this->Lerp(this->Alpha_.data(), s); }
  /// Alpha of a sample of length `length`.
  double Alpha(double s, double length) const;
  /// RGB at a scalar value.
  void Color(double s, float rgb[3]) const;

  /// True when every scalar in [lo, hi] gets exactly zero opacity (and alpha): no table entry
  /// that the interpolation of such a value could touch is non-zero. Conservative (it may say
  /// false for a transparent range, never true for a visible one). Used to skip empty space.
  bool IsTransparent(double lo, double hi) const;

  /// Extinction per unit distance of an opaque entry (opacity 1): that of the largest float
  /// opacity below 1, -ln(2^-24).
  static constexpr double TauMax = 16.635532333438686;
  /// Extinction per unit distance at s (the tabulated tau, linearly interpolated).
  double Tau(double s) const;
  /// Integral of tau from Lo to s (scalar units; linear extension outside [Lo, Hi]).
  double TauIntegral(double s) const;
  /// Integral of rgb * tau from Lo to s.
  void ColorTauIntegral(double s, double out[3]) const;
  /// The unit distance the opacities are given for.
  double GetUnitDistance() const { return this->UnitDistance; }

private:
  float Lerp(const float* table, double s) const
  {
    double x = (s - this->Lo_) * this->Scale;
    if (!(x > 0.0))
    {
      return table[0];
    }
    const int last = static_cast<int>(this->Opacity_.size()) - 1;
    if (x >= last)
    {
      return table[last];
    }
    const int i = static_cast<int>(x);
    const float f = static_cast<float>(x - i);
    return table[i] + f * (table[i + 1] - table[i]);
  }

  double Lo_ = 0.0, Hi_ = 1.0, Scale = 1.0;
  double Step = 1.0; ///< 1 / Scale: the scalar width of a table cell
  double UnitDistance = 1.0;
  std::vector<float> Opacity_, Alpha_, Rgb_;
  /// NonZero_[i] = number of entries before i whose opacity or alpha is non-zero.
  std::vector<int> NonZero_;
  /// Pre-integration: tau at the entries, and the integrals of tau and rgb tau up to them.
  std::vector<double> Tau_, TauCum_, ColorTauCum_;
  /// Cell of s and the fraction inside it; -1 below Lo, Size() - 1 above Hi.
  int Cell(double s, double& f) const;
};

} // namespace proxyimages

#endif
