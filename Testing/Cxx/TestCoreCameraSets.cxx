/**
 * The cameras of proxy sets (CameraSets), without VTK:
 * - view 0 of every set is the base camera bit for bit; Single and n = 1 give only it;
 * - Ring: view i is the base camera turned by i * 360 / N about the orthogonalised up through
 *   the focal point (same distance, same focal point, up unchanged, right-handed: a quarter turn
 *   of a camera on +Z with up +Y is exactly on +X), for N = 2 (180 degrees), 4 (90), 6, 7, 12;
 *   a non-orthogonal given up turns about its orthogonalised part;
 * - Sphere: well spread: the smallest angle between two views is at least 0.9 of the equal-area
 *   spacing sqrt(4 pi / N) (measured >= 0.954 for N <= 256), and the known best spreads for
 *   N = 2, 3, 4, 6, 12 (180, 120, 109.47, 90, 63.43 degrees) within 0.2 degrees;
 *   every up is unit, orthogonal to its view direction (also straight along the up axis and
 *   1e-13 from it: no degenerate up at the poles), and the sets are deterministic;
 * - Overscan keeps the pixel pitch: the pixel scale of the widened camera equals the base's and
 *   the centred W x H crop has the base camera's rays (1e-12), for perspective, orthographic
 *   and an odd padding; 0 is the identity; MinimumViewSeparation is right on known sets.
 */
#include "CameraSets.h"
#include "TestHelpers.h"

#include <cmath>

using namespace proxyimages;

namespace
{
constexpr double Pi = 3.14159265358979323846;

CameraSpec Base()
{
  CameraSpec s;
  s.Position = glm::dvec3(0.0, 0.0, 10.0);
  s.FocalPoint = glm::dvec3(0.0, 0.0, 0.0);
  s.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  s.ViewAngle = 30.0;
  s.Width = 64;
  s.Height = 48;
  return s;
}

bool Same(const CameraSpec& a, const CameraSpec& b)
{
  return a.Position == b.Position && a.FocalPoint == b.FocalPoint && a.ViewUp == b.ViewUp &&
    a.ViewAngle == b.ViewAngle && a.ParallelScale == b.ParallelScale && a.Width == b.Width &&
    a.Height == b.Height && a.Model == b.Model;
}

/// Rodrigues: v turned by `degrees` about unit axis k.
glm::dvec3 Turn(const glm::dvec3& v, const glm::dvec3& k, double degrees)
{
  const double a = degrees * Pi / 180.0;
  return v * std::cos(a) + glm::cross(k, v) * std::sin(a) + k * glm::dot(k, v) * (1 - std::cos(a));
}

void CheckRing(const CameraSpec& base, int n)
{
  const std::vector<CameraSpec> views = SetCameras(base, CameraSetType::Ring, n);
  CHECK(static_cast<int>(views.size()) == n);
  CHECK(Same(views[0], base));
  const glm::dvec3 back = base.Position - base.FocalPoint;
  const glm::dvec3 b = glm::normalize(back);
  const glm::dvec3 u = glm::normalize(base.ViewUp - glm::dot(base.ViewUp, b) * b);
  for (int i = 1; i < n; ++i)
  {
    const glm::dvec3 expected = base.FocalPoint + Turn(back, u, 360.0 * i / n);
    CHECK(glm::length(views[i].Position - expected) <= 1e-12 * glm::length(back));
    CHECK(views[i].FocalPoint == base.FocalPoint);
    CHECK(glm::length(views[i].ViewUp - u) <= 1e-12);
    CHECK(views[i].Width == base.Width && views[i].ViewAngle == base.ViewAngle);
  }
}
}

int main()
{
  const CameraSpec base = Base();

  // Single and one view: the base camera only.
  for (CameraSetType t : { CameraSetType::Single, CameraSetType::Ring, CameraSetType::Sphere })
  {
    const std::vector<CameraSpec> one = SetCameras(base, t, 1);
    CHECK(one.size() == 1 && Same(one[0], base));
  }
  CHECK(SetCameras(base, CameraSetType::Single, 5).size() == 1);
  CHECK(std::string(CameraSetName(CameraSetType::Sphere)) == "Sphere");
  CameraSetType parsed = CameraSetType::Single;
  CHECK(CameraSetFromName("Ring", parsed) && parsed == CameraSetType::Ring);
  CHECK(!CameraSetFromName("ring", parsed) && parsed == CameraSetType::Ring);

  // Exact quarter turns of an axis-aligned camera.
  double s, c;
  SinCosDegrees(90.0, s, c);
  CHECK(s == 1.0 && c == 0.0);
  SinCosDegrees(-90.0, s, c);
  CHECK(s == -1.0 && c == 0.0);
  SinCosDegrees(540.0, s, c);
  CHECK(s == 0.0 && c == -1.0);
  SinCosDegrees(30.0, s, c);
  CHECK_NEAR(s, 0.5, 1e-15);
  const std::vector<CameraSpec> quarter = SetCameras(base, CameraSetType::Ring, 4);
  CHECK(quarter[1].Position == glm::dvec3(10.0, 0.0, 0.0));
  CHECK(quarter[2].Position == glm::dvec3(0.0, 0.0, -10.0));
  CHECK(quarter[3].Position == glm::dvec3(-10.0, 0.0, 0.0));
  CHECK(quarter[1].ViewUp == glm::dvec3(0.0, 1.0, 0.0));

  // Rings of general cameras: a skew camera, a non-orthogonal up.
  CameraSpec skew = base;
  skew.Position = glm::dvec3(12.0, -7.0, 40.0);
  skew.FocalPoint = glm::dvec3(1.0, 2.0, -3.0);
  skew.ViewUp = glm::dvec3(0.2, 1.0, 0.1);
  for (int n : { 2, 4, 6, 7, 12 })
  {
    CheckRing(base, n);
    CheckRing(skew, n);
  }

  // Sphere: spread, known optima, ups.
  const double known[13] = { 0, 180, 180, 120, 109.4712, 0, 90, 0, 0, 0, 0, 0, 63.4349 };
  for (int n : { 2, 3, 4, 5, 6, 8, 12, 20, 26, 64, 256 })
  {
    const std::vector<CameraSpec> views = SetCameras(skew, CameraSetType::Sphere, n);
    CHECK(static_cast<int>(views.size()) == n);
    CHECK(Same(views[0], skew));
    const double sep = MinimumViewSeparation(views);
    const double spacing = std::sqrt(4.0 * Pi / n) * 180.0 / Pi;
    std::cout << "Sphere " << n << ": min separation " << sep << " deg, equal-area spacing "
              << spacing << " (ratio " << sep / spacing << ")" << std::endl;
    CHECK(sep >= 0.9 * std::min(spacing, 180.0));
    if (n < 13 && known[n] > 0)
    {
      CHECK_NEAR(sep, known[n], 0.2);
    }
    for (const CameraSpec& v : views)
    {
      const glm::dvec3 d = glm::normalize(v.Position - v.FocalPoint);
      CHECK_NEAR(glm::length(v.Position - v.FocalPoint), glm::length(skew.Position - skew.FocalPoint), 1e-9);
      if (&v != &views[0])
      {
        CHECK_NEAR(glm::length(v.ViewUp), 1.0, 1e-12);
        CHECK(std::fabs(glm::dot(v.ViewUp, d)) <= 1e-9);
      }
      std::string why;
      CHECK(ProxyCamera::Validate(v, &why));
      CHECK(!ProxyCamera(v).ViewUpReplaced());
    }
    const std::vector<CameraSpec> again = SetCameras(skew, CameraSetType::Sphere, n);
    bool same = true;
    for (int i = 0; i < n; ++i)
    {
      same = same && Same(views[i], again[i]);
    }
    CHECK(same);
  }
  // Views straight along the up axis (and within 1e-13 of it) get a unit up orthogonal to
  // their direction, the limit from view 0's side.
  for (double sign : { 1.0, -1.0 })
  {
    for (double off : { 0.0, 1e-13, 1e-7 })
    {
      const glm::dvec3 d = glm::normalize(glm::dvec3(0.0, sign, off));
      const glm::dvec3 up = TurntableViewUp(base, d);
      CHECK(std::fabs(glm::dot(up, d)) < 1e-9);
      CHECK_NEAR(glm::length(up), 1.0, 1e-9);
      CHECK(glm::dot(up, glm::dvec3(0.0, 0.0, -sign)) > 0.99);
    }
  }
  // On the horizon the turntable up is the base up.
  CHECK(glm::length(TurntableViewUp(base, glm::dvec3(1.0, 0.0, 0.0)) - base.ViewUp) < 1e-15);

  // Overscan.
  CHECK(Same(OverscanCamera(base, 0.0), base));
  CHECK(OverscanPadding(64, 0.1) == 3 && OverscanPadding(48, 0.1) == 2);
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic })
  {
    CameraSpec b = skew;
    b.Model = model;
    b.ParallelScale = 7.0;
    for (double over : { 0.1, 0.25, 1.0 })
    {
      const CameraSpec w = OverscanCamera(b, over);
      const int px = OverscanPadding(b.Width, over), py = OverscanPadding(b.Height, over);
      CHECK(w.Width == b.Width + 2 * px && w.Height == b.Height + 2 * py);
      const ProxyCamera cb(b), cw(w);
      CHECK_NEAR(cw.PixelsPerPlaneUnit(), cb.PixelsPerPlaneUnit(), 1e-9 * cb.PixelsPerPlaneUnit());
      double worst = 0.0;
      for (int j = 0; j < b.Height; j += 7)
      {
        for (int i = 0; i < b.Width; i += 5)
        {
          const Ray rb = cb.PixelRay(i + 0.5, j + 0.5);
          const Ray rw = cw.PixelRay(i + px + 0.5, j + py + 0.5);
          worst = std::max(worst, glm::length(rb.Direction - rw.Direction));
          worst = std::max(worst, glm::length(rb.Origin - rw.Origin) / 50.0);
        }
      }
      CHECK(worst < 1e-12);
      CHECK(w.ViewAngle > b.ViewAngle && w.ViewAngle < 180.0);
    }
  }
  return testing::Finish("TestCoreCameraSets");
}
