/**
 * @brief   Exact front-to-back composition of partial proxies (one pixel).
 *
 * A ray split into consecutive segments (for example the pieces of a distributed volume)
 * yields one partial proxy per segment. Composing them front to back with the over operator
 * gives the proxy of the whole ray:
 *   attenuation_k = a_k(front) + T(front) a_k(back),  T = 1 - opacity
 *   opacity       = 1 - T(front) T(back)
 *   reference     = ref(front) + (1 - alpha(front)) ref(back)   (premultiplied RGBA)
 *   depth_l       = the nearest hit (smallest non-negative depth), -1 if neither hit;
 *   distortion_l  goes with the depth that was chosen.
 */
#ifndef ProxyCompositing_h
#define ProxyCompositing_h

#include <vector>

namespace proxyimages
{

class SegmentAccumulator;

struct PixelProxy
{
  std::vector<double> Attenuation; ///< L values
  double Opacity = 0.0;
  double Reference[4] = { 0.0, 0.0, 0.0, 0.0 };
  std::vector<double> Depth;      ///< one per isovalue, -1 = no hit
  std::vector<double> Distortion; ///< one per isovalue, -1 = no hit (distortion camera)
  /// Depth segments (DepthSegments.h): the integrator hands it every contributing sample; null
  /// when DepthSegments is Off. Not owned; Reset leaves it (the caller resets it per ray).
  SegmentAccumulator* Segments = nullptr;

  void Reset(int intervals, int isoValues);
};

/// Composes `back` behind `front`, in place in `front`.
void CompositeBehind(PixelProxy& front, const PixelProxy& back);

/// Returns front over back.
PixelProxy CompositeFrontToBack(const PixelProxy& front, const PixelProxy& back);

} // namespace proxyimages

#endif
