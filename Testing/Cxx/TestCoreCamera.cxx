/**
 * Camera maths of the three camera models (ProxyCamera), without VTK:
 * - forward ray, then distortion (paper eq. 2), undistortion (eq. 3) and pinhole unprojection at
 *   the camera depth give back the 3D point (1e-5 relative), for every model and several
 *   distortion strengths including 0 and 2;
 * - ProjectPinhole and UnprojectPinhole invert each other;
 * - the distortion is 0 at the camera depth DistortionNearDepth and grows away from it on both
 *   sides (the generator puts z0 at the volume's farthest depth: hits lie nearer, their pinhole
 *   positions outside their pixels; eq. 3 moves them back out, PinholeAtDepth agrees);
 * - the pole pixel (odd image sizes put a pixel centre on it) is finite, with no division by 0;
 * - degenerate specs are rejected by Validate; a view up parallel to the view direction is
 *   replaced by a finite orthonormal frame.
 */
#include "ProxyCamera.h"
#include "TestHelpers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool Finite(const glm::dvec2& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y);
}

CameraSpec MakeSpec(CameraModelType model, int w, int h, double k)
{
  CameraSpec s;
  s.Model = model;
  s.Position = glm::dvec3(12.0, -7.0, 40.0);
  s.FocalPoint = glm::dvec3(1.0, 2.0, -3.0);
  s.ViewUp = glm::dvec3(0.2, 1.0, 0.1); // not orthogonal to the view direction on purpose
  s.ViewAngle = 35.0;
  s.ParallelScale = 9.0;
  s.Width = w;
  s.Height = h;
  s.DistortionStrength = k;
  s.DistortionNearDepth = 30.0;
  return s;
}

/// Round trip of one camera over random pixels and depths; returns the max relative error.
double RoundTrip(const ProxyCamera& cam, std::mt19937& rng, double& maxProjErr, int& checked)
{
  const CameraSpec& s = cam.Spec();
  std::uniform_real_distribution<double> px(0.0, s.Width), py(0.0, s.Height);
  // Depths on both sides of the zero-distortion depth (the generator puts z0 at the volume's
  // farthest depth, so hits have z <= z0; deeper points are checked as well).
  std::uniform_real_distribution<double> dt(-0.95 * s.DistortionNearDepth, 2.0 * s.DistortionNearDepth);
  double maxRel = 0.0;
  for (int n = 0; n < 2000; ++n)
  {
    const glm::dvec2 q(px(rng), py(rng));
    const Ray ray = cam.PixelRay(q.x, q.y);
    CHECK_NEAR(glm::length(ray.Direction), 1.0, 1e-12);
    // Choose t so that the camera depth is z0 + extra.
    const double z0 = s.DistortionNearDepth;
    const double zWanted = z0 + dt(rng);
    const double zOrigin = glm::dot(ray.Origin - s.Position, cam.Forward());
    const double t = (zWanted - zOrigin) / glm::dot(ray.Direction, cam.Forward());
    CHECK(t >= 0.0);
    const glm::dvec3 x = ray.Origin + t * ray.Direction;
    const double z = cam.CameraDepth(q, t);
    CHECK_NEAR(z, zWanted, 1e-9 * zWanted);
    const double d = cam.Distortion(q, x);
    CHECK(d >= 0.0);
    if (s.Model != CameraModelType::VolumeDistortion || s.DistortionStrength == 0.0)
    {
      // Pinhole and orthographic rays project onto their own pixel.
      CHECK(d <= 1e-7);
    }
    const glm::dvec2 p = cam.Undistort(q, d, z);
    const glm::dvec3 back = cam.UnprojectPinhole(p, z);
    const double scale = std::max(1.0, glm::length(x - s.Position));
    maxProjErr = std::max(maxProjErr, glm::length(cam.PinholeAtDepth(q, z) - p));
    maxRel = std::max(maxRel, glm::length(back - x) / scale);

    // ProjectPinhole then UnprojectPinhole and back.
    glm::dvec2 pp;
    double zz;
    CHECK(cam.ProjectPinhole(x, pp, zz));
    CHECK_NEAR(zz, z, 1e-9 * z);
    maxProjErr = std::max(maxProjErr, glm::length(pp - p));
    const glm::dvec3 x2 = cam.UnprojectPinhole(pp, zz);
    maxRel = std::max(maxRel, glm::length(x2 - x) / scale);
    glm::dvec2 pp2;
    double zz2;
    CHECK(cam.ProjectPinhole(cam.UnprojectPinhole(q, z), pp2, zz2));
    maxProjErr = std::max(maxProjErr, glm::length(pp2 - q));
    ++checked;
  }
  return maxRel;
}

/// Distortion at the zero depth, positivity and monotonic growth along rays away from z0 (both
/// ways).
void DistortionProfile(const ProxyCamera& cam, std::mt19937& rng, double& maxAtZ0)
{
  const CameraSpec& s = cam.Spec();
  std::uniform_real_distribution<double> px(0.0, s.Width), py(0.0, s.Height);
  for (int n = 0; n < 300; ++n)
  {
    const glm::dvec2 q(px(rng), py(rng));
    const Ray ray = cam.PixelRay(q.x, q.y);
    const double zOrigin = glm::dot(ray.Origin - s.Position, cam.Forward());
    const double cosF = glm::dot(ray.Direction, cam.Forward());
    auto tAtDepth = [&](double z) { return (z - zOrigin) / cosF; };
    const double z0 = s.DistortionNearDepth;
    const double d0 = cam.Distortion(q, ray.Origin + tAtDepth(z0) * ray.Direction);
    maxAtZ0 = std::max(maxAtZ0, d0);
    double prev = d0;
    const double r = glm::length(q - cam.Pole());
    for (double towards : { 1.0, -1.0 })
    {
      prev = d0;
      for (int m = 1; m <= 19; ++m)
      {
        // Deeper (towards +1) or nearer (-1, down to z0 / 20) than z0.
        const double z = towards > 0.0 ? z0 * (1.0 + 0.25 * m) : z0 * (1.0 - 0.05 * m);
        const double d = cam.Distortion(q, ray.Origin + tAtDepth(z) * ray.Direction);
        CHECK(d >= 0.0);
        if (s.DistortionStrength > 0.0 && r > 1.0)
        {
          CHECK(d > prev); // strictly growing away from z0
        }
        CHECK(d >= prev - 1e-9);
        // Closed form: d = |q - c| k / (1 + k) |1 - z0 / z|, in pixels.
        const double k = s.DistortionStrength;
        CHECK_NEAR(d, r * k / (1.0 + k) * std::fabs(1.0 - z0 / z), 1e-7 * std::max(1.0, r / z * z0));
        prev = d;
      }
    }
  }
}

void PolePixel(int w, int h, double k)
{
  for (CameraModelType model :
    { CameraModelType::Perspective, CameraModelType::Orthographic, CameraModelType::VolumeDistortion })
  {
    CameraSpec s = MakeSpec(model, w, h, k);
    const ProxyCamera cam(s);
    const glm::dvec2 pole = cam.Pole();
    // With odd sizes the pole is the centre of pixel ((w-1)/2, (h-1)/2).
    const glm::dvec2 q((w - 1) / 2 + 0.5, (h - 1) / 2 + 0.5);
    CHECK(q == pole);
    const Ray ray = cam.PixelRay(q.x, q.y);
    CHECK(Finite(ray.Origin));
    CHECK(Finite(ray.Direction));
    // The pole ray is the view axis.
    CHECK_NEAR(glm::dot(ray.Direction, cam.Forward()), 1.0, 1e-12);
    // (t = 0 is the eye itself for the pole ray of the perspective and distortion cameras,
    // where no projection exists; Distortion reports -1 there by contract.)
    for (double t : { 0.5, 1.0, 30.0, 100.0 })
    {
      const glm::dvec3 x = ray.Origin + t * ray.Direction;
      const double d = cam.Distortion(q, x);
      CHECK(std::isfinite(d));
      CHECK(d >= 0.0 && d <= 1e-9);
      const double z = cam.CameraDepth(q, t);
      const glm::dvec2 p = cam.Undistort(q, d, z);
      CHECK(Finite(p));
      CHECK(p == q);
      CHECK(std::isfinite(z));
      const glm::dvec3 back = cam.UnprojectPinhole(p, z);
      CHECK(Finite(back));
      CHECK_NEAR(glm::length(back - x), 0.0, 1e-9 * std::max(1.0, t));
    }
    // Even a non-zero distortion at the pole does not divide by zero: q comes back.
    CHECK(cam.Undistort(q, 3.0, 1.0) == q);
    CHECK(cam.Undistort(q, 3.0, 100.0) == q);
    CHECK(cam.PinholeAtDepth(q, 0.5) == q);
    // Pixels next to the pole stay finite and continuous.
    const glm::dvec2 near = q + glm::dvec2(1e-9, -1e-9);
    const Ray rn = cam.PixelRay(near.x, near.y);
    CHECK(Finite(rn.Direction) && Finite(rn.Origin));
    const glm::dvec3 xn = rn.Origin + 50.0 * rn.Direction;
    const double dn = cam.Distortion(near, xn);
    CHECK(std::isfinite(dn) && dn >= 0.0 && dn < 1e-6);
    CHECK(Finite(cam.Undistort(near, dn, 50.0)));
    // NaN and infinite distortions (damaged proxies) leave the pixel where it is.
    CHECK(cam.Undistort(near, std::numeric_limits<double>::quiet_NaN(), 50.0) == near);
    CHECK(cam.Undistort(near, std::numeric_limits<double>::infinity(), 50.0) == near);
  }
}
}

int main()
{
  std::mt19937 rng(1234);

  // ---- Round trips --------------------------------------------------------------------------
  struct Case
  {
    CameraModelType Model;
    double K;
    int W, H;
  };
  const std::vector<Case> cases = { { CameraModelType::Perspective, 0.0, 640, 480 },
    { CameraModelType::Perspective, 0.0, 301, 517 },
    { CameraModelType::Orthographic, 0.0, 640, 480 },
    { CameraModelType::Orthographic, 0.0, 255, 257 },
    { CameraModelType::VolumeDistortion, 0.0, 512, 512 },
    { CameraModelType::VolumeDistortion, 0.25, 513, 511 },
    { CameraModelType::VolumeDistortion, 0.5, 640, 480 },
    { CameraModelType::VolumeDistortion, 1.0, 333, 200 },
    { CameraModelType::VolumeDistortion, 2.0, 512, 512 },
    { CameraModelType::VolumeDistortion, 2.0, 5, 7 } };
  for (const Case& c : cases)
  {
    const CameraSpec spec = MakeSpec(c.Model, c.W, c.H, c.K);
    std::string why;
    CHECK(ProxyCamera::Validate(spec, &why));
    const ProxyCamera cam(spec);
    CHECK(!cam.ViewUpReplaced());
    // Orthonormal right-handed frame, up in the plane of the requested up and forward.
    CHECK_NEAR(glm::length(cam.Forward()), 1.0, 1e-12);
    CHECK_NEAR(glm::length(cam.Right()), 1.0, 1e-12);
    CHECK_NEAR(glm::length(cam.Up()), 1.0, 1e-12);
    CHECK_NEAR(glm::dot(cam.Forward(), cam.Right()), 0.0, 1e-12);
    CHECK_NEAR(glm::dot(cam.Forward(), cam.Up()), 0.0, 1e-12);
    CHECK_NEAR(glm::dot(cam.Right(), cam.Up()), 0.0, 1e-12);
    CHECK_NEAR(glm::dot(glm::cross(cam.Right(), cam.Up()), -cam.Forward()), 1.0, 1e-12);
    CHECK(glm::dot(cam.Up(), spec.ViewUp) > 0.0);
    double maxProj = 0.0;
    int checked = 0;
    const double maxRel = RoundTrip(cam, rng, maxProj, checked);
    double maxAtZ0 = 0.0;
    DistortionProfile(cam, rng, maxAtZ0);
    std::cout << CameraModelName(c.Model) << " k=" << c.K << " " << c.W << "x" << c.H << ": "
              << checked << " points, round trip max rel err " << maxRel
              << ", project/unproject max pixel err " << maxProj
              << ", max distortion at z0 " << maxAtZ0 << " px" << std::endl;
    CHECK(maxRel <= 1e-5);
    CHECK(maxProj <= 1e-6);
    CHECK(maxAtZ0 <= 1e-8);
  }

  // ---- Orthographic specifics: parallel rays, parallel scale is half the image height ----------
  {
    const CameraSpec spec = MakeSpec(CameraModelType::Orthographic, 200, 100, 0.0);
    const ProxyCamera cam(spec);
    const Ray top = cam.PixelRay(100.0, 100.0);
    const Ray bottom = cam.PixelRay(100.0, 0.0);
    CHECK_NEAR(glm::length(top.Origin - bottom.Origin), 2.0 * spec.ParallelScale, 1e-9);
    CHECK_NEAR(glm::dot(top.Direction, bottom.Direction), 1.0, 1e-15);
    // Rays start on the camera plane.
    CHECK_NEAR(glm::dot(top.Origin - spec.Position, cam.Forward()), 0.0, 1e-12);
  }
  // ---- Perspective specifics: the top edge is seen at half the view angle --------------------
  {
    const CameraSpec spec = MakeSpec(CameraModelType::Perspective, 200, 100, 0.0);
    const ProxyCamera cam(spec);
    const Ray top = cam.PixelRay(100.0, 100.0);
    const double angle = std::acos(glm::dot(top.Direction, cam.Forward())) * 180.0 / M_PI;
    CHECK_NEAR(angle, 0.5 * spec.ViewAngle, 1e-9);
    CHECK(top.Origin == spec.Position);
  }
  // ---- Distortion camera: k = 0 is the pinhole camera; rays start on the camera plane --------
  {
    const ProxyCamera pin(MakeSpec(CameraModelType::Perspective, 320, 240, 0.0));
    const ProxyCamera vd0(MakeSpec(CameraModelType::VolumeDistortion, 320, 240, 0.0));
    const ProxyCamera vd2(MakeSpec(CameraModelType::VolumeDistortion, 320, 240, 2.0));
    double maxDir = 0.0;
    for (int n = 0; n < 100; ++n)
    {
      const double x = 3.2 * n + 0.1, y = 2.4 * n + 0.2;
      const Ray a = pin.PixelRay(x, y), b = vd0.PixelRay(x, y), c = vd2.PixelRay(x, y);
      maxDir = std::max(maxDir, glm::length(a.Direction - b.Direction));
      CHECK_NEAR(glm::length(a.Origin - b.Origin), 0.0, 1e-12);
      CHECK_NEAR(glm::dot(c.Origin - vd2.Spec().Position, vd2.Forward()), 0.0, 1e-9);
      // At depth z0 the distorted ray passes through the pinhole ray's point.
      const double z0 = vd2.Spec().DistortionNearDepth;
      const glm::dvec3 pinPoint = pin.UnprojectPinhole(glm::dvec2(x, y), z0);
      const double tc = z0 / glm::dot(c.Direction, vd2.Forward());
      CHECK_NEAR(glm::length(c.Origin + tc * c.Direction - pinPoint), 0.0, 1e-9 * z0);
    }
    CHECK(maxDir <= 1e-12);
  }

  // ---- The pole pixel -------------------------------------------------------------------------
  PolePixel(5, 7, 2.0);
  PolePixel(5, 7, 0.0);
  PolePixel(513, 511, 0.5);
  PolePixel(1, 1, 1.0);

  // ---- Degenerate specs -----------------------------------------------------------------------
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    auto rejected = [](const CameraSpec& s, const char* what) {
      std::string why;
      const bool ok = ProxyCamera::Validate(s, &why);
      std::cout << "Validate(" << what << "): " << (ok ? "accepted" : "rejected: " + why)
                << std::endl;
      CHECK(!ok);
      CHECK(!why.empty());
      CHECK(!ProxyCamera::Validate(s, nullptr)); // no crash without a message
    };
    for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic,
           CameraModelType::VolumeDistortion })
    {
      CameraSpec s = MakeSpec(model, 64, 48, 1.0);
      CameraSpec t = s;
      t.FocalPoint = t.Position;
      rejected(t, "position == focal point");
      t = s;
      t.ViewUp = glm::dvec3(0.0);
      rejected(t, "zero view up");
      t = s;
      t.Position.x = nan;
      rejected(t, "NaN position");
      t = s;
      t.FocalPoint.z = inf;
      rejected(t, "Inf focal point");
      t = s;
      t.ViewUp.y = nan;
      rejected(t, "NaN view up");
      t = s;
      t.Width = 0;
      rejected(t, "width 0");
      t = s;
      t.Height = -3;
      rejected(t, "height -3");
      if (model != CameraModelType::Orthographic)
      {
        for (double angle : { 0.0, 180.0, -10.0, 200.0, nan, inf })
        {
          t = s;
          t.ViewAngle = angle;
          rejected(t, "view angle 0/180/out of range/NaN");
        }
      }
      else
      {
        for (double scale : { 0.0, -1.0, nan, inf })
        {
          t = s;
          t.ParallelScale = scale;
          rejected(t, "parallel scale");
        }
      }
      if (model == CameraModelType::VolumeDistortion)
      {
        for (double k : { -0.1, nan, inf })
        {
          t = s;
          t.DistortionStrength = k;
          rejected(t, "distortion strength");
        }
        for (double z0 : { 0.0, -1.0, nan })
        {
          t = s;
          t.DistortionNearDepth = z0;
          rejected(t, "distortion near depth");
        }
      }
      // And the valid spec is accepted.
      std::string why;
      CHECK(ProxyCamera::Validate(s, &why));
    }
  }

  // ---- View up parallel to the view direction ---------------------------------------------------
  for (CameraModelType model : { CameraModelType::Perspective, CameraModelType::Orthographic,
         CameraModelType::VolumeDistortion })
  {
    for (const glm::dvec3& dir : { glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), glm::dvec3(1, 1, 1),
           glm::dvec3(-2, 0.5, 0.1) })
    {
      for (double sign : { 1.0, -1.0 })
      {
        CameraSpec s = MakeSpec(model, 33, 21, 1.0);
        s.FocalPoint = s.Position + 10.0 * dir;
        s.ViewUp = sign * 3.0 * dir;
        std::string why;
        CHECK(ProxyCamera::Validate(s, &why));
        const ProxyCamera cam(s);
        CHECK(cam.ViewUpReplaced());
        CHECK(Finite(cam.Forward()) && Finite(cam.Right()) && Finite(cam.Up()));
        CHECK_NEAR(glm::length(cam.Right()), 1.0, 1e-12);
        CHECK_NEAR(glm::length(cam.Up()), 1.0, 1e-12);
        CHECK_NEAR(glm::dot(cam.Up(), cam.Forward()), 0.0, 1e-12);
        CHECK_NEAR(glm::dot(cam.Right(), cam.Forward()), 0.0, 1e-12);
        CHECK_NEAR(glm::dot(cam.Right(), cam.Up()), 0.0, 1e-12);
        for (double px : { 0.0, 16.5, 33.0 })
        {
          const Ray r = cam.PixelRay(px, 10.5);
          CHECK(Finite(r.Origin) && Finite(r.Direction));
        }
      }
    }
  }
  return testing::Finish("TestCoreCamera");
}
