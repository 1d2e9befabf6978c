/**
 * @class   AttenuationPropagation
 * @brief   Estimates a pixel's attenuation distribution under a new opacity map from the one
 *          stored under the generating map (paper section 6.3, step 1). Plain C++, no VTK.
 *
 * Per interval k the change of map is summarised by ratios over the interval's scalar range
 * (tables sampled uniformly over [e_k, e_k+1], ParaView's opacity per unit distance o(s)):
 *  - extinction ratio  s_k = mean(sigma_new) / mean(sigma_old), sigma = -ln(1 - o), which is
 *    the exact ratio of the optical depth of a sample whatever its length (alpha = 1 - (1 -
 *    o)^(ds/unit) gives -ln(1 - alpha) = sigma ds / unit);
 *  - opacity ratio  r_k = mean(o_new) / mean(o_old) (for the linear method).
 * An interval whose generating opacity is zero everywhere carries no information (a_k = 0
 * whatever lies there); it is flagged as unknown when the new map gives it opacity, and its
 * estimate stays 0.
 *
 * Methods (Documentation/colour-model.md derives them):
 *  - Linear (our reading of the paper's delegation to "explorable images"): a'_k = r_k a_k,
 *    rescaled to sum to at most 1.
 *  - Layered: intervals met one after another in a given order. Layer opacity b_k = a_k / T_k
 *    with T_k the transmittance in front, b'_k = 1 - (1 - b_k)^s_k, a'_k = b'_k T'_k. Exact for
 *    nested, non-interleaved structures in that order.
 *  - Mixed: the intervals share the ray evenly. tau = -ln(1 - A), tau_k = tau a_k / A,
 *    tau'_k = s_k tau_k, a'_k = tau'_k / tau' (1 - exp(-tau')). Exact for a well-mixed medium.
 * Guards: A -> 0 (nothing to scale: a' = 0), A -> 1 (tau clamped at -ln(1e-6), the generator's
 * termination transmittance), T_k -> 0 (b_k = 1), a_k = 0 (stays 0).
 */
#ifndef ProxyAttenuationPropagation_h
#define ProxyAttenuationPropagation_h

#include <string>
#include <vector>

namespace proxyimages
{

enum class PropagationMethod
{
  Linear = 0,
  Layered = 1,
  Mixed = 2
};

class AttenuationPropagation
{
public:
  /// Per-interval ratios of a map change. `edges` holds L+1 interval edges; both tables hold
  /// n >= 2 opacities (per unit distance) over [lo, hi]. Returns false (with `error`) on bad
  /// input (sizes, non-finite values, hi <= lo).
  bool SetMaps(const std::vector<double>& edges, double lo, double hi,
    const std::vector<float>& oldOpacity, const std::vector<float>& newOpacity,
    std::string* error = nullptr);

  /// The ratios for a given map change without tables (tests): s_k and r_k per interval.
  void SetRatios(const std::vector<double>& extinction, const std::vector<double>& opacity);

  void SetMethod(PropagationMethod m) { this->Method = m; }
  PropagationMethod GetMethod() const { return this->Method; }

  /// Front-to-back order of the intervals for the layered method (a permutation of 0..L-1);
  /// empty means ascending interval index.
  void SetLayerOrder(const std::vector<int>& order) { this->Order = order; }

  int Intervals() const { return static_cast<int>(this->Extinction.size()); }
  const std::vector<double>& ExtinctionRatios() const { return this->Extinction; }
  const std::vector<double>& OpacityRatios() const { return this->OpacityRatio; }
  /// Intervals transparent in the old map but not in the new one (what they hold is unknown).
  const std::vector<int>& UnknownIntervals() const { return this->Unknown; }
  /// True when every ratio is 1 (the maps agree) except in intervals transparent in the old
  /// map: the estimate is the input. A new map transparent where the old one is not is not
  /// the identity (its estimate is 0 there).
  bool IsIdentity() const;

  /// a (L values in [0,1], summing to <= 1) to the estimate under the new map (L values).
  void Propagate(const float* a, float* out) const;

  /// Optical depth cap: -ln of the generator's termination transmittance 1e-6.
  static constexpr double MaxOpticalDepth = 13.815510557964274;

private:
  PropagationMethod Method = PropagationMethod::Mixed;
  std::vector<double> Extinction, OpacityRatio;
  std::vector<int> Unknown, Order;
  std::vector<char> OldTransparent; ///< per interval: the old map gives it no opacity
};

} // namespace proxyimages

#endif
