/**
 * The nearest-view rule of camera sets (Rendering/Core/ViewSelection.h), no GL:
 * - at a stored camera exactly one view is chosen (no merge);
 * - halfway between two ring views (30 deg apart) both are, nearest first, and no third;
 * - 5 deg from a ring view only it (its neighbour's weight share is under MinShare), 10 deg both;
 * - MaxViews caps the choice; MaxViews 1 always gives the nearest;
 * - two identical views: both chosen (equal shares), in set order;
 * - 90 and 180 deg: the nearest is still chosen, angles exact (atan2: accurate near 180);
 * - volume distortion views are never chosen; an empty set chooses nothing;
 * - orthographic cameras compare view directions.
 */
#include "TestHelpers.h"
#include "ViewSelection.h"

#include <cmath>
#include <vector>

using namespace proxyimages;
using namespace proxyimages::render;

namespace
{
const double Pi = 3.14159265358979323846;

CameraSpec RingCamera(double degrees)
{
  CameraSpec c;
  const double a = degrees * Pi / 180.0;
  c.Position = glm::dvec3(50.0 * std::sin(a), 0.0, 50.0 * std::cos(a));
  c.FocalPoint = glm::dvec3(0.0);
  c.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  return c;
}

std::vector<CameraSpec> Ring(int n)
{
  std::vector<CameraSpec> views;
  for (int k = 0; k < n; ++k)
  {
    views.push_back(RingCamera(360.0 * k / n));
  }
  return views;
}
} // namespace

int main()
{
  const glm::dvec3 pivot(0.0);
  const std::vector<CameraSpec> ring12 = Ring(12);
  {
    const ViewChoice c = ChooseViews(ring12, RingCamera(60.0), pivot);
    CHECK(c.Views.size() == 1 && c.Views[0] == 2 && std::abs(c.Angles[0]) < 1e-9);
  }
  {
    const ViewChoice c = ChooseViews(ring12, RingCamera(45.0), pivot);
    CHECK(c.Views.size() == 2);
    CHECK(c.Views[0] == 1 && c.Views[1] == 2); // ties keep the set's order
    CHECK(std::abs(c.Angles[0] - 15.0) < 1e-9 && std::abs(c.Angles[1] - 15.0) < 1e-9);
  }
  {
    const ViewChoice c = ChooseViews(ring12, RingCamera(35.0), pivot);
    CHECK(c.Views.size() == 1 && c.Views[0] == 1); // 5 deg vs 25 deg: share 3.8 %
    const ViewChoice d = ChooseViews(ring12, RingCamera(40.0), pivot);
    CHECK(d.Views.size() == 2 && d.Views[0] == 1 && d.Views[1] == 2); // 10 vs 20: share 20 %
  }
  {
    ViewSelectionRule rule;
    rule.MaxViews = 1;
    const ViewChoice c = ChooseViews(ring12, RingCamera(45.0), pivot, rule);
    CHECK(c.Views.size() == 1 && c.Views[0] == 1);
    rule.MaxViews = 4;
    rule.MinShare = 0.0;
    const ViewChoice d = ChooseViews(ring12, RingCamera(45.0), pivot, rule);
    CHECK(d.Views.size() == 4 && d.Views[2] == 0 && d.Views[3] == 3);
  }
  {
    const std::vector<CameraSpec> twins = { RingCamera(0.0), RingCamera(0.0) };
    const ViewChoice c = ChooseViews(twins, RingCamera(15.0), pivot);
    CHECK(c.Views.size() == 2 && c.Views[0] == 0 && c.Views[1] == 1);
  }
  {
    const std::vector<CameraSpec> one = { RingCamera(0.0) };
    const ViewChoice c90 = ChooseViews(one, RingCamera(90.0), pivot);
    CHECK(c90.Views.size() == 1 && std::abs(c90.Angles[0] - 90.0) < 1e-9);
    const ViewChoice c180 = ChooseViews(one, RingCamera(180.0), pivot);
    CHECK(c180.Views.size() == 1 && std::abs(c180.Angles[0] - 180.0) < 1e-9);
    CHECK(std::abs(ViewAngleBetween(RingCamera(0.0), RingCamera(179.999), pivot) - 179.999) < 1e-6);
  }
  {
    std::vector<CameraSpec> views = Ring(4);
    views[0].Model = CameraModelType::VolumeDistortion;
    const ViewChoice c = ChooseViews(views, RingCamera(0.0), pivot);
    CHECK(!c.Views.empty() && c.Views[0] != 0);
    CHECK(ChooseViews({}, RingCamera(0.0), pivot).Views.empty());
  }
  {
    // Orthographic: the view direction counts, not the eye's offset from the pivot.
    CameraSpec a = RingCamera(0.0), b = RingCamera(0.0);
    a.Model = b.Model = CameraModelType::Orthographic;
    b.Position += glm::dvec3(20.0, 0.0, 0.0);
    b.FocalPoint += glm::dvec3(20.0, 0.0, 0.0);
    CHECK(std::abs(ViewAngleBetween(a, b, pivot)) < 1e-9);
  }
  return testing::Finish("TestCoreRenderingViewSelection");
}
