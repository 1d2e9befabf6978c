/**
 * @brief   Depth-resolved proxies: per pixel, up to S segments along the ray, each with its
 *          premultiplied RGBA composited alone and its depth extent. Plain C++, no VTK.
 *
 * Runs. The integrator (RayIntegrator.h) hands every contributing sample (alpha > 0) to a
 * SegmentAccumulator: its alpha, premultiplied colour (alpha * rgb), the ray extent
 * [tNear, tFar] it stands for and its interval index. A sample joins the last run when it is
 * adjacent to it (tNear <= Far + 1e-6 ds: no skipped, transparent or non-finite sample between)
 * and has the same key; otherwise it starts a new run. The key is
 * - Interval Runs: the intensity interval (IntervalBinning::Bin), so a run is a maximal run of
 *   consecutive contributing samples in one interval;
 * - Equal Opacity: the block of the ray's sample grid, floor(tMid / (SamplesPerBlock ds)), a grid
 *   fixed to the ray (so runs do not depend on how the ray is split into pieces).
 * Joining composites exactly, front to back: C += (1 - A) c, A += (1 - A) a; Far = max(Far, tFar).
 *
 * Hidden matter. A run whose front transmittance (the product of 1 - A over the runs in front)
 * is below Termination (the integrator's TerminationTransmittance, 1e-6) is dropped: it adds
 * less than 1e-6 to the pixel. The accumulator stops (Finished) at the first run it would
 * drop, so the integrator may end the ray there; a run that started in front of that point is
 * kept whole.
 *
 * Reduction to S (ReduceRuns), on the whole ray's list (serial: at the end of the ray;
 * distributed: on rank 0, after the pieces' lists are joined in ray order, AppendRuns), so the
 * result does not depend on the split:
 * - Interval Runs: while more than S runs remain, the adjacent pair (i, i+1) with the smallest
 *   cost T_i (1 - (1 - A_i)(1 - A_{i+1})) (Far_{i+1} - Near_i) is merged (T_i: transmittance in
 *   front of run i; so the cost is the pixel's visible opacity of the merged pair times the depth
 *   it smears over; ties: the front pair);
 * - Equal Opacity: with O the pixel's total opacity and Tb_k the transmittance in front of run k,
 *   run k goes to segment min(S - 1, floor(S (1 - Tb_k) / O)): each segment holds the runs whose
 *   accumulated opacity in front lies in [s O / S, (s + 1) O / S), so each carries about O / S of
 *   the pixel's opacity (at the granularity of one block of SamplesPerBlock samples).
 * Merging is exact (front-to-back over; the depth extent is the union), so compositing a
 * pixel's segments in order gives the composited runs: Reference, up to the dropped < 1e-6.
 */
#ifndef DepthSegments_h
#define DepthSegments_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace proxyimages
{

/// The generator's DepthSegments values (names: contract's DepthSegmentNames).
enum class DepthSegmentMode : int
{
  Off = 0,
  IntervalRuns = 1,
  EqualOpacity = 2
};

/// One run or segment (56 bytes; also the wire record of distributed runs).
struct DepthSegment
{
  double Color[4] = { 0.0, 0.0, 0.0, 0.0 }; ///< premultiplied RGBA, composited alone
  double Near = 0.0;                        ///< ray parameter (Depth's measure)
  double Far = 0.0;
  std::int64_t Key = 0; ///< interval (Interval Runs) or block of the ray (Equal Opacity)
};
static_assert(sizeof(DepthSegment) == 56, "DepthSegment is 56 bytes on the wire");

struct SegmentSettings
{
  DepthSegmentMode Mode = DepthSegmentMode::Off;
  int MaximumSegments = 16;
  double SampleDistance = 0.5;
  /// Runs behind a transmittance below this are dropped.
  double Termination = 1e-6;
  /// Equal Opacity: samples per block of the ray's grid (the granularity of its cuts).
  static constexpr int SamplesPerBlock = 4;
  /// Samples of opacity at or below this do not make or extend a run. A pre-integrated segment
  /// that only touches the edge of the map's visible range gets an opacity of rounding size,
  /// and whether it is 0 or 1e-15 depends on how the volume is split into pieces (the index
  /// arithmetic of a piece's sampler differs in the last bits): without this floor a run could
  /// start half a sample earlier on one split than on another. Such samples add at most this
  /// much each to the pixel, far below the segments' float32 storage.
  static constexpr double NegligibleAlpha = 1e-9;

  bool Enabled() const { return this->Mode != DepthSegmentMode::Off; }
};

/// Per-pixel run lists of a distributed piece, before the composition.
using SegmentRunLists = std::vector<std::vector<DepthSegment>>;

/// Builds the runs of one ray (or of the part of it that a piece owns) from its samples.
class SegmentAccumulator
{
public:
  void Configure(const SegmentSettings& settings);
  /// Empties the run list for a new ray.
  void Reset();
  /// One contributing sample: opacity alpha in (0, 1], premultiplied colour rgb = alpha * colour,
  /// the ray extent [tNear, tFar] it stands for, its interval index.
  void Add(double alpha, const double rgb[3], double tNear, double tFar, int interval);
  /// True once a run was refused because the transmittance in front fell below Termination:
  /// every later sample is refused too.
  bool Finished() const { return this->Done; }
  const std::vector<DepthSegment>& Runs() const { return this->List; }
  std::vector<DepthSegment>& Runs() { return this->List; }

private:
  SegmentSettings Settings;
  double Tolerance = 0.0;
  double BlockLength = 1.0;
  std::vector<DepthSegment> List;
  double ClosedTransmittance = 1.0; ///< product of 1 - A over the runs before the last
  bool Done = false;
};

/// Composites `back` behind `front` in place (exact over), the extent becomes their union.
void MergeBehind(DepthSegment& front, const DepthSegment& back);

/// Appends the runs `back[0..n)` of the part of the ray behind `runs`, joining the first with
/// the last of `runs` when they are one run (adjacent, same key), as the serial ray would.
void AppendRuns(std::vector<DepthSegment>& runs, const DepthSegment* back, std::size_t n,
  const SegmentSettings& settings);

/// Drops hidden runs and reduces the list to at most MaximumSegments segments (see above).
void ReduceRuns(std::vector<DepthSegment>& runs, const SegmentSettings& settings);

/// Front-to-back composite of segments: premultiplied RGBA.
void CompositeSegments(const DepthSegment* segments, std::size_t n, double rgba[4]);

/// Writes one pixel's segments (at most S) into its slots: colour 4S floats (clamped to
/// [0, 1]), depth 2S floats (near, far), count 1 float; unused slots 0 and -1. Any pointer may
/// be null.
void WriteSegmentSlots(const std::vector<DepthSegment>& segments, int S, float* color,
  float* depth, float* count);

} // namespace proxyimages

#endif
