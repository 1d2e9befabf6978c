/**
 * @class   ProxyCamera
 * @brief   The three camera models of a proxy image: pinhole, orthographic and the paper's
 *          single-pole volume distortion camera. Plain C++ (GLM), no VTK.
 *
 * Pixel coordinates are continuous: pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is
 * (i + 0.5, j + 0.5). Row j counts from the bottom, as in vtkWindowToImageFilter output.
 *
 * Every model gives each pixel one straight ray, Origin + t * Direction with |Direction| = 1, and
 * t is the depth stored in proxies:
 * - Perspective: the ray starts at the eye and passes through the pixel centre (vtkCamera
 *   conventions: vertical view angle, aspect = width / height).
 * - Orthographic: the ray starts on the camera plane (the plane through the eye, normal to the
 *   view direction) and runs along the view direction; ParallelScale is half the image height.
 * - Volume distortion (single pole at the image centre): a multi-perspective camera. In
 *   normalised image-plane coordinates (the pinhole image plane at distance 1), pixel q sits at
 *   Q. Its ray is the straight line whose pinhole projection at camera depth z is
 *       P(z) = F + (Q - F) * z0 / z,   F = Q / (1 + k),
 *   k = DistortionStrength, z0 = DistortionNearDepth. At depth z0 the ray is seen exactly at q;
 *   deeper points are seen closer to the pole than a pinhole would show them, nearer points
 *   farther from it. All rays meet at Eye - k z0 forward: the camera sees the volume from
 *   farther back, so a sample hidden behind a silhouette is pushed outwards into view. The
 *   generator puts z0 at the volume's farthest depth (FrameBounds): then every hit is nearer
 *   than z0 and the rays at the frame's edge reach beyond the pinhole frame, so nothing the
 *   pinhole frame sees is missed. The ray starts on the camera plane at Eye + z0 (Q - F) and
 *   runs along normalize(forward + F). Distortion (paper eq. 2) is the image-plane distance
 *   |q - p| in pixels between the pixel and the pinhole projection p of the hit point;
 *   undistortion (eq. 3) is p = q - s d (q - c) / |q - c|, c the pole, s = +1 for hits deeper
 *   than z0 and -1 for nearer ones. At the pole pixel Q = F = 0, the ray is the pinhole ray and
 *   d = 0: no division happens there.
 */
#ifndef ProxyCamera_h
#define ProxyCamera_h

#include "ProxyContract.h" // CameraModelType

#include <array>
#include <glm/glm.hpp>
#include <string>

namespace proxyimages
{

// proxyimages::CameraModelType: the one camera-model enum is the contract's (ProxyContract.h).

/// Name of a camera model as used in field data and the server-manager XML: the contract's
/// CameraModelString (ProxyContract.h).
const char* CameraModelName(CameraModelType model);

struct CameraSpec
{
  CameraModelType Model = CameraModelType::Perspective;
  glm::dvec3 Position{ 0.0, 0.0, 1.0 };
  glm::dvec3 FocalPoint{ 0.0, 0.0, 0.0 };
  glm::dvec3 ViewUp{ 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;    ///< degrees, vertical (vtkCamera)
  double ParallelScale = 1.0; ///< half the image height in world units (orthographic)
  int Width = 512;
  int Height = 512;
  double DistortionStrength = 0.0; ///< k >= 0 (volume distortion camera)
  double DistortionNearDepth = 1.0; ///< z0 > 0: camera depth where distortion is zero
};

struct Ray
{
  glm::dvec3 Origin;
  glm::dvec3 Direction; ///< unit length
};

/// Axis-aligned world bounds (x min, x max, y min, y max, z min, z max) of a volume's corners.
void CornerBounds(const std::array<glm::dvec3, 8>& corners, double bounds[6]);

/// Length of the diagonal of axis-aligned bounds.
double BoundsDiagonal(const double bounds[6]);

class ProxyCamera
{
public:
  /// Frames a volume whose world corners are `corners`. When spec.Position equals
  /// spec.FocalPoint (no camera given), places the camera as vtkRenderer::ResetCamera does:
  /// looking down -Z at the centre of the bounds, at the distance where the bounding sphere fills
  /// the view angle (30 degrees when ViewAngle is not in (0, 180)), ParallelScale the sphere's
  /// radius, ViewUp +Y when it was parallel to Z. Always sets DistortionNearDepth to the farthest
  /// camera depth of the corners (at least 1e-3 of the diagonal), so that the distortion
  /// camera's rays cover the pinhole frame at every depth of the volume.
  static void FrameBounds(CameraSpec& spec, const std::array<glm::dvec3, 8>& corners);

  /// Checks that a camera can be built; on failure says why in `why`.
  static bool Validate(const CameraSpec& spec, std::string* why);

  /// Builds the frame. The view up is orthogonalised against the view direction; if they are
  /// parallel another up is chosen (Validate reports that case as a warning-worthy condition).
  explicit ProxyCamera(const CameraSpec& spec);

  const CameraSpec& Spec() const { return this->S; }
  const glm::dvec3& Forward() const { return this->F; }
  const glm::dvec3& Right() const { return this->R; }
  const glm::dvec3& Up() const { return this->U; }
  /// Whether the view up had to be replaced because it was parallel to the view direction.
  bool ViewUpReplaced() const { return this->UpReplaced; }

  /// The ray of the continuous pixel position (px, py).
  Ray PixelRay(double px, double py) const;

  /// The pole (image centre) in pixel coordinates.
  glm::dvec2 Pole() const;

  /// Pinhole (or orthographic) projection of a world point: pixel coordinates and camera-space
  /// depth z along the view direction. Returns false if the point is not in front of the eye
  /// (perspective and distortion cameras).
  bool ProjectPinhole(const glm::dvec3& x, glm::dvec2& pixel, double& z) const;

  /// Inverse of ProjectPinhole: the world point at pixel coordinates `pixel` and camera depth z.
  glm::dvec3 UnprojectPinhole(const glm::dvec2& pixel, double z) const;

  /// Paper eq. 2: distance in pixels between pixel q and the pinhole projection of x.
  double Distortion(const glm::dvec2& q, const glm::dvec3& x) const;

  /// Paper eq. 3: the pinhole pixel position of a hit seen at pixel q with distortion d at
  /// camera depth z: p = q - s d (q - c) / |q - c|, s = +1 deeper than DistortionNearDepth
  /// (the hit is seen farther from the pole than a pinhole shows it), -1 nearer.
  glm::dvec2 Undistort(const glm::dvec2& q, double d, double z) const;

  /// The pinhole pixel position of the point at camera depth z on pixel q's ray (eq. 2 without
  /// a hit): q for the perspective and orthographic cameras; c + (q - c)(1 + k z0 / z)/(1 + k)
  /// for the distortion camera (q itself at z = z0). z must be > 0 for the distortion camera.
  glm::dvec2 PinholeAtDepth(const glm::dvec2& q, double z) const;

  /// Camera-space depth (along the view direction) of the point at distance t on pixel q's ray.
  double CameraDepth(const glm::dvec2& q, double t) const;

  /// Number of pixels per unit of the normalised image plane (perspective) or per world unit
  /// (orthographic).
  double PixelsPerPlaneUnit() const { return this->PixelScale; }

private:
  glm::dvec2 PixelToPlane(double px, double py) const;
  glm::dvec2 PlaneToPixel(const glm::dvec2& plane) const;

  CameraSpec S;
  glm::dvec3 F, R, U;
  double PixelScale = 1.0;
  bool UpReplaced = false;
};

} // namespace proxyimages

#endif
