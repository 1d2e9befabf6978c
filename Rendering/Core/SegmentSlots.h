/**
 * One view's depth segments laid out for the segment synthesis's lookup
 * (Shaders/ProxySegmentSynthesis_fs.glsl), and that lookup on the CPU. VTK-free, no GL
 * (TestCoreRenderingSegmentSlots).
 *
 * A pixel's segments define a piecewise-constant medium along its ray: slot k spans
 * [near_k, far_k] with optical depth -ln(1 - a_k) spread evenly over it and emission
 * rgb_k / a_k. The medium at ray distance d is found by a binary search over the slots' far
 * ends instead of a walk over the slots, so everything the walk accumulated is precomputed
 * here: per slot the transmittance in front of it (the prefix product of 1 - a) and its
 * extinction. The layout (all RGBA float, pixel i = y * Width + x fastest, then the layer):
 * - Slots, Slots + Groups layers: layer k < Slots holds slot k's (near, far of slot k - 1
 *   (-Big for k = 0), transmittance in front of it, extinction); layer Slots + g holds the far
 *   ends of slots 4g .. 4g + 3 (Big past the pixel's count);
 * - Emission, Slots layers: slot k's emission colour rgb / a (0 where a <= 1e-8), and a;
 * - Info, 1 layer: (count, first near, last far, transmittance behind every slot).
 * Slots are made monotone (near_k >= far_(k-1), far_k >= near_k: the generator's are already),
 * slots from the first non-finite depth on are dropped, non-finite colours count as empty.
 */
#ifndef ProxyImages_SegmentSlots_h
#define ProxyImages_SegmentSlots_h

#include "ProxySet.h"

#include <vector>

namespace proxyimages
{
namespace render
{
struct SegmentSlotArrays
{
  static constexpr float Big = 3.0e38f;
  int Width = 0, Height = 0;
  int Slots = 1;  ///< slot layers (MaximumSegments, at least 1)
  int Groups = 1; ///< far-end layers: ceil(Slots / 4)
  std::vector<float> Slots4, Emission, Info;
};

/// The medium at one point of a pixel's ray: extinction per unit length, emission colour, and
/// the transmittance from the eye to the point.
struct SegmentMedium
{
  float Sigma = 0.0f;
  float Emit[3] = { 0.0f, 0.0f, 0.0f };
  float Vis = 1.0f;
};

/// Lays out the view's segments (p.HasSegments; an empty layout of one slot otherwise).
SegmentSlotArrays PackSegmentSlots(const ProxySet& p);

/// The shader's lookup on the packed arrays, step for step (the texel fetches it makes are
/// counted into `fetches` when given).
SegmentMedium LookupSegmentSlots(const SegmentSlotArrays& t, int x, int y, float d,
  int* fetches = nullptr);

/// The former shader's lookup, a walk over the raw arrays front to back: the reference.
SegmentMedium WalkSegments(const ProxySet& p, int x, int y, float d);
} // namespace render
} // namespace proxyimages

#endif
