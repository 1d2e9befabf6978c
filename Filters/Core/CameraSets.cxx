#include "CameraSets.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// The set's frame: b (back, from the focal point to the eye), u (up), r (right), all unit.
struct SetFrame
{
  glm::dvec3 B, U, R;
  double Distance = 1.0;
};

SetFrame FrameOf(const CameraSpec& base)
{
  SetFrame f;
  const glm::dvec3 back = base.Position - base.FocalPoint;
  f.Distance = std::sqrt(glm::dot(back, back));
  f.B = back / f.Distance; // a division, not normalize(): exact for axis-aligned cameras
  const glm::dvec3 up = base.ViewUp;
  glm::dvec3 u = up - glm::dot(up, f.B) * f.B;
  const double lu = std::sqrt(glm::dot(u, u));
  if (!(lu > 1e-9 * std::sqrt(glm::dot(up, up))))
  {
    u = ProxyCamera(base).Up(); // the up ProxyCamera substitutes for one parallel to the view
  }
  else
  {
    u /= lu;
  }
  f.U = u;
  f.R = glm::cross(f.U, f.B);
  return f;
}

/// The camera looking at the focal point from direction d (in world coordinates), up `up`.
CameraSpec ViewFrom(const CameraSpec& base, const SetFrame& f, const glm::dvec3& d,
  const glm::dvec3& up)
{
  CameraSpec c = base;
  c.Position = base.FocalPoint + f.Distance * d;
  c.ViewUp = up;
  return c;
}

/// The turntable up of view direction d = x b + y u + z r (frame coordinates): the tangent of the
/// great circle through d and u, towards u; -sign(y) b on the axis itself.
glm::dvec3 TurntableUp(const SetFrame& f, const glm::dvec3& d)
{
  // The horizontal part of d (no cancellation: it is read off the frame coordinates).
  const glm::dvec3 h = d.x * f.B + d.z * f.R;
  const double ch = std::sqrt(d.x * d.x + d.z * d.z); // cos(elevation)
  if (ch < 1e-12)
  {
    return d.y > 0 ? -f.B : f.B;
  }
  const double sh = d.y; // sin(elevation)
  return -sh * (h / ch) + ch * f.U;
}

/// A Fibonacci lattice of n points with point 0 at the pole (1, 0, 0) and point n-1 at the
/// antipode (n >= 2).
std::vector<glm::dvec3> FibonacciLattice(int n)
{
  std::vector<glm::dvec3> p(static_cast<std::size_t>(n), glm::dvec3(1, 0, 0));
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int i = 1; i < n; ++i)
  {
    const double x = 1.0 - 2.0 * i / (n - 1);
    const double rad = std::sqrt(std::max(0.0, 1.0 - x * x));
    const double phi = golden * i;
    p[i] = glm::dvec3(x, rad * std::cos(phi), rad * std::sin(phi));
  }
  return p;
}

/// Relaxes points on the unit sphere under a Coulomb (1/distance) energy, point 0 held fixed;
/// the step shrinks linearly so that the result settles (deterministic).
void Relax(std::vector<glm::dvec3>& p, int iterations)
{
  const int n = static_cast<int>(p.size());
  const double spacing = std::sqrt(4.0 * Pi / n);
  std::vector<glm::dvec3> force(p.size());
  for (int it = 0; it < iterations; ++it)
  {
    double maxForce = 0.0;
    for (int i = 1; i < n; ++i)
    {
      glm::dvec3 fi(0.0);
      for (int j = 0; j < n; ++j)
      {
        if (j != i)
        {
          const glm::dvec3 d = p[i] - p[j];
          const double r2 = std::max(glm::dot(d, d), 1e-24);
          fi += d / (r2 * std::sqrt(r2));
        }
      }
      fi -= glm::dot(fi, p[i]) * p[i]; // tangential part
      force[i] = fi;
      maxForce = std::max(maxForce, std::sqrt(glm::dot(fi, fi)));
    }
    if (!(maxForce > 0.0))
    {
      return;
    }
    // The largest move is a fraction of the spacing, shrinking to nothing.
    const double step = 0.2 * spacing * (1.0 - static_cast<double>(it) / iterations) / maxForce;
    for (int i = 1; i < n; ++i)
    {
      const glm::dvec3 q = p[i] + step * force[i];
      p[i] = q / std::sqrt(glm::dot(q, q));
    }
  }
}
}

//------------------------------------------------------------------------------
const char* CameraSetName(CameraSetType type)
{
  const int t = static_cast<int>(type);
  return (t >= 0 && t < 3) ? CameraSetNames[t] : "Unknown";
}

bool CameraSetFromName(const std::string& name, CameraSetType& type)
{
  for (int t = 0; t < 3; ++t)
  {
    if (name == CameraSetNames[t])
    {
      type = static_cast<CameraSetType>(t);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void SinCosDegrees(double degrees, double& s, double& c)
{
  double d = std::fmod(degrees, 360.0);
  if (d < 0.0)
  {
    d += 360.0;
  }
  if (d == 0.0)
  {
    s = 0.0, c = 1.0;
  }
  else if (d == 90.0)
  {
    s = 1.0, c = 0.0;
  }
  else if (d == 180.0)
  {
    s = 0.0, c = -1.0;
  }
  else if (d == 270.0)
  {
    s = -1.0, c = 0.0;
  }
  else
  {
    s = std::sin(d * Pi / 180.0);
    c = std::cos(d * Pi / 180.0);
  }
}

//------------------------------------------------------------------------------
int OverscanPadding(int size, double overscan)
{
  return overscan > 0.0 ? static_cast<int>(std::lround(0.5 * overscan * size)) : 0;
}

CameraSpec OverscanCamera(const CameraSpec& camera, double overscan)
{
  CameraSpec c = camera;
  const int px = OverscanPadding(camera.Width, overscan);
  const int py = OverscanPadding(camera.Height, overscan);
  if (px == 0 && py == 0)
  {
    return c;
  }
  c.Width = camera.Width + 2 * px;
  c.Height = camera.Height + 2 * py;
  const double grow = static_cast<double>(c.Height) / camera.Height;
  c.ParallelScale = camera.ParallelScale * grow;
  const double half = 0.5 * camera.ViewAngle * Pi / 180.0;
  c.ViewAngle = 2.0 * std::atan(std::tan(half) * grow) * 180.0 / Pi;
  return c;
}

//------------------------------------------------------------------------------
std::vector<glm::dvec3> SphereDirections(int n)
{
  if (n <= 1)
  {
    return std::vector<glm::dvec3>(1, glm::dvec3(1, 0, 0));
  }
  std::vector<glm::dvec3> p = FibonacciLattice(n);
  Relax(p, 400);
  p[0] = glm::dvec3(1, 0, 0);
  return p;
}

//------------------------------------------------------------------------------
glm::dvec3 TurntableViewUp(const CameraSpec& base, const glm::dvec3& d)
{
  const SetFrame f = FrameOf(base);
  return TurntableUp(f, glm::dvec3(glm::dot(d, f.B), glm::dot(d, f.U), glm::dot(d, f.R)));
}

//------------------------------------------------------------------------------
std::vector<CameraSpec> SetCameras(const CameraSpec& base, CameraSetType type, int n)
{
  std::vector<CameraSpec> views(1, base);
  if (type == CameraSetType::Single || n <= 1)
  {
    return views;
  }
  const SetFrame f = FrameOf(base);
  if (type == CameraSetType::Ring)
  {
    for (int i = 1; i < n; ++i)
    {
      double s, c;
      SinCosDegrees(360.0 * i / n, s, c);
      views.push_back(ViewFrom(base, f, c * f.B + s * f.R, f.U));
    }
    return views;
  }
  const std::vector<glm::dvec3> dirs = SphereDirections(n);
  for (int i = 1; i < n; ++i)
  {
    const glm::dvec3& q = dirs[i];
    const glm::dvec3 d = q.x * f.B + q.y * f.U + q.z * f.R;
    views.push_back(ViewFrom(base, f, d / std::sqrt(glm::dot(d, d)), TurntableUp(f, q)));
  }
  return views;
}

//------------------------------------------------------------------------------
double MinimumViewSeparation(const std::vector<CameraSpec>& views)
{
  double best = 180.0;
  for (std::size_t i = 0; i < views.size(); ++i)
  {
    const glm::dvec3 a = glm::normalize(views[i].Position - views[i].FocalPoint);
    for (std::size_t j = i + 1; j < views.size(); ++j)
    {
      const glm::dvec3 b = glm::normalize(views[j].Position - views[j].FocalPoint);
      const double cosAngle = std::max(-1.0, std::min(1.0, glm::dot(a, b)));
      // atan2 of cross and dot: accurate for small angles too.
      const double angle = std::atan2(glm::length(glm::cross(a, b)), cosAngle) * 180.0 / Pi;
      best = std::min(best, angle);
    }
  }
  return best;
}

} // namespace proxyimages
