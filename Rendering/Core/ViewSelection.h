/**
 * Which views of a camera set a frame merges: the nearest views of the view camera, by the
 * angle between the directions from the pivot (the volume's centre) to the eyes. VTK-free (the
 * rule is tested on its own, TestCoreRenderingViewSelection).
 *
 * The rule: views are taken nearest first, each with the angular weight 1 / (angle^2 + a0^2)
 * (a0 = 0.5 deg), the same weight the segment synthesis gives a view's samples; a further view
 * joins only while its share of the weights of the views taken with it is at least MinShare, and
 * at most MaxViews are taken. So at a stored camera one view is taken (no merge), halfway
 * between two ring views both are, and 5 deg from a ring view of a 30 deg ring only that one
 * (its neighbour's share is 4%): fewer views where the nearest one covers the view.
 */
#ifndef ProxyImages_ViewSelection_h
#define ProxyImages_ViewSelection_h

#include "ProxyCamera.h"

#include <glm/glm.hpp>

#include <vector>

namespace proxyimages
{
namespace render
{
struct ViewChoice
{
  std::vector<int> Views;     ///< indices into the set, nearest first (empty: no usable view)
  std::vector<double> Angles; ///< degrees, the angle of each chosen view to the view camera
};

struct ViewSelectionRule
{
  int MaxViews = 4;       ///< at most this many (the segment synthesis binds 4 views at once)
  double MinShare = 0.1;  ///< a view joins while its weight share is at least this
  double FloorAngle = 0.5; ///< a0, degrees
};

/// The angle (degrees) between the directions from `pivot` to the eyes of `a` and `b` (for
/// orthographic cameras: between their view directions, negated).
double ViewAngleBetween(const CameraSpec& a, const CameraSpec& b, const glm::dvec3& pivot);

/// The views of `views` to merge for `target` (rule above). Views of the volume distortion model
/// are never chosen (their rays are not the pinhole rays the synthesis projects onto).
ViewChoice ChooseViews(const std::vector<CameraSpec>& views, const CameraSpec& target,
  const glm::dvec3& pivot, const ViewSelectionRule& rule = ViewSelectionRule());
} // namespace render
} // namespace proxyimages

#endif
