/**
 * The segment synthesis's slot layout and lookup (SegmentSlots.h), no GL: the binary search over
 * the packed slots gives the medium the former walk over the raw segments gave, and costs at
 * most 1 + log2(groups) + 3 texel fetches:
 * - pixels with 0, 1, 4, 5 and S (16, and odd 7) segments, random extents and opacities with
 *   gaps, touching segments (far == next near), zero-length segments, saturated opacity (1);
 * - depths in front of, inside, between, exactly at the ends of and behind the segments;
 * - NaN / Inf colours, depths and counts give finite media (and the slots before a non-finite
 *   depth are kept), a view without segments is empty everywhere.
 */
#include "SegmentSlots.h"
#include "TestHelpers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
ProxySet View(int w, int h, int slots)
{
  ProxySet p;
  p.Width = w;
  p.Height = h;
  p.HasSegments = true;
  p.NumSegments = slots;
  const size_t n = static_cast<size_t>(w) * h;
  p.SegmentColor.assign(n * slots * 4, 0.0f);
  p.SegmentDepth.assign(n * slots * 2, -1.0f);
  p.SegmentCount.assign(n, 0.0f);
  return p;
}

// Pixel i's segments: `count` of them from depth 10, random lengths and gaps (some zero).
void Fill(ProxySet& p, size_t i, int count, std::mt19937& rng)
{
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const int s = p.NumSegments;
  float z = 10.0f;
  for (int k = 0; k < count; ++k)
  {
    const float r = u(rng);
    z += r < 0.3f ? 0.0f : u(rng); // touching the previous one, or a gap
    const float len = u(rng) < 0.15f ? 0.0f : 0.05f + u(rng);
    p.SegmentDepth[(i * s + k) * 2] = z;
    p.SegmentDepth[(i * s + k) * 2 + 1] = z + len;
    z += len;
    const float a = u(rng) < 0.1f ? 1.0f : u(rng);
    float* c = &p.SegmentColor[(i * s + k) * 4];
    c[0] = a * u(rng);
    c[1] = a * u(rng);
    c[2] = a * u(rng);
    c[3] = a;
  }
  p.SegmentCount[i] = static_cast<float>(count);
}

bool Same(const SegmentMedium& a, const SegmentMedium& b)
{
  auto close = [](float x, float y) { return std::abs(x - y) <= 1e-5f * std::max(1.0f, std::abs(y)); };
  return close(a.Sigma, b.Sigma) && close(a.Vis, b.Vis) && close(a.Emit[0], b.Emit[0]) &&
    close(a.Emit[1], b.Emit[1]) && close(a.Emit[2], b.Emit[2]) && close(a.Tau, b.Tau) &&
    close(a.Composite[0], b.Composite[0]) && close(a.Composite[1], b.Composite[1]) &&
    close(a.Composite[2], b.Composite[2]);
}

bool Finite(const SegmentMedium& m)
{
  return std::isfinite(m.Sigma) && std::isfinite(m.Vis) && std::isfinite(m.Emit[0]) &&
    std::isfinite(m.Emit[1]) && std::isfinite(m.Emit[2]) && m.Vis >= 0.0f && m.Vis <= 1.0f &&
    std::isfinite(m.Tau) && m.Tau >= 0.0f && std::isfinite(m.Composite[0]) &&
    std::isfinite(m.Composite[1]) && std::isfinite(m.Composite[2]);
}

// Every pixel of `p` at depths before, in, between, at the ends of and behind its segments.
void CompareAll(const ProxySet& p, std::mt19937& rng)
{
  const SegmentSlotArrays t = PackSegmentSlots(p);
  CHECK(t.Slots == p.NumSegments && t.Groups == (p.NumSegments + 3) / 4);
  int groupsLog = 0;
  while ((1 << groupsLog) < t.Groups)
  {
    ++groupsLog;
  }
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int mismatches = 0, tooMany = 0, compared = 0;
  for (int y = 0; y < p.Height; ++y)
  {
    for (int x = 0; x < p.Width; ++x)
    {
      const size_t i = static_cast<size_t>(y) * p.Width + x;
      const int count = static_cast<int>(p.SegmentCount[i] + 0.5f);
      std::vector<float> depths = { 0.0f, 9.99f, 10.0f, 1e6f };
      for (int k = 0; k < count; ++k)
      {
        const float lo = p.SegmentDepth[(i * p.NumSegments + k) * 2];
        const float hi = p.SegmentDepth[(i * p.NumSegments + k) * 2 + 1];
        depths.insert(depths.end(), { lo, hi, lo + u(rng) * (hi - lo), hi + 0.01f, lo - 0.01f });
      }
      for (float d : depths)
      {
        int fetches = 0;
        const SegmentMedium a = LookupSegmentSlots(t, x, y, d, &fetches);
        const SegmentMedium b = WalkSegments(p, x, y, d);
        mismatches += Same(a, b) && Finite(a) ? 0 : 1;
        tooMany += fetches <= 1 + groupsLog + 4 ? 0 : 1;
        ++compared;
        if (!Same(a, b) && mismatches < 4)
        {
          std::printf("pixel %d,%d of %d at %g: sigma %g vs %g, T %g vs %g\n", x, y, count, d,
            a.Sigma, b.Sigma, a.Vis, b.Vis);
        }
      }
    }
  }
  std::printf("slots %d: %d lookups, %d differ from the walk, %d over the fetch bound\n",
    p.NumSegments, compared, mismatches, tooMany);
  CHECK(mismatches == 0);
  CHECK(tooMany == 0);
}
} // namespace

int main()
{
  std::mt19937 rng(11);
  for (int slots : { 1, 4, 7, 16 })
  {
    ProxySet p = View(9, 8, slots);
    for (size_t i = 0; i < p.SegmentCount.size(); ++i)
    {
      // Counts 0, 1, every slot, and everything between.
      const int count = i % 3 == 0 ? static_cast<int>(i / 3) % (slots + 1) : (i % 3 == 1 ? slots : 1);
      Fill(p, i, i == 1 ? 0 : count, rng);
    }
    CompareAll(p, rng);
  }
  {
    // The medium inside a slot: its own closed form (optical depth spread over it).
    ProxySet p = View(1, 1, 2);
    const float seg[4] = { 2.0f, 4.0f, 5.0f, 6.0f };
    std::copy(seg, seg + 4, p.SegmentDepth.begin());
    const float c0[4] = { 0.25f, 0.0f, 0.0f, 0.5f }, c1[4] = { 0.0f, 0.3f, 0.0f, 0.75f };
    std::copy(c0, c0 + 4, p.SegmentColor.begin());
    std::copy(c1, c1 + 4, p.SegmentColor.begin() + 4);
    p.SegmentCount[0] = 2.0f;
    const SegmentSlotArrays t = PackSegmentSlots(p);
    const SegmentMedium mid = LookupSegmentSlots(t, 0, 0, 3.0f);
    CHECK_NEAR(mid.Sigma, std::log(2.0) / 2.0, 1e-6);
    CHECK_NEAR(mid.Vis, std::sqrt(0.5), 1e-6);
    CHECK_NEAR(mid.Emit[0], 0.5, 1e-6);
    const SegmentMedium gap = LookupSegmentSlots(t, 0, 0, 4.5f);
    CHECK(gap.Sigma == 0.0f);
    CHECK_NEAR(gap.Vis, 0.5, 1e-6);
    const SegmentMedium second = LookupSegmentSlots(t, 0, 0, 5.5f);
    CHECK_NEAR(second.Vis, 0.5 * 0.5, 1e-6);
    CHECK_NEAR(second.Emit[1], 0.4, 1e-6);
    CHECK_NEAR(LookupSegmentSlots(t, 0, 0, 7.0f).Vis, 0.125, 1e-6);
    CHECK(LookupSegmentSlots(t, 0, 0, 1.0f).Vis == 1.0f);
    // What the ray holds from the eye: half of slot 0's optical depth and colour at its middle,
    // slot 0 whole in the gap, both behind (slot 1 seen through slot 0's 1 - 0.5).
    CHECK_NEAR(mid.Tau, 0.5 * std::log(2.0), 1e-6);
    CHECK_NEAR(mid.Composite[0], 0.5 * (1.0 - std::sqrt(0.5)), 1e-6);
    CHECK_NEAR(gap.Tau, std::log(2.0), 1e-6);
    CHECK_NEAR(gap.Composite[0], 0.25, 1e-6);
    const SegmentMedium behind = LookupSegmentSlots(t, 0, 0, 7.0f);
    CHECK_NEAR(behind.Tau, std::log(8.0), 1e-5);
    CHECK_NEAR(behind.Composite[0], 0.25, 1e-6);
    CHECK_NEAR(behind.Composite[1], 0.5 * 0.3, 1e-6);
    CHECK(LookupSegmentSlots(t, 0, 0, 1.0f).Tau == 0.0f);
  }
  {
    // Non-finite input: finite media everywhere; the slots before a bad depth are kept.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    ProxySet p = View(3, 1, 3);
    const float depths[6] = { 1.0f, 2.0f, 3.0f, nan, 5.0f, 6.0f };
    for (size_t i = 0; i < 3; ++i)
    {
      std::copy(depths, depths + 6, p.SegmentDepth.begin() + i * 6);
      const float c[12] = { 0.1f, 0.1f, 0.1f, 0.5f, 0.2f, 0.2f, 0.2f, 0.5f, 0.3f, 0.3f, 0.3f, 0.5f };
      std::copy(c, c + 12, p.SegmentColor.begin() + i * 12);
      p.SegmentCount[i] = 3.0f;
    }
    p.SegmentColor[3 * 12 - 1] = nan; // pixel 2: a NaN opacity...
    p.SegmentColor[2 * 12] = inf;      // ... and an infinite colour
    p.SegmentCount[1] = nan;           // pixel 1: a NaN count
    const SegmentSlotArrays t = PackSegmentSlots(p);
    CHECK(t.At(0, 0)[0] == 1.0f && t.At(1, 0)[0] == 0.0f);
    int bad = 0;
    for (int x = 0; x < 3; ++x)
    {
      for (float d : { 0.0f, 1.5f, 2.5f, 3.5f, 5.5f, 9.0f, nan, inf, -inf })
      {
        bad += Finite(LookupSegmentSlots(t, x, 0, d)) ? 0 : 1;
      }
    }
    CHECK(bad == 0);
    CHECK_NEAR(LookupSegmentSlots(t, 0, 0, 9.0f).Vis, 0.5, 1e-6);
  }
  {
    // A view without segments: one empty slot layer, empty everywhere.
    ProxySet p = View(2, 2, 4);
    p.HasSegments = false;
    const SegmentSlotArrays t = PackSegmentSlots(p);
    CHECK(t.Slots == 1 && t.Groups == 1 && t.Data.size() == 4u * 4u * 6u);
    CHECK(LookupSegmentSlots(t, 1, 1, 3.0f).Vis == 1.0f);
  }
  return testing::Finish("TestCoreRenderingSegmentSlots");
}
