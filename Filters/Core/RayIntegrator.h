/**
 * @class   RayIntegrator
 * @brief   One ray traversal that makes every proxy of a pixel: depth layers, attenuation per
 *          interval, opacity and the reference colour. Plain C++, no VTK.
 *
 * Sampling. Samples sit on a grid fixed to the ray, not to the volume: cell n of the ray is
 * [n ds, (n+1) ds). The ray's segment [t0, t1] inside the whole volume cuts each cell; the
 * sample of a cut cell is taken at the middle of the cut. The samples of a ray do not depend on
 * how the volume is split into pieces: a piece owns the samples whose position falls in its own
 * part [own0, own1) of the ray, and the composition (ProxyCompositing.h) of the pieces' partial
 * proxies equals the serial result.
 *
 * Pre-integration. Colour, opacity and attenuation integrate the segments between consecutive
 * points of the ray: the entry face t0, the samples, the exit face t1 (so the total length is
 * exact, and a slab's attenuation is exact). Along a segment the scalar runs linearly from the
 * value at its front point to the value at its far point; its opacity is the exact integral of
 * the tabulated extinction over that run (TransferTables.h), its colour the extinction-weighted
 * mean colour of the run, and its attenuation is split over the intervals the run crosses
 * (PreIntegratedBinning). The field is trilinear, so along a ray it bends only where the ray
 * crosses a voxel plane: the crossings of the whole volume's interior voxel planes are points
 * too (fixed to the volume, not to the pieces), so no segment straddles a bend, and along an
 * axis-aligned ray every segment is exactly linear. A segment belongs to the piece that owns its
 * front point (the entry
 * face: the piece whose part holds t0); its far point is the next piece's first sample, which
 * the ghost layers let this piece sample. A segment with one non-finite end keeps the half
 * next to its finite end, constant at that end's value.
 *
 * Depth. The first sign change of (value - iso) between consecutive samples is refined with
 * the Illinois variant of regula falsi on the trilinear field, so depth is sub-sample accurate.
 * A crossing between the last sample a piece owns and the next one belongs to that piece.
 * The field on the volume's entry and exit faces also counts (for the pieces that own the
 * entry and the last sample), so a crossing within half a sample of a face is found too
 * (one-cell-thick volumes).
 *
 * Non-finite voxels (NaN, Inf) are left out of the trilinear stencil and the remaining weights
 * renormalised; a sample with no finite corner is skipped, and the crossing test then pairs the
 * last finite sample before the run with the first finite one after it. When such a run
 * straddles a piece boundary, neither piece sees both samples: Integrate reports them in a
 * PieceBoundary, and the composition (PieceComposition.h) pairs them and refines the crossing
 * with the same CrossingRefinement, evaluating the field on the ranks that own the points.
 */
#ifndef RayIntegrator_h
#define RayIntegrator_h

#include "IntervalBinning.h"
#include "ProxyCamera.h"
#include "ProxyCompositing.h"
#include "TransferTables.h"
#include "VolumeSampler.h"

#include <cmath>
#include <glm/glm.hpp>
#include <vector>

namespace proxyimages
{

class MacroCellGrid;

struct IntegrationSettings
{
  double SampleDistance = 0.5;
  const TransferTables* Tables = nullptr;
  const IntervalBinning* Binning = nullptr;
  std::vector<double> IsoValues;
  bool ComputeAttenuation = true;
  bool ComputeReference = true;
  bool ComputeDepth = true;
  /// Attenuation binning: true splits each segment over the intervals its scalar run crosses
  /// (pre-integrated); false gives each segment to the interval of its mean value (per sample).
  bool PreIntegratedBinning = true;
  /// Stop once transmittance falls below this and every depth layer is found.
  double TerminationTransmittance = 1e-6;
  /// Optional min/max blocks of the volume for exact empty-space skipping (null: none).
  const MacroCellGrid* EmptySpace = nullptr;
  /// The whole volume's grid, whose voxel planes also end segments (null: the sampled grid,
  /// which is the whole volume in a serial run). Distributed pieces must give it, so that a
  /// plane where two pieces meet is the same number on both.
  const GridGeometry* Planes = nullptr;
};

/// Statistics of one traversal, for profiling and tests.
struct RayStatistics
{
  long long Samples = 0;
  long long SkippedSamples = 0;
  /// Of Samples, those jumped over as empty space without being evaluated.
  long long EmptySpaceSamples = 0;
};

/// What one piece of a distributed ray leaves to the composition when non-finite samples hide
/// a depth crossing test at its boundaries (filled only for volumes with non-finite voxels).
struct PieceBoundary
{
  /// The test from the sample in front of this piece (owned by a piece in front) to this
  /// piece's first finite sample was not made: the first sample this piece owns, or the one in
  /// front of it, is non-finite. FirstT, FirstV: that first finite sample (or the exit face,
  /// when this piece owns the ray's last sample and has no finite one).
  bool HasFirst = false;
  double FirstT = 0.0;
  float FirstV = 0.0f;
  /// The test from this piece's last finite sample (LastT, LastV; the entry face counts) to the
  /// next finite one was not made: the sample after its last owned one is non-finite.
  bool HasLast = false;
  double LastT = 0.0;
  float LastV = 0.0f;
};

/// The refinement of a depth crossing between ta and tb (fa, fb = value - iso of opposite signs,
/// or fa zero): Illinois regula falsi on the field, at most 8 steps. A state machine, so that
/// the serial ray and rank 0 of a distributed run (which gets each value from the rank that owns
/// the point) make the same steps: while !Done(), evaluate the field at Point() and Give() it.
class CrossingRefinement
{
public:
  CrossingRefinement(double iso, double ta, double fa, double tb, double fb);
  bool Done() const { return this->Finished; }
  double Point() const { return this->T; }
  /// `ok` false: the field could not be sampled there (no finite corner); this ends it.
  void Give(bool ok, float value);
  double Result() const { return this->T; }

private:
  void Propose();
  double Iso, Ta, Fa, Tb, Fb, T;
  int Side = 0;
  int Step = 0;
  bool Finished = false;
};

class RayIntegrator
{
public:
  /// Intersects a world ray with the grid's bounding box; returns the parameter range, clipped
  /// to t >= 0. Rays parallel to a face that lie on it count as inside (grazing rays).
  static bool IntersectGrid(const GridGeometry& grid, const Ray& ray, double& t0, double& t1);

  /// Integrates the part of the ray that the caller owns, [own0, own1), of the whole segment
  /// [t0, t1]. `out` must be Reset() first; its Distortion is left for the caller.
  /// `boundary` (optional, distributed runs) gets what the composition needs to test crossings
  /// across non-finite runs at this piece's boundaries; left empty unless the grid has
  /// non-finite voxels and depth is computed. The volume is read in its own scalar type T
  /// (instantiated for PROXYIMAGES_FOR_EACH_SCALAR_TYPE).
  template <typename T>
  static void Integrate(const VolumeSampler<T>& grid, const Ray& ray, double t0, double t1, double own0,
    double own1, const IntegrationSettings& settings, PixelProxy& out, RayStatistics* stats,
    PieceBoundary* boundary = nullptr);

  /// The field at ray parameter t, computed as Integrate computes its samples; false when the
  /// point has no finite corner.
  template <typename T>
  static bool FieldAt(const VolumeSampler<T>& grid, const Ray& ray, double t, float& value);
};

} // namespace proxyimages

#endif
