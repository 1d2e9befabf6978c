#include "SegmentOccupancy.h"

#include "ProxyCamera.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
namespace
{
struct Grid
{
  int N = 0;
  glm::dvec3 Lo{ 0.0 }, Cell{ 1.0 };
  std::vector<unsigned char> Cells;

  int Index(double x, int axis) const
  {
    const double c = std::floor((x - this->Lo[axis]) / this->Cell[axis]);
    return static_cast<int>(std::max(0.0, std::min(double(this->N - 1), c)));
  }
  // Marks the cells of the box [p - r, p + r] (clamped to the grid).
  void MarkBox(const glm::dvec3& p, double r)
  {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = this->Index(p[a] - r, a);
      hi[a] = this->Index(p[a] + r, a);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
    {
      for (int j = lo[1]; j <= hi[1]; ++j)
      {
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
          this->Cells[(static_cast<size_t>(k) * this->N + j) * this->N + i] = 1;
        }
      }
    }
  }
};

void MarkView(const ProxySet& p, Grid& g)
{
  const ProxyCamera cam(p.Camera);
  const int s = std::max(1, p.NumSegments);
  const double pad = 0.5 * std::max(0.0, p.SampleDistance);
  const double step = 0.5 * std::min(g.Cell.x, std::min(g.Cell.y, g.Cell.z));
  const bool ortho = p.Camera.Model == CameraModelType::Orthographic;
  for (int j = 0; j < p.Height; ++j)
  {
    for (int i = 0; i < p.Width; ++i)
    {
      const size_t id = static_cast<size_t>(j) * p.Width + i;
      const int count = std::min(s, std::max(0, static_cast<int>(p.SegmentCount[id] + 0.5f)));
      if (count == 0)
      {
        continue;
      }
      const Ray ray = cam.PixelRay(i + 0.5, j + 0.5);
      for (int k = 0; k < count; ++k)
      {
        const float* d = &p.SegmentDepth[(id * s + k) * 2];
        const double t0 = d[0] - pad, t1 = d[1] + pad;
        if (!(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1))
        {
          continue;
        }
        // The footprint of the bilinear lookup: two pixels at the far end.
        const double footprint =
          2.0 * (ortho ? 1.0 : std::max(1.0, std::abs(t1))) / cam.PixelsPerPlaneUnit();
        for (double t = t0;; t += step)
        {
          g.MarkBox(ray.Origin + std::min(t, t1) * ray.Direction, footprint);
          if (t >= t1)
          {
            break;
          }
        }
      }
    }
  }
}

void Dilate(Grid& g)
{
  const int n = g.N;
  std::vector<unsigned char> out(g.Cells.size(), 0);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        if (!g.Cells[(static_cast<size_t>(k) * n + j) * n + i])
        {
          continue;
        }
        for (int c = std::max(0, k - 1); c <= std::min(n - 1, k + 1); ++c)
        {
          for (int b = std::max(0, j - 1); b <= std::min(n - 1, j + 1); ++b)
          {
            for (int a = std::max(0, i - 1); a <= std::min(n - 1, i + 1); ++a)
            {
              out[(static_cast<size_t>(c) * n + b) * n + a] = 1;
            }
          }
        }
      }
    }
  }
  g.Cells.swap(out);
}
} // namespace

std::vector<unsigned char> SegmentOccupancy(
  const std::vector<const ProxySet*>& views, const double bounds[6], int n)
{
  Grid g;
  g.N = std::max(1, n);
  g.Lo = glm::dvec3(bounds[0], bounds[2], bounds[4]);
  for (int a = 0; a < 3; ++a)
  {
    g.Cell[a] = std::max(1e-12, (bounds[2 * a + 1] - bounds[2 * a]) / g.N);
  }
  g.Cells.assign(static_cast<size_t>(g.N) * g.N * g.N, 0);
  for (const ProxySet* p : views)
  {
    if (p && p->HasSegments)
    {
      MarkView(*p, g);
    }
  }
  Dilate(g);
  return g.Cells;
}

std::vector<unsigned char> OccupancyDistance(const std::vector<unsigned char>& cells, int n, int cap)
{
  const size_t total = static_cast<size_t>(n) * n * n;
  cap = std::max(0, std::min(255, cap));
  std::vector<unsigned char> dist(total, static_cast<unsigned char>(cap));
  if (n <= 0 || cells.size() < total)
  {
    return dist;
  }
  // Grown one cell (a 3 x 3 x 3 cube, as three separable passes) per distance.
  std::vector<unsigned char> reached(cells.begin(), cells.begin() + total), next(total);
  const size_t stride[3] = { 1, static_cast<size_t>(n), static_cast<size_t>(n) * n };
  for (int r = 0; r < cap; ++r)
  {
    for (size_t i = 0; i < total; ++i)
    {
      if (reached[i] && dist[i] > r)
      {
        dist[i] = static_cast<unsigned char>(r);
      }
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      for (size_t i = 0; i < total; ++i)
      {
        const int c = static_cast<int>((i / stride[axis]) % n);
        next[i] = reached[i] | (c > 0 ? reached[i - stride[axis]] : 0) |
          (c + 1 < n ? reached[i + stride[axis]] : 0);
      }
      reached.swap(next);
    }
  }
  return dist;
}
} // namespace render
} // namespace proxyimages
