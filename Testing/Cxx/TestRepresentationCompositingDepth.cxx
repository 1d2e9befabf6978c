// vtkProxyImageCompositingDepth's GL-free parts (no context is made): when it runs (only under
// a pass chain holding ParaView's vtkIceTCompositePass, matched by name) and the depth it writes
// (the window depth of the nearest corner of the bounds), with its hard cases: the eye inside
// the bounds, bounds behind the far plane, uninitialized bounds, orthographic cameras.
#include "TestHelpers.h"

#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkProxyImageCompositingDepth.h"
#include "vtkRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"

namespace
{
// Stands in for ParaView's IceT pass: Needed() matches the class name only.
class vtkIceTCompositePass : public vtkRenderPass
{
public:
  static vtkIceTCompositePass* New();
  vtkTypeMacro(vtkIceTCompositePass, vtkRenderPass);
  void Render(const vtkRenderState*) override {}
};
vtkStandardNewMacro(vtkIceTCompositePass);

/// Window depth of a point at view distance `dist`, perspective, clipping range [n, f].
double PerspectiveDepth(double dist, double n, double f)
{
  const double ndc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * dist);
  return 0.5 * ndc + 0.5;
}
}

int main()
{
  using D = vtkProxyImageCompositingDepth;
  vtkNew<vtkRenderWindow> win;
  win->SetSize(200, 200);
  vtkNew<vtkRenderer> ren;
  win->AddRenderer(ren);

  // When: not for a plain renderer, a camera pass over something else, or no renderer.
  CHECK(!D::Needed(nullptr));
  CHECK(!D::Needed(ren));
  vtkNew<vtkCameraPass> camera;
  vtkNew<vtkSequencePass> other;
  camera->SetDelegatePass(other);
  ren->SetPass(camera);
  CHECK(!D::Needed(ren));
  // ... but under the IceT pass, directly or as the camera pass's delegate.
  vtkNew<vtkIceTCompositePass> icet;
  camera->SetDelegatePass(icet);
  CHECK(D::Needed(ren));
  ren->SetPass(icet);
  CHECK(D::Needed(ren));
  ren->SetPass(nullptr);

  // The depth: eye at z = 10 looking down -z, clipping range [5, 15].
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, 0, 10);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(30);
  cam->SetClippingRange(5, 15);
  const double box[6] = { -1, 1, -1, 1, -1, 1 };
  // The nearest corners lie on z = 1, 9 along the view direction.
  CHECK_NEAR(D::NearestDepth(ren, box), PerspectiveDepth(9.0, 5.0, 15.0), 1e-6);
  // A box moved away gives a larger depth; one behind the far plane stays below 1 (IceT's
  // background), one in front of the near plane is clamped to 0.
  const double farther[6] = { -1, 1, -1, 1, -4, -2 };
  CHECK(D::NearestDepth(ren, farther) > D::NearestDepth(ren, box));
  const double beyond[6] = { -1, 1, -1, 1, -30, -20 };
  const double dBeyond = D::NearestDepth(ren, beyond);
  CHECK(dBeyond < 1.0 && dBeyond > 0.99);
  const double nearer[6] = { -1, 1, -1, 1, 7, 8 };
  CHECK(D::NearestDepth(ren, nearer) == 0.0);
  // The eye inside the bounds (corners behind it): 0, in front of everything.
  const double around[6] = { -20, 20, -20, 20, -20, 20 };
  CHECK(D::NearestDepth(ren, around) == 0.0);
  // Uninitialized bounds (no proxies' bounds): 0.
  double none[6];
  vtkMath::UninitializeBounds(none);
  CHECK(D::NearestDepth(ren, none) == 0.0);
  // Orthographic: depth is linear in the view distance.
  cam->ParallelProjectionOn();
  cam->SetParallelScale(3);
  CHECK_NEAR(D::NearestDepth(ren, box), (9.0 - 5.0) / (15.0 - 5.0), 1e-6);
  return testing::Finish("TestRepresentationCompositingDepth");
}
