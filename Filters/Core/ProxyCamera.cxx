#include "ProxyCamera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace proxyimages
{

const char* CameraModelName(CameraModelType model)
{
  return CameraModelString(model); // the contract's names (ProxyContract.h)
}

namespace
{
bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
}

bool ProxyCamera::Validate(const CameraSpec& s, std::string* why)
{
  std::ostringstream msg;
  if (!Finite(s.Position) || !Finite(s.FocalPoint) || !Finite(s.ViewUp))
  {
    msg << "camera position, focal point and view up must be finite";
  }
  else if (glm::length(s.FocalPoint - s.Position) <= 0.0)
  {
    msg << "camera position and focal point coincide";
  }
  else if (glm::length(s.ViewUp) <= 0.0)
  {
    msg << "camera view up is the zero vector";
  }
  else if (s.Width < 1 || s.Height < 1)
  {
    msg << "image size must be at least 1x1, got " << s.Width << "x" << s.Height;
  }
  else if (s.Model != CameraModelType::Orthographic &&
    !(std::isfinite(s.ViewAngle) && s.ViewAngle > 0.0 && s.ViewAngle < 180.0))
  {
    msg << "view angle must lie in (0, 180) degrees, got " << s.ViewAngle;
  }
  else if (s.Model == CameraModelType::Orthographic &&
    !(std::isfinite(s.ParallelScale) && s.ParallelScale > 0.0))
  {
    msg << "parallel scale must be positive, got " << s.ParallelScale;
  }
  else if (s.Model == CameraModelType::VolumeDistortion &&
    !(std::isfinite(s.DistortionStrength) && s.DistortionStrength >= 0.0))
  {
    msg << "distortion strength must be >= 0, got " << s.DistortionStrength;
  }
  else if (s.Model == CameraModelType::VolumeDistortion &&
    !(std::isfinite(s.DistortionNearDepth) && s.DistortionNearDepth > 0.0))
  {
    msg << "distortion near depth must be > 0, got " << s.DistortionNearDepth;
  }
  if (msg.str().empty())
  {
    return true;
  }
  if (why)
  {
    *why = msg.str();
  }
  return false;
}

ProxyCamera::ProxyCamera(const CameraSpec& spec)
  : S(spec)
{
  this->F = glm::normalize(spec.FocalPoint - spec.Position);
  glm::dvec3 up = glm::normalize(spec.ViewUp);
  glm::dvec3 right = glm::cross(this->F, up);
  if (glm::length(right) < 1e-9)
  {
    // View up parallel to the view direction: take the world axis least aligned with it.
    this->UpReplaced = true;
    glm::dvec3 a = glm::abs(this->F);
    up = (a.x <= a.y && a.x <= a.z) ? glm::dvec3(1, 0, 0)
                                     : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
    right = glm::cross(this->F, up);
  }
  this->R = glm::normalize(right);
  this->U = glm::cross(this->R, this->F);
  if (spec.Model == CameraModelType::Orthographic)
  {
    this->PixelScale = spec.Height / (2.0 * spec.ParallelScale);
  }
  else
  {
    const double tanHalf = std::tan(0.5 * spec.ViewAngle * 3.14159265358979323846 / 180.0);
    this->PixelScale = spec.Height / (2.0 * tanHalf);
  }
}

glm::dvec2 ProxyCamera::Pole() const
{
  return glm::dvec2(0.5 * this->S.Width, 0.5 * this->S.Height);
}

glm::dvec2 ProxyCamera::PixelToPlane(double px, double py) const
{
  return (glm::dvec2(px, py) - this->Pole()) / this->PixelScale;
}

glm::dvec2 ProxyCamera::PlaneToPixel(const glm::dvec2& plane) const
{
  return plane * this->PixelScale + this->Pole();
}

Ray ProxyCamera::PixelRay(double px, double py) const
{
  const glm::dvec2 q = this->PixelToPlane(px, py);
  Ray ray;
  switch (this->S.Model)
  {
    case CameraModelType::Orthographic:
      ray.Origin = this->S.Position + q.x * this->R + q.y * this->U;
      ray.Direction = this->F;
      break;
    case CameraModelType::VolumeDistortion:
    {
      const glm::dvec2 far = q / (1.0 + this->S.DistortionStrength);
      const glm::dvec2 offset = (q - far) * this->S.DistortionNearDepth;
      ray.Origin = this->S.Position + offset.x * this->R + offset.y * this->U;
      ray.Direction = glm::normalize(this->F + far.x * this->R + far.y * this->U);
      break;
    }
    case CameraModelType::Perspective:
    default:
      ray.Origin = this->S.Position;
      ray.Direction = glm::normalize(this->F + q.x * this->R + q.y * this->U);
      break;
  }
  return ray;
}

bool ProxyCamera::ProjectPinhole(const glm::dvec3& x, glm::dvec2& pixel, double& z) const
{
  const glm::dvec3 v = x - this->S.Position;
  z = glm::dot(v, this->F);
  const glm::dvec2 lateral(glm::dot(v, this->R), glm::dot(v, this->U));
  if (this->S.Model == CameraModelType::Orthographic)
  {
    pixel = this->PlaneToPixel(lateral);
    return true;
  }
  if (!(z > 0.0))
  {
    return false;
  }
  pixel = this->PlaneToPixel(lateral / z);
  return true;
}

glm::dvec3 ProxyCamera::UnprojectPinhole(const glm::dvec2& pixel, double z) const
{
  const glm::dvec2 p = this->PixelToPlane(pixel.x, pixel.y);
  if (this->S.Model == CameraModelType::Orthographic)
  {
    return this->S.Position + z * this->F + p.x * this->R + p.y * this->U;
  }
  return this->S.Position + z * (this->F + p.x * this->R + p.y * this->U);
}

double ProxyCamera::Distortion(const glm::dvec2& q, const glm::dvec3& x) const
{
  glm::dvec2 p;
  double z;
  if (!this->ProjectPinhole(x, p, z))
  {
    return -1.0;
  }
  return glm::length(q - p);
}

glm::dvec2 ProxyCamera::Undistort(const glm::dvec2& q, double d, double z) const
{
  const glm::dvec2 radial = q - this->Pole();
  const double r = glm::length(radial);
  // At the pole pixel the distortion is zero by construction; never divide by r there.
  if (r <= 1e-12 * this->S.Height || !(d > 0.0) || !std::isfinite(d))
  {
    return q;
  }
  // Deeper than z0 the hit is seen outside its pinhole position (p towards the pole), nearer
  // than z0 inside it (p away from the pole).
  const double sign = z < this->S.DistortionNearDepth ? -1.0 : 1.0;
  return q - (sign * d / r) * radial;
}

glm::dvec2 ProxyCamera::PinholeAtDepth(const glm::dvec2& q, double z) const
{
  if (this->S.Model != CameraModelType::VolumeDistortion)
  {
    return q;
  }
  const double k = this->S.DistortionStrength;
  const double scale = (1.0 + k * this->S.DistortionNearDepth / z) / (1.0 + k);
  return this->Pole() + scale * (q - this->Pole());
}

double ProxyCamera::CameraDepth(const glm::dvec2& q, double t) const
{
  const Ray ray = this->PixelRay(q.x, q.y);
  return glm::dot(ray.Origin + t * ray.Direction - this->S.Position, this->F);
}

void CornerBounds(const std::array<glm::dvec3, 8>& corners, double bounds[6])
{
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = std::numeric_limits<double>::max();
    bounds[2 * a + 1] = -std::numeric_limits<double>::max();
  }
  for (const glm::dvec3& p : corners)
  {
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], p[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], p[a]);
    }
  }
}

double BoundsDiagonal(const double b[6])
{
  return std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));
}

void ProxyCamera::FrameBounds(CameraSpec& cam, const std::array<glm::dvec3, 8>& corners)
{
  double bounds[6];
  CornerBounds(corners, bounds);
  const glm::dvec3 center(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  const double diagonal = BoundsDiagonal(bounds);
  if (cam.Position == cam.FocalPoint)
  {
    // Frame the volume as vtkRenderer::ResetCamera does, looking down -Z.
    const double radius = std::max(0.5 * diagonal, 1e-12);
    const double angle = std::isfinite(cam.ViewAngle) && cam.ViewAngle > 0 && cam.ViewAngle < 180
      ? cam.ViewAngle
      : 30.0;
    const double distance = radius / std::sin(0.5 * angle * 3.14159265358979323846 / 180.0);
    cam.FocalPoint = center;
    cam.Position = center + glm::dvec3(0.0, 0.0, distance);
    cam.ParallelScale = radius;
    if (glm::length(glm::cross(cam.ViewUp, glm::dvec3(0, 0, 1))) < 1e-9)
    {
      cam.ViewUp = glm::dvec3(0, 1, 0);
    }
  }
  // Distortion is zero at the farthest depth of the volume: there the rays meet the pinhole
  // frame's edge, and nearer they reach beyond it, so the distortion camera sees all that the
  // pinhole frame sees (at the nearest depth it would miss the frame's rim deeper down).
  const glm::dvec3 fwd = glm::normalize(cam.FocalPoint - cam.Position);
  double farthest = -std::numeric_limits<double>::max();
  for (const auto& p : corners)
  {
    farthest = std::max(farthest, glm::dot(p - cam.Position, fwd));
  }
  cam.DistortionNearDepth = std::max(farthest, 1e-3 * std::max(diagonal, 1e-12));
}

} // namespace proxyimages
