/**
 * The pinhole (perspective) and orthographic projections of ProxyCamera agree with vtkCamera's
 * composite projection transform, so proxy images line up pixel for pixel with ParaView
 * screenshots of the same camera (vtkWindowToImageFilter: column i from the left, row j from the
 * bottom, pixel (i, j) covering [i, i+1) x [j, j+1)).
 *
 * World points are projected with vtkCamera::GetCompositeProjectionTransformMatrix(W/H, -1, 1)
 * to normalised device coordinates, converted to pixels by (ndc + 1) / 2 * size, and compared
 * with ProxyCamera::ProjectPinhole (1e-6 pixels). The pixel rays of ProxyCamera are checked the
 * other way round: points on the ray of a pixel centre project to that centre under vtkCamera.
 */
#include "ProxyCamera.h"
#include "TestHelpers.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include <algorithm>
#include <random>

using namespace proxyimages;

namespace
{
struct Setup
{
  bool Parallel;
  double Position[3];
  double Focal[3];
  double Up[3];
  double Angle;
  double Scale;
  int W, H;
};

/// Projects x with vtkCamera's matrix; returns false when w <= 0 (behind the eye).
bool VtkProject(vtkMatrix4x4* m, const glm::dvec3& x, int w, int h, glm::dvec2& pixel)
{
  const double in[4] = { x.x, x.y, x.z, 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  if (!(out[3] > 0.0))
  {
    return false;
  }
  pixel.x = (out[0] / out[3] + 1.0) * 0.5 * w;
  pixel.y = (out[1] / out[3] + 1.0) * 0.5 * h;
  return true;
}
}

int main()
{
  const std::vector<Setup> setups = {
    { false, { 0, 0, 10 }, { 0, 0, 0 }, { 0, 1, 0 }, 30.0, 1.0, 512, 512 },
    { false, { 12, -7, 40 }, { 1, 2, -3 }, { 0.2, 1, 0.1 }, 35.0, 1.0, 640, 480 },
    { false, { -50, 20, 5 }, { 10, 11, 12 }, { 0, 0, 1 }, 60.0, 1.0, 300, 517 },
    { false, { 3, 4, 5 }, { 3.5, 4.2, -1 }, { 1, 0, 0 }, 12.0, 1.0, 1024, 255 },
    { true, { 0, 0, 10 }, { 0, 0, 0 }, { 0, 1, 0 }, 30.0, 4.0, 512, 512 },
    { true, { 12, -7, 40 }, { 1, 2, -3 }, { 0.2, 1, 0.1 }, 30.0, 9.0, 640, 480 },
    { true, { -50, 20, 5 }, { 10, 11, 12 }, { 0, 0, 1 }, 30.0, 25.0, 301, 517 },
  };
  std::mt19937 rng(77);
  double worst = 0.0;
  for (const Setup& s : setups)
  {
    vtkNew<vtkCamera> vcam;
    vcam->SetPosition(s.Position);
    vcam->SetFocalPoint(s.Focal);
    vcam->SetViewUp(s.Up);
    vcam->SetViewAngle(s.Angle);
    vcam->SetParallelScale(s.Scale);
    vcam->SetParallelProjection(s.Parallel);
    // The clipping range changes only the NDC depth, not x and y; keep it wide.
    vcam->SetClippingRange(0.01, 1000.0);
    const double aspect = static_cast<double>(s.W) / s.H;
    vtkMatrix4x4* m = vcam->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);

    CameraSpec spec;
    spec.Model = s.Parallel ? CameraModelType::Orthographic : CameraModelType::Perspective;
    spec.Position = glm::dvec3(s.Position[0], s.Position[1], s.Position[2]);
    spec.FocalPoint = glm::dvec3(s.Focal[0], s.Focal[1], s.Focal[2]);
    spec.ViewUp = glm::dvec3(s.Up[0], s.Up[1], s.Up[2]);
    spec.ViewAngle = s.Angle;
    spec.ParallelScale = s.Scale;
    spec.Width = s.W;
    spec.Height = s.H;
    std::string why;
    CHECK(ProxyCamera::Validate(spec, &why));
    const ProxyCamera cam(spec);

    // The frames agree: vtkCamera's orthogonalised view up is ours.
    double vup[3];
    vcam->OrthogonalizeViewUp();
    vcam->GetViewUp(vup);
    CHECK_NEAR(glm::length(glm::dvec3(vup[0], vup[1], vup[2]) - cam.Up()), 0.0, 1e-9);

    // Random world points in front of the camera, inside and outside the view.
    const double dist = glm::length(spec.FocalPoint - spec.Position);
    std::uniform_real_distribution<double> u(-1.5, 1.5), depth(0.1 * dist, 3.0 * dist);
    double maxErr = 0.0;
    int n = 0;
    for (int k = 0; k < 5000; ++k)
    {
      const double z = depth(rng);
      const double halfH =
        s.Parallel ? s.Scale : z * std::tan(0.5 * s.Angle * 3.14159265358979323846 / 180.0);
      const glm::dvec3 x = spec.Position + z * cam.Forward() + u(rng) * halfH * aspect * cam.Right() +
        u(rng) * halfH * cam.Up();
      glm::dvec2 pv, pp;
      double zp;
      if (!VtkProject(m, x, s.W, s.H, pv))
      {
        continue;
      }
      CHECK(cam.ProjectPinhole(x, pp, zp));
      CHECK_NEAR(zp, z, 1e-9 * z);
      maxErr = std::max(maxErr, glm::length(pv - pp));
      ++n;
    }
    // Pixel rays: points on the ray of a pixel centre project there under vtkCamera.
    double maxRayErr = 0.0;
    for (int j = 0; j < s.H; j += std::max(1, s.H / 9))
    {
      for (int i = 0; i < s.W; i += std::max(1, s.W / 11))
      {
        const glm::dvec2 q(i + 0.5, j + 0.5);
        const Ray ray = cam.PixelRay(q.x, q.y);
        for (double t : { 0.5 * dist, dist, 2.0 * dist })
        {
          glm::dvec2 pv;
          CHECK(VtkProject(m, ray.Origin + t * ray.Direction, s.W, s.H, pv));
          maxRayErr = std::max(maxRayErr, glm::length(pv - q));
        }
      }
    }
    // The image corners are the viewport corners.
    {
      glm::dvec2 pv;
      CHECK(VtkProject(m, cam.UnprojectPinhole(glm::dvec2(0.0, 0.0), dist), s.W, s.H, pv));
      maxRayErr = std::max(maxRayErr, glm::length(pv));
      CHECK(VtkProject(m, cam.UnprojectPinhole(glm::dvec2(s.W, s.H), dist), s.W, s.H, pv));
      maxRayErr = std::max(maxRayErr, glm::length(pv - glm::dvec2(s.W, s.H)));
    }
    std::cout << (s.Parallel ? "Orthographic" : "Perspective") << " " << s.W << "x" << s.H
              << ": " << n << " points, max |vtkCamera - ProjectPinhole| = " << maxErr
              << " px; pixel rays max err " << maxRayErr << " px" << std::endl;
    CHECK(n > 4000);
    CHECK(maxErr <= 1e-6);
    CHECK(maxRayErr <= 1e-6);
    worst = std::max(worst, std::max(maxErr, maxRayErr));
  }
  std::cout << "worst pixel error over all cameras: " << worst << std::endl;
  return testing::Finish("TestCameraMatchesVTK");
}
