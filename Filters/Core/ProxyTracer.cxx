#include "ProxyTracer.h"

#include <algorithm>
#include <atomic>
#include <limits>

namespace proxyimages
{

ProxyTracer::ProxyTracer(
  const ProxyCamera& camera, const GridGeometry& whole, const IntegrationSettings& settings)
  : Camera(camera)
  , Whole(whole)
  , Settings(settings)
{
  this->Layers = settings.ComputeDepth ? static_cast<int>(settings.IsoValues.size()) : 0;
}

void ProxyTracer::SetOutput(const ProxyImageBuffers& buffers, int intervals)
{
  this->Buffers = buffers;
  this->Intervals = intervals;
}

void ProxyTracer::SetPiece(
  const CellBox& mine, const CellBox& whole, double* entry, PieceBoundary* boundaries)
{
  this->Distributed = true;
  this->Mine = mine;
  this->WholeCells = whole;
  this->Entry = entry;
  this->Boundaries = boundaries;
}

bool ProxyTracer::Trace()
{
  this->Samples = 0;
  const int H = this->Camera.Spec().Height;
  const int chunks = std::min(H, MaximumChunks);
  std::atomic<long long> samples(0);
  const RowsFunction rows = [&](long long b, long long e) { samples += this->TraceRows(b, e); };
  for (int c = 0; c < chunks; ++c)
  {
    const long long r0 = static_cast<long long>(H) * c / chunks;
    const long long r1 = static_cast<long long>(H) * (c + 1) / chunks;
    if (this->ParallelFor)
    {
      this->ParallelFor(r0, r1, rows);
    }
    else
    {
      rows(r0, r1);
    }
    if (this->Progress)
    {
      this->Progress(static_cast<double>(c + 1) / chunks);
    }
    if (this->Abort && this->Abort())
    {
      this->Samples = samples;
      return false;
    }
  }
  this->Samples = samples;
  return true;
}

long long ProxyTracer::TraceRows(long long rowBegin, long long rowEnd)
{
  const int W = this->Camera.Spec().Width;
  const int L = this->Intervals;
  PixelProxy px;
  RayStatistics stats;
  SegmentAccumulator segments;
  segments.Configure(this->Segments);
  px.Segments = this->Segments.Enabled() ? &segments : nullptr;
  for (long long j = rowBegin; j < rowEnd; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      const long long id = j * W + i;
      px.Reset(L, this->Layers);
      segments.Reset();
      const glm::dvec2 q(i + 0.5, j + 0.5);
      const Ray ray = this->Camera.PixelRay(q.x, q.y);
      double t0, t1;
      if (RayIntegrator::IntersectGrid(this->Whole, ray, t0, t1))
      {
        double own0 = t0, own1 = std::numeric_limits<double>::infinity();
        bool mine = true;
        if (this->Distributed)
        {
          // The part [own0, own1) of the ray in the cells this piece owns.
          mine = this->IntegrateRay &&
            OwnedInterval(this->Whole.WorldToIndex * (ray.Origin - this->Whole.Origin),
              this->Whole.WorldToIndex * ray.Direction, this->Mine, this->WholeCells, own0,
              own1) &&
            own1 > t0 && own0 < t1;
          if (mine)
          {
            this->Entry[id] = std::max(own0, t0);
          }
        }
        if (mine && this->IntegrateRay)
        {
          this->IntegrateRay(ray, t0, t1, own0, own1, this->Settings, px, &stats,
            this->Boundaries ? &this->Boundaries[id] : nullptr);
        }
      }
      this->WritePixel(id, px, q, ray);
      if (px.Segments)
      {
        this->WriteSegments(id, segments);
      }
    }
  }
  return stats.Samples;
}

void ProxyTracer::WriteSegments(long long id, SegmentAccumulator& segments)
{
  const ProxyImageBuffers& out = this->Buffers;
  std::vector<DepthSegment>& runs = segments.Runs();
  if (this->Distributed)
  {
    // Unreduced: the reduction needs the whole ray's list (rank 0, ComposePartialImages).
    if (out.PieceRuns)
    {
      (*out.PieceRuns)[static_cast<std::size_t>(id)] = runs;
    }
    return;
  }
  ReduceRuns(runs, this->Segments);
  const long long S = this->Segments.MaximumSegments;
  WriteSegmentSlots(runs, this->Segments.MaximumSegments,
    out.SegmentColor ? out.SegmentColor + id * 4 * S : nullptr,
    out.SegmentDepth ? out.SegmentDepth + id * 2 * S : nullptr,
    out.SegmentCount ? out.SegmentCount + id : nullptr);
}

void ProxyTracer::WritePixel(long long id, const PixelProxy& px, const glm::dvec2& q, const Ray& ray)
{
  const int nIso = this->Layers;
  const int L = this->Intervals;
  const ProxyImageBuffers& out = this->Buffers;
  for (int l = 0; l < nIso; ++l)
  {
    const double t = px.Depth[l];
    out.Depth[id * nIso + l] = static_cast<float>(t);
    if (out.Distortion)
    {
      float d = -1.0f;
      if (t >= 0.0)
      {
        const double dist = this->Camera.Distortion(q, ray.Origin + t * ray.Direction);
        d = dist >= 0.0 ? static_cast<float>(dist) : -1.0f;
      }
      out.Distortion[id * nIso + l] = d;
    }
  }
  if (out.Attenuation)
  {
    for (int k = 0; k < L; ++k)
    {
      out.Attenuation[id * L + k] = static_cast<float>(px.Attenuation[k]);
    }
  }
  if (out.Opacity)
  {
    out.Opacity[id] = static_cast<float>(px.Opacity);
  }
  if (out.Reference)
  {
    for (int c = 0; c < 4; ++c)
    {
      out.Reference[id * 4 + c] = static_cast<float>(std::min(1.0, std::max(0.0, px.Reference[c])));
    }
  }
}

bool ProxyTracer::FieldAt(std::int32_t pixel, double t, float& value) const
{
  const int W = this->Camera.Spec().Width;
  return this->Field && this->Field(this->Camera.PixelRay((pixel % W) + 0.5, (pixel / W) + 0.5), t, value);
}

float ProxyTracer::HitDistortion(std::int32_t pixel, double t) const
{
  const int W = this->Camera.Spec().Width;
  const glm::dvec2 q((pixel % W) + 0.5, (pixel / W) + 0.5);
  const Ray ray = this->Camera.PixelRay(q.x, q.y);
  const double dist = this->Camera.Distortion(q, ray.Origin + t * ray.Direction);
  return dist >= 0.0 ? static_cast<float>(dist) : -1.0f;
}

} // namespace proxyimages
