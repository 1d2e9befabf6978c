/**
 * @struct  GridGeometry
 * @brief   Where a regular grid of points lies in the world: its size and the affine map between
 *          continuous index positions and world points. Plain C++, no VTK.
 *
 * The geometry part of a volume (VolumeSampler adds the values). The whole volume of a
 * distributed run is a GridGeometry without values: rays are cut against it.
 */
#ifndef GridGeometry_h
#define GridGeometry_h

#include <array>
#include <glm/glm.hpp>

namespace proxyimages
{

struct GridGeometry
{
  int Dims[3] = { 0, 0, 0 };
  /// world = Origin + IndexToWorld * index, index in [0, Dims - 1] on each axis.
  glm::dvec3 Origin{ 0.0 };
  glm::dmat3 IndexToWorld{ 1.0 };
  glm::dmat3 WorldToIndex{ 1.0 };
  /// Whether some values are NaN or infinite (they are then left out of the trilinear stencil).
  bool HasNonFinite = false;

  /// Sets the affine map from spacing, a direction matrix (rows as in vtkImageData) and the
  /// world position of index 0.
  void SetGeometry(const double origin[3], const double spacing[3], const double direction[9]);

  /// The world positions of the grid's 8 corner points (corner c has the upper index on axis a
  /// when bit a of c is set).
  std::array<glm::dvec3, 8> WorldCorners() const;
};

} // namespace proxyimages

#endif
