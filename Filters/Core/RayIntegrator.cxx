#include "RayIntegrator.h"

#include "DepthSegments.h"
#include "MacroCellGrid.h"

#include <algorithm>
#include <limits>

namespace proxyimages
{

bool RayIntegrator::IntersectGrid(const GridGeometry& grid, const Ray& ray, double& t0, double& t1)
{
  const glm::dvec3 o = grid.WorldToIndex * (ray.Origin - grid.Origin);
  const glm::dvec3 d = grid.WorldToIndex * ray.Direction;
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const double bmax = grid.Dims[a] - 1;
    // Tolerance so that rays lying exactly on a face (grazing) are kept.
    const double eps = 1e-9 * std::max(1.0, bmax);
    if (std::fabs(d[a]) < 1e-15)
    {
      if (o[a] < -eps || o[a] > bmax + eps)
      {
        return false;
      }
      continue;
    }
    double ta = (0.0 - o[a]) / d[a];
    double tb = (bmax - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
  }
  if (!(hi > lo) || !std::isfinite(hi))
  {
    return false;
  }
  t0 = lo;
  t1 = hi;
  return true;
}

namespace
{
/// Value of the field at ray parameter t; false if it cannot be sampled.
template <typename T>
inline bool ValueAt(const VolumeSampler<T>& grid, const glm::dvec3& o, const glm::dvec3& d, double t,
  float& value)
{
  return grid.Sample(o + t * d, value);
}

/// Illinois regula falsi for value(t) = iso in [ta, tb], with fa, fb = value - iso of opposite
/// signs (or one of them zero).
template <typename T>
double RefineCrossing(const VolumeSampler<T>& grid, const glm::dvec3& o, const glm::dvec3& d,
  double iso, double ta, double fa, double tb, double fb)
{
  CrossingRefinement r(iso, ta, fa, tb, fb);
  while (!r.Done())
  {
    float v;
    const bool ok = ValueAt(grid, o, d, r.Point(), v);
    r.Give(ok, v);
  }
  return r.Result();
}
}

CrossingRefinement::CrossingRefinement(double iso, double ta, double fa, double tb, double fb)
  : Iso(iso)
  , Ta(ta)
  , Fa(fa)
  , Tb(tb)
  , Fb(fb)
  , T(ta)
{
  if (fa == 0.0)
  {
    this->Finished = true;
    return;
  }
  this->Propose();
}

void CrossingRefinement::Propose()
{
  const double denom = this->Fb - this->Fa;
  if (this->Step >= 8 || denom == 0.0)
  {
    this->Finished = true;
    return;
  }
  this->T = (this->Ta * this->Fb - this->Tb * this->Fa) / denom;
}

void CrossingRefinement::Give(bool ok, float v)
{
  if (this->Finished)
  {
    return;
  }
  if (!ok)
  {
    this->Finished = true;
    return;
  }
  const double ft = v - this->Iso;
  if (ft == 0.0 || std::fabs(this->Tb - this->Ta) < 1e-9)
  {
    this->Finished = true;
    return;
  }
  if ((ft < 0.0) == (this->Fb < 0.0))
  {
    this->Tb = this->T;
    this->Fb = ft;
    if (this->Side == -1)
    {
      this->Fa *= 0.5;
    }
    this->Side = -1;
  }
  else
  {
    this->Ta = this->T;
    this->Fa = ft;
    if (this->Side == 1)
    {
      this->Fb *= 0.5;
    }
    this->Side = 1;
  }
  ++this->Step;
  this->Propose();
}

template <typename T>
bool RayIntegrator::FieldAt(const VolumeSampler<T>& grid, const Ray& ray, double t, float& value)
{
  const glm::dvec3 o = grid.WorldToIndex * (ray.Origin - grid.Origin);
  const glm::dvec3 d = grid.WorldToIndex * ray.Direction;
  return ValueAt(grid, o, d, t, value);
}


namespace
{
/// Adds the sample (value v, cut [a, b]) to attenuation and reference (and the depth segments),
/// and lowers the transmittance T.
inline void AccumulateColor(const IntegrationSettings& s, float v, double a, double b, double& T,
  double* att, PixelProxy& out)
{
  const double length = b - a;
  const double ds = s.SampleDistance;
  const TransferTables& tables = *s.Tables;
  const double alpha =
    std::fabs(length - ds) <= 1e-9 * ds ? tables.AlphaFull(v) : tables.Alpha(v, length);
  if (alpha > 0.0)
  {
    const double w = T * alpha;
    if (s.ComputeAttenuation)
    {
      att[s.Binning->Bin(v)] += w;
    }
    if (s.ComputeReference || out.Segments)
    {
      float rgb[3];
      tables.Color(v, rgb);
      if (s.ComputeReference)
      {
        out.Reference[0] += w * rgb[0];
        out.Reference[1] += w * rgb[1];
        out.Reference[2] += w * rgb[2];
        out.Reference[3] += w;
      }
      if (out.Segments)
      {
        // Depth segments: one call per contributing sample (DepthSegments.h).
        const double premultiplied[3] = { alpha * rgb[0], alpha * rgb[1], alpha * rgb[2] };
        out.Segments->Add(alpha, premultiplied, a, b, s.Binning->Bin(v));
      }
    }
    T *= (1.0 - alpha);
    if (T < 1e-300)
    {
      T = 0.0; // saturated: no underflow into denormals
    }
  }
}

/// Empty space (MacroCellGrid.h): the sample index the loop goes on from after sample n at tm
/// (n itself when nothing is jumped); the jumped samples are added to `samples` and `jumped`.
inline long long JumpEmptySpace(const IntegrationSettings& s, const glm::dvec3& o,
  const glm::dvec3& d, long long n, long long nEnd, double tm, double own1, int nIso,
  bool colorMatters, const PixelProxy& out, double& noRunBefore, long long& samples,
  long long& jumped)
{
  const double ds = s.SampleDistance;
  double tExit;
  if (!s.EmptySpace->EmptyRunExit(
        o, d, tm, s.IsoValues.data(), out.Depth.data(), nIso, colorMatters, tExit))
  {
    noRunBefore = tExit; // the rest of this sample's cell is not empty
    return n;
  }
  const double last = std::min(
    std::floor(std::min(tExit, own1) / ds - 0.5 - 1e-3), static_cast<double>(nEnd - 2));
  const long long m = static_cast<long long>(last);
  if (m > n + 1)
  {
    samples += m - n - 1;
    jumped += m - n - 1;
    return m - 1;
  }
  return n;
}
}

template <typename Scalar>
void RayIntegrator::Integrate(const VolumeSampler<Scalar>& grid, const Ray& ray, double t0, double t1,
  double own0, double own1, const IntegrationSettings& s, PixelProxy& out, RayStatistics* stats,
  PieceBoundary* boundary)
{
  const double ds = s.SampleDistance;
  const glm::dvec3 o = grid.WorldToIndex * (ray.Origin - grid.Origin);
  const glm::dvec3 d = grid.WorldToIndex * ray.Direction;
  const int nIso = s.ComputeDepth ? static_cast<int>(s.IsoValues.size()) : 0;
  const bool needColor = s.ComputeAttenuation || s.ComputeReference || out.Segments;
  // Depth segments record samples behind saturation too, up to the end of the run that was
  // open there (DepthSegments.h), so that the pieces of a distributed ray agree with it.
  auto segmentsOpen = [&out]() { return out.Segments && !out.Segments->Finished(); };

  double T = 1.0;
  double* att = out.Attenuation.data();
  int remainingIso = nIso;
  bool havePrev = false;
  double prevT = 0.0, prevV = 0.0;
  long long samples = 0, skipped = 0, emptySkipped = 0;
  double noRunBefore = -std::numeric_limits<double>::infinity();
  bool leftToNext = false; // the samples behind belong to the piece behind
  // Distributed, non-finite voxels: crossings across non-finite runs at the piece's boundaries
  // are left to the composition (PieceBoundary). `leading`: the test into the first finite
  // sample is left to it (decided at the first owned sample).
  if (boundary)
  {
    *boundary = PieceBoundary();
  }
  const bool reportBoundary = boundary && grid.HasNonFinite && nIso > 0;
  bool firstOwnedSeen = false, leading = false;

  // Depth also looks at the field on the volume's entry and exit faces (when this call owns
  // them), so that a crossing within half a sample of a face is not missed (thin volumes).
  auto findCrossings = [&](double tb, double vb) {
    for (int l = 0; l < nIso; ++l)
    {
      if (out.Depth[l] >= 0.0)
      {
        continue;
      }
      const double iso = s.IsoValues[l];
      const double fa = prevV - iso;
      const double fb = vb - iso;
      if ((fa < 0.0) != (fb < 0.0))
      {
        out.Depth[l] = RefineCrossing(grid, o, d, iso, prevT, fa, tb, fb);
        --remainingIso;
      }
    }
  };
  if (remainingIso > 0 && own0 <= t0)
  {
    float v0;
    if (ValueAt(grid, o, d, t0, v0))
    {
      havePrev = true;
      prevT = t0;
      prevV = v0;
    }
  }

  const long long nBegin = static_cast<long long>(std::floor(std::max(t0, own0) / ds));
  const long long nEnd = static_cast<long long>(std::ceil(t1 / ds));
  for (long long n = nBegin; n < nEnd; ++n)
  {
    const double a = std::max(n * ds, t0);
    const double b = std::min((n + 1) * ds, t1);
    if (!(b > a))
    {
      continue;
    }
    const double tm = 0.5 * (a + b);
    if (tm < own0)
    {
      continue;
    }
    const bool owned = tm < own1;
    if (!owned && (remainingIso == 0 || !havePrev))
    {
      leftToNext = true;
      break;
    }
    float v;
    const bool finite = ValueAt(grid, o, d, tm, v);
    if (reportBoundary && owned && !firstOwnedSeen)
    {
      firstOwnedSeen = true;
      if (own0 > t0)
      {
        // The sample in front of this one (or the entry face when there is none) belongs to a
        // piece in front; unless both are finite, that piece has not tested this pair.
        const double pa = std::max((n - 1) * ds, t0), pb = std::min(n * ds, t1);
        float pv;
        leading = !finite || !ValueAt(grid, o, d, pb > pa ? 0.5 * (pa + pb) : t0, pv);
      }
    }
    if (!finite)
    {
      ++skipped;
      if (!owned)
      {
        if (reportBoundary && remainingIso > 0)
        {
          boundary->HasLast = true;
          boundary->LastT = prevT;
          boundary->LastV = static_cast<float>(prevV);
        }
        leftToNext = true;
        break;
      }
      continue;
    }
    if (leading && owned && !havePrev && !boundary->HasFirst)
    {
      boundary->HasFirst = true;
      boundary->FirstT = tm;
      boundary->FirstV = v;
    }
    // Depth layers: crossing between the previous sample and this one.
    if (remainingIso > 0 && havePrev)
    {
      findCrossings(tm, v);
    }
    if (!owned)
    {
      leftToNext = true;
      break; // this sample only closed a crossing of the piece in front
    }
    havePrev = true;
    prevT = tm;
    prevV = v;
    ++samples;

    if (needColor && (T > 0.0 || segmentsOpen()))
    {
      AccumulateColor(s, v, a, b, T, att, out);
    }
    if (remainingIso == 0 && (!needColor || T < s.TerminationTransmittance) && !segmentsOpen())
    {
      break;
    }
    // Empty space (MacroCellGrid.h): jump over samples that would add nothing and cross no
    // isovalue still to find. The last sample of the run is taken as usual, so the proxies are
    // identical; the jumped samples still count in Samples.
    if (s.EmptySpace && n + 2 < nEnd && tm >= noRunBefore)
    {
      n = JumpEmptySpace(s, o, d, n, nEnd, tm, own1, nIso, needColor && (T > 0.0 || segmentsOpen()), out,
        noRunBefore, samples, emptySkipped);
    }
  }
  if (remainingIso > 0 && havePrev && !leftToNext && prevT < t1)
  {
    // Between the last sample and the exit face, for the piece that owns the last sample.
    float v1;
    if (ValueAt(grid, o, d, t1, v1))
    {
      findCrossings(t1, v1);
    }
  }
  else if (leading && !havePrev && !leftToNext && firstOwnedSeen && remainingIso > 0)
  {
    // This piece owns the ray's last sample and has no finite one: the exit face is the first
    // finite value after the run (the serial ray tests it against the last finite sample).
    float v1;
    if (ValueAt(grid, o, d, t1, v1))
    {
      boundary->HasFirst = true;
      boundary->FirstT = t1;
      boundary->FirstV = v1;
    }
  }
  out.Opacity = needColor ? 1.0 - T : 0.0;
  if (stats)
  {
    stats->Samples += samples;
    stats->SkippedSamples += skipped;
    stats->EmptySpaceSamples += emptySkipped;
  }
}

#define PROXYIMAGES_INSTANTIATE_INTEGRATOR(T)                                                      \
  template void RayIntegrator::Integrate<T>(const VolumeSampler<T>&, const Ray&, double, double,    \
    double, double, const IntegrationSettings&, PixelProxy&, RayStatistics*, PieceBoundary*);      \
  template bool RayIntegrator::FieldAt<T>(const VolumeSampler<T>&, const Ray&, double, float&);
PROXYIMAGES_FOR_EACH_SCALAR_TYPE(PROXYIMAGES_INSTANTIATE_INTEGRATOR)
#undef PROXYIMAGES_INSTANTIATE_INTEGRATOR

} // namespace proxyimages
