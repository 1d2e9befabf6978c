/**
 * The synthesis speed-ups' CPU geometry (Rendering/Core/ProxyGeometry.h), no GL context:
 * - FrontSourceLayer against a brute force of its rule over random 1-3 layer sets (nested,
 *   mixed, ties, misses); where it names a layer, BuildLayerSurface(FrontLayer) is bit for bit
 *   that layer's surface (points, triangles, box), which is what lets synthesis draw it once;
 * - BuildLayerSurface's mergeTolerance: 0 is the exact mesh; a plane facing an orthographic
 *   camera merges every cell (closed-form triangle counts, odd and even sizes, remainders
 *   fine); the merged cells are exactly those of a brute force of the rule (all eight
 *   triangles kept, five points within the tolerance of their corners' midpoints) on random
 *   curved surfaces with holes; the merged mesh covers exactly the fine mesh's area of the pixel
 *   grid (every sample point in exactly one triangle of each, same total area: no hole, no
 *   overlap) and every point it shares with a merged cell's edge lies on that edge (no
 *   T-junction crack);
 * - mergeLevels (the quadtree): a plane merges into the fewest cells (closed-form counts at 1-3
 *   levels); on random curved surfaces with holes at 2-4 levels the merged mesh covers exactly
 *   the fine mesh's area of the pixel grid, every grid point strictly inside a merged cell's
 *   edge lies on that edge's 3D segment (no crack against finer cells, after the coarser edges
 *   moved its corners), every kept point lies within (levels + 1) x tolerance footprints of the
 *   merged surface at its grid position, and more levels never draw more triangles.
 */
#include "ProxyCamera.h"
#include "ProxyGeometry.h"
#include "ProxySet.h"
#include "TestHelpers.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
CameraSpec Ortho(int w, int h)
{
  CameraSpec c;
  c.Model = CameraModelType::Orthographic;
  c.Position = glm::dvec3(0.0, 0.0, 10.0);
  c.FocalPoint = glm::dvec3(0.0, 0.0, 0.0);
  c.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  c.ParallelScale = 0.5 * h; // one world unit per pixel
  c.Width = w;
  c.Height = h;
  return c;
}

CameraSpec Persp(int w, int h)
{
  CameraSpec c = Ortho(w, h);
  c.Model = CameraModelType::Perspective;
  c.Position = glm::dvec3(1.0, 2.0, 3.0);
  c.FocalPoint = glm::dvec3(1.5, 1.0, -6.0);
  c.ViewUp = glm::dvec3(0.1, 1.0, 0.0);
  c.ViewAngle = 30.0;
  return c;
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

bool Hit(float t)
{
  return std::isfinite(t) && t >= 0.0f;
}

/// The rule: the layer l that, at every pixel where some layer hits, hits and is strictly nearer
/// than the layers before it and no farther than those after it.
int BruteFrontSource(const ProxySet& s)
{
  const size_t n = static_cast<size_t>(s.Width) * s.Height;
  for (int l = 0; l < s.NumLayers; ++l)
  {
    bool ok = true;
    for (size_t k = 0; k < n && ok; ++k)
    {
      bool any = false;
      for (int m = 0; m < s.NumLayers; ++m)
      {
        any = any || Hit(s.Depth[4 * k + m]);
      }
      if (!any)
      {
        continue;
      }
      const float d = s.Depth[4 * k + l];
      ok = Hit(d);
      for (int m = 0; m < s.NumLayers && ok; ++m)
      {
        const float e = s.Depth[4 * k + m];
        if (m != l && Hit(e))
        {
          ok = m < l ? d < e : d <= e;
        }
      }
    }
    if (ok)
    {
      return l;
    }
  }
  return -1;
}

void TestFrontSourceLayer()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int named = 0, none = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const int w = 3 + trial % 5, h = 2 + trial % 4, layers = 1 + trial % 3;
    const size_t n = static_cast<size_t>(w) * h;
    const int kind = (trial / 3) % 4; // 0 nested, 1 mixed, 2 ties, 3 inner hits alone
    std::vector<std::vector<float>> t(layers, std::vector<float>(n, -1.0f));
    for (size_t k = 0; k < n; ++k)
    {
      if (u(rng) < 0.2)
      {
        continue; // no layer hits
      }
      double d = 5.0 + u(rng);
      for (int l = 0; l < layers; ++l)
      {
        t[l][k] = static_cast<float>(d);
        d += kind == 2 && u(rng) < 0.3 ? 0.0 : 0.5 + u(rng);
        if (kind == 3 && l == 0 && u(rng) < 0.05)
        {
          t[0][k] = -1.0f;
        }
      }
      if (kind == 1 && layers > 1 && u(rng) < 0.05)
      {
        std::swap(t[0][k], t[layers - 1][k]);
      }
    }
    const ProxySet set = MakeSet(Persp(w, h), t);
    const ProxyCamera cam(set.Camera);
    const int got = FrontSourceLayer(set);
    CHECK(got == BruteFrontSource(set));
    if (got >= 0)
    {
      ++named;
      const LayerSurface a = BuildLayerSurface(set, cam, got, 8.0);
      const LayerSurface f = BuildLayerSurface(set, cam, FrontLayer, 8.0);
      CHECK(a.Xyz == f.Xyz && a.T == f.T && a.Indices == f.Indices);
      CHECK(a.Lo == f.Lo && a.Hi == f.Hi);
    }
    else
    {
      ++none;
    }
  }
  CHECK(named > 50 && none > 50); // both outcomes exercised
}

/// The fine blocks kept (bit 1: (a, a+1, a+w+1), bit 2: (a, a+w+1, a+w)) from the exact mesh.
std::vector<int> KeptBits(const LayerSurface& exact, int w, int h)
{
  std::vector<int> bits(static_cast<size_t>(w) * h, 0);
  for (size_t q = 0; q < exact.Indices.size(); q += 3)
  {
    const unsigned int a = exact.Indices[q];
    bits[a] |= exact.Indices[q + 1] == a + 1 ? 1 : 2;
  }
  return bits;
}

void TestPlaneMergesEverything()
{
  for (int w : { 3, 4, 7, 8, 9 })
  {
    for (int h : { 3, 5, 6 })
    {
      const ProxySet set = MakeSet(Ortho(w, h), { std::vector<float>(size_t(w) * h, 4.0f) });
      const ProxyCamera cam(set.Camera);
      const LayerSurface exact = BuildLayerSurface(set, cam, 0, 8.0);
      CHECK(BuildLayerSurface(set, cam, 0, 8.0, 0.0).Indices == exact.Indices);
      const LayerSurface m = BuildLayerSurface(set, cam, 0, 8.0, 0.01);
      const int cw = (w - 1) / 2, ch = (h - 1) / 2;
      const int fineBlocks = (w - 1) * (h - 1) - 4 * cw * ch;
      CHECK(m.Indices.size() == size_t(3 * (2 * cw * ch + 2 * fineBlocks)));
      CHECK(m.Lo == exact.Lo && m.Hi == exact.Hi);
    }
  }
}

double Cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p)
{
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

/// How many triangles of `idx` (in the pixel grid: vertex k at (k % w, k / w)) hold p.
int Cover(const std::vector<unsigned int>& idx, int w, const glm::dvec2& p)
{
  int count = 0;
  for (size_t q = 0; q < idx.size(); q += 3)
  {
    glm::dvec2 v[3];
    for (int e = 0; e < 3; ++e)
    {
      v[e] = glm::dvec2(idx[q + e] % w, idx[q + e] / w);
    }
    const double c0 = Cross(v[0], v[1], p), c1 = Cross(v[1], v[2], p), c2 = Cross(v[2], v[0], p);
    count += (c0 > 0 && c1 > 0 && c2 > 0) || (c0 < 0 && c1 < 0 && c2 < 0);
  }
  return count;
}

double Area(const std::vector<unsigned int>& idx, int w)
{
  double a = 0.0;
  for (size_t q = 0; q < idx.size(); q += 3)
  {
    glm::dvec2 v[3];
    for (int e = 0; e < 3; ++e)
    {
      v[e] = glm::dvec2(idx[q + e] % w, idx[q + e] / w);
    }
    a += 0.5 * std::abs(Cross(v[0], v[1], v[2]));
  }
  return a;
}

void TestRandomMergeAgainstBruteForce()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int mergedTotal = 0, cellsTotal = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const int w = 6 + trial % 7, h = 5 + trial % 6;
    const bool ortho = trial % 2 == 0;
    const CameraSpec c = ortho ? Ortho(w, h) : Persp(w, h);
    const size_t n = static_cast<size_t>(w) * h;
    std::vector<float> t(n);
    const double curve = 0.02 * (trial % 5);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        t[j * w + i] = static_cast<float>(8.0 + 0.05 * i + 0.03 * j + curve * (i * i + 0.5 * j * j) +
          (trial % 3 == 0 ? 0.002 * u(rng) : 0.0));
      }
    }
    for (int holes = 0; holes < trial % 4; ++holes)
    {
      t[static_cast<size_t>(u(rng) * n) % n] = -1.0f;
    }
    const ProxySet set = MakeSet(c, { t });
    const ProxyCamera cam(set.Camera);
    const double tol = 0.05 + 0.1 * (trial % 4);
    const LayerSurface exact = BuildLayerSurface(set, cam, 0, 8.0);
    const LayerSurface m = BuildLayerSurface(set, cam, 0, 8.0, tol);
    const std::vector<int> bits = KeptBits(exact, w, h);
    // The merged cells, by the rule, on the exact points.
    const double scale = cam.PixelsPerPlaneUnit();
    auto P = [&](size_t k) {
      return glm::dvec3(exact.Xyz[3 * k], exact.Xyz[3 * k + 1], exact.Xyz[3 * k + 2]);
    };
    std::set<std::vector<unsigned int>> expectMerged;
    const size_t ww = static_cast<size_t>(w);
    for (int cj = 0; 2 * cj + 2 < h; ++cj)
    {
      for (int ci = 0; 2 * ci + 2 < w; ++ci)
      {
        ++cellsTotal;
        const size_t a = 2 * cj * ww + 2 * ci;
        bool ok = bits[a] == 3 && bits[a + 1] == 3 && bits[a + ww] == 3 && bits[a + ww + 1] == 3;
        const size_t mids[5][3] = { { a + 1, a, a + 2 }, { a + 2 * ww + 1, a + 2 * ww, a + 2 * ww + 2 },
          { a + ww, a, a + 2 * ww }, { a + ww + 2, a + 2, a + 2 * ww + 2 },
          { a + ww + 1, a, a + 2 * ww + 2 } };
        for (int e = 0; e < 5 && ok; ++e)
        {
          const double fp = (ortho ? 1.0 : double(t[mids[e][0]])) / scale;
          ok = glm::length(P(mids[e][0]) - 0.5 * (P(mids[e][1]) + P(mids[e][2]))) <= tol * fp;
        }
        if (ok)
        {
          const unsigned int c00 = unsigned(a), c20 = unsigned(a + 2), c02 = unsigned(a + 2 * ww),
                             c22 = unsigned(a + 2 * ww + 2);
          expectMerged.insert({ c00, c20, c22 });
          expectMerged.insert({ c00, c22, c02 });
          // Its edge midpoints are on its edges (the finer neighbours meet it there).
          for (int e = 0; e < 4; ++e)
          {
            const size_t k = mids[e][0];
            const glm::dvec3 x(m.Xyz[3 * k], m.Xyz[3 * k + 1], m.Xyz[3 * k + 2]);
            const glm::dvec3 mid = 0.5 * (P(mids[e][1]) + P(mids[e][2]));
            CHECK(glm::length(x - mid) <= 1e-5 * (1.0 + glm::length(mid)));
          }
        }
      }
    }
    // The coarse triangles of the merged mesh are exactly those of the rule.
    std::set<std::vector<unsigned int>> gotMerged;
    for (size_t q = 0; q < m.Indices.size(); q += 3)
    {
      if (m.Indices[q + 1] == m.Indices[q] + 2 || m.Indices[q + 2] == m.Indices[q] + 2 * ww)
      {
        gotMerged.insert({ m.Indices[q], m.Indices[q + 1], m.Indices[q + 2] });
      }
    }
    CHECK(gotMerged == expectMerged);
    mergedTotal += static_cast<int>(expectMerged.size() / 2);
    // Same area of the pixel grid, each sample point covered as often by both (0 or 1).
    CHECK(std::abs(Area(m.Indices, w) - Area(exact.Indices, w)) < 1e-9);
    for (int s = 0; s < 200; ++s)
    {
      const glm::dvec2 p(u(rng) * (w - 1), u(rng) * (h - 1));
      const int ce = Cover(exact.Indices, w, p), cm = Cover(m.Indices, w, p);
      CHECK(ce == cm && cm <= 1);
    }
    // Points not on a merged cell's edge are not moved.
    for (size_t k = 0; k < n; ++k)
    {
      const int i = int(k % ww), j = int(k / ww);
      if (i % 2 == 0 && j % 2 == 0)
      {
        CHECK(m.Xyz[3 * k] == exact.Xyz[3 * k] && m.Xyz[3 * k + 1] == exact.Xyz[3 * k + 1] &&
          m.Xyz[3 * k + 2] == exact.Xyz[3 * k + 2]);
      }
    }
  }
  CHECK(mergedTotal > 0 && mergedTotal < cellsTotal); // both outcomes exercised
}
void TestPlaneQuadtree()
{
  // (w, h, levels, triangles): 8x8 blocks are one cell at 3 levels; 16x8 two; at 2 levels 8.
  const int cases[][4] = { { 9, 9, 3, 2 }, { 17, 9, 3, 4 }, { 17, 9, 2, 16 }, { 9, 9, 1, 32 },
    { 10, 9, 3, 2 + 2 * 8 } };
  for (const auto& c : cases)
  {
    const int w = c[0], h = c[1];
    const ProxySet set = MakeSet(Ortho(w, h), { std::vector<float>(size_t(w) * h, 4.0f) });
    const ProxyCamera cam(set.Camera);
    const LayerSurface m = BuildLayerSurface(set, cam, 0, 8.0, 0.01, c[2]);
    CHECK(m.Indices.size() == size_t(3 * c[3]));
    CHECK(std::abs(Area(m.Indices, w) - double((w - 1) * (h - 1))) < 1e-9);
  }
}

/// The merged surface at grid point (i, j): the point of the triangle of `m` that holds it,
/// interpolated in grid coordinates (false: no triangle holds it).
bool SurfaceAt(const LayerSurface& m, int w, int i, int j, glm::dvec3& x)
{
  const glm::dvec2 p(i, j);
  for (size_t q = 0; q < m.Indices.size(); q += 3)
  {
    glm::dvec2 v[3];
    glm::dvec3 X[3];
    for (int e = 0; e < 3; ++e)
    {
      const unsigned int k = m.Indices[q + e];
      v[e] = glm::dvec2(k % w, k / w);
      X[e] = glm::dvec3(m.Xyz[3 * k], m.Xyz[3 * k + 1], m.Xyz[3 * k + 2]);
    }
    const double area = Cross(v[0], v[1], v[2]);
    const double b0 = Cross(v[1], v[2], p) / area, b1 = Cross(v[2], v[0], p) / area;
    const double b2 = 1.0 - b0 - b1;
    if (b0 >= -1e-12 && b1 >= -1e-12 && b2 >= -1e-12)
    {
      x = b0 * X[0] + b1 * X[1] + b2 * X[2];
      return true;
    }
  }
  return false;
}

void TestRandomQuadtree()
{
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int coarse = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const int w = 12 + trial % 9, h = 10 + trial % 7, levels = 2 + trial % 3;
    const bool ortho = trial % 2 == 0;
    const CameraSpec c = ortho ? Ortho(w, h) : Persp(w, h);
    const size_t n = static_cast<size_t>(w) * h;
    std::vector<float> t(n);
    const double curve = 0.005 * (trial % 4);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        t[j * w + i] = static_cast<float>(8.0 + 0.05 * i + 0.03 * j +
          curve * ((i - 5) * (i - 5) + 0.5 * j * j) + (trial % 3 == 0 ? 0.01 * u(rng) : 0.0));
      }
    }
    for (int holes = 0; holes < trial % 3; ++holes)
    {
      t[static_cast<size_t>(u(rng) * n) % n] = -1.0f;
    }
    const ProxySet set = MakeSet(c, { t });
    const ProxyCamera cam(set.Camera);
    const double tol = 0.1 + 0.2 * (trial % 4);
    const LayerSurface exact = BuildLayerSurface(set, cam, 0, 8.0);
    const LayerSurface m = BuildLayerSurface(set, cam, 0, 8.0, tol, levels);
    const LayerSurface fewer = BuildLayerSurface(set, cam, 0, 8.0, tol, levels - 1);
    CHECK(m.Indices.size() <= fewer.Indices.size());
    CHECK(std::abs(Area(m.Indices, w) - Area(exact.Indices, w)) < 1e-9);
    for (int s = 0; s < 200; ++s)
    {
      const glm::dvec2 p(u(rng) * (w - 1), u(rng) * (h - 1));
      const int ce = Cover(exact.Indices, w, p), cm = Cover(m.Indices, w, p);
      CHECK(ce == cm && cm <= 1);
    }
    auto X = [&](const LayerSurface& s, size_t k) {
      return glm::dvec3(s.Xyz[3 * k], s.Xyz[3 * k + 1], s.Xyz[3 * k + 2]);
    };
    // Merged cells: their axis edges hold their inner grid points (moved onto them).
    for (size_t q = 0; q < m.Indices.size(); q += 3)
    {
      const unsigned int a = m.Indices[q], b = m.Indices[q + 1], d = m.Indices[q + 2];
      const int size = b == a + 1 || d == a + unsigned(w) ? 1 : 0;
      if (size == 1)
      {
        continue; // a fine block's triangle
      }
      ++coarse;
      const unsigned int vs[3] = { a, b, d };
      for (int e = 0; e < 3; ++e)
      {
        const unsigned int p0 = vs[e], p1 = vs[(e + 1) % 3];
        const int i0 = int(p0 % w), j0 = int(p0 / w), i1 = int(p1 % w), j1 = int(p1 / w);
        if (i0 != i1 && j0 != j1)
        {
          continue; // the diagonal
        }
        const int steps = std::abs(i1 - i0) + std::abs(j1 - j0);
        for (int k = 1; k < steps; ++k)
        {
          const size_t g = size_t(j0 + (j1 - j0) * k / steps) * w + size_t(i0 + (i1 - i0) * k / steps);
          const glm::dvec3 on = X(m, p0) + (double(k) / steps) * (X(m, p1) - X(m, p0));
          CHECK(glm::length(X(m, g) - on) <= 1e-5 * (1.0 + glm::length(on)));
        }
      }
    }
    // Every kept point within (levels + 1) x tolerance footprints of the merged surface.
    const double scale = cam.PixelsPerPlaneUnit();
    const std::vector<int> bits = KeptBits(exact, w, h);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const size_t k = size_t(j) * w + i;
        glm::dvec3 x;
        if (t[k] < 0.0f || !SurfaceAt(m, w, i, j, x))
        {
          continue;
        }
        const double fp = (ortho ? 1.0 : double(t[k])) / scale;
        CHECK(glm::length(x - X(exact, k)) <= (levels + 1) * tol * fp * 1.05 + 1e-6);
      }
    }
  }
  CHECK(coarse > 0);
}
} // namespace

int main()
{
  TestFrontSourceLayer();
  TestPlaneMergesEverything();
  TestRandomMergeAgainstBruteForce();
  TestPlaneQuadtree();
  TestRandomQuadtree();
  return testing::Finish("TestCoreRenderingMeshMerge");
}
