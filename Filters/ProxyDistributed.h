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
#include "RayIntegrator.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkMultiProcessController;

namespace proxyimages
{
class ProxyTracer;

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

/// Collective. Redistribution of a volume that one rank holds alone (a serial reader or a
/// TrivialProducer under MPI: the other ranks have no points). `input` and `scalars` are this
/// rank's input and its checked point scalars (null where it has no data), `localOk` whether its
/// checks passed. When exactly one rank holds cells (and every rank is ok), the holder's extent
/// (the whole volume) is split into one block per rank (vtkExtentTranslator, block mode) grown
/// by the ghost layers the sampling needs (max(requestedGhosts, GhostLevelsForSampling)), and the
/// holder sends each rank its block: the scalar array only, in its own type (float32 when it is
/// not a plain contiguous array); extent, spacing, origin and direction travel in a broadcast
/// header. `piece` then holds this rank's block (its scalars under the same name, cells outside
/// the owned block marked as ghosts), so the rest of the run treats it like a reader's piece.
/// Returns 0 when nothing was done (same on all ranks: several or no holders, one process, or a
/// rank not ok, which AgreeOnPieces then reports), 1 when `piece` is this rank's block, -1 on a
/// failure (same on all ranks, reason in `why`). `bytesReceived` gets on every rank the bytes
/// each rank received (all zero when nothing was done).
int RedistributeSingleHolder(vtkMultiProcessController* controller, vtkImageData* input,
  vtkDataArray* scalars, bool localOk, double sampleDistance, int requestedGhosts,
  vtkImageData* piece, std::vector<double>& bytesReceived, std::string& why);

/// Collective. `input` is this rank's piece (may have no points); `localOk` says whether its
/// local checks passed. `sampleDistance` is the SampleDistance property (0 = half the smallest
/// spacing). Agrees on the whole volume, its geometry and the owned boxes, and checks ghost
/// layers. Returns false (same on all ranks) with a reason; a rank that is not ok passes its own
/// error in `localError`, which every rank's reason then quotes (with the rank's number), so
/// rank 0 (the client's messages) says what was wrong with another rank's piece.
bool AgreeOnPieces(vtkMultiProcessController* controller, vtkImageData* input, bool localOk,
  double sampleDistance, DistributedVolume& dv, std::string& why,
  const std::string& localError = std::string());

/// Collective. Counts points, non-finite points and the finite range over the points this rank
/// owns (`values`: the local piece in its own scalar type `valueType`, a VTK type, x fastest over
/// `localExtent`, read as VoxelValue; null for an empty piece), summed/reduced over all ranks
/// into dv.
void ReduceOwnedStatistics(vtkMultiProcessController* controller, const void* values,
  int valueType, const int localExtent[6], DistributedVolume& dv);

/// Collective. Adds this rank's owned points to `histogram` and sums the histograms of all
/// ranks (every rank gets the global one).
void ReduceHistogram(vtkMultiProcessController* controller, const void* values, int valueType,
  const int localExtent[6], const DistributedVolume& dv, IntervalBinning::Histogram& histogram);

/// Collective. Gathers every rank's partial image on rank 0 (`all` is filled there, empty
/// elsewhere). `bytesPerRank` gets, on every rank, the bytes each rank sent. Returns false (same
/// on all ranks) when a message could not be read.
bool GatherPartialImages(vtkMultiProcessController* controller, const PartialProxyImage& mine,
  const ProxyLayout& layout, std::size_t numberOfPixels, std::vector<PartialProxyImage>& all,
  std::vector<double>& bytesPerRank, std::string& why);

/// Collective. Refines, on rank 0, the depth crossings the composition found between pieces
/// across non-finite runs (`crossings`, from ComposePartialImages; empty on the other ranks)
/// with the serial CrossingRefinement steps, all crossings together: each round rank 0 sends
/// every rank the points it owns (`owner(pixel, t)`, rank 0 only) as (pixel id int32, t
/// float64), the rank samples its piece there (`field(pixel, t, value)`, every rank) and
/// answers one float32 each (NaN: no finite corner); at most 8 rounds, each opened by a
/// broadcast of the request counts. `depth` gets (rank 0) the refined ray parameter of every
/// crossing; `bytes` (every rank) the request and reply bytes of all rounds, `rounds` their
/// number.
void RefineBoundaryCrossings(vtkMultiProcessController* controller,
  const std::vector<BoundaryCrossing>& crossings, const std::vector<double>& isoValues,
  const std::function<int(std::int32_t, double)>& owner,
  const std::function<bool(std::int32_t, double, float&)>& field, std::vector<double>& depth,
  double& bytes, int& rounds);

/// What the composition of a distributed run did (field data of the proxies, for tests and
/// benchmarks).
struct CompositionReport
{
  std::vector<double> PieceBytes;  ///< bytes each rank sent
  std::vector<double> PiecePixels; ///< pixels each rank sent (rank 0)
  double ComposedPixelCounts[2] = { 0.0, 0.0 }; ///< pixels with several pieces, of them reordered
  double BoundaryStatistics[3] = { 0.0, 0.0, 0.0 }; ///< crossings refined, bytes, rounds
  int BoundaryRounds = 0;
};

/// This rank's partial proxy image, packed for the gather: every pixel whose ray enters this
/// rank's cells (`entry` finite) and that is not the identity of the composition (no opacity,
/// no hit) or carries a boundary record (`boundaries`, may be null).
PartialProxyImage PackPartialImage(const ProxyLayout& layout, const ProxyImageBuffers& buffers,
  std::size_t numberOfPixels, const std::vector<double>& entry,
  const std::vector<PieceBoundary>* boundaries);

/// Collective, after every rank traced its piece into `buffers`. Packs this rank's partial image,
/// gathers the partial images on rank 0 and composes them there into `buffers` in entry order;
/// with `boundaries` (volumes with non-finite voxels and depth layers), refines the depth
/// crossings hidden across piece boundaries with the field of the ranks that own the points
/// (`tracer`'s FieldAt) and writes their depth (and distortion) on rank 0. `camera` and `whole`
/// are the proxy camera and the whole volume. Returns false (same on all ranks) when a message
/// could not be read.
bool ComposeDistributedProxies(vtkMultiProcessController* controller, const DistributedVolume& dv,
  const ProxyLayout& layout, const ProxyImageBuffers& buffers, std::size_t numberOfPixels,
  const std::vector<double>& entry, const std::vector<PieceBoundary>* boundaries,
  const std::vector<double>& isoValues, const ProxyTracer& tracer, const ProxyCamera& camera,
  const GridGeometry& whole, CompositionReport& report, std::string& why);

} // namespace proxyimages

#endif
