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
 * extinction. The layout: one RGBA float texel run per pixel (pixel i = y * Width + x), so a
 * lookup reads neighbouring memory (a 3D texture of Texels() x Width x Height):
 * - texel 0: (count, first near, last far, transmittance behind every slot);
 * - texels 1 .. Groups: the far ends of slots 4g .. 4g + 3 (Big past the pixel's count);
 * - texel 1 + Groups + k: slot k's (near, far of slot k - 1 (-Big for k = 0), transmittance in
 *   front of it, extinction);
 * - texel 1 + Groups + Slots + k: slot k's emission colour rgb / a (0 where a <= 1e-8), and a;
 * - texel 1 + Groups + 2 Slots + k: what the ray holds in front of slot k, composited from the
 *   eye: (premultiplied colour rgb, optical depth), and texel 1 + Groups + 3 Slots the same behind
 *   every slot. With them the synthesis integrates the medium exactly between any two depths of a
 *   ray (the colour and optical depth at d minus those at d'), so a march step of any length
 *   counts every slot it crosses (PrefixTexel).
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
  int Groups = 1; ///< far-end texels: ceil(Slots / 4)
  std::vector<float> Data; ///< 4 * Texels() per pixel
  int Texels() const { return 2 + this->Groups + 3 * this->Slots; }
  int FarTexel(int g) const { return 1 + g; }
  int SlotTexel(int k) const { return 1 + this->Groups + k; }
  int EmissionTexel(int k) const { return 1 + this->Groups + this->Slots + k; }
  /// k in [0, Slots]: Slots is the texel behind every slot.
  int PrefixTexel(int k) const { return 1 + this->Groups + 2 * this->Slots + k; }
  float* At(size_t pixel, int texel) { return &this->Data[(pixel * this->Texels() + texel) * 4]; }
  const float* At(size_t pixel, int texel) const
  {
    return &this->Data[(pixel * this->Texels() + texel) * 4];
  }
};

/// The medium at one point of a pixel's ray: extinction per unit length, emission colour, and
/// the transmittance from the eye to the point; and what the ray holds from the eye to the point:
/// its optical depth and its premultiplied colour composited front to back.
struct SegmentMedium
{
  float Sigma = 0.0f;
  float Emit[3] = { 0.0f, 0.0f, 0.0f };
  float Vis = 1.0f;
  float Tau = 0.0f;
  float Composite[3] = { 0.0f, 0.0f, 0.0f };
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
