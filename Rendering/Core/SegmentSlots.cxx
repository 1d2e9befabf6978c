#include "SegmentSlots.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
namespace
{
float Finite(float v)
{
  return std::isfinite(v) ? v : 0.0f;
}

// The opacity a slot's extinction is made of (saturated opacity stays finite).
float SlotAlpha(float a)
{
  return std::min(std::max(Finite(a), 0.0f), 1.0f - 1e-6f);
}

float SlotSigma(float a, float lo, float hi)
{
  const float len = std::max(hi - lo, 1e-6f * std::max(1.0f, std::abs(hi)));
  return -std::log(1.0f - a) / len;
}

// One pixel's slots into the layers.
void PackPixel(const ProxySet& p, size_t i, SegmentSlotArrays& t)
{
  const int s = t.Slots;
  const float rawCount = Finite(p.SegmentCount[i]);
  int count = std::min(s, std::max(0, static_cast<int>(rawCount + 0.5f)));
  for (int k = 0; k < count; ++k)
  {
    const float* d = &p.SegmentDepth[(i * s + k) * 2];
    if (!std::isfinite(d[0]) || !std::isfinite(d[1]))
    {
      count = k;
    }
  }
  float transmit = 1.0f, after = 1.0f, prevFar = -SegmentSlotArrays::Big, first = -1.0f;
  float tau = 0.0f, composite[3] = { 0.0f, 0.0f, 0.0f };
  auto setPrefix = [&](int k) {
    float* q = t.At(i, t.PrefixTexel(k));
    std::copy(composite, composite + 3, q);
    q[3] = tau;
  };
  for (int k = 0; k < count; ++k)
  {
    setPrefix(k);
    const float* c = &p.SegmentColor[(i * s + k) * 4];
    const float* d = &p.SegmentDepth[(i * s + k) * 2];
    const float lo = k == 0 ? d[0] : std::max(d[0], prevFar);
    const float hi = std::max(d[1], lo);
    const float a = SlotAlpha(c[3]);
    float* slot = t.At(i, t.SlotTexel(k));
    slot[0] = lo;
    slot[1] = prevFar;
    slot[2] = transmit;
    slot[3] = SlotSigma(a, lo, hi);
    float* e = t.At(i, t.EmissionTexel(k));
    for (int j = 0; j < 3; ++j)
    {
      e[j] = a > 1e-8f ? Finite(c[j]) / a : 0.0f;
    }
    e[3] = a;
    for (int j = 0; j < 3; ++j)
    {
      composite[j] += transmit * a * e[j];
    }
    tau -= std::log(1.0f - a);
    t.At(i, t.FarTexel(k / 4))[k & 3] = hi;
    first = k == 0 ? lo : first;
    prevFar = hi;
    transmit *= 1.0f - a;
    after *= 1.0f - std::min(1.0f, std::max(0.0f, Finite(c[3])));
  }
  setPrefix(t.Slots);
  float* info = t.At(i, 0);
  info[0] = static_cast<float>(count);
  info[1] = first;
  info[2] = count > 0 ? prevFar : -1.0f;
  info[3] = after;
}
} // namespace

SegmentSlotArrays PackSegmentSlots(const ProxySet& p)
{
  SegmentSlotArrays t;
  t.Width = p.Width;
  t.Height = p.Height;
  const size_t n = static_cast<size_t>(p.Width) * p.Height;
  const bool any = p.HasSegments && p.NumSegments > 0 && p.SegmentCount.size() >= n &&
    p.SegmentColor.size() >= n * p.NumSegments * 4 && p.SegmentDepth.size() >= n * p.NumSegments * 2;
  t.Slots = any ? p.NumSegments : 1;
  t.Groups = (t.Slots + 3) / 4;
  t.Data.assign(4 * n * t.Texels(), 0.0f);
  for (size_t i = 0; i < n; ++i)
  {
    std::fill(t.At(i, t.FarTexel(0)), t.At(i, t.FarTexel(0)) + 4 * t.Groups, SegmentSlotArrays::Big);
    if (any)
    {
      PackPixel(p, i, t);
    }
  }
  return t;
}

SegmentMedium LookupSegmentSlots(const SegmentSlotArrays& t, int x, int y, float d, int* fetches)
{
  const size_t i = static_cast<size_t>(y) * t.Width + x;
  int fetched = 0;
  auto fetch = [&](int texel) {
    ++fetched;
    return t.At(i, texel);
  };
  SegmentMedium m;
  const float* info = fetch(0);
  const int count = static_cast<int>(info[0] + 0.5f);
  if (count == 0 || d < info[1])
  {
    // In front of the first segment (or none): seen, empty.
  }
  else if (d > info[2])
  {
    m.Vis = info[3]; // behind the last: seen through all of them
    const float* q = fetch(t.PrefixTexel(t.Slots));
    std::copy(q, q + 3, m.Composite);
    m.Tau = q[3];
  }
  else
  {
    // The first group of four whose last far end is at or beyond d, then the slot in it.
    int lo = 0, hi = (count + 3) / 4 - 1;
    while (lo < hi)
    {
      const int mid = (lo + hi) / 2;
      if (fetch(t.FarTexel(mid))[3] >= d)
      {
        hi = mid;
      }
      else
      {
        lo = mid + 1;
      }
    }
    const float* fars = fetch(t.FarTexel(lo));
    const int k = 4 * lo + (fars[0] < d) + (fars[1] < d) + (fars[2] < d);
    const float* slot = fetch(t.SlotTexel(k));
    const float* q = fetch(t.PrefixTexel(k));
    m.Vis = slot[2];
    std::copy(q, q + 3, m.Composite);
    m.Tau = q[3];
    if (d >= slot[0])
    {
      const float* e = fetch(t.EmissionTexel(k));
      m.Sigma = slot[3];
      std::copy(e, e + 3, m.Emit);
      const float inside = m.Sigma * (d - slot[0]);
      const float vis = m.Vis * std::exp(-inside);
      for (int j = 0; j < 3; ++j)
      {
        m.Composite[j] += (m.Vis - vis) * m.Emit[j];
      }
      m.Tau += inside;
      m.Vis = vis;
    }
  }
  if (fetches)
  {
    *fetches += fetched;
  }
  return m;
}

SegmentMedium WalkSegments(const ProxySet& p, int x, int y, float d)
{
  SegmentMedium m;
  const int s = std::max(1, p.NumSegments);
  const size_t i = static_cast<size_t>(y) * p.Width + x;
  const int count = std::min(s, std::max(0, static_cast<int>(p.SegmentCount[i] + 0.5f)));
  if (count == 0 || d < p.SegmentDepth[i * s * 2])
  {
    return m;
  }
  for (int k = 0; k < count; ++k)
  {
    const float* c = &p.SegmentColor[(i * s + k) * 4];
    const float lo = p.SegmentDepth[(i * s + k) * 2], hi = p.SegmentDepth[(i * s + k) * 2 + 1];
    if (d < lo)
    {
      return m; // in the gap before slot k
    }
    const float a = std::min(std::max(c[3], 0.0f), 1.0f - 1e-6f);
    float emit[3];
    for (int j = 0; j < 3; ++j)
    {
      emit[j] = a > 1e-8f ? c[j] / a : 0.0f;
    }
    if (d <= hi)
    {
      m.Sigma = SlotSigma(a, lo, hi);
      std::copy(emit, emit + 3, m.Emit);
      const float vis = m.Vis * std::exp(-m.Sigma * (d - lo));
      for (int j = 0; j < 3; ++j)
      {
        m.Composite[j] += (m.Vis - vis) * emit[j];
      }
      m.Tau += m.Sigma * (d - lo);
      m.Vis = vis;
      return m;
    }
    for (int j = 0; j < 3; ++j)
    {
      m.Composite[j] += m.Vis * a * emit[j];
    }
    m.Tau -= std::log(1.0f - a);
    m.Vis *= 1.0f - a;
  }
  // Behind the last segment (the former shader took the product of the unclamped opacities).
  float after = 1.0f;
  for (int k = 0; k < count; ++k)
  {
    after *= 1.0f - std::min(1.0f, std::max(0.0f, p.SegmentColor[(i * s + k) * 4 + 3]));
  }
  m.Vis = after;
  return m;
}
} // namespace render
} // namespace proxyimages
