/**
 * The pass library's CPU geometry (Rendering/Core/ProxyGeometry.h), no GL context:
 * - BuildLayerSurface: every hit's world point lies on its pixel ray at the stored depth
 *   (perspective and orthographic against ProxyCamera::PixelRay at the pixel centre, volume
 *   distortion against the closed form of its ray); the kept triangles are exactly those of an
 *   independent brute force of the rule (three hits, depth range <= threshold footprints of the
 *   nearest), with hand-listed cases (a full 4x3 image, a hole), a depth step at 0.999 and 1.001
 *   of the threshold in both directions, at depth scales 1e-6, 1 and 1e6; FrontLayer takes the
 *   nearest hit of the used layers; the box is that of the kept vertices; an all-miss image has
 *   no triangle and an empty box; NaN and infinite depths are no hits (no non-finite point in a
 *   kept triangle, in the box, the shell or the radiality); the pole pixel of an odd-sized
 *   volume distortion image is finite and on the axis, whatever distortion is stored there;
 *   volume distortion meshes close their gaps in the pinhole image (the image edge, a depth
 *   jump at k = 0 and the gap the warp opens at k = 1) and keep interior points exact;
 * - RadialityAngles: planes facing an orthographic camera give 0, tilted planes atan of their
 *   slope, a plane facing a perspective camera the off-axis angle of each ray; isolated pixels
 *   and depth jumps over the threshold give 90; PredictedRotationError is 0 at 0 degrees and a
 *   step function of the angle;
 * - BuildShellColumns: columns exactly at the pixels the front mesh does not cover (brute force),
 *   at the pixel centre and stored distance, -1-k where a corner leaves the bounds, a box holding
 *   every column corner; BuildShellBack: points pushed back by exactly `thickness` along the ray;
 * - ShellThickness closed form; BackFaceReachable at 30/89/91/120 degrees (orthographic) and
 *   with perspective fields and bounds spheres; GrowViewBox's pixel rectangle (margin, clamps,
 *   union), a box behind the eye, an empty box.
 */
#include "ProxyCamera.h"
#include "ProxyGeometry.h"
#include "ProxySet.h"
#include "TestHelpers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
constexpr double Pi = 3.14159265358979323846;
using Tri = std::array<unsigned int, 3>;

bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// A generic pose (not axis aligned), scaled by `s`.
CameraSpec Generic(CameraModelType model, int w, int h, double s = 1.0)
{
  CameraSpec c;
  c.Model = model;
  c.Position = s * glm::dvec3(1.0, 2.0, 3.0);
  c.FocalPoint = s * glm::dvec3(1.5, 1.0, -6.0);
  c.ViewUp = glm::dvec3(0.1, 1.0, 0.0);
  c.ViewAngle = 30.0;
  c.ParallelScale = 2.0 * s;
  c.Width = w;
  c.Height = h;
  return c;
}

/// Eye at `eye` looking down -z, up +y: right = +x, up = +y.
CameraSpec Axis(CameraModelType model, int w, int h, const glm::dvec3& eye = glm::dvec3(0.0))
{
  CameraSpec c;
  c.Model = model;
  c.Position = eye;
  c.FocalPoint = eye - glm::dvec3(0.0, 0.0, 1.0);
  c.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  c.ViewAngle = 40.0;
  c.ParallelScale = 0.5 * h; // one world unit per pixel
  c.Width = w;
  c.Height = h;
  return c;
}

/// Pixels per plane unit, from the spec (not from ProxyCamera).
double PlaneScale(const CameraSpec& c)
{
  if (c.Model == CameraModelType::Orthographic)
  {
    return c.Height / (2.0 * c.ParallelScale);
  }
  return c.Height / (2.0 * std::tan(0.5 * c.ViewAngle * Pi / 180.0));
}

ProxySet MakeSet(const CameraSpec& c, const std::vector<std::vector<float>>& layers)
{
  ProxySet s;
  s.Version = 1.0;
  s.Camera = c;
  s.Width = c.Width;
  s.Height = c.Height;
  s.NumLayers = static_cast<int>(layers.size());
  const size_t n = static_cast<size_t>(c.Width) * c.Height;
  s.Depth.assign(4 * n, -1.0f);
  s.Distortion.assign(4 * n, 0.0f);
  for (size_t l = 0; l < layers.size(); ++l)
  {
    for (size_t k = 0; k < n; ++k)
    {
      s.Depth[4 * k + l] = layers[l][k];
    }
  }
  return s;
}

/// A w x h volume distortion camera on the axis with k = 0.3 and z0 = 20: at that depth the
/// proxy pixels are the pinhole pixels.
CameraSpec DistortionPlaneCamera(int w, int h)
{
  CameraSpec c = Axis(CameraModelType::VolumeDistortion, w, h);
  c.DistortionStrength = 0.3;
  c.DistortionNearDepth = 20.0;
  return c;
}

/// Distortion proxies of a plane facing camera c at depth 20, hit where inside(i, j).
template <class Inside>
ProxySet DistortionPlane(const CameraSpec& c, Inside inside)
{
  const ProxyCamera cam(c);
  const int w = c.Width, h = c.Height;
  ProxySet set = MakeSet(c, { std::vector<float>(static_cast<size_t>(w) * h, -1.0f) });
  set.HasDistortion = true;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      if (!inside(i, j))
      {
        continue;
      }
      const size_t p = static_cast<size_t>(j) * w + i;
      const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
      const double tt = (20.0 - glm::dot(r.Origin - c.Position, cam.Forward())) /
        glm::dot(r.Direction, cam.Forward());
      set.Depth[4 * p] = static_cast<float>(tt);
      set.Distortion[4 * p] = static_cast<float>(
        cam.Distortion(glm::dvec2(i + 0.5, j + 0.5), r.Origin + tt * r.Direction));
    }
  }
  return set;
}

bool Hit(float t)
{
  return std::isfinite(t) && t >= 0.0f;
}

/// The rule, written from its description: per 2x2 block (a, a+1, a+w+1) then (a, a+w+1, a+w),
/// kept when all three hit and max - min <= threshold * footprint(min).
std::vector<Tri> ExpectedTriangles(
  int w, int h, const std::vector<float>& t, bool ortho, double scale, double threshold)
{
  std::vector<Tri> out;
  auto keep = [&](const Tri& tri) {
    double lo = 1e300, hi = -1e300;
    for (unsigned int v : tri)
    {
      if (!Hit(t[v]))
      {
        return false;
      }
      lo = std::min(lo, static_cast<double>(t[v]));
      hi = std::max(hi, static_cast<double>(t[v]));
    }
    const double footprint = (ortho ? 1.0 : lo) / scale;
    return hi - lo <= threshold * footprint;
  };
  const unsigned int uw = static_cast<unsigned int>(w);
  for (int j = 0; j + 1 < h; ++j)
  {
    for (int i = 0; i + 1 < w; ++i)
    {
      const unsigned int a = static_cast<unsigned int>(j * w + i);
      const Tri t1{ a, a + 1, a + uw + 1 }, t2{ a, a + uw + 1, a + uw };
      if (keep(t1))
      {
        out.push_back(t1);
      }
      if (keep(t2))
      {
        out.push_back(t2);
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Tri> Triangles(const LayerSurface& s)
{
  std::vector<Tri> out;
  CHECK(s.Indices.size() % 3 == 0);
  for (size_t q = 0; q + 2 < s.Indices.size(); q += 3)
  {
    out.push_back({ s.Indices[q], s.Indices[q + 1], s.Indices[q + 2] });
  }
  std::sort(out.begin(), out.end());
  return out;
}

glm::dvec3 Point(const LayerSurface& s, size_t k)
{
  return glm::dvec3(s.Xyz[3 * k], s.Xyz[3 * k + 1], s.Xyz[3 * k + 2]);
}

/// The front-most hit of the first `numLayers` layers per pixel (-1 none).
std::vector<float> FrontDepths(const ProxySet& s)
{
  std::vector<float> t(static_cast<size_t>(s.Width) * s.Height, -1.0f);
  for (size_t k = 0; k < t.size(); ++k)
  {
    for (int l = 0; l < s.NumLayers; ++l)
    {
      const float d = s.Depth[4 * k + l];
      if (Hit(d) && (t[k] < 0.0f || d < t[k]))
      {
        t[k] = d;
      }
    }
  }
  return t;
}

/// Checks a surface's points against PixelRay, its triangles against the brute force and its
/// box against the kept vertices; returns the number of kept triangles.
size_t CheckSurface(const ProxySet& set, const ProxyCamera& cam, const LayerSurface& surf,
  const std::vector<float>& t, double threshold)
{
  const int w = set.Width, h = set.Height;
  const size_t n = static_cast<size_t>(w) * h;
  CHECK(surf.T.size() == n);
  CHECK(surf.Xyz.size() == 3 * n);
  if (surf.T.size() != n || surf.Xyz.size() != 3 * n)
  {
    return 0;
  }
  std::vector<glm::dvec3> expected(n);
  double worst = 0.0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t k = static_cast<size_t>(j) * w + i;
      if (!Hit(t[k]))
      {
        CHECK(surf.T[k] < 0.0f);
        continue;
      }
      CHECK(surf.T[k] == t[k]);
      const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
      expected[k] = r.Origin + static_cast<double>(t[k]) * r.Direction;
      const double size = glm::length(expected[k]) + glm::length(set.Camera.Position) + t[k];
      worst = std::max(worst, glm::length(Point(surf, k) - expected[k]) / size);
    }
  }
  // Float storage of the points: a few float epsilons of the scene's size.
  CHECK(worst <= 1e-6);
  const bool ortho = set.Camera.Model == CameraModelType::Orthographic;
  const std::vector<Tri> want = ExpectedTriangles(w, h, t, ortho, PlaneScale(set.Camera), threshold);
  const std::vector<Tri> got = Triangles(surf);
  CHECK(got == want);
  if (want.empty())
  {
    CHECK(surf.Lo.x > surf.Hi.x && surf.Lo.y > surf.Hi.y && surf.Lo.z > surf.Hi.z);
    return got.size();
  }
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const Tri& tri : want)
  {
    for (unsigned int v : tri)
    {
      lo = glm::min(lo, expected[v]);
      hi = glm::max(hi, expected[v]);
    }
  }
  const double size = glm::length(hi) + glm::length(lo) + glm::length(set.Camera.Position);
  CHECK(Finite(surf.Lo) && Finite(surf.Hi));
  CHECK(glm::length(surf.Lo - lo) <= 1e-6 * size);
  CHECK(glm::length(surf.Hi - hi) <= 1e-6 * size);
  return got.size();
}

// ---------------------------------------------------------------------------------------------
void TestPointsOnRays()
{
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    for (const auto& size : { std::array<int, 2>{ 4, 3 }, std::array<int, 2>{ 5, 5 } })
    {
      const int w = size[0], h = size[1];
      std::vector<float> t(static_cast<size_t>(w) * h);
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          t[j * w + i] = static_cast<float>(3.0 + 0.1 * i + 0.05 * j + 0.01 * i * j);
        }
      }
      t[1] = -1.0f; // a hole
      const ProxySet set = MakeSet(Generic(model, w, h), { t });
      const ProxyCamera cam(set.Camera);
      const LayerSurface s0 = BuildLayerSurface(set, cam, 0, 8.0);
      const size_t kept = CheckSurface(set, cam, s0, t, 8.0);
      // Every block but the one of the hole's two triangles... (hole at pixel 1 of row 0: the
      // blocks at i = 0 and i = 1 of row 0 lose (0,1,w+1) and both of block 1 -> 3 lost).
      CHECK(kept == static_cast<size_t>(2 * (w - 1) * (h - 1) - 3));
      const LayerSurface sf = BuildLayerSurface(set, cam, FrontLayer, 8.0);
      CheckSurface(set, cam, sf, t, 8.0);
      CHECK(sf.Indices == s0.Indices);
    }
  }
}

/// The volume distortion camera (eye at the origin looking down -z): at camera depth z the ray
/// of plane point Q sits laterally at z0 (Q - F) + z F, F = Q / (1 + k); its distance is
/// t = z sqrt(1 + |F|^2) and its stored distortion |Q| k / (1 + k) (1 - z0 / z) pixels.
void TestVolumeDistortionPoints(int w, int h)
{
  CameraSpec c = Axis(CameraModelType::VolumeDistortion, w, h);
  c.DistortionStrength = 0.8;
  c.DistortionNearDepth = 4.0;
  const double k = c.DistortionStrength, z0 = c.DistortionNearDepth, scale = PlaneScale(c);
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<float> t(n), dist(n);
  std::vector<glm::dvec3> expected(n);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t p = static_cast<size_t>(j) * w + i;
      const glm::dvec2 q((i + 0.5 - 0.5 * w) / scale, (j + 0.5 - 0.5 * h) / scale);
      const glm::dvec2 f = q / (1.0 + k);
      const double z = 5.0 + 0.3 * i + 0.2 * j;
      t[p] = static_cast<float>(z * std::sqrt(1.0 + glm::dot(f, f)));
      dist[p] = static_cast<float>(glm::length(q) * k / (1.0 + k) * (1.0 - z0 / z) * scale);
      // The point at the stored (float) distance.
      const double zf = t[p] / std::sqrt(1.0 + glm::dot(f, f));
      const glm::dvec2 lateral = z0 * (q - f) + zf * f;
      expected[p] = glm::dvec3(lateral.x, lateral.y, -zf);
    }
  }
  ProxySet set = MakeSet(c, { t });
  set.HasDistortion = true;
  for (size_t p = 0; p < n; ++p)
  {
    set.Distortion[4 * p] = dist[p];
  }
  const ProxyCamera cam(c);
  const LayerSurface s = BuildLayerSurface(set, cam, 0, 8.0);
  double worst = 0.0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t p = static_cast<size_t>(j) * w + i;
      const bool border = i == 0 || j == 0 || i == w - 1 || j == h - 1;
      if (!border)
      {
        worst = std::max(worst, glm::length(Point(s, p) - expected[p]) / glm::length(expected[p]));
        continue;
      }
      // The image's edge is the mesh's: its vertices move outwards (at their own camera depth)
      // by less than a pixel, so that their pixel centres lie inside the mesh.
      glm::dvec2 moved, stored;
      double zm, zs;
      CHECK(cam.ProjectPinhole(Point(s, p), moved, zm));
      CHECK(cam.ProjectPinhole(expected[p], stored, zs));
      CHECK_NEAR(zm, zs, 1e-5 * zs);
      const glm::dvec2 out(i == 0 ? -1.0 : (i == w - 1 ? 1.0 : 0.0),
        j == 0 ? -1.0 : (j == h - 1 ? 1.0 : 0.0));
      const double along = glm::dot(moved - stored, out) / glm::length(out);
      CHECK(along > 0.1 && along < 1.5);
    }
  }
  CHECK(worst <= 2e-6);
  CHECK(Triangles(s) == ExpectedTriangles(w, h, t, false, scale, 8.0));
  CHECK(Triangles(s).size() == static_cast<size_t>(2 * (w - 1) * (h - 1)));
  if (w % 2 == 1 && h % 2 == 1)
  {
    // The pole pixel: Q = F = 0, the pinhole ray; a distortion stored there (rounding in a
    // generator) must not move it or divide by zero.
    const size_t pole = static_cast<size_t>(h / 2) * w + w / 2;
    CHECK(dist[pole] == 0.0f);
    const glm::dvec3 x = Point(s, pole);
    CHECK(Finite(x));
    CHECK_NEAR(x.x, 0.0, 1e-6);
    CHECK_NEAR(x.y, 0.0, 1e-6);
    CHECK_NEAR(x.z, -static_cast<double>(t[pole]), 1e-5);
    set.Distortion[4 * pole] = 0.37f;
    const LayerSurface s2 = BuildLayerSurface(set, cam, 0, 8.0);
    const glm::dvec3 x2 = Point(s2, pole);
    CHECK(Finite(x2));
    CHECK_NEAR(x2.x, 0.0, 1e-6);
    CHECK_NEAR(x2.y, 0.0, 1e-6);
    CHECK_NEAR(x2.z, -static_cast<double>(t[pole]), 1e-5);
    CHECK(s2.Indices == s.Indices);
  }
}

/// Hand-listed triangles of a 4x3 image: all of them, and with pixel 5 (1, 1) a hole.
/// Volume distortion proxies: the gaps that dropped triangles and the warp leave in the pinhole
/// image are closed (CloseDistortionGaps). A plane at depth 10 beside one at depth 20 (a jump
/// over the threshold 4: 10 > 4 x 1.56, the distortion footprint (10 + k z0) / ((1 + k) 9.6)
/// at k = 1; the triangles between them are dropped), z0 = 20. At k = 0 the two
/// sides move half a pixel each and meet on the pixel edge; at k = 1 the nearer plane is seen
/// 1.5 times as far from the pole as its pixels, so on the side away from the pole the warp
/// opens a gap of 2.5 pixels between the planes, which the farther plane's edge closes (it
/// reaches under the nearer one); on the pole side they overlap and stay as they are.
void TestDistortionGapClosing()
{
  constexpr double GapThreshold = 4.0;
  const int w = 9, h = 7;
  for (double k : { 0.0, 1.0 })
  {
    CameraSpec c = Axis(CameraModelType::VolumeDistortion, w, h);
    c.DistortionStrength = k;
    c.DistortionNearDepth = 20.0;
    const ProxyCamera cam(c);
    // Columns 0-1 near (outer side, left of the pole at x = 4.5), 2-8 far.
    std::vector<float> t(static_cast<size_t>(w) * h);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const glm::dvec2 q(i + 0.5, j + 0.5);
        const double z = i < 2 ? 10.0 : 20.0;
        const Ray r = cam.PixelRay(q.x, q.y);
        t[static_cast<size_t>(j) * w + i] = static_cast<float>(
          (z - glm::dot(r.Origin - c.Position, cam.Forward())) / glm::dot(r.Direction, cam.Forward()));
      }
    }
    ProxySet set = MakeSet(c, { t });
    set.HasDistortion = true;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const size_t p = static_cast<size_t>(j) * w + i;
        const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
        set.Distortion[4 * p] = static_cast<float>(
          cam.Distortion(glm::dvec2(i + 0.5, j + 0.5), r.Origin + double(t[p]) * r.Direction));
      }
    }
    const LayerSurface s = BuildLayerSurface(set, cam, 0, GapThreshold);
    // No triangle joins the planes.
    for (size_t q = 0; q < s.Indices.size(); q += 3)
    {
      const int c0 = s.Indices[q] % w, c1 = s.Indices[q + 1] % w, c2 = s.Indices[q + 2] % w;
      CHECK((c0 < 2) == (c1 < 2) && (c1 < 2) == (c2 < 2));
    }
    for (int j = 1; j + 1 < h; ++j)
    {
      glm::dvec2 pn, pf, pin, pfar;
      double z;
      const size_t near = static_cast<size_t>(j) * w + 1, far = near + 1;
      CHECK(cam.ProjectPinhole(Point(s, near), pn, z));
      CHECK_NEAR(z, 10.0, 1e-4);
      CHECK(cam.ProjectPinhole(Point(s, far), pf, z));
      CHECK_NEAR(z, 20.0, 1e-4);
      pin = cam.PinholeAtDepth(glm::dvec2(1.5, j + 0.5), 10.0);
      pfar = cam.PinholeAtDepth(glm::dvec2(2.5, j + 0.5), 20.0);
      if (k == 0.0)
      {
        CHECK_NEAR(pn.x, 2.0, 1e-4); // half a pixel each: they meet on the pixel edge
        CHECK_NEAR(pf.x, 2.0, 1e-4);
      }
      else
      {
        CHECK_NEAR(pfar.x - pin.x, 2.5, 1e-9); // the gap the warp opened
        CHECK(pf.x <= pn.x + 1e-6);           // closed: the far edge reaches under the near one
        CHECK(pn.x > pin.x && pn.x < pin.x + 1.0);
      }
      // Inside the far plane nothing moves.
      glm::dvec2 pm;
      CHECK(cam.ProjectPinhole(Point(s, far + 3), pm, z));
      CHECK_NEAR(pm.x, cam.PinholeAtDepth(glm::dvec2(5.5, j + 0.5), 20.0).x, 1e-4);
    }
  }
  // The pole side: the near plane holds the pole (columns 0-6 at depth 10), the far one lies
  // outside it (7-8 at 20): the warp pushes the near plane outwards over the far one, so
  // there is no gap and the far one's edge stays (it never moves past the near neighbours
  // across its dropped triangles, which lie beyond it in the pinhole image).
  {
    CameraSpec c = Axis(CameraModelType::VolumeDistortion, w, h);
    c.DistortionStrength = 1.0;
    c.DistortionNearDepth = 20.0;
    const ProxyCamera cam(c);
    std::vector<float> t(static_cast<size_t>(w) * h);
    ProxySet set = MakeSet(c, { t });
    set.HasDistortion = true;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const size_t p = static_cast<size_t>(j) * w + i;
        const double z = i <= 6 ? 10.0 : 20.0;
        const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
        const double tt = (z - glm::dot(r.Origin - c.Position, cam.Forward())) /
          glm::dot(r.Direction, cam.Forward());
        set.Depth[4 * p] = static_cast<float>(tt);
        set.Distortion[4 * p] = static_cast<float>(
          cam.Distortion(glm::dvec2(i + 0.5, j + 0.5), r.Origin + tt * r.Direction));
      }
    }
    const LayerSurface s = BuildLayerSurface(set, cam, 0, GapThreshold);
    for (int j = 1; j + 1 < h; ++j)
    {
      glm::dvec2 pf;
      double z;
      CHECK(cam.ProjectPinhole(Point(s, static_cast<size_t>(j) * w + 7), pf, z));
      CHECK_NEAR(pf.x, 7.5, 1e-4);
    }
  }
}

/// The distortion camera's footprint is its rays' spacing, (t + k z0) / ((1 + k) scale): a step
/// of f times the threshold's depth range at that footprint keeps 12 (f < 1) or 8 (f > 1)
/// triangles of a 4x3 image at k = 0.3, 1, 2 (k = 0: the pinhole footprint t / scale), and
/// with fillJumps (layer synthesis) the 4 dropped triangles are appended after the 8 kept ones;
/// other camera models append nothing.
void TestDistortionFootprintAndFill()
{
  const int w = 4, h = 3;
  for (double k : { 0.0, 0.3, 1.0, 2.0 })
  {
    for (double f : { 0.999, 1.001 })
    {
      CameraSpec c = Generic(CameraModelType::VolumeDistortion, w, h, 1.0);
      c.DistortionStrength = k;
      c.DistortionNearDepth = 0.9;
      const ProxyCamera cam(c);
      const double tNear = 0.5, threshold = 8.0;
      const double footprint = (tNear + k * c.DistortionNearDepth) / ((1.0 + k) * PlaneScale(c));
      const float tFar = static_cast<float>(tNear + f * threshold * footprint);
      std::vector<float> t(12);
      for (int q = 0; q < 12; ++q)
      {
        t[q] = q % w < 2 ? static_cast<float>(tNear) : tFar;
      }
      // Recomputed from the stored floats, as the code sees them.
      const bool keepStep = double(tFar) - double(float(tNear)) <=
        threshold * (double(float(tNear)) + k * c.DistortionNearDepth) / ((1.0 + k) * PlaneScale(c));
      const ProxySet set = MakeSet(c, { t });
      const LayerSurface plain = BuildLayerSurface(set, cam, 0, threshold);
      CHECK(plain.Indices.size() / 3 == (keepStep ? 12u : 8u));
      CHECK(keepStep == (f < 1.0));
      // No Distortion array: fillJumps appends the dropped triangles all the same (the mesh
      // follows the camera model's rays).
      ProxySet withDistortion = set;
      withDistortion.HasDistortion = true;
      const LayerSurface filled = BuildLayerSurface(withDistortion, cam, 0, threshold, 0.0, 1, true);
      const LayerSurface kept = BuildLayerSurface(withDistortion, cam, 0, threshold);
      CHECK(filled.Indices.size() == 36u);
      CHECK(std::equal(kept.Indices.begin(), kept.Indices.end(), filled.Indices.begin()));
      std::vector<Tri> all = Triangles(filled);
      CHECK(std::adjacent_find(all.begin(), all.end()) == all.end()); // no triangle twice
      // A hole: no triangle with a pixel without a hit is ever appended.
      ProxySet holed = withDistortion;
      holed.Depth[4 * 5] = -1.0f;
      const LayerSurface hf = BuildLayerSurface(holed, cam, 0, threshold, 0.0, 1, true);
      for (unsigned int v : hf.Indices)
      {
        CHECK(v != 5u);
      }
    }
  }
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    const CameraSpec c = Generic(model, w, h, 1.0);
    const ProxyCamera cam(c);
    std::vector<float> t(12);
    for (int q = 0; q < 12; ++q)
    {
      t[q] = q % w < 2 ? 0.5f : 50.0f;
    }
    const ProxySet set = MakeSet(c, { t });
    CHECK(BuildLayerSurface(set, cam, 0, 8.0, 0.0, 1, true).Indices ==
      BuildLayerSurface(set, cam, 0, 8.0).Indices);
  }
}

/// The outline triangles of distortion meshes with fillJumps (AppendOutlineTriangles): a 3x3
/// plane of hits at one depth. Without the top-right pixel (8, the end a+w+1 of block (1,1)'s
/// diagonal) both triangles of that block hold it and are dropped; the triangle (4, 5, 7) of
/// its three hits over the other diagonal is appended. Without the bottom-left pixel (0, the
/// end a of block (0,0)'s diagonal) the triangle (1, 4, 3) is. Without the bottom-right pixel
/// (2, not on the diagonal) block (1,0) keeps its triangle (1, 5, 4) and nothing is appended.
/// Never without fillJumps, never for perspective proxies, never a pixel without a hit, and at
/// every k (0 to 50) every point finite.
void TestDistortionOutlineTriangles()
{
  const int w = 3, h = 3;
  auto sorted = [](Tri t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  auto has = [&](const LayerSurface& s, Tri t) {
    const std::vector<Tri> all = Triangles(s);
    for (const Tri& x : all)
    {
      if (sorted(x) == sorted(t))
      {
        return true;
      }
    }
    return false;
  };
  struct Case
  {
    int Missing;
    bool Appended;
    Tri Triangle;
  };
  for (double k : { 0.0, 0.3, 2.0, 50.0 })
  {
    CameraSpec c = Generic(CameraModelType::VolumeDistortion, w, h, 1.0);
    c.DistortionStrength = k;
    c.DistortionNearDepth = 0.9;
    const ProxyCamera cam(c);
    for (const Case& cs : { Case{ 8, true, { 4, 5, 7 } }, Case{ 0, true, { 1, 4, 3 } },
           Case{ 2, false, { 1, 5, 4 } } })
    {
      std::vector<float> t(9, 0.5f);
      t[cs.Missing] = -1.0f;
      ProxySet set = MakeSet(c, { t });
      set.HasDistortion = true;
      const LayerSurface plain = BuildLayerSurface(set, cam, 0, 8.0);
      const LayerSurface filled = BuildLayerSurface(set, cam, 0, 8.0, 0.0, 1, true);
      // Four blocks, one of them holding the missing pixel: 6 kept triangles, or 7 when the
      // missing pixel was off the block's diagonal.
      CHECK(plain.Indices.size() / 3 == (cs.Appended ? 6u : 7u));
      CHECK(filled.Indices.size() / 3 == 7u);
      CHECK(has(filled, cs.Triangle));
      CHECK(has(plain, cs.Triangle) == !cs.Appended);
      CHECK(std::equal(plain.Indices.begin(), plain.Indices.end(), filled.Indices.begin()));
      for (unsigned int v : filled.Indices)
      {
        CHECK(v != static_cast<unsigned int>(cs.Missing));
      }
      for (float x : filled.Xyz)
      {
        CHECK(std::isfinite(x));
      }
    }
  }
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    const CameraSpec c = Generic(model, w, h, 1.0);
    std::vector<float> t(9, 0.5f);
    t[8] = -1.0f;
    const ProxySet set = MakeSet(c, { t });
    CHECK(BuildLayerSurface(set, ProxyCamera(c), 0, 8.0, 0.0, 1, true).Indices.size() / 3 == 6u);
  }
}

/// Outline vertices of distortion proxies (CloseDistortionGaps): a plane facing the camera that
/// ends at column 4 of 9 (no hits beyond): the chord along the plane reaches the missing ray
/// at the plane's depth, so the edge moves OutlineExtension (0.35) of that proxy pixel outwards
/// in the pinhole image. A rim bent towards the camera (the edge column at depth 8, the rest at
/// 20; k = 2, z0 = 60): the edge is seen farther from the missing ray in the pinhole image than
/// its inner neighbour (the chord turns back: the pinhole camera's silhouette lies inside the
/// stored surface), so it stays on its pixel's point. Every point keeps its camera depth.
void TestDistortionOutline()
{
  const int w = 9, h = 7;
  for (bool bent : { false, true })
  {
    CameraSpec c = Axis(CameraModelType::VolumeDistortion, w, h);
    c.DistortionStrength = 2.0;
    c.DistortionNearDepth = 60.0;
    const ProxyCamera cam(c);
    ProxySet set = MakeSet(c, { std::vector<float>(static_cast<size_t>(w) * h, -1.0f) });
    set.HasDistortion = true;
    std::vector<double> depth(static_cast<size_t>(w) * h, -1.0);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 5; i < w; ++i) // columns 5-8 hit, right of the pole (x = 4.5)
      {
        const size_t p = static_cast<size_t>(j) * w + i;
        const double z = bent && i == 5 ? 8.0 : 20.0; // column 5: the edge
        const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
        const double tt = (z - glm::dot(r.Origin - c.Position, cam.Forward())) /
          glm::dot(r.Direction, cam.Forward());
        depth[p] = z;
        set.Depth[4 * p] = static_cast<float>(tt);
        set.Distortion[4 * p] = static_cast<float>(
          cam.Distortion(glm::dvec2(i + 0.5, j + 0.5), r.Origin + tt * r.Direction));
      }
    }
    const LayerSurface s = BuildLayerSurface(set, cam, 0, 1e6);
    // Rows 2-4: the outline smoothing mixes rows 1 and 5 with the image's edge rows, whose
    // vertices also border the image.
    for (int j = 2; j + 2 < h; ++j)
    {
      const size_t p = static_cast<size_t>(j) * w + 5;
      glm::dvec2 pe;
      double z;
      CHECK(cam.ProjectPinhole(Point(s, p), pe, z));
      CHECK_NEAR(z, depth[p], 1e-3);
      const glm::dvec2 at = cam.PinholeAtDepth(glm::dvec2(5.5, j + 0.5), depth[p]);
      const glm::dvec2 miss = cam.PinholeAtDepth(glm::dvec2(4.5, j + 0.5), depth[p]);
      if (!bent)
      {
        CHECK_NEAR(pe.x, at.x + 0.35 * (miss.x - at.x), 1e-3);
      }
      else
      {
        CHECK_NEAR(pe.x, at.x, 1e-3);
      }
      CHECK_NEAR(pe.y, at.y, 1e-3);
    }
  }
}

/// A grazing rim (CloseDistortionGaps' rim vertices): the plane of TestDistortionOutline
/// (columns 5-8 hit, k = 2, z0 = 60) with its edge column 5 at depth 30 instead of 20, a jump
/// beyond the threshold (2 footprints of (20 + k z0) / ((1 + k) scale), about 3.6 here): every
/// triangle about an edge vertex is dropped, towards
/// column 6 at the jump and towards column 4 for the missing hits. The vertex is on the outline
/// all the same (layer synthesis draws its jump triangles): it moves outwards (to smaller x,
/// towards the missing column; along the chord from column 6, which off the pole's row also
/// has a vertical part), by at most a proxy pixel in the pinhole image, at its own camera depth.
/// Before, it stayed on its hit (the outline a third of a pixel or more inside on MNI152's
/// grazing rims).
void TestDistortionRim()
{
  const int w = 9, h = 7;
  CameraSpec c = Axis(CameraModelType::VolumeDistortion, w, h);
  c.DistortionStrength = 2.0;
  c.DistortionNearDepth = 60.0;
  const ProxyCamera cam(c);
  ProxySet set = MakeSet(c, { std::vector<float>(static_cast<size_t>(w) * h, -1.0f) });
  set.HasDistortion = true;
  std::vector<double> depth(static_cast<size_t>(w) * h, -1.0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 5; i < w; ++i)
    {
      const size_t p = static_cast<size_t>(j) * w + i;
      const double z = i == 5 ? 30.0 : 20.0;
      const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
      const double tt = (z - glm::dot(r.Origin - c.Position, cam.Forward())) /
        glm::dot(r.Direction, cam.Forward());
      depth[p] = z;
      set.Depth[4 * p] = static_cast<float>(tt);
      set.Distortion[4 * p] = static_cast<float>(
        cam.Distortion(glm::dvec2(i + 0.5, j + 0.5), r.Origin + tt * r.Direction));
    }
  }
  const LayerSurface s = BuildLayerSurface(set, cam, 0, 2.0, 0.0, 1, true);
  // No kept triangle holds column 5; the drawn (jump) triangles do.
  const LayerSurface kept = BuildLayerSurface(set, cam, 0, 2.0);
  for (unsigned int v : kept.Indices)
  {
    CHECK(static_cast<int>(v) % w != 5);
  }
  bool drawn = false;
  for (unsigned int v : s.Indices)
  {
    drawn = drawn || static_cast<int>(v) % w == 5;
  }
  CHECK(drawn);
  for (int j = 1; j + 1 < h; ++j)
  {
    const size_t p = static_cast<size_t>(j) * w + 5;
    glm::dvec2 pe;
    double z;
    CHECK(cam.ProjectPinhole(Point(s, p), pe, z));
    CHECK_NEAR(z, depth[p], 1e-3);
    const glm::dvec2 at = cam.PinholeAtDepth(glm::dvec2(5.5, j + 0.5), depth[p]);
    const glm::dvec2 miss = cam.PinholeAtDepth(glm::dvec2(4.5, j + 0.5), depth[p]);
    CHECK(pe.x < at.x - 0.05);
    CHECK(glm::length(pe - at) <= glm::length(miss - at) + 1e-6);
    if (j == 3) // the pole's row: the chord runs along it
    {
      CHECK_NEAR(pe.y, at.y, 1e-3);
    }
  }
}

/// The outline of distortion proxies is smoothed (SmoothOutline): a plane facing the camera
/// (depth 20, k = 0.3, z0 = 20: at that depth the proxy pixels are the pinhole pixels) whose
/// hits end at a slanted straight line, x > 5.2 + 0.37 y in pixels. The first hit of each row
/// makes a staircase about that line; the mesh's outline vertices lie on a line to within a
/// fraction of the staircase's scatter (residual RMS of a straight-line fit, rows 2 to 13).
void TestDistortionOutlineSmoothing()
{
  const int w = 16, h = 16;
  const CameraSpec c = DistortionPlaneCamera(w, h);
  const ProxyCamera cam(c);
  auto inside = [](int i, int j) { return i + 0.5 > 5.2 + 0.37 * (j + 0.5); };
  const ProxySet set = DistortionPlane(c, inside);
  std::vector<int> first(h, -1);
  for (int j = 0; j < h; ++j)
  {
    for (int i = w - 1; i >= 0; --i)
    {
      first[j] = inside(i, j) ? i : first[j];
    }
  }
  const LayerSurface s = BuildLayerSurface(set, cam, 0, 8.0);
  // Residual RMS of x = a + b y over rows 2..13, for the hits' own pixels and the mesh's points.
  auto rms = [&](bool mesh) {
    std::vector<glm::dvec2> pts;
    for (int j = 2; j < h - 2; ++j)
    {
      const size_t p = static_cast<size_t>(j) * w + first[j];
      glm::dvec2 q(first[j] + 0.5, j + 0.5);
      double z;
      if (mesh)
      {
        CHECK(cam.ProjectPinhole(Point(s, p), q, z));
        CHECK_NEAR(z, 20.0, 1e-3);
      }
      pts.push_back(q);
    }
    double sy = 0, sx = 0, syy = 0, sxy = 0;
    for (const auto& q : pts)
    {
      sy += q.y;
      sx += q.x;
      syy += q.y * q.y;
      sxy += q.x * q.y;
    }
    const double n = double(pts.size());
    const double b = (n * sxy - sx * sy) / (n * syy - sy * sy), a = (sx - b * sy) / n;
    double e = 0;
    for (const auto& q : pts)
    {
      e += (q.x - a - b * q.y) * (q.x - a - b * q.y);
    }
    return std::sqrt(e / n);
  };
  const double staircase = rms(false), outline = rms(true);
  std::cerr << "  outline smoothing: staircase RMS " << staircase << " px, mesh outline " << outline
            << " px" << std::endl;
  CHECK(staircase > 0.2);
  CHECK(outline < 0.6 * staircase);
}

/// A curved outline (SmoothOutline's line fit): the same plane (depth 20 = z0, k = 0.3) hit
/// inside a disc of radius 9.3 pixels about (16.2, 15.7), off the pole. Each outline vertex,
/// moved and smoothed, is compared with the circle along the radius: the mean of the signed
/// distances (outwards positive) and their RMS. Measured (2026-12-17): the staircase (the last
/// hits' pixel centres) mean -0.450 px, RMS 0.530 px; the mesh outline mean -0.171 px, RMS 0.257
/// px (with the mean offset of the neighbours instead of the line fit: -0.176 px, 0.270 px).
/// The mesh stays inside by about 0.17 px: the outline step is 0.35 of the way to the missing
/// ray (OutlineExtension, chosen on MNI152), not the middle. Floors: the measured values with
/// a margin of about 0.03 px.
void TestDistortionOutlineCurved()
{
  const int w = 32, h = 32;
  const CameraSpec c = DistortionPlaneCamera(w, h);
  const ProxyCamera cam(c);
  const glm::dvec2 centre(16.2, 15.7);
  const double radius = 9.3;
  auto inside = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < w && j < h &&
      glm::length(glm::dvec2(i + 0.5, j + 0.5) - centre) < radius;
  };
  const ProxySet set = DistortionPlane(c, inside);
  const LayerSurface s = BuildLayerSurface(set, cam, 0, 8.0);
  double stairSum = 0.0, stairSq = 0.0, meshSum = 0.0, meshSq = 0.0;
  int n = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      // The outline: hits with a 4-neighbour without one.
      if (!inside(i, j) ||
        (inside(i - 1, j) && inside(i + 1, j) && inside(i, j - 1) && inside(i, j + 1)))
      {
        continue;
      }
      const size_t p = static_cast<size_t>(j) * w + i;
      glm::dvec2 q;
      double z;
      CHECK(cam.ProjectPinhole(Point(s, p), q, z));
      CHECK_NEAR(z, 20.0, 1e-3);
      const double stair = glm::length(glm::dvec2(i + 0.5, j + 0.5) - centre) - radius;
      const double mesh = glm::length(q - centre) - radius;
      CHECK(std::isfinite(mesh));
      stairSum += stair;
      stairSq += stair * stair;
      meshSum += mesh;
      meshSq += mesh * mesh;
      ++n;
    }
  }
  CHECK(n > 40);
  const double stairMean = stairSum / n, stairRms = std::sqrt(stairSq / n);
  const double meshMean = meshSum / n, meshRms = std::sqrt(meshSq / n);
  std::cerr << "  curved outline: staircase mean " << stairMean << " px, RMS " << stairRms
            << " px; mesh outline mean " << meshMean << " px, RMS " << meshRms << " px ("
            << n << " vertices)" << std::endl;
  CHECK(stairMean < -0.4);
  CHECK(meshMean > -0.2 && meshMean < 0.0);
  CHECK(meshRms < 0.29);
  CHECK(meshRms < 0.6 * stairRms);
}

void TestHandListed()
{
  const int w = 4, h = 3;
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    std::vector<float> t(12, 5.0f);
    const ProxyCamera cam(Generic(model, w, h));
    std::vector<Tri> all = { { 0, 1, 5 }, { 0, 5, 4 }, { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 },
      { 2, 7, 6 }, { 4, 5, 9 }, { 4, 9, 8 }, { 5, 6, 10 }, { 5, 10, 9 }, { 6, 7, 11 },
      { 6, 11, 10 } };
    std::sort(all.begin(), all.end());
    CHECK(Triangles(BuildLayerSurface(MakeSet(Generic(model, w, h), { t }), cam, 0, 8.0)) == all);
    // Threshold 0 still keeps equal depths.
    CHECK(Triangles(BuildLayerSurface(MakeSet(Generic(model, w, h), { t }), cam, 0, 0.0)) == all);
    t[5] = -1.0f;
    std::vector<Tri> holed = { { 1, 2, 6 }, { 2, 3, 7 }, { 2, 7, 6 }, { 4, 9, 8 }, { 6, 7, 11 },
      { 6, 11, 10 } };
    std::sort(holed.begin(), holed.end());
    CHECK(Triangles(BuildLayerSurface(MakeSet(Generic(model, w, h), { t }), cam, 0, 8.0)) == holed);
  }
}

/// A 4x3 image with columns 0-1 at one depth and 2-3 at another: the two triangles of each
/// block (1, j) straddle the step. A step of `f` times the threshold's depth range (relative to
/// the nearer depth, which is on the left or on the right) keeps 12 (f <= 1) or 8 (f > 1)
/// triangles, at every depth scale.
void TestThresholdStep()
{
  const int w = 4, h = 3;
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    for (double s : { 1e-6, 1.0, 1e6 })
    {
      for (double threshold : { 8.0, 1.5 })
      {
        for (bool nearLeft : { true, false })
        {
          for (double f : { 0.999, 1.001 })
          {
            const CameraSpec c = Generic(model, w, h, s);
            const bool ortho = model == CameraModelType::Orthographic;
            const double tNear = 0.5 * s;
            // The pixel footprint at the nearer depth: tNear / scale (perspective), 1 / scale
            // (orthographic, world units per pixel).
            const double footprint = (ortho ? 1.0 : tNear) / PlaneScale(c);
            const double tFar = tNear + f * threshold * footprint;
            std::vector<float> t(12);
            for (int j = 0; j < h; ++j)
            {
              for (int i = 0; i < w; ++i)
              {
                t[j * w + i] = static_cast<float>((i < 2) == nearLeft ? tNear : tFar);
              }
            }
            const ProxySet set = MakeSet(c, { t });
            const ProxyCamera cam(c);
            const LayerSurface surf = BuildLayerSurface(set, cam, 0, threshold);
            const size_t kept = CheckSurface(set, cam, surf, t, threshold);
            const size_t want = f < 1.0 ? 12 : 8;
            if (kept != want)
            {
              std::cerr << "  step: model " << CameraModelName(model) << " scale " << s
                        << " threshold " << threshold << " near " << (nearLeft ? "left" : "right")
                        << " f " << f << ": " << kept << " triangles kept, expected " << want
                        << std::endl;
            }
            CHECK(kept == want);
          }
        }
      }
    }
  }
}

/// Random depths with holes and steps around the threshold, against the brute force, at three
/// depth scales, both models, one to three layers (FrontLayer).
void TestRandomAgainstBruteForce()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    for (double s : { 1e-6, 1.0, 1e6 })
    {
      for (int rep = 0; rep < 20; ++rep)
      {
        const int w = 5 + rep % 3, h = 4 + rep % 2;
        const CameraSpec c = Generic(model, w, h, s);
        const ProxyCamera cam(c);
        const int layers = 1 + rep % 3;
        std::vector<std::vector<float>> t(layers, std::vector<float>(static_cast<size_t>(w) * h));
        for (auto& layer : t)
        {
          for (float& d : layer)
          {
            const double r = u(rng);
            d = r < 0.15 ? -1.0f
                         : static_cast<float>(s * (0.4 + (r < 0.5 ? 0.0 : 0.6 * u(rng))));
          }
        }
        const ProxySet set = MakeSet(c, t);
        for (double threshold : { 0.5, 2.0, 8.0 })
        {
          for (int l = 0; l < layers; ++l)
          {
            CheckSurface(set, cam, BuildLayerSurface(set, cam, l, threshold), t[l], threshold);
          }
          CheckSurface(
            set, cam, BuildLayerSurface(set, cam, FrontLayer, threshold), FrontDepths(set), threshold);
        }
      }
    }
  }
}

/// FrontLayer: the nearest hit among the NumLayers used layers, hand-set pixels.
void TestFrontLayer()
{
  const int w = 4, h = 3;
  std::vector<float> l0(12, 5.0f), l1(12, -1.0f), l2(12, 6.0f), l3(12, 0.1f);
  l0[0] = -1.0f; // only layer 2 hits: 6
  l2[0] = 6.0f;
  l1[3] = 4.0f; // all three hit: 4
  l0[7] = -1.0f; // none hits (layer 3 is not used)
  l2[7] = -1.0f;
  l1[9] = 7.0f; // layer 1 behind layer 0: 5
  ProxySet set = MakeSet(Generic(CameraModelType::Perspective, w, h), { l0, l1, l2 });
  for (size_t k = 0; k < 12; ++k)
  {
    set.Depth[4 * k + 3] = l3[k]; // the fourth layer holds nearer depths but is not in use
  }
  const ProxyCamera cam(set.Camera);
  const LayerSurface s = BuildLayerSurface(set, cam, FrontLayer, 8.0);
  CHECK(s.T[0] == 6.0f);
  CHECK(s.T[3] == 4.0f);
  CHECK(s.T[7] < 0.0f);
  CHECK(s.T[9] == 5.0f);
  CHECK(s.T[5] == 5.0f);
  CheckSurface(set, cam, s, FrontDepths(set), 8.0);
  // Layer 1 alone: only pixels 3 and 9 hit, no triangle.
  const LayerSurface s1 = BuildLayerSurface(set, cam, 1, 8.0);
  CHECK(s1.Indices.empty());
  CHECK(s1.T[3] == 4.0f && s1.T[9] == 7.0f && s1.T[0] < 0.0f);
}

/// The box is that of the kept vertices only: an isolated far pixel is left out.
void TestBox()
{
  const int w = 5, h = 5;
  std::vector<float> t(25, 4.0f);
  t[0] = 40.0f; // its block (0,1,6), (0,6,5) is over the threshold
  const ProxySet set = MakeSet(Generic(CameraModelType::Perspective, w, h), { t });
  const ProxyCamera cam(set.Camera);
  const LayerSurface s = BuildLayerSurface(set, cam, 0, 8.0);
  CHECK(CheckSurface(set, cam, s, t, 8.0) == 30);
  const Ray r = cam.PixelRay(0.5, 0.5);
  const glm::dvec3 far = r.Origin + 40.0 * r.Direction;
  const bool inside = far.x >= s.Lo.x && far.x <= s.Hi.x && far.y >= s.Lo.y && far.y <= s.Hi.y &&
    far.z >= s.Lo.z && far.z <= s.Hi.z;
  CHECK(!inside);
}

void TestAllMiss()
{
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    const int w = 4, h = 3;
    const std::vector<float> t(12, -1.0f);
    const ProxySet set = MakeSet(Generic(model, w, h), { t, t });
    const ProxyCamera cam(set.Camera);
    for (int layer : { 0, 1, 2, FrontLayer })
    {
      const LayerSurface s = BuildLayerSurface(set, cam, layer, 8.0);
      CHECK(s.Indices.empty());
      CHECK(s.Lo.x > s.Hi.x && s.Lo.y > s.Hi.y && s.Lo.z > s.Hi.z);
      for (size_t k = 0; k < 12; ++k)
      {
        CHECK(s.T[k] < 0.0f);
        CHECK(Finite(Point(s, k)));
      }
      const double b[6] = { -100, 100, -100, 100, -100, 100 };
      const ShellColumns shell = BuildShellColumns(cam, s, w, h, 0.5, b);
      CHECK(shell.Count == 0 && shell.Vertices.empty() && shell.Indices.empty());
      CHECK(shell.Lo.x > shell.Hi.x);
    }
    CHECK(RadialityAngles(set, cam, 8.0).empty());
  }
}

/// NaN and infinite depths are no hits.
void TestNonFinite()
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (CameraModelType model :
    { CameraModelType::Perspective, CameraModelType::Orthographic, CameraModelType::VolumeDistortion })
  {
    const int w = 5, h = 5;
    std::vector<float> l0(25, 3.0f), l1(25, 5.0f);
    l0[12] = nan;  // centre; layer 1 hits behind it
    l0[20] = inf;  // top left corner; layer 1 hits
    l0[4] = -inf;  // bottom right
    l0[24] = nan;  // top right; layer 1 is NaN too
    l1[24] = nan;
    l0[6] = inf;   // layer 1 is inf too: no hit anywhere
    l1[6] = inf;
    l1[18] = nan;  // layer 0 hits
    CameraSpec c = Generic(model, w, h);
    c.DistortionStrength = 0.5;
    c.DistortionNearDepth = 1.0;
    ProxySet set = MakeSet(c, { l0, l1 });
    if (model == CameraModelType::VolumeDistortion)
    {
      set.HasDistortion = true;
      for (size_t k = 0; k < 25; ++k)
      {
        set.Distortion[4 * k] = 0.1f;
        set.Distortion[4 * k + 1] = 0.2f;
      }
      set.Distortion[4 * 3] = nan; // a NaN distortion at a hit
    }
    const ProxyCamera cam(c);
    const double b[6] = { -100, 100, -100, 100, -100, 100 };
    for (int layer : { 0, 1, FrontLayer })
    {
      const std::vector<float>& t = layer == 0 ? l0 : (layer == 1 ? l1 : FrontDepths(set));
      const LayerSurface s = BuildLayerSurface(set, cam, layer, 8.0);
      bool finite = true, onlyHits = true;
      for (unsigned int v : s.Indices)
      {
        finite = finite && Finite(Point(s, v));
        onlyHits = onlyHits && Hit(t[v]);
      }
      CHECK(finite);
      CHECK(onlyHits);
      for (size_t k = 0; k < 25; ++k)
      {
        if (!Hit(t[k]))
        {
          CHECK(s.T[k] < 0.0f); // no NaN or inf left as a depth
        }
      }
      if (model != CameraModelType::VolumeDistortion)
      {
        CHECK(Triangles(s) ==
          ExpectedTriangles(w, h, t, model == CameraModelType::Orthographic, PlaneScale(c), 8.0));
      }
      CHECK(Finite(s.Lo) && Finite(s.Hi));
      if (layer == FrontLayer)
      {
        CHECK(s.T[12] == 5.0f && s.T[20] == 5.0f && s.T[4] == 5.0f && s.T[18] == 3.0f);
        CHECK(s.T[24] < 0.0f && s.T[6] < 0.0f);
      }
      const ShellColumns shell = BuildShellColumns(cam, s, w, h, 0.5, b);
      bool shellFinite = true;
      for (float v : shell.Vertices)
      {
        shellFinite = shellFinite && std::isfinite(v);
      }
      CHECK(shellFinite);
      CHECK(Finite(shell.Lo) && Finite(shell.Hi));
      const std::vector<float> back = BuildShellBack(cam, s, 0.5);
      bool backFinite = true;
      for (float v : back)
      {
        backFinite = backFinite && std::isfinite(v);
      }
      CHECK(backFinite);
    }
    // Radiality over the front layer: one angle per finite hit, each in [0, 90].
    const std::vector<float> front = FrontDepths(set);
    const size_t hits = static_cast<size_t>(std::count_if(front.begin(), front.end(), Hit));
    const std::vector<double> angles = RadialityAngles(set, cam, 8.0);
    CHECK(angles.size() == hits);
    for (double a : angles)
    {
      CHECK(std::isfinite(a) && a >= 0.0 && a <= 90.0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
/// An orthographic camera at (0, 0, 10) looking down -z, 5x5 pixels of one world unit: pixel
/// (i, j) is at x = i - 2, y = j - 2.
CameraSpec Ortho5()
{
  return Axis(CameraModelType::Orthographic, 5, 5, glm::dvec3(0.0, 0.0, 10.0));
}

void TestRadiality()
{
  const int w = 5, h = 5;
  {
    // A plane facing the camera: 0 everywhere.
    const ProxySet set = MakeSet(Ortho5(), { std::vector<float>(25, 4.0f) });
    const std::vector<double> a = RadialityAngles(set, ProxyCamera(set.Camera), 8.0);
    CHECK(a.size() == 25);
    for (double v : a)
    {
      CHECK_NEAR(v, 0.0, 1e-4);
    }
  }
  // Tilted planes t = 4 + sx i + sy j: z = 6 - sx x - sy y + const, normal (sx, sy, 1), angle
  // atan(sqrt(sx^2 + sy^2)) with the rays (0, 0, -1).
  for (const auto& slope : { std::array<double, 2>{ 0.2, 0.1 }, std::array<double, 2>{ 2.0, 0.0 },
         std::array<double, 2>{ -0.7, 1.1 } })
  {
    std::vector<float> t(25);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        t[j * w + i] = static_cast<float>(8.0 + slope[0] * i + slope[1] * j);
      }
    }
    const ProxySet set = MakeSet(Ortho5(), { t });
    const std::vector<double> a = RadialityAngles(set, ProxyCamera(set.Camera), 8.0);
    const double want = std::atan(std::hypot(slope[0], slope[1])) * 180.0 / Pi;
    CHECK(a.size() == 25);
    for (double v : a)
    {
      CHECK_NEAR(v, want, 1e-3);
    }
  }
  {
    // A plane z = -6 facing a perspective camera at the origin: t = 6 sqrt(1 + |Q|^2), the angle
    // is each ray's angle off the axis, atan |Q|.
    const CameraSpec c = Axis(CameraModelType::Perspective, w, h);
    const double scale = PlaneScale(c);
    std::vector<float> t(25);
    std::vector<double> want;
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const double q = std::hypot((i + 0.5 - 2.5) / scale, (j + 0.5 - 2.5) / scale);
        t[j * w + i] = static_cast<float>(6.0 * std::sqrt(1.0 + q * q));
        want.push_back(std::atan(q) * 180.0 / Pi);
      }
    }
    std::sort(want.begin(), want.end());
    const std::vector<double> a = RadialityAngles(MakeSet(c, { t }), ProxyCamera(c), 8.0);
    CHECK(a.size() == want.size());
    for (size_t k = 0; k < std::min(a.size(), want.size()); ++k)
    {
      CHECK_NEAR(a[k], want[k], 1e-3);
    }
    CHECK(std::is_sorted(a.begin(), a.end()));
  }
  {
    // Isolated pixels: one alone, then two side by side (no neighbour on the y axis).
    std::vector<float> t(25, -1.0f);
    t[12] = 4.0f;
    std::vector<double> a = RadialityAngles(MakeSet(Ortho5(), { t }), ProxyCamera(Ortho5()), 8.0);
    CHECK(a.size() == 1 && a[0] == 90.0);
    t[13] = 4.0f;
    a = RadialityAngles(MakeSet(Ortho5(), { t }), ProxyCamera(Ortho5()), 8.0);
    CHECK(a.size() == 2 && a[0] == 90.0 && a[1] == 90.0);
  }
  // A spike at the centre, delta = f * threshold footprints above the plane (footprint 1 here).
  // Over the threshold: the spike has no neighbour within it (90), its neighbours take their
  // other side (0). Under: the spike takes its +x and +y neighbours, tangents (1, 0, delta) and
  // (0, 1, delta), normal (-delta, -delta, 1): atan(delta sqrt 2); the others stay 0.
  for (double f : { 1.001, 0.999 })
  {
    const double threshold = 1.5, delta = f * threshold;
    std::vector<float> t(25, 4.0f);
    t[12] = static_cast<float>(4.0 + delta);
    const std::vector<double> a =
      RadialityAngles(MakeSet(Ortho5(), { t }), ProxyCamera(Ortho5()), threshold);
    CHECK(a.size() == 25);
    if (a.size() != 25)
    {
      continue;
    }
    for (size_t k = 0; k < 24; ++k)
    {
      CHECK_NEAR(a[k], 0.0, 1e-4);
    }
    CHECK_NEAR(a[24], f > 1.0 ? 90.0 : std::atan(delta * std::sqrt(2.0)) * 180.0 / Pi, 1e-3);
  }
  // A two-layer image: the front depth is used (layer 1 is the facing plane in front of a tilted
  // layer 0).
  {
    std::vector<float> l0(25), l1(25, 3.0f);
    for (int k = 0; k < 25; ++k)
    {
      l0[k] = static_cast<float>(6.0 + 2.0 * (k % 5));
    }
    const std::vector<double> a =
      RadialityAngles(MakeSet(Ortho5(), { l0, l1 }), ProxyCamera(Ortho5()), 8.0);
    CHECK(a.size() == 25 && std::abs(a.back()) < 1e-4);
  }
}

void TestPredictedRotationError()
{
  std::vector<double> a;
  for (int k = 0; k <= 9; ++k)
  {
    a.push_back(10.0 * k); // 0, 10, ..., 90
  }
  CHECK(PredictedRotationError(a, 0.0) == 0.0);
  CHECK(PredictedRotationError(std::vector<double>(5, 90.0), 0.0) == 0.0);
  CHECK(PredictedRotationError(std::vector<double>(5, 90.0), 1e-9) == 1.0);
  CHECK(PredictedRotationError({}, 30.0) == 0.0);
  CHECK(PredictedRotationError(a, -5.0) == 0.0);
  // The fraction of angles above 90 - degrees.
  struct Case
  {
    double Degrees, Want;
  };
  for (const Case& c : { Case{ 5.0, 0.1 }, Case{ 10.0, 0.1 }, Case{ 10.0001, 0.2 },
         Case{ 45.0, 0.5 }, Case{ 89.9999, 0.9 }, Case{ 90.0, 0.9 }, Case{ 90.0001, 1.0 },
         Case{ 180.0, 1.0 } })
  {
    CHECK_NEAR(PredictedRotationError(a, c.Degrees), c.Want, 1e-12);
  }
  // Monotonic in the angle.
  double prev = 0.0;
  for (double d = 0.0; d <= 100.0; d += 0.5)
  {
    const double e = PredictedRotationError(a, d);
    CHECK(e >= prev);
    prev = e;
  }
}

// ---------------------------------------------------------------------------------------------
/// The pixels that need a column: hits not inside the mesh (the eight triangles of the four
/// blocks around them kept; blocks outside the image are not), from the brute-force triangles.
std::vector<size_t> ExpectedColumns(int w, int h, const std::vector<float>& t,
  const std::vector<Tri>& tris)
{
  std::vector<int> kept(static_cast<size_t>(w) * h, 0); // per block's first pixel: 0..2
  for (const Tri& tri : tris)
  {
    kept[tri[0]] += 1;
  }
  auto full = [&](int i, int j) {
    return i >= 0 && j >= 0 && i + 1 < w && j + 1 < h && kept[static_cast<size_t>(j) * w + i] == 2;
  };
  std::vector<size_t> out;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t k = static_cast<size_t>(j) * w + i;
      if (Hit(t[k]) && !(full(i - 1, j - 1) && full(i, j - 1) && full(i - 1, j) && full(i, j)))
      {
        out.push_back(k);
      }
    }
  }
  return out;
}

/// Checks the columns' layout: four equal vertices (pixel x, y, distance, index) and two
/// triangles each; returns the pixel index of each column (decoded from k or -1-k) and whether
/// it was flagged outside.
void Columns(const ShellColumns& s, std::vector<size_t>& pixels, std::vector<bool>& outside,
  std::vector<std::array<float, 3>>& where)
{
  pixels.clear();
  outside.clear();
  where.clear();
  CHECK(s.Vertices.size() == 16 * static_cast<size_t>(s.Count));
  CHECK(s.Indices.size() == 6 * static_cast<size_t>(s.Count));
  if (s.Vertices.size() != 16 * static_cast<size_t>(s.Count) ||
    s.Indices.size() != 6 * static_cast<size_t>(s.Count))
  {
    return;
  }
  for (int c = 0; c < s.Count; ++c)
  {
    const float* v = &s.Vertices[16 * c];
    for (int m = 1; m < 4; ++m)
    {
      for (int e = 0; e < 4; ++e)
      {
        CHECK(v[4 * m + e] == v[e]);
      }
    }
    const unsigned int v0 = 4 * c;
    const unsigned int* idx = &s.Indices[6 * c];
    CHECK(idx[0] == v0 && idx[1] == v0 + 1 && idx[2] == v0 + 2 && idx[3] == v0 &&
      idx[4] == v0 + 2 && idx[5] == v0 + 3);
    const float index = v[3];
    outside.push_back(index < 0.0f);
    pixels.push_back(static_cast<size_t>(index < 0.0f ? -1.0f - index : index));
    where.push_back({ v[0], v[1], v[2] });
  }
}

void TestShellColumns()
{
  const int w = 5, h = 5;
  // Orthographic plane at distance 5 (z = 5), thickness 1 (back to z = 4).
  const ProxySet set = MakeSet(Ortho5(), { std::vector<float>(25, 5.0f) });
  const ProxyCamera cam(set.Camera);
  const LayerSurface front = BuildLayerSurface(set, cam, FrontLayer, 8.0);
  CHECK(front.Indices.size() == 3 * 32);
  const double e = 1e-3;
  const double inside[6] = { -2.5 - e, 2.5 + e, -2.5 - e, 2.5 + e, 4.0 - e, 5.0 + e };
  ShellColumns s = BuildShellColumns(cam, front, w, h, 1.0, inside);
  std::vector<size_t> pixels;
  std::vector<bool> outside;
  std::vector<std::array<float, 3>> where;
  Columns(s, pixels, outside, where);
  // The 16 border pixels, interior ones (1..3 x 1..3) none.
  CHECK(s.Count == 16);
  std::vector<size_t> border;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      if (i == 0 || j == 0 || i == w - 1 || j == h - 1)
      {
        border.push_back(static_cast<size_t>(j) * w + i);
      }
    }
  }
  std::vector<size_t> sorted = pixels;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == border);
  for (size_t c = 0; c < pixels.size(); ++c)
  {
    CHECK(!outside[c]);
    const int i = static_cast<int>(pixels[c] % w), j = static_cast<int>(pixels[c] / w);
    CHECK_NEAR(where[c][0], i + 0.5, 1e-4);
    CHECK_NEAR(where[c][1], j + 0.5, 1e-4);
    CHECK_NEAR(where[c][2], 5.0, 1e-5);
  }
  // The box holds every column corner: x, y in [-2.5, 2.5], z in [4, 5].
  CHECK(s.Lo.x <= -2.5 && s.Lo.y <= -2.5 && s.Lo.z <= 4.0);
  CHECK(s.Hi.x >= 2.5 && s.Hi.y >= 2.5 && s.Hi.z >= 5.0);
  CHECK(s.Lo.x >= -3.0 - e && s.Hi.x <= 3.0 + e && s.Lo.z >= 3.0 - e && s.Hi.z <= 6.0 + e);

  // Bounds that cut column i = 0 (x in [-2.5, -1.5]) but not i = 1 ([-1.5, -0.5]).
  const double cut[6] = { -1.5 - e, 2.5 + e, -2.5 - e, 2.5 + e, 4.0 - e, 5.0 + e };
  s = BuildShellColumns(cam, front, w, h, 1.0, cut);
  Columns(s, pixels, outside, where);
  CHECK(s.Count == 16);
  int flagged = 0;
  for (size_t c = 0; c < pixels.size(); ++c)
  {
    CHECK(outside[c] == (pixels[c] % w == 0));
    flagged += outside[c] ? 1 : 0;
  }
  CHECK(flagged == 5);
  // Bounds that cut only a sliver (0.05) of the squares of columns i = 0 and i = 4: a column is
  // the whole pixel square, so those leave.
  const double sliver[6] = { -2.45, 2.45, -2.5 - e, 2.5 + e, 4.0 - e, 5.0 + e };
  s = BuildShellColumns(cam, front, w, h, 1.0, sliver);
  Columns(s, pixels, outside, where);
  CHECK(s.Count == 16);
  for (size_t c = 0; c < pixels.size(); ++c)
  {
    CHECK(outside[c] == (pixels[c] % w == 0 || pixels[c] % w == 4));
  }
  CHECK(std::count(outside.begin(), outside.end(), true) == 10);
  // Bounds that the far end (z = 4) leaves: every column.
  const double shallow[6] = { -2.5 - e, 2.5 + e, -2.5 - e, 2.5 + e, 4.5, 5.0 + e };
  s = BuildShellColumns(cam, front, w, h, 1.0, shallow);
  Columns(s, pixels, outside, where);
  CHECK(s.Count == 16 && std::count(outside.begin(), outside.end(), true) == 16);

  // Random holes and steps (perspective and orthographic): columns exactly at the brute-force
  // pixels, at the pixel centre and the stored distance, and a box holding every corner.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    for (int rep = 0; rep < 10; ++rep)
    {
      const int rw = 6 + rep % 2, rh = 5;
      const CameraSpec c = Axis(model, rw, rh, glm::dvec3(0.0, 0.0, 10.0));
      const ProxyCamera rc(c);
      std::vector<float> t(static_cast<size_t>(rw) * rh);
      for (float& d : t)
      {
        const double r = u(rng);
        d = r < 0.2 ? -1.0f : static_cast<float>(r < 0.8 ? 6.0 : 6.0 + 3.0 * u(rng));
      }
      const ProxySet rs = MakeSet(c, { t });
      const double threshold = 2.0, thickness = 0.75;
      const LayerSurface rf = BuildLayerSurface(rs, rc, 0, threshold);
      const bool ortho = model == CameraModelType::Orthographic;
      const std::vector<Tri> tris = ExpectedTriangles(rw, rh, t, ortho, PlaneScale(c), threshold);
      CHECK(Triangles(rf) == tris);
      const double big[6] = { -1e3, 1e3, -1e3, 1e3, -1e3, 1e3 };
      const ShellColumns rcol = BuildShellColumns(rc, rf, rw, rh, thickness, big);
      Columns(rcol, pixels, outside, where);
      std::vector<size_t> want = ExpectedColumns(rw, rh, t, tris);
      sorted = pixels;
      std::sort(sorted.begin(), sorted.end());
      CHECK(sorted == want);
      CHECK(std::count(outside.begin(), outside.end(), true) == 0);
      for (size_t m = 0; m < pixels.size(); ++m)
      {
        const size_t k = pixels[m];
        CHECK_NEAR(where[m][0], k % rw + 0.5, 1e-3);
        CHECK_NEAR(where[m][1], k / rw + 0.5, 1e-3);
        CHECK_NEAR(where[m][2], t[k], 1e-5 * t[k]);
      }
      // Every corner of every hit pixel's column (front and back), inside the box.
      const double scale = PlaneScale(c);
      bool held = true;
      for (size_t k = 0; k < t.size(); ++k)
      {
        if (!Hit(t[k]))
        {
          continue;
        }
        for (int corner = 0; corner < 8; ++corner)
        {
          const glm::dvec2 q((k % rw + ((corner & 1) ? 1.0 : 0.0) - 0.5 * rw) / scale,
            (k / rw + ((corner & 2) ? 1.0 : 0.0) - 0.5 * rh) / scale);
          const double d = t[k] + ((corner & 4) ? thickness : 0.0);
          const glm::dvec3 eye(0.0, 0.0, 10.0);
          const glm::dvec3 y = ortho ? eye + glm::dvec3(q.x, q.y, -d)
                                     : eye + d * glm::normalize(glm::dvec3(q.x, q.y, -1.0));
          held = held && y.x >= rcol.Lo.x - 1e-5 && y.x <= rcol.Hi.x + 1e-5 &&
            y.y >= rcol.Lo.y - 1e-5 && y.y <= rcol.Hi.y + 1e-5 && y.z >= rcol.Lo.z - 1e-5 &&
            y.z <= rcol.Hi.z + 1e-5;
        }
      }
      CHECK(held);
    }
  }
}

void TestShellBack()
{
  for (CameraModelType model :
    { CameraModelType::Perspective, CameraModelType::Orthographic, CameraModelType::VolumeDistortion })
  {
    const int w = 5, h = 4;
    std::vector<float> t(20);
    for (int k = 0; k < 20; ++k)
    {
      t[k] = static_cast<float>(3.0 + 0.1 * k);
    }
    t[7] = -1.0f;
    CameraSpec c = Generic(model, w, h);
    c.DistortionStrength = 0.6;
    c.DistortionNearDepth = 2.0;
    const ProxySet set = MakeSet(c, { t });
    const ProxyCamera cam(c);
    const LayerSurface front = BuildLayerSurface(set, cam, 0, 8.0);
    const double thickness = 0.8;
    const std::vector<float> back = BuildShellBack(cam, front, thickness);
    CHECK(back.size() == 4 * 20);
    if (back.size() != 80)
    {
      continue;
    }
    for (int k = 0; k < 20; ++k)
    {
      const glm::dvec3 b(back[4 * k], back[4 * k + 1], back[4 * k + 2]);
      CHECK(back[4 * k + 3] == static_cast<float>(k));
      const glm::dvec3 x = Point(front, k);
      if (!Hit(t[k]))
      {
        CHECK(glm::length(b - x) <= 1e-6);
        continue;
      }
      CHECK_NEAR(glm::length(b - x), thickness, 1e-5);
      if (model == CameraModelType::VolumeDistortion)
      {
        // Along the pinhole ray of the point: collinear with the eye, away from it.
        const glm::dvec3 a = glm::normalize(x - c.Position), d = (b - x) / thickness;
        CHECK(glm::length(a - d) <= 1e-5);
      }
      else
      {
        const Ray r = cam.PixelRay(k % w + 0.5, k / w + 0.5);
        const glm::dvec3 want = r.Origin + (static_cast<double>(t[k]) + thickness) * r.Direction;
        CHECK(glm::length(b - want) <= 1e-5);
      }
    }
  }
}

void TestShellThickness()
{
  const double b[6] = { 1.0, 4.0, -2.0, 2.0, 5.0, 17.0 }; // 3 x 4 x 12: diagonal 13
  CHECK_NEAR(ShellThickness(b, 96), 3.0 * 13.0 / 96.0, 1e-12);
  CHECK_NEAR(ShellThickness(b, 13), 3.0, 1e-12);
  const double flat[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  CHECK(ShellThickness(flat, 96) == 0.0);
}

// ---------------------------------------------------------------------------------------------
/// A camera at distance `dist` from the origin, `deg` degrees about +y from +z, looking at it.
CameraSpec Around(CameraModelType model, double deg, double dist)
{
  CameraSpec c;
  c.Model = model;
  const double a = deg * Pi / 180.0;
  c.Position = dist * glm::dvec3(std::sin(a), 0.0, std::cos(a));
  c.FocalPoint = glm::dvec3(0.0);
  c.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  c.ViewAngle = 30.0;
  c.ParallelScale = 2.0;
  c.Width = 64;
  c.Height = 64;
  return c;
}

void TestBackFaceReachable()
{
  const double unit[6] = { -1, 1, -1, 1, -1, 1 };
  const ProxyCamera proxyO(Around(CameraModelType::Orthographic, 0.0, 10.0));
  // Orthographic: the angle between the views alone (no fields, no cones).
  CHECK(!BackFaceReachable(ProxyCamera(Around(CameraModelType::Orthographic, 30.0, 10.0)), proxyO, unit));
  CHECK(!BackFaceReachable(ProxyCamera(Around(CameraModelType::Orthographic, 89.0, 10.0)), proxyO, unit));
  CHECK(BackFaceReachable(ProxyCamera(Around(CameraModelType::Orthographic, 91.0, 10.0)), proxyO, unit));
  CHECK(BackFaceReachable(ProxyCamera(Around(CameraModelType::Orthographic, 120.0, 10.0)), proxyO, unit));
  CHECK(BackFaceReachable(ProxyCamera(Around(CameraModelType::Orthographic, -120.0, 10.0)), proxyO, unit));
  CHECK(BackFaceReachable(ProxyCamera(Around(CameraModelType::Orthographic, 180.0, 10.0)), proxyO, unit));
  CHECK(!BackFaceReachable(proxyO, proxyO, unit));
  // Perspective 64x64, 30 degrees: half diagonal field atan(sqrt(2) tan 15) = 20.75 degrees each.
  // The bounds' sphere (radius sqrt 3) from distance 10: cones of asin(sqrt(3) / 10) = 9.97.
  const double half = std::atan(std::sqrt(2.0) * std::tan(15.0 * Pi / 180.0)) * 180.0 / Pi;
  CHECK_NEAR(half, 20.75, 0.01);
  const ProxyCamera proxyP(Around(CameraModelType::Perspective, 0.0, 10.0));
  // 40 degrees apart: fields 81.5 < 90: no.
  CHECK(!BackFaceReachable(ProxyCamera(Around(CameraModelType::Perspective, 40.0, 10.0)), proxyP, unit));
  // 50 apart: fields 91.5 > 90 but the cones 50 + 2 x 9.97 = 70 < 90: no.
  CHECK(!BackFaceReachable(ProxyCamera(Around(CameraModelType::Perspective, 50.0, 10.0)), proxyP, unit));
  // From distance 3 the cones are asin(sqrt(3) / 3) = 35.3 each: 120 > 90 and fields 91.5: yes.
  const ProxyCamera proxyNear(Around(CameraModelType::Perspective, 0.0, 3.0));
  CHECK(BackFaceReachable(ProxyCamera(Around(CameraModelType::Perspective, 50.0, 3.0)), proxyNear, unit));
  // ... and at 40 apart the fields (81.5) still say no.
  CHECK(!BackFaceReachable(ProxyCamera(Around(CameraModelType::Perspective, 40.0, 3.0)), proxyNear, unit));
  // A view inside the bounds' sphere (cone pi) at 50 apart: the fields decide, 91.5: yes.
  CHECK(BackFaceReachable(ProxyCamera(Around(CameraModelType::Perspective, 50.0, 1.0)), proxyP, unit));
}

void TestGrowViewBox()
{
  // Orthographic 20x10, parallel scale 5: one pixel per world unit, pole (10, 5).
  CameraSpec c = Axis(CameraModelType::Orthographic, 20, 10, glm::dvec3(0.0, 0.0, 10.0));
  const ProxyCamera view(c);
  {
    // x in [-3.2, 4.7] -> pixels [6.8, 14.7]; y in [-1.3, 1.6] -> [3.7, 6.6]:
    // floor - 2 and ceil + 2: (4, 1) to (17, 9).
    int rect[4] = { 20, 10, 0, 0 };
    CHECK(GrowViewBox(view, glm::dvec3(-3.2, -1.3, -1.0), glm::dvec3(4.7, 1.6, 1.0), rect));
    CHECK(rect[0] == 4 && rect[1] == 1 && rect[2] == 17 && rect[3] == 9);
    // Union with a box already there.
    int grown[4] = { 0, 0, 3, 3 };
    CHECK(GrowViewBox(view, glm::dvec3(-3.2, -1.3, -1.0), glm::dvec3(4.7, 1.6, 1.0), grown));
    CHECK(grown[0] == 0 && grown[1] == 0 && grown[2] == 17 && grown[3] == 9);
  }
  {
    // Clamped low: pixels x [-2, 10.2], y [-2, 5.3] -> (0, 0) to (13, 8).
    int rect[4] = { 20, 10, 0, 0 };
    CHECK(GrowViewBox(view, glm::dvec3(-12.0, -7.0, 0.0), glm::dvec3(0.2, 0.3, 0.0), rect));
    CHECK(rect[0] == 0 && rect[1] == 0 && rect[2] == 13 && rect[3] == 8);
    // Clamped high: pixels x [15, 40], y [4, 16] -> (13, 2) to (20, 10).
    int high[4] = { 20, 10, 0, 0 };
    CHECK(GrowViewBox(view, glm::dvec3(5.0, -1.0, 0.0), glm::dvec3(30.0, 11.0, 0.0), high));
    CHECK(high[0] == 13 && high[1] == 2 && high[2] == 20 && high[3] == 10);
  }
  {
    // An empty box leaves the rect as it is.
    int rect[4] = { 3, 4, 5, 6 };
    CHECK(!GrowViewBox(view, glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 1.0), rect));
    CHECK(rect[0] == 3 && rect[1] == 4 && rect[2] == 5 && rect[3] == 6);
  }
  // Perspective 20x20, 30 degrees, eye at (0, 0, 10) looking down -z.
  CameraSpec p = Axis(CameraModelType::Perspective, 20, 20, glm::dvec3(0.0, 0.0, 10.0));
  p.ViewAngle = 30.0;
  const ProxyCamera pv(p);
  {
    // A point box at (1, 0, 0), camera depth 10: pixel x = 10 + 0.1 * scale.
    const double px = 10.0 + 0.1 * PlaneScale(p);
    int rect[4] = { 20, 20, 0, 0 };
    CHECK(GrowViewBox(pv, glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(1.0, 0.0, 0.0), rect));
    CHECK(rect[0] == static_cast<int>(std::floor(px)) - 2 && rect[1] == 8 &&
      rect[2] == static_cast<int>(std::ceil(px)) + 2 && rect[3] == 12);
  }
  for (const auto& z : { std::array<double, 2>{ 11.0, 12.0 }, std::array<double, 2>{ 5.0, 15.0 },
         std::array<double, 2>{ 10.0, 10.5 } })
  {
    // Behind the eye, straddling it, or from the eye's plane back: the whole view.
    int rect[4] = { 5, 5, 6, 6 };
    CHECK(GrowViewBox(pv, glm::dvec3(-1.0, -1.0, z[0]), glm::dvec3(1.0, 1.0, z[1]), rect));
    CHECK(rect[0] == 0 && rect[1] == 0 && rect[2] == 20 && rect[3] == 20);
  }
}
} // namespace

int main()
{
  TestPointsOnRays();
  TestVolumeDistortionPoints(5, 5);
  TestVolumeDistortionPoints(4, 3);
  TestVolumeDistortionPoints(7, 5);
  TestDistortionGapClosing();
  TestDistortionFootprintAndFill();
  TestDistortionOutlineTriangles();
  TestDistortionOutline();
  TestDistortionRim();
  TestDistortionOutlineSmoothing();
  TestDistortionOutlineCurved();
  TestHandListed();
  TestThresholdStep();
  TestRandomAgainstBruteForce();
  TestFrontLayer();
  TestBox();
  TestAllMiss();
  TestNonFinite();
  TestRadiality();
  TestPredictedRotationError();
  TestShellColumns();
  TestShellBack();
  TestShellThickness();
  TestBackFaceReachable();
  TestGrowViewBox();
  return testing::Finish("TestCoreRenderingGeometry");
}
