#include "ViewSelection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace proxyimages
{
namespace render
{
namespace
{
// The direction from the pivot towards the viewer (unit; zero when undefined).
glm::dvec3 Towards(const CameraSpec& c, const glm::dvec3& pivot)
{
  glm::dvec3 d = c.Model == CameraModelType::Orthographic ? c.Position - c.FocalPoint
                                                          : c.Position - pivot;
  const double n = glm::length(d);
  return n > 0.0 && std::isfinite(n) ? d / n : glm::dvec3(0.0);
}
} // namespace

double ViewAngleBetween(const CameraSpec& a, const CameraSpec& b, const glm::dvec3& pivot)
{
  const glm::dvec3 da = Towards(a, pivot), db = Towards(b, pivot);
  if (glm::length(da) == 0.0 || glm::length(db) == 0.0)
  {
    return 180.0;
  }
  // atan2 of the cross and dot products: accurate near 0 and 180 degrees.
  const double s = glm::length(glm::cross(da, db)), c = glm::dot(da, db);
  return std::atan2(s, c) * 180.0 / 3.14159265358979323846;
}

ViewChoice ChooseViews(const std::vector<CameraSpec>& views, const CameraSpec& target,
  const glm::dvec3& pivot, const ViewSelectionRule& rule)
{
  ViewChoice choice;
  std::vector<int> order;
  std::vector<double> angle(views.size(), 0.0);
  for (size_t i = 0; i < views.size(); ++i)
  {
    if (views[i].Model == CameraModelType::VolumeDistortion)
    {
      continue;
    }
    angle[i] = ViewAngleBetween(views[i], target, pivot);
    order.push_back(static_cast<int>(i));
  }
  // Nearest first; ties keep the set's order.
  std::stable_sort(
    order.begin(), order.end(), [&](int a, int b) { return angle[a] < angle[b]; });
  const double a0 = std::max(1e-6, rule.FloorAngle);
  double total = 0.0;
  for (int i : order)
  {
    if (static_cast<int>(choice.Views.size()) >= std::max(1, rule.MaxViews))
    {
      break;
    }
    const double w = 1.0 / (angle[i] * angle[i] + a0 * a0);
    if (!choice.Views.empty() && w / (total + w) < rule.MinShare)
    {
      break; // nearer views cover the view: the later ones weigh even less
    }
    total += w;
    choice.Views.push_back(i);
    choice.Angles.push_back(angle[i]);
  }
  return choice;
}
} // namespace render
} // namespace proxyimages
