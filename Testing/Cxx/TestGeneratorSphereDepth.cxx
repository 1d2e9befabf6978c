/**
 * Depth of a sphere, with a known answer: the volume is the distance field f = |x - c| and the
 * isovalue is R, so the depth layer is the sphere of radius R. For every camera model
 * (perspective, orthographic, volume distortion with k = 0.5 and 2), on an isotropic 64^3 grid
 * and on an anisotropic grid with a non-zero origin:
 * - Depth equals the exact ray/sphere distance (the analytic ray of ProxyCamera, built from the
 *   camera recorded in the output's field data) within 0.05 voxel at interior pixels, i.e.
 *   pixels whose ray passes at least 1.5 voxels inside the silhouette;
 * - pixels whose ray passes at least 1.5 voxels outside the sphere have Depth exactly -1 (and
 *   Distortion exactly -1);
 * - Distortion matches the analytic distortion (paper eq. 2) of the exact hit point, within the
 *   change of the analytic distortion over the depth tolerance.
 *
 * Why 0.05 voxel is reachable: trilinear interpolation of |x - c| errs by at most about
 * h^2 / (8 R) in value (the Hessian of |x| is 1/r across the radius), and the regula falsi
 * refinement converges on the interpolated field; at 1.5 voxels inside the silhouette the ray
 * meets the sphere at an angle whose cosine is sqrt(1 - (1 - 1.5h/R)^2) ~ 0.38 (h = 1, R = 20), so
 * the depth error stays near 0.02 voxel.
 */
#include "ProxyCamera.h"
#include "ProxyFieldData.h"
#include "TestHelpers.h"
#include "VtkTestHelpers.h"
#include "vtkProxyImageGenerator.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>

using namespace proxyimages;

namespace
{
double Field(vtkFieldData* fd, const char* name, int i = 0)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  CHECK(a != nullptr);
  return a ? a->GetComponent(i, 0) : 0.0;
}

/// The camera that made the proxies, rebuilt from the field data alone.
CameraSpec SpecFromFieldData(vtkImageData* out)
{
  CameraSpec s;
  std::string error;
  CHECK(proxyimages::fielddata::ReadCamera(out, s, error));
  return s;
}

struct Volume
{
  const char* Name;
  int Dims[3];
  double Spacing[3];
  double Origin[3];
  glm::dvec3 Centre;
  double Radius;
};

void Run(const Volume& v, int model, double k, const char* modelName)
{
  const glm::dvec3 c = v.Centre;
  auto img = testing::MakeVolume(v.Dims, v.Spacing, v.Origin,
    [c](double x, double y, double z) { return glm::length(glm::dvec3(x, y, z) - c); });
  const double hMin = std::min(v.Spacing[0], std::min(v.Spacing[1], v.Spacing[2]));
  const double hMax = std::max(v.Spacing[0], std::max(v.Spacing[1], v.Spacing[2]));

  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<testing::MessageObserver> messages;
  messages->Watch(gen);
  gen->SetInputData(img);
  gen->SetCameraModel(model);
  const glm::dvec3 eye = c + glm::dvec3(25.0, -35.0, 90.0) * (v.Radius / 20.0);
  gen->SetCameraPosition(eye.x, eye.y, eye.z);
  gen->SetCameraFocalPoint(c.x, c.y, c.z);
  gen->SetCameraViewUp(0.0, 0.0, 1.0);
  gen->SetCameraViewAngle(30.0);
  gen->SetCameraParallelScale(1.4 * v.Radius);
  gen->SetDistortionStrength(k);
  gen->SetImageSize(121, 101);
  gen->SetNumberOfIsoValues(1);
  gen->SetIsoValue(0, v.Radius);
  gen->SetGenerateAttenuation(false);
  gen->SetGenerateReference(false);
  gen->Update();
  CHECK(messages->Errors == 0);
  vtkImageData* out = gen->GetOutput();
  vtkFloatArray* depth = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Depth"));
  vtkFloatArray* dist = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Distortion"));
  CHECK(depth != nullptr);
  const bool isVD = model == vtkProxyImageGenerator::VOLUME_DISTORTION;
  CHECK(isVD == (dist != nullptr));
  if (!depth)
  {
    return;
  }

  const CameraSpec spec = SpecFromFieldData(out);
  std::string why;
  CHECK(ProxyCamera::Validate(spec, &why));
  CHECK(static_cast<int>(spec.Model) == model);
  CHECK(spec.DistortionStrength == k);
  const ProxyCamera cam(spec);

  const double depthTol = 0.05 * hMin;
  double maxErr = 0.0, sumErr = 0.0, maxDistErr = 0.0, maxDistRatio = 0.0;
  int interior = 0, misses = 0, missesWrong = 0, hitsWrong = 0, distWrong = 0;
  for (int j = 0; j < spec.Height; ++j)
  {
    for (int i = 0; i < spec.Width; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * spec.Width + i;
      const glm::dvec2 q(i + 0.5, j + 0.5);
      const Ray ray = cam.PixelRay(q.x, q.y);
      const glm::dvec3 oc = ray.Origin - c;
      const double b = glm::dot(oc, ray.Direction);
      const glm::dvec3 closest = oc - b * ray.Direction;
      const double miss = glm::length(closest); // distance from the centre to the ray line
      const double d = depth->GetValue(id);
      const double dd = dist ? dist->GetValue(id) : -1.0;
      if (miss > v.Radius + 1.5 * hMax)
      {
        ++misses;
        if (d != -1.0)
          ++missesWrong;
        if (dist && dd != -1.0)
          ++distWrong;
        continue;
      }
      if (miss > v.Radius - 1.5 * hMax)
      {
        continue; // near the silhouette
      }
      ++interior;
      const double disc = b * b - (glm::dot(oc, oc) - v.Radius * v.Radius);
      const double tExact = -b - std::sqrt(disc);
      if (!(d >= 0.0))
      {
        ++hitsWrong;
        continue;
      }
      const double err = std::fabs(d - tExact);
      maxErr = std::max(maxErr, err);
      sumErr += err;
      if (dist)
      {
        const glm::dvec3 x = ray.Origin + tExact * ray.Direction;
        const double dExact = cam.Distortion(q, x);
        // The distortion may move by as much as the analytic distortion moves over the depth
        // tolerance, plus float32 storage.
        const double slope = std::fabs(cam.Distortion(q, x + 1e-3 * ray.Direction) -
                               cam.Distortion(q, x - 1e-3 * ray.Direction)) /
          2e-3;
        const double distTol = slope * depthTol + 1e-6 * std::max(1.0, dExact);
        const double de = std::fabs(dd - dExact);
        maxDistErr = std::max(maxDistErr, de);
        if (err > 0.0 && slope > 0.0)
        {
          maxDistRatio = std::max(maxDistRatio, de / (slope * err + 1e-6 * std::max(1.0, dExact)));
        }
        if (!(de <= distTol))
        {
          ++distWrong;
        }
        CHECK(dd >= 0.0);
      }
    }
  }
  std::cout << v.Name << ", " << modelName << (isVD ? " k=" + std::to_string(k) : "") << ": "
            << interior << " interior pixels, depth error max " << maxErr / hMin << " mean "
            << (interior ? sumErr / interior / hMin : 0.0) << " (voxels of the smallest spacing "
            << hMin << "); " << misses << " misses, " << missesWrong << " not -1; hits missing "
            << hitsWrong;
  if (dist)
  {
    std::cout << "; distortion max error " << maxDistErr
              << " px (ratio to slope*depth error " << maxDistRatio << ")";
  }
  std::cout << std::endl;
  CHECK(interior > 1000);
  CHECK(misses > 1000);
  CHECK(maxErr <= depthTol);
  CHECK(missesWrong == 0);
  CHECK(hitsWrong == 0);
  CHECK(distWrong == 0);
}
}

int main()
{
  const Volume volumes[] = {
    { "isotropic 64^3", { 64, 64, 64 }, { 1.0, 1.0, 1.0 }, { 0.0, 0.0, 0.0 },
      glm::dvec3(31.2, 32.7, 30.9), 20.0 },
    { "anisotropic 80x60x48, spacing (0.6, 0.8, 1.0), origin (-20, 5, 100)", { 80, 60, 48 },
      { 0.6, 0.8, 1.0 }, { -20.0, 5.0, 100.0 }, glm::dvec3(-20.0 + 23.9, 5.0 + 23.3, 100.0 + 24.1),
      15.0 },
  };
  for (const Volume& v : volumes)
  {
    Run(v, vtkProxyImageGenerator::PERSPECTIVE, 0.0, "Perspective");
    Run(v, vtkProxyImageGenerator::ORTHOGRAPHIC, 0.0, "Orthographic");
    Run(v, vtkProxyImageGenerator::VOLUME_DISTORTION, 0.5, "Volume Distortion");
    Run(v, vtkProxyImageGenerator::VOLUME_DISTORTION, 2.0, "Volume Distortion");
  }
  return testing::Finish("TestGeneratorSphereDepth");
}
