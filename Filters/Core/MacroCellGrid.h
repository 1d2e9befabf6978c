/**
 * @class   MacroCellGrid
 * @brief   Min/max of the volume over blocks of voxels, to skip empty space along rays exactly.
 *
 * Macro cell c on each axis covers the voxel index range [CellSize c, CellSize (c + 1)]
 * (clamped to the grid; neighbours share a layer of voxels), so every trilinear sample at a
 * continuous index position inside the cell's box interpolates only voxels of that cell, and
 * its value lies in [Min, Max] of the cell.
 *
 * A run of cells along a ray is empty when, over each cell's [Min, Max], the opacity map is
 * exactly zero (when colour still matters) and no isovalue whose depth is still unknown can be
 * crossed: each such isovalue lies strictly below Min or strictly above Max, on the same side
 * in every cell of the run. Samples inside an empty run then add nothing to attenuation or
 * reference (alpha is exactly 0) and keep the sign of (value - iso), so the ray integrator can
 * jump over them and produce bit-identical proxies. Plain C++, no VTK.
 */
#ifndef MacroCellGrid_h
#define MacroCellGrid_h

#include "RayIntegrator.h"

#include <glm/glm.hpp>
#include <vector>

namespace proxyimages
{

class MacroCellGrid
{
public:
  static constexpr int CellSize = 8;

  /// Builds the min/max of every cell. Volumes with non-finite voxels are not handled (the
  /// integrator's renormalised stencil can leave the cell range): Build returns false for them,
  /// and the grid stays empty (no skipping). The volume is read in its own scalar type
  /// (VoxelValue), so no float copy of it is needed.
  template <typename T>
  bool Build(const VolumeSampler<T>& grid);

  bool Empty() const { return this->Min.empty(); }

  /// Marks the cells whose whole [Min, Max] is transparent under `tables` (call after Build,
  /// whenever the maps change).
  void ClassifyOpacity(const TransferTables& tables);

  /// For a ray o + t d in index space and a sample at parameter t inside the volume: if the
  /// cell that holds the sample starts an empty run (see the class comment), returns true and
  /// the parameter where the run leaves its last cell. Otherwise returns false and sets tExit
  /// to where the ray leaves the sample's own cell (no run can start before it), or to t.
  /// `iso`, `depth` and `nIso` are the isovalues and the depths found so far (< 0: not found
  /// yet); `colorMatters` is false for depth only, or once transmittance is 0.
  bool EmptyRunExit(const glm::dvec3& o, const glm::dvec3& d, double t, const double* iso,
    const double* depth, int nIso, bool colorMatters, double& tExit) const;

private:
  int CellDims[3] = { 0, 0, 0 };
  int GridMax[3] = { 0, 0, 0 }; ///< Dims - 1 of the volume
  std::vector<float> Min, Max;
  std::vector<unsigned char> Transparent; ///< per cell, from ClassifyOpacity
};

} // namespace proxyimages

#endif
