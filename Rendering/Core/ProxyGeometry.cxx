#include "ProxyGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace proxyimages
{
namespace render
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// Whether a stored depth is a hit: NaN and infinite depths (damaged or hand-made proxies) are
// none, as -1 is.
bool IsHit(double d)
{
  return std::isfinite(d) && d >= 0.0;
}

// The depth and distortion of `layer` (or the front-most hit) at every pixel (-1: no hit).
void LayerDepths(const ProxySet& s, int layer, std::vector<float>& t, std::vector<float>& dist)
{
  const size_t n = static_cast<size_t>(s.Width) * s.Height;
  t.assign(n, -1.0f);
  dist.assign(n, 0.0f);
  for (size_t k = 0; k < n; ++k)
  {
    if (layer < MaxLayers)
    {
      const float d = s.Depth[4 * k + layer];
      if (IsHit(d))
      {
        t[k] = d;
        dist[k] = s.Distortion[4 * k + layer];
      }
      continue;
    }
    for (int l = 0; l < s.NumLayers; ++l)
    {
      const float d = s.Depth[4 * k + l];
      if (IsHit(d) && (t[k] < 0.0f || d < t[k]))
      {
        t[k] = d;
        dist[k] = s.Distortion[4 * k + l];
      }
    }
  }
}

void KeptTriangles(const ProxyCamera& cam, int w, int h, const std::vector<float>& t,
  double threshold, std::vector<unsigned int>& idx)
{
  const bool ortho = cam.Spec().Model == CameraModelType::Orthographic;
  const double scale = cam.PixelsPerPlaneUnit();
  // The footprint is the distance between neighbouring rays at the nearest depth. Volume
  // distortion rays meet k z0 behind the eye, 1 / ((1 + k) scale) radians apart: at distance t
  // from the camera plane they lie (t + k z0) / ((1 + k) scale) apart, not t / scale (at k = 2
  // and t = 0.7 z0, 1.3 times as far); k = 0 is the pinhole footprint.
  const bool distortion = cam.Spec().Model == CameraModelType::VolumeDistortion;
  const double k = distortion ? cam.Spec().DistortionStrength : 0.0;
  const double behind = k * cam.Spec().DistortionNearDepth;
  auto keep = [&](size_t a, size_t b, size_t c) {
    const double ta = t[a], tb = t[b], tc = t[c];
    if (ta < 0.0 || tb < 0.0 || tc < 0.0)
    {
      return false;
    }
    const double tmin = std::min(ta, std::min(tb, tc));
    const double tmax = std::max(ta, std::max(tb, tc));
    // Relative to the nearest depth, with no absolute floor: a floor in world units (it was
    // 1e-6) widens the threshold of scenes whose depths are below it.
    const double footprint = ortho ? 1.0 / scale : (tmin + behind) / ((1.0 + k) * scale);
    return tmax - tmin <= threshold * footprint;
  };
  idx.clear();
  idx.reserve(static_cast<size_t>(w) * h);
  const unsigned int ww = static_cast<unsigned int>(w);
  for (int j = 0; j + 1 < h; ++j)
  {
    for (int i = 0; i + 1 < w; ++i)
    {
      const unsigned int a = static_cast<unsigned int>(j * w + i);
      if (keep(a, a + 1, a + ww + 1))
      {
        idx.insert(idx.end(), { a, a + 1, a + ww + 1 });
      }
      if (keep(a, a + ww + 1, a + ww))
      {
        idx.insert(idx.end(), { a, a + ww + 1, a + ww });
      }
    }
  }
}
// The quadtree of merged cells (BuildLayerSurface's mergeTolerance and mergeLevels): a cell of
// level m is the 2^m x 2^m blocks at (ci 2^m, cj 2^m); level 0 is a block.
class CellMerger
{
public:
  CellMerger(const ProxyCamera& cam, int w, int h, const std::vector<float>& t,
    std::vector<float>& xyz, double threshold, double tolerance, int levels)
    : W(w)
    , H(h)
    , T(t)
    , Xyz(xyz)
    , Tolerance(tolerance)
    , Levels(std::max(1, std::min(levels, 12)))
    , Ortho(cam.Spec().Model == CameraModelType::Orthographic)
    , Scale(cam.PixelsPerPlaneUnit())
  {
    std::vector<unsigned int> fine;
    KeptTriangles(cam, w, h, t, threshold, fine);
    // Which of the two triangles of each block KeptTriangles kept, and the prefix sums of the
    // fully kept blocks (a cell is mergeable only when all its triangles are kept).
    this->Kept.assign(static_cast<size_t>(w) * h, 0);
    for (size_t k = 0; k < fine.size(); k += 3)
    {
      const size_t a = fine[k];
      this->Kept[a] |= fine[k + 1] == a + 1 ? 1 : 2;
    }
    this->Full.assign(static_cast<size_t>(w + 1) * (h + 1), 0);
    for (int j = 0; j + 1 < h; ++j)
    {
      for (int i = 0; i + 1 < w; ++i)
      {
        const int full = this->Kept[static_cast<size_t>(j) * w + i] == 3 ? 1 : 0;
        this->Full[this->F(i + 1, j + 1)] =
          full + this->Full[this->F(i, j + 1)] + this->Full[this->F(i + 1, j)] - this->Full[this->F(i, j)];
      }
    }
  }

  /// The triangles, cells in rows of top-level cells, each cell's quadrants in the order
  /// (0,0), (1,0), (0,1), (1,1); moves the points on merged cells' edges onto those edges.
  void Emit(std::vector<unsigned int>& idx)
  {
    idx.clear();
    const int bw = this->W - 1, bh = this->H - 1;
    const int top = 1 << this->Levels;
    for (int cj = 0; cj * top < bh; ++cj)
    {
      for (int ci = 0; ci * top < bw; ++ci)
      {
        this->Cell(ci * top, cj * top, this->Levels, idx);
      }
    }
    // Coarse edges first: a finer cell's corner on a coarser edge has moved before the finer
    // cell's own edge points are placed between its corners.
    std::sort(this->Snaps.begin(), this->Snaps.end(),
      [](const Snap& a, const Snap& b) { return a.Size > b.Size; });
    for (const Snap& e : this->Snaps)
    {
      this->SnapEdge(e);
    }
  }

private:
  struct Snap
  {
    int I, J, Di, Dj, Size; // from pixel (I, J), Size steps of (Di, Dj)
  };

  size_t F(int i, int j) const { return static_cast<size_t>(j) * (this->W + 1) + i; }
  size_t P(int i, int j) const { return static_cast<size_t>(j) * this->W + i; }
  glm::dvec3 Point(size_t k) const
  {
    return glm::dvec3(this->Xyz[3 * k], this->Xyz[3 * k + 1], this->Xyz[3 * k + 2]);
  }

  // Whether the cell of `size` blocks at block (i0, j0) lies inside the image, has every
  // triangle kept, and every point within the tolerance of the cell's two triangles (the same
  // diagonal as the blocks': (0,0)-(1,1)) at its grid position.
  bool Mergeable(int i0, int j0, int size) const
  {
    if (i0 + size > this->W - 1 || j0 + size > this->H - 1)
    {
      return false;
    }
    const int full = this->Full[this->F(i0 + size, j0 + size)] - this->Full[this->F(i0, j0 + size)] -
      this->Full[this->F(i0 + size, j0)] + this->Full[this->F(i0, j0)];
    if (full != size * size)
    {
      return false;
    }
    const glm::dvec3 c00 = this->Point(this->P(i0, j0)), c10 = this->Point(this->P(i0 + size, j0));
    const glm::dvec3 c01 = this->Point(this->P(i0, j0 + size));
    const glm::dvec3 c11 = this->Point(this->P(i0 + size, j0 + size));
    for (int dj = 0; dj <= size; ++dj)
    {
      for (int di = 0; di <= size; ++di)
      {
        const double u = double(di) / size, v = double(dj) / size;
        const glm::dvec3 plane = u >= v ? c00 + u * (c10 - c00) + v * (c11 - c10)
                                        : c00 + v * (c01 - c00) + u * (c11 - c01);
        const size_t k = this->P(i0 + di, j0 + dj);
        const double footprint = (this->Ortho ? 1.0 : double(this->T[k])) / this->Scale;
        if (glm::length(this->Point(k) - plane) > this->Tolerance * footprint)
        {
          return false;
        }
      }
    }
    return true;
  }

  void Block(int i, int j, std::vector<unsigned int>& idx) const
  {
    if (i >= this->W - 1 || j >= this->H - 1)
    {
      return;
    }
    const unsigned int a = static_cast<unsigned int>(this->P(i, j));
    const unsigned int uw = static_cast<unsigned int>(this->W);
    if (this->Kept[a] & 1)
    {
      idx.insert(idx.end(), { a, a + 1, a + uw + 1 });
    }
    if (this->Kept[a] & 2)
    {
      idx.insert(idx.end(), { a, a + uw + 1, a + uw });
    }
  }

  void Cell(int i0, int j0, int level, std::vector<unsigned int>& idx)
  {
    if (i0 >= this->W - 1 || j0 >= this->H - 1)
    {
      return;
    }
    if (level == 0)
    {
      this->Block(i0, j0, idx);
      return;
    }
    const int size = 1 << level;
    if (this->Mergeable(i0, j0, size))
    {
      const unsigned int u00 = static_cast<unsigned int>(this->P(i0, j0));
      const unsigned int u10 = static_cast<unsigned int>(this->P(i0 + size, j0));
      const unsigned int u01 = static_cast<unsigned int>(this->P(i0, j0 + size));
      const unsigned int u11 = static_cast<unsigned int>(this->P(i0 + size, j0 + size));
      idx.insert(idx.end(), { u00, u10, u11, u00, u11, u01 });
      this->Snaps.push_back({ i0, j0, 1, 0, size });
      this->Snaps.push_back({ i0, j0 + size, 1, 0, size });
      this->Snaps.push_back({ i0, j0, 0, 1, size });
      this->Snaps.push_back({ i0 + size, j0, 0, 1, size });
      return;
    }
    const int half = size / 2;
    this->Cell(i0, j0, level - 1, idx);
    this->Cell(i0 + half, j0, level - 1, idx);
    this->Cell(i0, j0 + half, level - 1, idx);
    this->Cell(i0 + half, j0 + half, level - 1, idx);
  }

  // The points strictly between an edge's ends onto the straight edge.
  void SnapEdge(const Snap& e)
  {
    const glm::dvec3 a = this->Point(this->P(e.I, e.J));
    const glm::dvec3 b = this->Point(this->P(e.I + e.Size * e.Di, e.J + e.Size * e.Dj));
    for (int s = 1; s < e.Size; ++s)
    {
      const glm::dvec3 x = a + (double(s) / e.Size) * (b - a);
      const size_t k = this->P(e.I + s * e.Di, e.J + s * e.Dj);
      this->Xyz[3 * k] = static_cast<float>(x.x);
      this->Xyz[3 * k + 1] = static_cast<float>(x.y);
      this->Xyz[3 * k + 2] = static_cast<float>(x.z);
    }
  }

  const int W, H;
  const std::vector<float>& T;
  std::vector<float>& Xyz;
  const double Tolerance;
  const int Levels;
  const bool Ortho;
  const double Scale;
  std::vector<unsigned char> Kept;
  std::vector<int> Full;
  std::vector<Snap> Snaps;
};


// Volume distortion proxies: closes the gaps that the distortion warp and the dropped
// (silhouette) triangles leave in the pinhole image, so that at its own camera the surface
// covers what the pinhole camera sees. A vertex on the edge of the mesh (some of the six
// triangles about it dropped) moves, at its own camera depth, into the dropped sectors (their
// mean direction u, in proxy pixels mapped to the pinhole image at that depth):
// - at the outline (a dropped triangle with a pixel without a hit): the surface's chord from
//   the inner neighbour to the vertex, extended to the missing pixel's ray (ExtendedOutline),
//   OutlineExtension of the way in the pinhole image (at most a proxy pixel, never inwards):
//   where the pinhole camera's silhouette lies on the stored surface (the distortion camera
//   sees it from farther back, past the pinhole camera's contour), the chord turns back in the
//   pinhole image and the vertex stays; where the silhouette lies beyond the last hit, it moves
//   out. Without an inner neighbour, OutlineStep of a pinhole pixel (at most a proxy pixel);
//   then the outline is smoothed (SmoothOutline);
// - else across a depth jump (a dropped triangle whose three pixels hit), half a proxy pixel,
//   so that the two sides meet half way, and farther by as much as a nearer neighbour across it
//   was seen farther out than its ray lies at this depth (the gap the warp opened: there the
//   pinhole camera sees the farther surface going on under the nearer one); never farther
//   along u than the farthest of those neighbours lies in the pinhole image (a vertex beside a
//   grazing outline went past it: 1-2 dB of extra outline at k = 1 and 2).
// At k = 0 every vertex sits on its pixel centre and either step puts that centre strictly
// inside the mesh. Pixels of no kept triangle (isolated hits) are not drawn, as before.
constexpr double JumpStep = 0.5;
// Chosen by measurement (MNI152 at 256^2, isovalues 100 and 160, k = 2, Layers at the proxies'
// own camera, an earlier variant with one step in proxy pixels for all sectors): 0.25: 30.4 dB,
// 0.35: 30.9 dB, 0.5: 30.2 dB.
constexpr double OutlineStep = 0.35;
// The same scene with the gap-filling triangles, k = 0.3 / 1 / 2: 0.35: 34.31 / 35.07 / 34.93
// dB; 0.45: 33.82 / 34.36 / 34.37 (unbiased outline at k = 0.3 but more pixels off by one);
// OutlineStep alone: 34.19 / 34.69 / 34.81.
constexpr double OutlineExtension = 0.35;

// The proxy (distortion camera) pixel position of the point at pinhole pixel p and camera depth
// z > 0: the inverse of PinholeAtDepth.
glm::dvec2 DistortionPixel(const ProxyCamera& cam, const glm::dvec2& p, double z)
{
  const double k = cam.Spec().DistortionStrength;
  const double spread = (1.0 + k) / (1.0 + k * cam.Spec().DistortionNearDepth / z);
  return cam.Pole() + spread * (p - cam.Pole());
}

// Outline vertex a at proxy pixel (i, j) whose missing neighbour lies at the pixel offset o
// (components -1..1): the surface's chord from the inner neighbour b = a - o to a, extended
// until it reaches the missing pixel's ray (|o| proxy pixels along o), as a pinhole pixel
// position in `end`; a itself when the chord runs back along o in the pinhole image (the
// pinhole camera's silhouette lies inside the stored surface). False when b has no hit or the
// extension does not reach that ray within four chords (a chord along the rays).
bool ExtendedOutline(const ProxyCamera& cam, int w, int h, int i, int j, const glm::ivec2& o,
  const std::vector<float>& t, const std::vector<glm::dvec2>& pinhole,
  const std::vector<double>& depthZ, glm::dvec2& end)
{
  const int bi = i - o.x, bj = j - o.y;
  if (bi < 0 || bj < 0 || bi >= w || bj >= h)
  {
    return false;
  }
  const size_t a = static_cast<size_t>(j) * w + i, b = static_cast<size_t>(bj) * w + bi;
  if (t[b] < 0.0f || !(depthZ[b] > 0.0))
  {
    return false;
  }
  const glm::dvec2 du = glm::dvec2(o) / glm::length(glm::dvec2(o));
  if (!(glm::dot(pinhole[a] - pinhole[b], du) > 0.0))
  {
    end = pinhole[a]; // the chord turns back in the pinhole image: the silhouette is inside
    return true;
  }
  const glm::dvec3 xa = cam.UnprojectPinhole(pinhole[a], depthZ[a]);
  const glm::dvec3 d = xa - cam.UnprojectPinhole(pinhole[b], depthZ[b]);
  const double reach = glm::length(glm::dvec2(o));
  const glm::dvec2 qa(i + 0.5, j + 0.5);
  // f(s) = du . (proxy pixel of xa + s d - qa) is a projective function of s (the distortion
  // rays meet in one point): f(s) = A s / (1 + B s), fitted at s = 1/2 and 1 (a chord
  // towards the camera may cross the camera plane soon after a).
  double v[2];
  for (int m = 0; m < 2; ++m)
  {
    glm::dvec2 p;
    double z;
    if (!cam.ProjectPinhole(xa + 0.5 * double(m + 1) * d, p, z) || !(z > 0.0))
    {
      return false;
    }
    v[m] = glm::dot(DistortionPixel(cam, p, z) - qa, du);
  }
  if (!(std::abs(v[1] - v[0]) > 1e-12))
  {
    return false;
  }
  const double B = (v[1] - 2.0 * v[0]) / (v[0] - v[1]);
  const double A = v[1] * (1.0 + B);
  const double den = A - B * reach;
  const double s = den > 0.0 ? reach / den : -1.0;
  if (!(s > 0.0 && s <= 4.0))
  {
    return false;
  }
  double z;
  return cam.ProjectPinhole(xa + s * d, end, z) && z > 0.0;
}

// The outline vertices' pinhole positions (after their moves) refitted with those of the
// outline vertices within OutlineSmoothing proxy pixels that face the same way (directions
// within acos(OutlineAgreement)) at about the same camera depth (OutlineDepthSpread): each
// moves along its direction u to the least-squares line through their positions (offset along
// u against position along the outline, the tangent perp(u)), evaluated at the vertex, and
// clamped to the range of their offsets. The last hits of a straight silhouette form a
// staircase a proxy pixel high (the silhouette lies anywhere in the pixel beyond them); the
// line through them is the silhouette's line. The mean offset (before: the same neighbours)
// is that line only where the neighbours lie symmetrically about the vertex; at the corners
// of the staircase and where the outline bends (one neighbour on a side, or a slanted run) it
// pulled the vertex off the line. Needs 3 such vertices (the mean where they all lie on one
// tangent position). Not at k = 0, where the proxy rays are the pinhole rays and the staircase
// is exact.
constexpr int OutlineSmoothing = 1;
constexpr double OutlineAgreement = 0.7;
constexpr double OutlineDepthSpread = 0.05;
// Measured (MNI152 at 256^2, Layers at the own camera, k = 0.3 / 1 / 2), the mean offset:
// radius 0 (none): 34.31 / 35.07 / 34.93 dB; 1: 34.86 / 35.75 / 35.32 dB; 2: 34.51 / 35.08 /
// 34.70 dB; 3: 33.66 / 34.09 / 33.73 dB. The line fit, radius 1: 35.01 / 36.04 / 35.51 dB
// (radius 2: 34.93 / 35.71 / 35.16; a quadratic over radius 2: 35.09 / 35.85 / 35.32; 2026-12-17),
// better than the mean on all of 12 MNI152 cases (k = 0.3 / 1 / 2, the camera 0.75 / 1 / 1.2
// times as far at 256^2 / 200^2 / 320^2 and the benchmark), by 0.07 to 0.35 dB.
void SmoothOutline(const ProxyCamera& cam, int w, int h, const std::vector<double>& depthZ,
  const std::vector<unsigned char>& onOutline, const std::vector<glm::dvec2>& outlinePos,
  const std::vector<glm::dvec2>& outlineDir, std::vector<float>& xyz)
{
  const size_t ww = static_cast<size_t>(w);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t a = j * ww + i;
      if (!onOutline[a])
      {
        continue;
      }
      const glm::dvec2 u = outlineDir[a];
      const glm::dvec2 along(-u.y, u.x);
      // Sums of the least-squares line y = c0 + c1 x (x along the outline, y along u).
      double sx = 0.0, sxx = 0.0, sy = 0.0, sxy = 0.0, lo = 0.0, hi = 0.0;
      int count = 0;
      for (int nj = std::max(0, j - OutlineSmoothing); nj <= std::min(h - 1, j + OutlineSmoothing); ++nj)
      {
        for (int ni = std::max(0, i - OutlineSmoothing); ni <= std::min(w - 1, i + OutlineSmoothing); ++ni)
        {
          const size_t n = nj * ww + ni;
          if (onOutline[n] && glm::dot(outlineDir[n], u) >= OutlineAgreement &&
            std::abs(depthZ[n] - depthZ[a]) <= OutlineDepthSpread * depthZ[a])
          {
            const glm::dvec2 d = outlinePos[n] - outlinePos[a];
            const double x = glm::dot(d, along), y = glm::dot(d, u);
            sx += x;
            sxx += x * x;
            sy += y;
            sxy += x * y;
            lo = std::min(lo, y);
            hi = std::max(hi, y);
            ++count;
          }
        }
      }
      if (count < 3)
      {
        continue;
      }
      // The vertex itself is one of them (x = y = 0). All on one tangent position (det 0, up
      // to rounding): the mean.
      const double det = count * sxx - sx * sx;
      double offset = sy / count;
      if (det > 1e-6 * count * sxx)
      {
        offset = (sxx * sy - sx * sxy) / det;
      }
      offset = std::max(lo, std::min(hi, offset));
      if (!std::isfinite(offset))
      {
        continue;
      }
      const glm::dvec3 x = cam.UnprojectPinhole(outlinePos[a] + offset * u, depthZ[a]);
      xyz[3 * a] = static_cast<float>(x.x);
      xyz[3 * a + 1] = static_cast<float>(x.y);
      xyz[3 * a + 2] = static_cast<float>(x.z);
    }
  }
}

void CloseDistortionGaps(const ProxyCamera& cam, int w, int h, const std::vector<float>& t,
  const std::vector<glm::dvec2>& pinhole, const std::vector<double>& depthZ,
  const std::vector<unsigned int>& idx, std::vector<float>& xyz)
{
  const size_t ww = static_cast<size_t>(w);
  std::vector<unsigned char> kept(ww * h, 0); // per 2x2 block: bit 0 (a, a+1, a+w+1), bit 1
  for (size_t k = 0; k + 2 < idx.size(); k += 3)
  {
    kept[idx[k]] |= idx[k + 1] == idx[k] + 1 ? 1 : 2;
  }
  // The six triangles about vertex (i, j): block offset, bit, angular sector (degrees) and
  // the offsets of their two other vertices.
  struct Sector
  {
    int Di, Dj, Bit;
    double From, To;
    int N[2][2];
  };
  static const Sector sectors[6] = { { 0, 0, 1, 0, 45, { { 1, 0 }, { 1, 1 } } },
    { 0, 0, 2, 45, 90, { { 1, 1 }, { 0, 1 } } }, { -1, 0, 1, 90, 180, { { -1, 0 }, { 0, 1 } } },
    { -1, -1, 2, 180, 225, { { -1, -1 }, { -1, 0 } } },
    { -1, -1, 1, 225, 270, { { -1, -1 }, { 0, -1 } } },
    { 0, -1, 2, 270, 360, { { 0, -1 }, { 1, 0 } } } };
  const double degree = Pi / 180.0;
  std::vector<unsigned char> onOutline(ww * h, 0);
  std::vector<glm::dvec2> outlinePos(ww * h), outlineDir(ww * h);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t a = j * ww + i;
      if (t[a] < 0.0f || !(depthZ[a] > 0.0))
      {
        continue;
      }
      glm::dvec2 open(0.0); // the integral of the direction over the dropped sectors
      glm::dvec2 openOutline(0.0); // over those dropped for a pixel without a hit
      int dropped = 0;
      for (const Sector& sc : sectors)
      {
        const int bi = i + sc.Di, bj = j + sc.Dj;
        const bool in = bi >= 0 && bj >= 0 && bi + 1 < w && bj + 1 < h;
        if (!in || !(kept[bj * ww + bi] & sc.Bit))
        {
          const glm::dvec2 dir(std::sin(sc.To * degree) - std::sin(sc.From * degree),
            std::cos(sc.From * degree) - std::cos(sc.To * degree));
          open += dir;
          ++dropped;
          if (in && (t[(j + sc.N[0][1]) * ww + (i + sc.N[0][0])] < 0.0f ||
                      t[(j + sc.N[1][1]) * ww + (i + sc.N[1][0])] < 0.0f))
          {
            openOutline += dir;
          }
        }
      }
      double len = glm::length(open);
      // A last hit whose every triangle was dropped, towards the outside for missing hits and
      // inwards at depth jumps (a grazing rim: the depth steps faster than the threshold near
      // the silhouette), is on the outline all the same: layer synthesis draws its jump
      // triangles (fillJumps). It takes the outline move along its outline sectors (before, it
      // stayed on its hit and the outline there lay a third of a pixel or more inside), but
      // does not join the smoothing (SmoothOutline): it lies off the outline's other vertices.
      const bool rim = glm::length(openOutline) > 1e-9 && (dropped == 6 || !(len > 1e-9));
      if (rim)
      {
        open = openOutline;
        len = glm::length(open);
      }
      else if (dropped == 0 || dropped == 6 || !(len > 1e-9))
      {
        continue; // inside the mesh, or drawn by no triangle
      }
      const glm::dvec2 u = open / len;
      const glm::dvec2 q(i + 0.5, j + 0.5);
      const double z = depthZ[a];
      const glm::dvec2 here = cam.PinholeAtDepth(q, z);
      // Whether a dropped sector is a depth jump (all three pixels hit), and how much farther
      // out than its ray at depth z a nearer neighbour across one was seen.
      bool jump = false, outline = false;
      double extra = 0.0, reach = 0.0;
      for (const Sector& sc : sectors)
      {
        const int bi = i + sc.Di, bj = j + sc.Dj;
        const bool in = bi >= 0 && bj >= 0 && bi + 1 < w && bj + 1 < h;
        if (!in || (kept[bj * ww + bi] & sc.Bit))
        {
          continue;
        }
        const size_t n0 = (j + sc.N[0][1]) * ww + (i + sc.N[0][0]);
        const size_t n1 = (j + sc.N[1][1]) * ww + (i + sc.N[1][0]);
        if (t[n0] < 0.0f || t[n1] < 0.0f)
        {
          outline = true; // dropped for a missing hit, not for a depth jump
          continue;
        }
        jump = true;
        for (const auto& off : sc.N)
        {
          const int ni = i + off[0], nj = j + off[1];
          const size_t n = nj * ww + ni;
          reach = std::max(reach, glm::dot(pinhole[n] - pinhole[a], u));
          if (depthZ[n] < z)
          {
            const glm::dvec2 e =
              pinhole[n] - cam.PinholeAtDepth(glm::dvec2(ni + 0.5, nj + 0.5), z);
            extra = std::max(extra, glm::dot(e, u));
          }
        }
      }
      const glm::dvec2 grid = cam.PinholeAtDepth(q + u, z) - here; // a proxy pixel along u
      const double gridLength = glm::length(grid);
      glm::dvec2 move;
      if (jump && !outline)
      {
        move = JumpStep * grid + extra * u;
        const double along = glm::dot(move, u);
        if (along > reach)
        {
          move *= std::max(0.0, reach) / along;
        }
      }
      else
      {
        move = OutlineStep * grid / std::max(1.0, gridLength);
        // The pixel neighbour nearest u (|u| = 1: a diagonal has both components near 0.71).
        const glm::ivec2 o(static_cast<int>(std::lround(u.x * std::sqrt(2.0))),
          static_cast<int>(std::lround(u.y * std::sqrt(2.0))));
        const glm::ivec2 oc = glm::clamp(o, glm::ivec2(-1), glm::ivec2(1));
        glm::dvec2 end;
        if (outline && (oc.x != 0 || oc.y != 0) && gridLength > 0.0 &&
          ExtendedOutline(cam, w, h, i, j, oc, t, pinhole, depthZ, end))
        {
          move = OutlineExtension * (end - pinhole[a]);
          const double len = glm::length(move);
          if (len > gridLength)
          {
            move *= gridLength / len;
          }
          if (!(glm::dot(move, u) > 0.0))
          {
            move = glm::dvec2(0.0);
          }
        }
      }
      const glm::dvec3 x = cam.UnprojectPinhole(pinhole[a] + move, z);
      xyz[3 * a] = static_cast<float>(x.x);
      xyz[3 * a + 1] = static_cast<float>(x.y);
      xyz[3 * a + 2] = static_cast<float>(x.z);
      if (outline && !rim)
      {
        onOutline[a] = 1;
        outlinePos[a] = pinhole[a] + move;
        outlineDir[a] = u;
      }
    }
  }
  // At k = 0 the proxy rays are the pinhole camera's: its staircase is the pinhole outline.
  if (cam.Spec().DistortionStrength > 0.0)
  {
    SmoothOutline(cam, w, h, depthZ, onOutline, outlinePos, outlineDir, xyz);
  }
}

// Appends the triangles whose three pixels hit that `kept` (KeptTriangles' list) lacks: the
// ones the silhouette test dropped at depth jumps.
void AppendJumpTriangles(int w, int h, const std::vector<float>& t,
  const std::vector<unsigned int>& kept, std::vector<unsigned int>& idx)
{
  std::vector<unsigned char> bits(static_cast<size_t>(w) * h, 0);
  for (size_t q = 0; q + 2 < kept.size(); q += 3)
  {
    bits[kept[q]] |= kept[q + 1] == kept[q] + 1 ? 1 : 2;
  }
  const unsigned int ww = static_cast<unsigned int>(w);
  auto hit = [&](unsigned int v) { return t[v] >= 0.0f; };
  for (int j = 0; j + 1 < h; ++j)
  {
    for (int i = 0; i + 1 < w; ++i)
    {
      const unsigned int a = static_cast<unsigned int>(j * w + i);
      if (!(bits[a] & 1) && hit(a) && hit(a + 1) && hit(a + ww + 1))
      {
        idx.insert(idx.end(), { a, a + 1, a + ww + 1 });
      }
      if (!(bits[a] & 2) && hit(a) && hit(a + ww + 1) && hit(a + ww))
      {
        idx.insert(idx.end(), { a, a + ww + 1, a + ww });
      }
    }
  }
}
// Appends the outline triangles: for every 2x2 block with exactly three hits whose missing
// pixel is an end of the blocks' diagonal (a or a+w+1), the triangle of its three hits over
// the other diagonal, (a, a+1, a+w) or (a+1, a+w+1, a+w). Both of the block's own triangles
// hold the missing pixel, so without it the mesh has a notch of half a pixel there: along an
// outline whose outside faces the diagonal's ends (north-east or south-west in pixels) every
// step of the staircase left one, and those outlines showed 3-15 times as many pinhole pixels
// missed as shown beyond (MNI152 at 256^2, k = 0.3: 15 / 0 north-east and 4 / 0 south-west
// on the outer layer, against 4 / 4 north-west and 5 / 4 south-east). The block's missing pixel
// stays outside: the triangle spans the hits' (moved) points only. Its depth range is not
// tested: like the jump triangles, it lies between points of the same layer that the pinhole
// camera sees.
void AppendOutlineTriangles(int w, int h, const std::vector<float>& t, std::vector<unsigned int>& idx)
{
  const unsigned int ww = static_cast<unsigned int>(w);
  auto hit = [&](unsigned int v) { return t[v] >= 0.0f; };
  for (int j = 0; j + 1 < h; ++j)
  {
    for (int i = 0; i + 1 < w; ++i)
    {
      const unsigned int a = static_cast<unsigned int>(j * w + i);
      const unsigned int b = a + 1, c = a + ww, d = a + ww + 1;
      if (!hit(b) || !hit(c) || hit(a) == hit(d))
      {
        continue;
      }
      if (hit(a))
      {
        idx.insert(idx.end(), { a, b, c });
      }
      else
      {
        idx.insert(idx.end(), { b, d, c });
      }
    }
  }
}
} // namespace

LayerSurface BuildLayerSurface(const ProxySet& s, const ProxyCamera& cam, int layer,
  double threshold, double mergeTolerance, int mergeLevels, bool fillJumps)
{
  LayerSurface out;
  const int w = s.Width, h = s.Height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<float> dist;
  LayerDepths(s, layer, out.T, dist);
  const double fallback = glm::length(s.Camera.FocalPoint - s.Camera.Position);
  const bool distortion = s.HasDistortion && cam.Spec().Model == CameraModelType::VolumeDistortion;
  std::vector<glm::dvec2> pinhole(distortion ? n : 0);
  std::vector<double> depthZ(distortion ? n : 0);
  out.Xyz.resize(3 * n);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t k = static_cast<size_t>(j) * w + i;
      const bool hit = out.T[k] >= 0.0f;
      const glm::dvec2 q(i + 0.5, j + 0.5);
      const double z = cam.CameraDepth(q, hit ? out.T[k] : fallback);
      const glm::dvec2 pp = (hit && s.HasDistortion) ? cam.Undistort(q, dist[k], z) : q;
      const glm::dvec3 x = cam.UnprojectPinhole(pp, z);
      out.Xyz[3 * k] = static_cast<float>(x.x);
      out.Xyz[3 * k + 1] = static_cast<float>(x.y);
      out.Xyz[3 * k + 2] = static_cast<float>(x.z);
      if (distortion)
      {
        pinhole[k] = pp;
        depthZ[k] = z;
      }
    }
  }
  std::vector<unsigned int> fine;
  if (distortion)
  {
    KeptTriangles(cam, w, h, out.T, threshold, fine);
    CloseDistortionGaps(cam, w, h, out.T, pinhole, depthZ, fine, out.Xyz);
  }
  if (mergeTolerance > 0.0)
  {
    CellMerger(cam, w, h, out.T, out.Xyz, threshold, mergeTolerance, mergeLevels).Emit(out.Indices);
  }
  else if (distortion)
  {
    out.Indices = fine;
  }
  else
  {
    KeptTriangles(cam, w, h, out.T, threshold, out.Indices);
  }
  if (distortion && fillJumps)
  {
    AppendJumpTriangles(w, h, out.T, fine, out.Indices);
    AppendOutlineTriangles(w, h, out.T, out.Indices);
  }
  out.Lo = glm::dvec3(std::numeric_limits<double>::max());
  out.Hi = glm::dvec3(-std::numeric_limits<double>::max());
  for (unsigned int k : out.Indices)
  {
    const glm::dvec3 x(out.Xyz[3 * k], out.Xyz[3 * k + 1], out.Xyz[3 * k + 2]);
    out.Lo = glm::min(out.Lo, x);
    out.Hi = glm::max(out.Hi, x);
  }
  return out;
}

int FrontSourceLayer(const ProxySet& s)
{
  const size_t n = static_cast<size_t>(s.Width) * s.Height;
  // Candidates: a layer stays one while it is, at every pixel so far, the layer LayerDepths
  // picks for the front-most hit (or no layer hits there).
  bool candidate[MaxLayers] = { false, false, false, false };
  for (int l = 0; l < s.NumLayers && l < MaxLayers; ++l)
  {
    candidate[l] = true;
  }
  for (size_t k = 0; k < n; ++k)
  {
    int pick = -1;
    float t = -1.0f;
    for (int l = 0; l < s.NumLayers && l < MaxLayers; ++l)
    {
      const float d = s.Depth[4 * k + l];
      if (IsHit(d) && (t < 0.0f || d < t))
      {
        t = d;
        pick = l;
      }
    }
    if (pick < 0)
    {
      continue;
    }
    bool any = false;
    for (int l = 0; l < MaxLayers; ++l)
    {
      candidate[l] = candidate[l] && l == pick;
      any = any || candidate[l];
    }
    if (!any)
    {
      return -1;
    }
  }
  for (int l = 0; l < s.NumLayers && l < MaxLayers; ++l)
  {
    if (candidate[l])
    {
      return l;
    }
  }
  return -1;
}

std::vector<double> RadialityAngles(const ProxySet& s, const ProxyCamera& cam, double threshold)
{
  std::vector<double> angles;
  if (s.NumLayers < 1)
  {
    return angles;
  }
  const int w = s.Width, h = s.Height;
  std::vector<double> t(static_cast<size_t>(w) * h, -1.0);
  for (size_t i = 0; i < t.size(); ++i)
  {
    for (int l = 0; l < s.NumLayers; ++l)
    {
      const double v = s.Depth[4 * i + l];
      if (IsHit(v) && (t[i] < 0.0 || v < t[i]))
      {
        t[i] = v;
      }
    }
  }
  auto at = [&](int i, int j) { return (i < 0 || j < 0 || i >= w || j >= h) ? -1.0 : t[j * w + i]; };
  auto point = [&](int i, int j) {
    const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
    return r.Origin + at(i, j) * r.Direction;
  };
  const bool ortho = cam.Spec().Model == CameraModelType::Orthographic;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double ti = at(i, j);
      if (ti < 0.0)
      {
        continue;
      }
      const double footprint = (ortho ? 1.0 : ti) / cam.PixelsPerPlaneUnit();
      const glm::dvec3 x = point(i, j);
      glm::dvec3 tan[2];
      bool ok = true;
      for (int axis = 0; axis < 2 && ok; ++axis)
      {
        const int di = axis == 0 ? 1 : 0, dj = axis == 0 ? 0 : 1;
        const double tp = at(i + di, j + dj), tm = at(i - di, j - dj);
        const bool usePlus = tp >= 0.0 && (tm < 0.0 || std::abs(tp - ti) <= std::abs(tm - ti));
        const double tn = usePlus ? tp : tm;
        if (tn < 0.0 || std::abs(tn - ti) > threshold * footprint)
        {
          ok = false;
          break;
        }
        tan[axis] = usePlus ? point(i + di, j + dj) - x : x - point(i - di, j - dj);
      }
      double angle = 90.0;
      if (ok)
      {
        const glm::dvec3 nrm = glm::cross(tan[0], tan[1]);
        const double len = glm::length(nrm);
        const glm::dvec3 d = cam.PixelRay(i + 0.5, j + 0.5).Direction;
        if (len > 0.0)
        {
          angle = std::acos(std::min(1.0, std::abs(glm::dot(nrm, d)) / len)) * 180.0 / Pi;
        }
      }
      angles.push_back(angle);
    }
  }
  std::sort(angles.begin(), angles.end());
  return angles;
}

double PredictedRotationError(const std::vector<double>& a, double degrees)
{
  if (a.empty() || degrees <= 0.0)
  {
    return 0.0;
  }
  const auto it = std::upper_bound(a.begin(), a.end(), 90.0 - degrees);
  return static_cast<double>(a.end() - it) / static_cast<double>(a.size());
}

namespace
{
glm::dvec3 PushedBack(const ProxyCamera& cam, const float* x, double thickness)
{
  const bool ortho = cam.Spec().Model == CameraModelType::Orthographic;
  const glm::dvec3 p(x[0], x[1], x[2]);
  return p + thickness * (ortho ? cam.Forward() : glm::normalize(p - cam.Spec().Position));
}

// Whether the corners of pixel `pp`'s column (from `dist` back by `thickness`) are all inside
// `b`.
bool ColumnInside(const ProxyCamera& cam, const glm::dvec2& pp, double dist, double thickness,
  const double b[6])
{
  const bool ortho = cam.Spec().Model == CameraModelType::Orthographic;
  const glm::dvec3 eye = cam.Spec().Position;
  for (int c = 0; c < 8; ++c)
  {
    const glm::dvec2 q =
      (pp + glm::dvec2((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5) - cam.Pole()) /
      cam.PixelsPerPlaneUnit();
    const double d = dist + ((c & 4) ? thickness : 0.0);
    const glm::dvec3 side = q.x * cam.Right() + q.y * cam.Up();
    const glm::dvec3 y =
      ortho ? eye + d * cam.Forward() + side : eye + d * glm::normalize(cam.Forward() + side);
    if (!(y.x >= b[0] && y.x <= b[1] && y.y >= b[2] && y.y <= b[3] && y.z >= b[4] && y.z <= b[5]))
    {
      return false;
    }
  }
  return true;
}
} // namespace

ShellColumns BuildShellColumns(const ProxyCamera& cam, const LayerSurface& front, int w, int h,
  double thickness, const double b[6])
{
  ShellColumns shell;
  const size_t n = static_cast<size_t>(w) * h;
  const auto& idx = front.Indices;
  // The triangles kept per 2x2 block (bit 0: (a, a + 1, a + w + 1), bit 1: (a, a + w + 1,
  // a + w)). A pixel is inside the mesh when the eight triangles of its four blocks are kept.
  std::vector<unsigned char> kept(n, 0);
  for (size_t q = 0; q + 2 < idx.size(); q += 3)
  {
    kept[idx[q]] |= idx[q + 1] == idx[q] + 1 ? 1 : 2;
  }
  auto full = [&](int i, int j) {
    return i >= 0 && j >= 0 && i + 1 < w && j + 1 < h && kept[static_cast<size_t>(j) * w + i] == 3;
  };
  const bool ortho = cam.Spec().Model == CameraModelType::Orthographic;
  const glm::dvec3 eye = cam.Spec().Position;
  shell.Lo = glm::dvec3(std::numeric_limits<double>::max());
  shell.Hi = glm::dvec3(-std::numeric_limits<double>::max());
  double far = 0.0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t k = static_cast<size_t>(j) * w + i;
      if (front.T[k] < 0.0f)
      {
        continue;
      }
      const glm::dvec3 x(front.Xyz[3 * k], front.Xyz[3 * k + 1], front.Xyz[3 * k + 2]);
      const glm::dvec3 y = PushedBack(cam, &front.Xyz[3 * k], thickness);
      shell.Lo = glm::min(shell.Lo, glm::min(x, y));
      shell.Hi = glm::max(shell.Hi, glm::max(x, y));
      const double dist = ortho ? glm::dot(x - eye, cam.Forward()) : glm::length(x - eye);
      far = std::max(far, dist + thickness);
      if (full(i - 1, j - 1) && full(i, j - 1) && full(i - 1, j) && full(i, j))
      {
        continue;
      }
      glm::dvec2 pp;
      double z;
      if (!cam.ProjectPinhole(x, pp, z))
      {
        continue;
      }
      const bool inside = ColumnInside(cam, pp, dist, thickness, b);
      const float index = inside ? static_cast<float>(k) : -1.0f - static_cast<float>(k);
      const unsigned int v0 = static_cast<unsigned int>(shell.Vertices.size() / 4);
      for (int c = 0; c < 4; ++c)
      {
        shell.Vertices.insert(shell.Vertices.end(),
          { static_cast<float>(pp.x), static_cast<float>(pp.y), static_cast<float>(dist), index });
      }
      shell.Indices.insert(shell.Indices.end(), { v0, v0 + 1, v0 + 2, v0, v0 + 2, v0 + 3 });
    }
  }
  // The columns reach half a texel beyond their points.
  const double texel = (ortho ? 1.0 : far) / cam.PixelsPerPlaneUnit();
  shell.Lo -= glm::dvec3(texel);
  shell.Hi += glm::dvec3(texel);
  shell.Count = static_cast<int>(shell.Indices.size() / 6);
  return shell;
}

std::vector<float> BuildShellBack(
  const ProxyCamera& cam, const LayerSurface& front, double thickness)
{
  const size_t n = front.T.size();
  std::vector<float> back(4 * n);
  for (size_t k = 0; k < n; ++k)
  {
    const glm::dvec3 x = front.T[k] >= 0.0f
      ? PushedBack(cam, &front.Xyz[3 * k], thickness)
      : glm::dvec3(front.Xyz[3 * k], front.Xyz[3 * k + 1], front.Xyz[3 * k + 2]);
    back[4 * k] = static_cast<float>(x.x);
    back[4 * k + 1] = static_cast<float>(x.y);
    back[4 * k + 2] = static_cast<float>(x.z);
    back[4 * k + 3] = static_cast<float>(k);
  }
  return back;
}

namespace
{
double Diagonal(const double b[6])
{
  return std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
}

double HalfDiagonal(const ProxyCamera& c)
{
  if (c.Spec().Model == CameraModelType::Orthographic)
  {
    return 0.0;
  }
  const int w = c.Spec().Width, h = c.Spec().Height;
  double r = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    r = std::max(r, glm::length(glm::dvec2((k & 1) ? w : 0, (k & 2) ? h : 0) - c.Pole()));
  }
  return std::atan(r / c.PixelsPerPlaneUnit());
}

double Angle(const glm::dvec3& x, const glm::dvec3& y)
{
  return std::acos(std::max(-1.0, std::min(1.0, glm::dot(x, y))));
}

// The half angle of the cone about the ray from `c` to the bounds' centre that holds the
// bounds' sphere (pi when the camera is inside it), and that ray.
double Cone(const ProxyCamera& c, const double b[6], glm::dvec3& axis)
{
  if (c.Spec().Model == CameraModelType::Orthographic)
  {
    axis = c.Forward();
    return 0.0;
  }
  const glm::dvec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  const glm::dvec3 v = centre - c.Spec().Position;
  const double dist = glm::length(v);
  const double diag = Diagonal(b);
  axis = dist > 0.0 ? v / dist : c.Forward();
  return dist > 0.5 * diag ? std::asin(0.5 * diag / dist) : Pi;
}
} // namespace

double ShellThickness(const double b[6], int steps)
{
  return 3.0 * Diagonal(b) / steps;
}

bool BackFaceReachable(const ProxyCamera& view, const ProxyCamera& proxy, const double b[6])
{
  const double byFields =
    Angle(view.Forward(), proxy.Forward()) + HalfDiagonal(view) + HalfDiagonal(proxy);
  glm::dvec3 viewAxis, proxyAxis;
  const double bySphere = Cone(view, b, viewAxis) + Cone(proxy, b, proxyAxis) +
    Angle(viewAxis, proxyAxis);
  return std::min(byFields, bySphere) > 0.5 * Pi - 1e-3;
}

bool GrowViewBox(const ProxyCamera& view, const glm::dvec3& lo, const glm::dvec3& hi, int rect[4])
{
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
  {
    return false;
  }
  const int vw = view.Spec().Width, vh = view.Spec().Height;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int c = 0; c < 8; ++c)
  {
    const glm::dvec3 x((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    glm::dvec2 px;
    double z;
    if (!view.ProjectPinhole(x, px, z))
    {
      rect[0] = rect[1] = 0;
      rect[2] = vw;
      rect[3] = vh;
      return true;
    }
    x0 = std::min(x0, px.x);
    y0 = std::min(y0, px.y);
    x1 = std::max(x1, px.x);
    y1 = std::max(y1, px.y);
  }
  auto clampTo = [](double v, int top) {
    return static_cast<int>(std::max(0.0, std::min(static_cast<double>(top), v)));
  };
  rect[0] = std::min(rect[0], clampTo(std::floor(x0) - 2.0, vw));
  rect[1] = std::min(rect[1], clampTo(std::floor(y0) - 2.0, vh));
  rect[2] = std::max(rect[2], clampTo(std::ceil(x1) + 2.0, vw));
  rect[3] = std::max(rect[3], clampTo(std::ceil(y1) + 2.0, vh));
  return true;
}
} // namespace render
} // namespace proxyimages
