#include "MacroCellGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace proxyimages
{

template <typename T>
bool MacroCellGrid::Build(const VolumeSampler<T>& grid)
{
  this->Min.clear();
  this->Max.clear();
  if (grid.HasNonFinite || !grid.Values)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (grid.Dims[a] < 2)
    {
      return false;
    }
    this->GridMax[a] = grid.Dims[a] - 1;
    this->CellDims[a] = (this->GridMax[a] + CellSize - 1) / CellSize;
  }
  const int nx = this->CellDims[0], ny = this->CellDims[1], nz = this->CellDims[2];
  const std::size_t nCells = static_cast<std::size_t>(nx) * ny * nz;
  this->Min.assign(nCells, std::numeric_limits<float>::max());
  this->Max.assign(nCells, -std::numeric_limits<float>::max());
  const long long sy = grid.Dims[0];
  const long long sz = static_cast<long long>(grid.Dims[0]) * grid.Dims[1];
  // Min/max of each voxel row segment [8 cx, 8 cx + 8], then spread to the cells that hold it.
  for (int k = 0; k < grid.Dims[2]; ++k)
  {
    // The cells holding voxel layer k: those with 8 c <= k <= 8 c + 8.
    const int cz0 = std::min(nz - 1, k / CellSize);
    const int cz1 = k >= CellSize ? (k - 1) / CellSize : 0;
    for (int j = 0; j < grid.Dims[1]; ++j)
    {
      const int cy0 = std::min(ny - 1, j / CellSize);
      const int cy1 = j >= CellSize ? (j - 1) / CellSize : 0;
      const T* row = grid.Values + k * sz + j * sy;
      for (int cx = 0; cx < nx; ++cx)
      {
        const int i0 = cx * CellSize;
        const int i1 = std::min(i0 + CellSize, this->GridMax[0]);
        float lo = VoxelValue(row[i0]), hi = lo;
        for (int i = i0 + 1; i <= i1; ++i)
        {
          const float v = VoxelValue(row[i]);
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        for (int cz = cz1; cz <= cz0; ++cz)
        {
          for (int cy = cy1; cy <= cy0; ++cy)
          {
            const std::size_t c = (static_cast<std::size_t>(cz) * ny + cy) * nx + cx;
            this->Min[c] = std::min(this->Min[c], lo);
            this->Max[c] = std::max(this->Max[c], hi);
          }
        }
      }
    }
  }
  return true;
}

#define PROXYIMAGES_INSTANTIATE_MACRO_CELLS(T)                                                     \
  template bool MacroCellGrid::Build<T>(const VolumeSampler<T>&);
PROXYIMAGES_FOR_EACH_SCALAR_TYPE(PROXYIMAGES_INSTANTIATE_MACRO_CELLS)
#undef PROXYIMAGES_INSTANTIATE_MACRO_CELLS

void MacroCellGrid::ClassifyOpacity(const TransferTables& tables)
{
  this->Transparent.assign(this->Min.size(), 0);
  for (std::size_t c = 0; c < this->Min.size(); ++c)
  {
    this->Transparent[c] = tables.IsTransparent(this->Min[c], this->Max[c]) ? 1 : 0;
  }
}

bool MacroCellGrid::EmptyRunExit(const glm::dvec3& o, const glm::dvec3& d, double t,
  const double* iso, const double* depth, int nIso, bool colorMatters, double& tExit) const
{
  tExit = t;
  if (this->Min.empty() || (colorMatters && this->Transparent.size() != this->Min.size()))
  {
    return false;
  }
  // The cell of the sample (its position clamped to the grid, as VolumeSampler::Sample does).
  const glm::dvec3 p = o + t * d;
  int c[3];
  for (int a = 0; a < 3; ++a)
  {
    const double x = std::min(std::max(p[a], 0.0), static_cast<double>(this->GridMax[a]));
    c[a] = std::min(this->CellDims[a] - 1, static_cast<int>(x / CellSize));
  }
  // Side of each isovalue still to find: +1 below the cell (values above it), -1 above.
  constexpr int MaxTrackedIso = 64;
  signed char side[MaxTrackedIso];
  if (nIso > MaxTrackedIso)
  {
    return false;
  }
  bool any = false;
  double tCell = t;
  for (int steps = 0; steps < 4 * (this->CellDims[0] + this->CellDims[1] + this->CellDims[2]);
       ++steps)
  {
    const std::size_t id =
      (static_cast<std::size_t>(c[2]) * this->CellDims[1] + c[1]) * this->CellDims[0] + c[0];
    const float lo = this->Min[id], hi = this->Max[id];
    bool empty = !colorMatters || this->Transparent[id];
    for (int l = 0; empty && l < nIso; ++l)
    {
      if (depth[l] >= 0.0)
      {
        continue;
      }
      const signed char s = iso[l] < lo ? 1 : (iso[l] > hi ? -1 : 0);
      if (s == 0 || (any && s != side[l]))
      {
        empty = false;
      }
      side[l] = s;
    }
    // Leave this cell: the nearest exit face along the ray.
    double tNext = std::numeric_limits<double>::infinity();
    int axis = -1;
    for (int a = 0; a < 3; ++a)
    {
      if (d[a] == 0.0)
      {
        continue;
      }
      const double face = d[a] > 0.0 ? std::min((c[a] + 1) * CellSize, this->GridMax[a])
                                     : c[a] * CellSize;
      const double ta = (face - o[a]) / d[a];
      if (ta < tNext)
      {
        tNext = ta;
        axis = a;
      }
    }
    if (!empty)
    {
      if (!any && axis >= 0 && std::isfinite(tNext) && tNext > t)
      {
        tExit = tNext; // no empty run starts inside the sample's own cell
      }
      return any ? (tExit = tCell, true) : false;
    }
    if (axis < 0 || !(tNext > tCell - 1e-12) || !std::isfinite(tNext))
    {
      break;
    }
    any = true;
    tCell = tNext;
    c[axis] += d[axis] > 0.0 ? 1 : -1;
    if (c[axis] < 0 || c[axis] >= this->CellDims[axis])
    {
      break; // left the volume
    }
  }
  if (!any)
  {
    return false;
  }
  tExit = tCell;
  return true;
}

} // namespace proxyimages
