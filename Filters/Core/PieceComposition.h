/**
 * @brief   Scale-out of proxy generation: which piece of a distributed volume owns which part of
 *          a ray, and the exact composition of the pieces' partial proxy images. Plain C++, no
 *          VTK (the MPI exchange lives in the generator, see Documentation/scale-out.md).
 *
 * Ownership. Each piece owns a box of cells in the global index space of the whole volume,
 * half open, [Lo, Hi) on each axis; a box face on the whole volume's boundary is open to
 * infinity, so the boxes of a partition cover the closed volume, and every sample position of a
 * ray (RayIntegrator.h) belongs to exactly one piece. The part of a ray a piece owns is the
 * convex interval [own0, own1) of the ray inside its box. Boundaries between neighbouring
 * pieces are computed from the same plane on every rank (same o, d, same formula), so the
 * intervals of neighbours meet exactly.
 *
 * Composition. Every rank sends, for the pixels its box touches, the entry parameter of the ray
 * into its box and its partial proxy (float32). Per pixel the pieces are sorted by entry (ties by
 * rank) and composed front to back with CompositeBehind (ProxyCompositing.h).
 *
 * Non-finite runs across piece boundaries. A piece also sends, for the pixels where it left a
 * crossing test to the composition (RayIntegrator.h, PieceBoundary), its last finite sample
 * before a non-finite look-ahead and/or its first finite sample after a non-finite start. In
 * front-to-back order, a pending "last" is paired with the next piece's "first", exactly the
 * pair of finite samples the serial ray tests; a sign change for a layer still without depth is
 * returned as a BoundaryCrossing to refine (CrossingRefinement, with field values from the ranks
 * that own the points), and it takes that layer's depth.
 */
#ifndef PieceComposition_h
#define PieceComposition_h

#include "DepthSegments.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace proxyimages
{

/// Cells [Lo, Hi) on each axis, global index space (extent indices). Empty if Hi <= Lo anywhere.
struct CellBox
{
  int Lo[3] = { 0, 0, 0 };
  int Hi[3] = { 0, 0, 0 };

  bool IsEmpty() const;
  long long Volume() const; ///< number of cells, 0 when empty
  bool Overlaps(const CellBox& o) const;
  bool Contains(const CellBox& o) const;
  /// The box of cells of a point extent [e0, e1] per axis (cells e0 .. e1 - 1).
  static CellBox FromPointExtent(const int extent[6]);
};

/// Decides the boxes the pieces own. `nonGhost[r]` is the box of rank r's cells that are not
/// ghosts (its whole piece when it has no ghost array), `full[r]` the box of all its cells, and
/// `whole` the whole volume. If the non-ghost boxes are disjoint and cover `whole`, they are
/// used; otherwise the full boxes are taken rank by rank, a box that overlaps one taken before
/// is dropped (a source that gives every rank the whole volume, or data only on some ranks), and
/// they must cover `whole`. Returns false with a reason when no partition is found.
bool ResolveOwnership(const std::vector<CellBox>& nonGhost, const std::vector<CellBox>& full,
  const CellBox& whole, std::vector<CellBox>& owned, std::string* why);

/// The sample distance a traversal uses: `requested` when positive, else half the smallest
/// spacing. Every rank and every pipeline pass must agree on it (ghost levels depend on it).
double EffectiveSampleDistance(double requested, const double spacing[3]);

/// Ghost layers a piece needs so that the sample after its last owned one, and the trilinear
/// stencils of both, lie in its data: ceil(ds / smallest spacing), at least 1.
int GhostLevelsForSampling(double sampleDistance, double minSpacing);

/// True when the full box of a piece holds its owned box grown by `ghost` cells (clamped to the
/// whole volume).
bool HasGhostLayers(const CellBox& owned, const CellBox& full, const CellBox& whole, int ghost);

/// The part [own0, own1) of the ray o + t d (index space of the whole volume, index 0 = the
/// whole extent's minimum) inside the half-open `box` (global extent indices), whose faces on
/// `whole`'s boundary are open to infinity. Returns false when the ray misses the box.
bool OwnedInterval(const glm::dvec3& o, const glm::dvec3& d, const CellBox& box,
  const CellBox& whole, double& own0, double& own1);

/// Which proxies a partial image carries, in this order per pixel: Depth (IsoValues), Distortion
/// (IsoValues, when Distortion), Attenuation (Intervals), Opacity (when Opacity), Reference (4,
/// when Reference).
struct ProxyLayout
{
  int IsoValues = 0;
  bool Distortion = false;
  int Intervals = 0;
  bool Opacity = false;
  bool Reference = false;
  /// Depth segments (Mode Off: none): not among the Components; each listed pixel carries its
  /// run list (PartialProxyImage::SegmentCounts, SegmentRuns).
  SegmentSettings Segments;

  int Components() const
  {
    return IsoValues * (Distortion ? 2 : 1) + Intervals + (Opacity ? 1 : 0) + (Reference ? 4 : 0);
  }
};

/// A piece's crossing tests left to the composition for one of its listed pixels (32 bytes on
/// the wire, in this layout).
struct BoundaryRecord
{
  enum : std::int32_t
  {
    First = 1, ///< FirstT, FirstV are valid (PieceBoundary::HasFirst)
    Last = 2   ///< LastT, LastV are valid (PieceBoundary::HasLast)
  };
  std::int32_t Index = 0; ///< into the piece's Pixels
  std::int32_t Flags = 0;
  float FirstV = 0.0f;
  float LastV = 0.0f;
  double FirstT = 0.0;
  double LastT = 0.0;
};

/// The partial proxies of one piece, for the pixels it touches.
struct PartialProxyImage
{
  std::vector<std::int32_t> Pixels; ///< pixel ids (j * W + i), increasing
  std::vector<double> Entry;        ///< ray parameter where the pixel's ray enters the piece
  std::vector<float> Values;        ///< Components() floats per listed pixel (ProxyLayout order)
  std::vector<BoundaryRecord> Boundaries; ///< increasing Index; only for pixels that need one
  /// Depth segments (layout.Segments enabled): the number of runs of each listed pixel, and
  /// the runs of all listed pixels in order, front to back (unreduced: DepthSegments.h).
  std::vector<std::int32_t> SegmentCounts;
  std::vector<DepthSegment> SegmentRuns;

  /// Bytes: a header (magic, pixels, components, records), then the pixel ids, entries, values
  /// and boundary records; with depth segments, then the run counts (int32 per pixel) and the
  /// runs (56 bytes each).
  void Serialize(const ProxyLayout& layout, std::vector<char>& bytes) const;
  /// Reads what Serialize wrote; false (with a reason) on a malformed or mismatched buffer.
  bool Deserialize(const ProxyLayout& layout, const char* bytes, std::size_t n,
    std::size_t numberOfPixels, std::string* why);
};

/// Output arrays of a composed proxy image (any may be null when the layout lacks it).
struct ProxyImageBuffers
{
  float* Depth = nullptr;       ///< IsoValues per pixel
  float* Distortion = nullptr;  ///< IsoValues per pixel
  float* Attenuation = nullptr; ///< Intervals per pixel
  float* Opacity = nullptr;
  float* Reference = nullptr; ///< 4 per pixel, clamped to [0, 1]
  /// Depth segments (WriteSegmentSlots): 4S, 2S and 1 per pixel, S = MaximumSegments.
  float* SegmentColor = nullptr;
  float* SegmentDepth = nullptr;
  float* SegmentCount = nullptr;
  /// A distributed piece's unreduced run lists, one per pixel (null: not distributed).
  SegmentRunLists* PieceRuns = nullptr;
};

/// A depth crossing between the finite samples of two pieces (a non-finite run between them),
/// found by the composition; refine it with CrossingRefinement(iso, Ta, Fa, Tb, Fb).
struct BoundaryCrossing
{
  std::int32_t Pixel = 0;
  int Layer = 0;
  double Ta = 0.0, Fa = 0.0, Tb = 0.0, Fb = 0.0;
};

/// Composes the pieces' partial images front to back, per pixel ordered by entry (ties by piece
/// index), into `out` (numberOfPixels pixels). Depth segments: the pieces' run lists are joined
/// in the same order (AppendRuns) and reduced (ReduceRuns), as the serial ray reduces its own. Pixels no piece touches get the background
/// (depth and distortion -1, zeros).
/// `multiPiece` (optional) counts pixels with more than one piece, `reordered` those whose
/// front-to-back order is not the piece index order.
/// `crossings` (optional, with `isoValues`): the crossings across non-finite runs between
/// pieces (from the pieces' BoundaryRecords); the layer's depth in `out` is then Ta (and its
/// distortion -1) until the caller writes the refined crossing.
void ComposePartialImages(const std::vector<PartialProxyImage>& pieces, const ProxyLayout& layout,
  std::size_t numberOfPixels, const ProxyImageBuffers& out, std::size_t* multiPiece = nullptr,
  std::size_t* reordered = nullptr, const std::vector<double>* isoValues = nullptr,
  std::vector<BoundaryCrossing>* crossings = nullptr);

} // namespace proxyimages

#endif
