#include "VtkFrameView.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkRenderer.h"

namespace proxyimages
{
namespace render
{
void CameraFromVTK(vtkCamera* cam, int width, int height, FrameView& view)
{
  CameraSpec& v = view.Camera;
  v = CameraSpec();
  v.Model =
    cam->GetParallelProjection() ? CameraModelType::Orthographic : CameraModelType::Perspective;
  double p[3], f[3], u[3], range[2];
  cam->GetPosition(p);
  cam->GetFocalPoint(f);
  cam->GetViewUp(u);
  cam->GetClippingRange(range);
  v.Position = glm::dvec3(p[0], p[1], p[2]);
  v.FocalPoint = glm::dvec3(f[0], f[1], f[2]);
  v.ViewUp = glm::dvec3(u[0], u[1], u[2]);
  v.ViewAngle = cam->GetViewAngle();
  v.ParallelScale = cam->GetParallelScale();
  v.Width = width;
  v.Height = height;
  view.Near = range[0];
  view.Far = range[1];
}

void LightsFromVTK(vtkRenderer* ren, std::vector<Light>& out)
{
  vtkLightCollection* lights = ren->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    double lp[3], lf[3], c[3];
    light->GetTransformedPosition(lp);
    light->GetTransformedFocalPoint(lf);
    light->GetDiffuseColor(c);
    const glm::dvec3 dir(lp[0] - lf[0], lp[1] - lf[1], lp[2] - lf[2]);
    const double len = glm::length(dir);
    if (!light->GetSwitch() || len <= 0.0 || out.size() >= 8)
    {
      continue;
    }
    out.push_back({ dir / len, light->GetIntensity() * (c[0] + c[1] + c[2]) / 3.0 });
  }
}
} // namespace render
} // namespace proxyimages
