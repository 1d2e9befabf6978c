/**
 * Empty-space skipping of the segment synthesis: a conservative occupancy grid of the chosen
 * views' depth segments over the march bounds. VTK-free (TestCoreRenderingSegmentOccupancy).
 */
#ifndef ProxyImages_SegmentOccupancy_h
#define ProxyImages_SegmentOccupancy_h

#include "ProxySet.h"

#include <vector>

namespace proxyimages
{
namespace render
{
/// n x n x n cells over `bounds` (x fastest), 1 where a segment of some view may lie: each
/// segment's extent along its pixel's ray (padded by half the sample distance) is stepped at
/// half a cell, marking the cells within the pixel's footprint at the segment's far end, and the
/// result is dilated by one cell. So every point where some view's bilinear lookup can give
/// matter is in a marked cell; the march skips the others.
std::vector<unsigned char> SegmentOccupancy(
  const std::vector<const ProxySet*>& views, const double bounds[6], int n);
/// The Chebyshev distance, in cells, from each cell of an n^3 grid (x fastest) to the nearest
/// marked cell, at most `cap` (also where nothing is marked). The march leaps over the samples
/// that lie within (distance - 1) cells of an empty cell's point: none of them can be in a
/// marked cell, so the result is the same as stepping through them.
std::vector<unsigned char> OccupancyDistance(const std::vector<unsigned char>& cells, int n, int cap);
} // namespace render
} // namespace proxyimages

#endif
