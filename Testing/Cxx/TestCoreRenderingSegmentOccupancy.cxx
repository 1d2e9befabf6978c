/**
 * The occupancy grid of the segment synthesis's empty-space skipping (SegmentOccupancy.h), no GL:
 * - no view, or views without segments: every cell empty;
 * - one orthographic view, one pixel with one segment: the cells along that segment are marked
 *   (every point of it), cells far from it are not, and the grid is conservative for the
 *   bilinear footprint (the neighbouring pixel's ray is marked too);
 * - a segment beyond the bounds marks nothing inside them; non-finite depths are skipped.
 */
#include "SegmentOccupancy.h"
#include "TestHelpers.h"

#include "ProxyCamera.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
ProxySet OrthoView(int w, int h)
{
  ProxySet p;
  p.Camera.Model = CameraModelType::Orthographic;
  p.Camera.Position = glm::dvec3(0.0, 0.0, 20.0);
  p.Camera.FocalPoint = glm::dvec3(0.0);
  p.Camera.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  p.Camera.ParallelScale = 10.0;
  p.Camera.Width = p.Width = w;
  p.Camera.Height = p.Height = h;
  p.HasSegments = true;
  p.NumSegments = 2;
  const size_t n = static_cast<size_t>(w) * h;
  p.SegmentColor.assign(n * 8, 0.0f);
  p.SegmentDepth.assign(n * 4, -1.0f);
  p.SegmentCount.assign(n, 0.0f);
  return p;
}

int Cell(const std::vector<unsigned char>& g, int n, const double b[6], const glm::dvec3& x)
{
  int idx[3];
  for (int a = 0; a < 3; ++a)
  {
    const double c = std::floor((x[a] - b[2 * a]) / ((b[2 * a + 1] - b[2 * a]) / n));
    idx[a] = static_cast<int>(std::max(0.0, std::min(double(n - 1), c)));
  }
  return g[(static_cast<size_t>(idx[2]) * n + idx[1]) * n + idx[0]];
}
} // namespace

int main()
{
  const double bounds[6] = { -10, 10, -10, 10, -10, 10 };
  const int n = 20;
  {
    const std::vector<unsigned char> g = SegmentOccupancy({}, bounds, n);
    int marked = 0;
    for (unsigned char c : g)
    {
      marked += c;
    }
    CHECK(g.size() == 8000u && marked == 0);
    ProxySet none = OrthoView(20, 20);
    none.HasSegments = false;
    int marked2 = 0;
    for (unsigned char c : SegmentOccupancy({ &none }, bounds, n))
    {
      marked2 += c;
    }
    CHECK(marked2 == 0);
  }
  {
    ProxySet p = OrthoView(20, 20);
    // Pixel (10, 10): its ray is x = 0.5, y = 0.5 (1 world unit a pixel), z from 20 down.
    const size_t id = 10 * 20 + 10;
    p.SegmentCount[id] = 1.0f;
    p.SegmentDepth[id * 4] = 15.0f; // z = 5
    p.SegmentDepth[id * 4 + 1] = 25.0f; // z = -5
    p.SegmentColor[id * 8 + 3] = 0.5f;
    const std::vector<unsigned char> g = SegmentOccupancy({ &p }, bounds, n);
    const ProxyCamera cam(p.Camera);
    const Ray ray = cam.PixelRay(10.5, 10.5);
    for (double t = 15.0; t <= 25.0; t += 0.25)
    {
      CHECK(Cell(g, n, bounds, ray.Origin + t * ray.Direction) == 1);
    }
    // The neighbouring pixel's ray (a bilinear lookup there reads this pixel) is marked.
    const Ray next = cam.PixelRay(11.5, 10.5);
    CHECK(Cell(g, n, bounds, next.Origin + 20.0 * next.Direction) == 1);
    // Far from it: empty.
    CHECK(Cell(g, n, bounds, glm::dvec3(-8.0, -8.0, 0.0)) == 0);
    CHECK(Cell(g, n, bounds, glm::dvec3(0.5, 0.5, 9.5)) == 0);
    CHECK(Cell(g, n, bounds, glm::dvec3(0.5, 0.5, -9.5)) == 0);
  }
  {
    ProxySet p = OrthoView(20, 20);
    p.SegmentCount[0] = 2.0f;
    p.SegmentDepth[0] = 40.0f; // beyond the bounds (z = -20 .. -25)
    p.SegmentDepth[1] = 45.0f;
    p.SegmentDepth[2] = std::nanf("");
    p.SegmentDepth[3] = 5.0f;
    int marked = 0;
    for (unsigned char c : SegmentOccupancy({ &p }, bounds, n))
    {
      marked += c;
    }
    // Clamped to the grid the far segment marks the last layer of cells only near its pixel
    // (a conservative edge), never the middle.
    const std::vector<unsigned char> g = SegmentOccupancy({ &p }, bounds, n);
    CHECK(Cell(g, n, bounds, glm::dvec3(-9.5, -9.5, 0.0)) == 0);
    CHECK(marked < 40);
  }
  {
    // The leap distances: the Chebyshev distance to the nearest marked cell (brute force),
    // capped; nothing marked: the cap everywhere.
    const int m = 9, cap = 5;
    std::vector<unsigned char> cells(static_cast<size_t>(m) * m * m, 0);
    const int marks[3][3] = { { 1, 2, 3 }, { 7, 7, 7 }, { 4, 0, 8 } };
    for (const auto& c : marks)
    {
      cells[(static_cast<size_t>(c[2]) * m + c[1]) * m + c[0]] = 1;
    }
    const std::vector<unsigned char> dist = OccupancyDistance(cells, m, cap);
    int wrong = 0;
    for (int k = 0; k < m; ++k)
    {
      for (int j = 0; j < m; ++j)
      {
        for (int i = 0; i < m; ++i)
        {
          int best = cap;
          for (const auto& c : marks)
          {
            best = std::min(best, std::max({ std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2]) }));
          }
          wrong += dist[(static_cast<size_t>(k) * m + j) * m + i] == best ? 0 : 1;
        }
      }
    }
    CHECK(wrong == 0);
    const std::vector<unsigned char> none =
      OccupancyDistance(std::vector<unsigned char>(cells.size(), 0), m, cap);
    CHECK(*std::min_element(none.begin(), none.end()) == cap);
  }
  return testing::Finish("TestCoreRenderingSegmentOccupancy");
}
