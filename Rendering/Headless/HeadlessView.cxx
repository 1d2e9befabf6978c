#include "HeadlessView.h"

#include "VtkFrameView.h"

#include "ProxyCamera.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkNew.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace proxyimages
{
namespace headless
{
namespace
{
// ParaView 5.11's render view defaults for its light kit (Remoting/Views/Resources/
// views_and_representations.xml, RenderView: KeyLightWarmth ... MaintainLuminance).
void ParaViewLightKit(vtkLightKit* kit)
{
  kit->SetKeyLightWarmth(0.60);
  kit->SetKeyLightIntensity(0.75);
  kit->SetKeyLightElevation(50.0);
  kit->SetKeyLightAzimuth(10.0);
  kit->SetFillLightWarmth(0.40);
  kit->SetKeyToFillRatio(3.0);
  kit->SetFillLightElevation(-75.0);
  kit->SetFillLightAzimuth(-10.0);
  kit->SetBackLightWarmth(0.50);
  kit->SetKeyToBackRatio(3.5);
  kit->SetBackLightElevation(0.0);
  kit->SetBackLightAzimuth(110.0);
  kit->SetHeadLightWarmth(0.50);
  kit->SetKeyToHeadRatio(3.0);
  kit->SetMaintainLuminance(0);
}
} // namespace

void ClippingBounds(const render::ProxySet& set, double bounds[6])
{
  if (set.HasBounds)
  {
    std::copy(set.VolumeBounds, set.VolumeBounds + 6, bounds);
    return;
  }
  const double inf = std::numeric_limits<double>::infinity();
  double b[6] = { inf, -inf, inf, -inf, inf, -inf };
  const ProxyCamera cam(set.Camera);
  for (int j = 0; j < set.Height; ++j)
  {
    for (int i = 0; i < set.Width; ++i)
    {
      const size_t p = static_cast<size_t>(j) * set.Width + i;
      for (int l = 0; l < set.NumLayers; ++l)
      {
        const float t = set.Depth[4 * p + l];
        if (t < 0.0f)
        {
          continue;
        }
        const Ray r = cam.PixelRay(i + 0.5, j + 0.5);
        const glm::dvec3 x = r.Origin + double(t) * r.Direction;
        for (int c = 0; c < 3; ++c)
        {
          b[2 * c] = std::min(b[2 * c], x[c]);
          b[2 * c + 1] = std::max(b[2 * c + 1], x[c]);
        }
      }
    }
  }
  if (!(b[0] <= b[1]))
  {
    // Nothing hit: a unit box at the focal point.
    for (int c = 0; c < 3; ++c)
    {
      b[2 * c] = set.Camera.FocalPoint[c] - 1.0;
      b[2 * c + 1] = set.Camera.FocalPoint[c] + 1.0;
    }
  }
  std::copy(b, b + 6, bounds);
}

void MakeFrameView(const render::ProxySet& set, const CameraRequest& req, double extraAzimuth,
  int width, int height, LightsMode lights, render::FrameView& view)
{
  const CameraSpec& g = set.Camera;
  vtkNew<vtkCamera> cam;
  double p[3] = { g.Position.x, g.Position.y, g.Position.z };
  double f[3] = { g.FocalPoint.x, g.FocalPoint.y, g.FocalPoint.z };
  double u[3] = { g.ViewUp.x, g.ViewUp.y, g.ViewUp.z };
  cam->SetPosition(req.HasPosition ? req.Position : p);
  cam->SetFocalPoint(req.HasFocalPoint ? req.FocalPoint : f);
  cam->SetViewUp(req.HasViewUp ? req.ViewUp : u);
  cam->SetViewAngle(req.HasViewAngle ? req.ViewAngle : g.ViewAngle);
  // Orthographic proxies give a parallel view; volume distortion proxies are seen through a
  // perspective camera with their pinhole (same eye, direction, up and view angle).
  cam->SetParallelProjection(g.Model == CameraModelType::Orthographic ? 1 : 0);
  cam->SetParallelScale(req.HasParallelScale ? req.ParallelScale : g.ParallelScale);
  cam->Azimuth(req.Azimuth + extraAzimuth);
  cam->Elevation(req.Elevation);
  cam->OrthogonalizeViewUp();
  if (req.Zoom != 1.0)
  {
    cam->Zoom(req.Zoom);
  }

  vtkNew<vtkRenderer> ren;
  ren->SetActiveCamera(cam);
  // vtkRenderer picks 0.001 when its window has a depth buffer of more than 16 bits, as
  // ParaView's render windows (24 bits) do; without a window it would pick 0.01.
  ren->SetNearClippingPlaneTolerance(0.001);
  double bounds[6];
  ClippingBounds(set, bounds);
  ren->ResetCameraClippingRange(bounds);

  render::CameraFromVTK(cam, width, height, view);
  const CameraSpec& v = view.Camera;
  view.ViewportX = view.ViewportY = 0;
  view.HasScissor = false;

  view.Lights.clear();
  if (lights == LightsMode::LightKit)
  {
    vtkNew<vtkLightKit> kit;
    ParaViewLightKit(kit);
    kit->AddLightsToRenderer(ren);
    ren->UpdateLightsGeometryToFollowCamera();
    render::LightsFromVTK(ren, view.Lights);
  }
  if (view.Lights.empty())
  {
    render::Light l;
    l.Direction = glm::normalize(v.Position - v.FocalPoint);
    l.Intensity = 1.0;
    view.Lights.push_back(l);
  }
}
} // namespace headless
} // namespace proxyimages
