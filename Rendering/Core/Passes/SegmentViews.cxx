#include "SegmentViews.h"

#include "FrameContext.h"
#include "ProxyGeometry.h"
#include "SegmentOccupancy.h"
#include "SegmentSlots.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace proxyimages
{
namespace render
{
namespace
{
// Lays one view's segments out into its texture (SegmentSlots.h): one texel run per pixel, the
// run along x, the pixel's column along y and its row along z.
void UploadSegments(const ProxySet& p, SegmentTextures& t)
{
  const SegmentSlotArrays a = PackSegmentSlots(p);
  t.Segments.Allocate3D(a.Texels(), a.Width, a.Height, a.Data.data());
  t.Version = p.Version;
}

// The occupancy grid of the chosen views over the march bounds, rebuilt when they change.
constexpr int OccupancyCells = 48;
void EnsureOccupancy(FrameContext& ctx)
{
  FrameResources& r = ctx.Resources;
  std::vector<double> key(ctx.MarchBounds, ctx.MarchBounds + 6);
  for (const ProxySet* p : ctx.SegmentViews)
  {
    key.push_back(p->Version);
  }
  if (r.Occupancy && key == r.OccupancyKey)
  {
    return;
  }
  const std::vector<unsigned char> cells =
    SegmentOccupancy(ctx.SegmentViews, ctx.MarchBounds, OccupancyCells);
  const std::vector<unsigned char> dist = OccupancyDistance(cells, OccupancyCells, 16);
  std::vector<float> texels(4 * cells.size(), 0.0f);
  for (size_t i = 0; i < cells.size(); ++i)
  {
    texels[4 * i] = cells[i] ? 1.0f : 0.0f;
    texels[4 * i + 1] = static_cast<float>(dist[i]); // the empty-space leap (SegmentOccupancy.h)
  }
  r.Occupancy.Allocate3D(OccupancyCells, OccupancyCells, OccupancyCells, texels.data());
  r.OccupancyKey = key;
}

SegmentTextures& Ensure(FrameResources& r, const ProxySet& p)
{
  auto& cache = r.SegmentViews;
  for (SegmentTextures& t : cache)
  {
    if (t.Version == p.Version && t.Segments)
    {
      t.LastUse = r.FrameNumber;
      return t;
    }
  }
  // A new entry, or the least recently used one not used this frame (at most 8 are kept).
  SegmentTextures* slot = nullptr;
  if (cache.size() < 8)
  {
    cache.emplace_back();
    slot = &cache.back();
  }
  else
  {
    slot = &*std::min_element(cache.begin(), cache.end(),
      [](const SegmentTextures& a, const SegmentTextures& b) { return a.LastUse < b.LastUse; });
  }
  UploadSegments(p, *slot);
  slot->LastUse = r.FrameNumber;
  return *slot;
}

void SetView(gl::Program& prog, int v, const ProxySet& p)
{
  const ProxyCamera cam(p.Camera);
  auto name = [v](const char* base) { return std::string(base) + "[" + std::to_string(v) + "]"; };
  auto set3 = [&](const char* base, const glm::dvec3& x) {
    const float f[3] = { float(x.x), float(x.y), float(x.z) };
    prog.Set3(name(base).c_str(), f);
  };
  prog.Set(name("uSModel").c_str(), static_cast<int>(p.Camera.Model));
  set3("uSPos", p.Camera.Position);
  set3("uSRight", cam.Right());
  set3("uSUp", cam.Up());
  set3("uSFwd", cam.Forward());
  prog.Set(name("uSScale").c_str(), static_cast<float>(cam.PixelsPerPlaneUnit()));
  const float pole[2] = { float(cam.Pole().x), float(cam.Pole().y) };
  prog.Set2(name("uSPole").c_str(), pole);
  const float size[2] = { float(p.Width), float(p.Height) };
  prog.Set2(name("uSSize").c_str(), size);
  // The slot layers before the far-end layers (SegmentSlots.h). The generator's segments span
  // exactly the ray extent their matter came from (pre-integrated segments between ray points,
  // Filters/Core/DepthSegments.h): no padding.
  prog.Set(name("uSSlots").c_str(), p.HasSegments ? std::max(1, p.NumSegments) : 1);
}
} // namespace

std::vector<double> SegmentViewsKey(const FrameContext& ctx)
{
  const CameraSpec& v = ctx.View.Camera;
  std::vector<double> key = { double(v.Model), v.Position.x, v.Position.y, v.Position.z,
    v.FocalPoint.x, v.FocalPoint.y, v.FocalPoint.z, v.ViewUp.x, v.ViewUp.y, v.ViewUp.z,
    v.ViewAngle, v.ParallelScale, double(ctx.VW), double(ctx.VH), ctx.View.Near, ctx.View.Far,
    double(ctx.Settings.SegmentSteps), double(ctx.Settings.SegmentReduction) };
  for (const ProxySet* p : ctx.SegmentViews)
  {
    key.push_back(p->Version);
  }
  return key;
}

void BindSegmentViews(FrameContext& ctx, gl::Program& prog)
{
  FrameResources& r = ctx.Resources;
  prog.Use();
  const int views = std::min<int>(MaxSegmentViews, static_cast<int>(ctx.SegmentViews.size()));
  // Every upload first: making a texture binds it on the active unit, which would replace an
  // earlier view's binding there.
  std::vector<const SegmentTextures*> textures;
  for (int v = 0; v < views; ++v)
  {
    textures.push_back(&Ensure(r, *ctx.SegmentViews[v]));
  }
  for (int v = 0; v < views; ++v)
  {
    // Ensure() may have moved entries (the cache grows): look each one up again.
    textures[v] = &Ensure(r, *ctx.SegmentViews[v]);
  }
  EnsureOccupancy(ctx);
  r.Occupancy.Bind(MaxSegmentViews);
  prog.Set("uOccupancy", MaxSegmentViews);
  for (int v = 0; v < MaxSegmentViews; ++v)
  {
    // Unused slots repeat view 0 (every sampler must name a texture of its type).
    const ProxySet& p = *ctx.SegmentViews[v < views ? v : 0];
    const SegmentTextures& t = *textures[v < views ? v : 0];
    t.Segments.Bind(v);
    prog.Set(("uSeg" + std::to_string(v)).c_str(), v);
    SetView(prog, v, p);
  }
  prog.Set("uNumViews", views);
  const double* b = ctx.MarchBounds;
  const float bmin[3] = { float(b[0]), float(b[2]), float(b[4]) };
  const float bmax[3] = { float(b[1]), float(b[3]), float(b[5]) };
  prog.Set3("uBoundsMin", bmin);
  prog.Set3("uBoundsMax", bmax);
  const float vsize[2] = { float(ctx.VW), float(ctx.VH) };
  prog.Set2("uViewSize", vsize);
  prog.Set2("uMarchSize", vsize); // every pixel of the view (SegmentSynthesisPass may reduce it)
  prog.Set("uFoldRows", 0);
  prog.Set("uNear", static_cast<float>(ctx.View.Near));
  prog.Set("uFar", static_cast<float>(ctx.View.Far));
  prog.Set("uSteps", std::max(1, ctx.Settings.SegmentSteps));
  prog.Set("uFloorAngle", static_cast<float>(0.5 * 3.14159265358979323846 / 180.0));
  FrameContext::SetCamera(prog, 'V', ctx.ViewCam);
}

void SegmentViewBox(const FrameContext& ctx, int rect[4])
{
  const double* b = ctx.MarchBounds;
  int r[4] = { 1 << 30, 1 << 30, -(1 << 30), -(1 << 30) };
  const bool any =
    GrowViewBox(ctx.ViewCam, glm::dvec3(b[0], b[2], b[4]), glm::dvec3(b[1], b[3], b[5]), r);
  for (int k = 0; k < 4; ++k)
  {
    rect[k] = any ? r[k] : 0;
  }
  if (any)
  {
    rect[0] = std::max(0, rect[0]);
    rect[1] = std::max(0, rect[1]);
    rect[2] = std::min(ctx.VW, rect[2]);
    rect[3] = std::min(ctx.VH, rect[3]);
  }
}
} // namespace render
} // namespace proxyimages
