#include "GridGeometry.h"

namespace proxyimages
{

void GridGeometry::SetGeometry(
  const double origin[3], const double spacing[3], const double direction[9])
{
  glm::dmat3 m(1.0);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      // glm is column-major: m[c][r] is row r, column c.
      m[c][r] = direction[3 * r + c] * spacing[c];
    }
  }
  this->IndexToWorld = m;
  this->WorldToIndex = glm::inverse(m);
  this->Origin = glm::dvec3(origin[0], origin[1], origin[2]);
}

std::array<glm::dvec3, 8> GridGeometry::WorldCorners() const
{
  std::array<glm::dvec3, 8> corners;
  for (int c = 0; c < 8; ++c)
  {
    const glm::dvec3 idx((c & 1) ? this->Dims[0] - 1 : 0, (c & 2) ? this->Dims[1] - 1 : 0,
      (c & 4) ? this->Dims[2] - 1 : 0);
    corners[c] = this->Origin + this->IndexToWorld * idx;
  }
  return corners;
}

} // namespace proxyimages
