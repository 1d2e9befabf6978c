/**
 * @brief   The cameras of a proxy set (the generator's CameraSet): a ring about the view up, or
 *          views spread over the sphere, each widened by an overscan. Plain C++ (GLM), no VTK.
 *
 * Every view looks at the base camera's focal point from the base camera's distance. View 0 is
 * the base camera itself, bit for bit (so a set's view 0 equals the single-view generator at that
 * camera). The frame of the set is the base camera's: b = (Position - FocalPoint) / distance (the
 * way back), u = the view up orthogonalised against b, r = u x b (the camera's right).
 * - Ring: view i is the base camera turned by i * 360 / N degrees about u through the focal point
 *   (vtkCamera::Azimuth's sense: a positive turn moves the camera to its right); its view up is u.
 *   The sine and cosine of multiples of 90 degrees are exact, so a quarter turn of an
 *   axis-aligned camera is exactly the axis-aligned camera.
 * - Sphere: N directions over the sphere, view 0 the base camera's, found by relaxing a Fibonacci
 *   lattice (pole at b) under a Coulomb energy with view 0 held fixed: deterministic, and for
 *   small N the known best spreads (2: antipodal, 3: a great-circle triangle, 4: a tetrahedron,
 *   6: an octahedron). Each view's up is the turntable up: the tangent towards u of the great
 *   circle through the view direction and u (what vtkCamera::Elevation gives before the pole);
 *   looking straight along +-u, where that circle is not defined, the up is -+b (the limit from
 *   view 0's side). So no view has an up parallel to its view direction.
 * Overscan widens a camera's frame by round(Overscan * W / 2) pixels on the left and on the right
 * and round(Overscan * H / 2) at the bottom and at the top, keeping the pixel pitch: the view
 * angle (perspective, volume distortion) grows so that tan(angle / 2) scales with the height, the
 * parallel scale (orthographic) with the height. The pixels of the original frame keep their rays
 * (the centred W x H crop of a widened view is the unwidened view, to rounding); the field data of
 * each view records the widened camera and size, so nothing else is needed to map it.
 */
#ifndef CameraSets_h
#define CameraSets_h

#include "ProxyCamera.h"

#include <string>
#include <vector>

namespace proxyimages
{

enum class CameraSetType : int
{
  Single = 0,
  Ring = 1,
  Sphere = 2
};

// The names of the camera sets: the contract's CameraSetNames (ProxyContract.h).
/// The name of a camera set ("Unknown" outside the enum).
const char* CameraSetName(CameraSetType type);
/// The set of a name; false (and `type` unchanged) for an unknown name.
bool CameraSetFromName(const std::string& name, CameraSetType& type);

/// Largest number of views of a set.
constexpr int MaximumNumberOfViews = 256;
/// Largest overscan (the frame at most doubles in width and height).
constexpr double MaximumOverscan = 1.0;

/// sin and cos of an angle in degrees, exact at multiples of 90 degrees.
void SinCosDegrees(double degrees, double& s, double& c);

/// The base camera widened by `overscan` (see above). `overscan` 0 returns the camera unchanged.
CameraSpec OverscanCamera(const CameraSpec& camera, double overscan);

/// The extra pixels on each side of a frame of `size` pixels widened by `overscan`.
int OverscanPadding(int size, double overscan);

/// The turntable view up (see above) of a view looking at base's focal point from the unit world
/// direction `d` (from the focal point towards the eye), in base's set frame.
glm::dvec3 TurntableViewUp(const CameraSpec& base, const glm::dvec3& d);

/// The N view directions of a Sphere set in the frame (b, u, r): unit vectors, [0] = (1, 0, 0)
/// meaning b. Coordinates (x, y, z) mean x b + y u + z r.
std::vector<glm::dvec3> SphereDirections(int n);

/**
 * The cameras of a set. `base` must pass ProxyCamera::Validate. Single gives { base }; Ring and
 * Sphere give `n` cameras (1 <= n <= MaximumNumberOfViews), [0] == base. The cameras keep the
 * base's model, size, angle, parallel scale and distortion; DistortionNearDepth is the base's and
 * must be set again per view (ProxyCamera::FrameBounds) when the volume matters.
 */
std::vector<CameraSpec> SetCameras(const CameraSpec& base, CameraSetType type, int n);

/// The smallest angle in degrees between two view directions (Position - FocalPoint) of `views`
/// (180 when there is only one).
double MinimumViewSeparation(const std::vector<CameraSpec>& views);

} // namespace proxyimages

#endif
