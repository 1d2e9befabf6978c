/**
 * @brief   The MPI side of distributed proxy generation (vtkProxyImageGenerator under pvbatch or
 *          pvserver): agreeing on the pieces, global statistics, and gathering partial proxy
 *          images on rank 0. The maths (ownership, composition) is in Core/PieceComposition.h.
 *
 * Every function here is collective: all ranks of the controller must call it, in the same order.
 * A rank that fails locally still calls them (with its failure flag), so that no rank is left
 * waiting; every rank then returns the same verdict.
 */
#ifndef ProxyDistributed_h
#define ProxyDistributed_h

#include "IntervalBinning.h"
#include "PieceComposition.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkMultiProcessController;

namespace proxyimages
{

struct DistributedVolume
{
  int Rank = 0;
  int Size = 1;
  CellBox Whole;               ///< cells of the whole volume (bounding box of the pieces)
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 }; ///< its point extent
  double Spacing[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 }; ///< vtkImageData origin (world position of index 0 0 0)
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::vector<CellBox> Owned; ///< per rank
  CellBox Mine;               ///< Owned[Rank]
  int GhostLevels = 1;        ///< ghost layers needed (and checked) for the sample distance
  // Global statistics over owned points (each point of the whole volume counted once).
  long long Points = 0;
  long long NonFinite = 0;
  double Range[2] = { 0.0, 0.0 }; ///< finite values; empty (max < min) when none
};

/// Is this a distributed execution: a controller with more than one process, and a request for
/// as many pieces?
bool IsDistributedRequest(vtkMultiProcessController* controller, int numberOfPieces);

/// Collective. `input` is this rank's piece (may have no points); `localOk` says whether its
/// local checks passed. `sampleDistance` is the SampleDistance property (0 = half the smallest
/// spacing). Agrees on the whole volume, its geometry and the owned boxes, and checks ghost
/// layers. Returns false (same on all ranks) with a reason.
bool AgreeOnPieces(vtkMultiProcessController* controller, vtkImageData* input, bool localOk,
  double sampleDistance, DistributedVolume& dv, std::string& why);

/// Collective. Counts points, non-finite points and the finite range over the points this rank
/// owns (`values`: the local piece as floats, x fastest over `localExtent`; null for an empty
/// piece), summed/reduced over all ranks into dv.
void ReduceOwnedStatistics(vtkMultiProcessController* controller, const float* values,
  const int localExtent[6], DistributedVolume& dv);

/// Collective. Adds this rank's owned points to `histogram` and sums the histograms of all
/// ranks (every rank gets the global one).
void ReduceHistogram(vtkMultiProcessController* controller, const float* values,
  const int localExtent[6], const DistributedVolume& dv, IntervalBinning::Histogram& histogram);

/// Collective. Gathers every rank's partial image on rank 0 (`all` is filled there, empty
/// elsewhere). `bytesPerRank` gets, on every rank, the bytes each rank sent. Returns false (same
/// on all ranks) when a message could not be read.
bool GatherPartialImages(vtkMultiProcessController* controller, const PartialProxyImage& mine,
  const ProxyLayout& layout, std::size_t numberOfPixels, std::vector<PartialProxyImage>& all,
  std::vector<double>& bytesPerRank, std::string& why);

} // namespace proxyimages

#endif
