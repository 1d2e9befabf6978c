/**
 * @class   ProxyTracer
 * @brief   Traces every pixel of a proxy image: one RayIntegrator traversal per pixel ray, the
 *          results written into the proxy buffers. Plain C++, no VTK.
 *
 * The image is traced in up to MaximumChunks chunks of rows. Inside a chunk the rows are handed
 * to the ParallelFor callback (the filter spreads them over threads; without one they run on the
 * calling thread); after each chunk the tracer calls the Progress callback with the fraction of
 * the image done and then the Abort callback, and stops when it returns true. Both run on the
 * calling thread, between chunks (VTK's UpdateProgress must be called from the filter's thread,
 * and a distributed run reduces the abort flag there, so every rank leaves after the same chunk).
 *
 * The volume is read in its own scalar type (SetVolume with a VolumeSampler<T>), so no float copy
 * of it is made. A distributed piece (SetPiece) traces only the part of each ray inside the cells
 * it owns, records where each ray enters them, and (with non-finite voxels) what the composition
 * needs at its boundaries (Documentation/scale-out.md).
 */
#ifndef ProxyTracer_h
#define ProxyTracer_h

#include "DepthSegments.h"
#include "PieceComposition.h"
#include "ProxyCamera.h"
#include "RayIntegrator.h"

#include <cstdint>
#include <functional>

namespace proxyimages
{

class ProxyTracer
{
public:
  static constexpr int MaximumChunks = 40;

  /// fraction: the part of the image traced so far, in (0, 1], 1 after the last chunk.
  using ProgressCallback = std::function<void(double fraction)>;
  /// true: stop after this chunk (Trace then returns false).
  using AbortCallback = std::function<bool()>;
  using RowsFunction = std::function<void(long long rowBegin, long long rowEnd)>;
  /// Runs rows(b, e) over sub-ranges that cover [begin, end), possibly on several threads.
  using ParallelForCallback =
    std::function<void(long long begin, long long end, const RowsFunction& rows)>;

  /// `whole`: the whole volume (rays are cut against it); `settings` must outlive the tracer.
  ProxyTracer(const ProxyCamera& camera, const GridGeometry& whole,
    const IntegrationSettings& settings);

  /// The proxy buffers (pixel-major, any may be null); `intervals`: attenuation components.
  void SetOutput(const ProxyImageBuffers& buffers, int intervals);

  /// The volume this process samples (the whole volume, or a distributed piece with its ghost
  /// layers). Without one (an empty piece) nothing is integrated.
  template <typename T>
  void SetVolume(const VolumeSampler<T>& volume)
  {
    this->IntegrateRay = [volume](const Ray& ray, double t0, double t1, double own0, double own1,
                           const IntegrationSettings& s, PixelProxy& px, RayStatistics* stats,
                           PieceBoundary* boundary) {
      RayIntegrator::Integrate(volume, ray, t0, t1, own0, own1, s, px, stats, boundary);
    };
    this->Field = [volume](const Ray& ray, double t, float& value) {
      return RayIntegrator::FieldAt(volume, ray, t, value);
    };
  }

  /// Distributed: this piece owns the cells `mine` of `whole`. `entry` (one per pixel) gets where
  /// each ray enters them (left as it is where it does not); `boundaries` (one per pixel, or
  /// null) what the composition needs at the piece's boundaries.
  void SetPiece(const CellBox& mine, const CellBox& whole, double* entry, PieceBoundary* boundaries);

  /// Depth segments (DepthSegments.h; Mode Off, the default: none). Serial: each ray's runs are
  /// reduced and written to the buffers' segment slots; distributed (SetPiece): the unreduced
  /// runs go to the buffers' PieceRuns, for the composition.
  void SetSegments(const SegmentSettings& segments) { this->Segments = segments; }

  void SetProgressCallback(ProgressCallback f) { this->Progress = std::move(f); }
  void SetAbortCallback(AbortCallback f) { this->Abort = std::move(f); }
  void SetParallelFor(ParallelForCallback f) { this->ParallelFor = std::move(f); }

  /// Traces the image. Returns false when the Abort callback stopped it (the buffers are then
  /// partly written).
  bool Trace();

  /// Samples taken by the last Trace (jumped empty-space samples included).
  long long GetNumberOfSamples() const { return this->Samples; }

  /// The field of this process's volume at parameter t of pixel `pixel`'s ray (pixel = j * width
  /// + i); false without a volume or where the point has no finite corner.
  bool FieldAt(std::int32_t pixel, double t, float& value) const;

  /// The distortion (eq. 2) of the hit at parameter t of pixel `pixel`'s ray, -1 when negative.
  float HitDistortion(std::int32_t pixel, double t) const;

private:
  long long TraceRows(long long rowBegin, long long rowEnd);
  void WritePixel(long long id, const PixelProxy& px, const glm::dvec2& q, const Ray& ray);
  void WriteSegments(long long id, SegmentAccumulator& segments);

  const ProxyCamera& Camera;
  const GridGeometry& Whole;
  const IntegrationSettings& Settings;
  ProxyImageBuffers Buffers;
  int Intervals = 0;
  int Layers = 0;
  bool Distributed = false;
  CellBox Mine, WholeCells;
  double* Entry = nullptr;
  PieceBoundary* Boundaries = nullptr;
  SegmentSettings Segments;
  std::function<void(const Ray&, double, double, double, double, const IntegrationSettings&,
    PixelProxy&, RayStatistics*, PieceBoundary*)>
    IntegrateRay;
  std::function<bool(const Ray&, double, float&)> Field;
  ProgressCallback Progress;
  AbortCallback Abort;
  ParallelForCallback ParallelFor;
  long long Samples = 0;
};

} // namespace proxyimages

#endif
