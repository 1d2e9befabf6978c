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
/// Adds the ray segment of length `length` whose scalar runs linearly from va to vb
/// (pre-integration, TransferTables.h) to attenuation and reference, and lowers the
/// transmittance T. The segment's colour is the tau-weighted mean colour over [va, vb] (the
/// attenuation inside the segment is neglected for the colour only); its opacity is exact for
/// the tabulated maps. Attenuation is split over the intervals the run crosses
/// (IntervalBinning::SplitRun), each part attenuated by the parts in front of it, so the parts
/// add up to the segment's opacity; per-sample binning gives it all to the interval of the
/// segment's mean value.
/// The tau integral of the last far point: the next segment starts there (same value).
struct TauCache
{
  double V = std::numeric_limits<double>::quiet_NaN();
  double I = 0.0;
};

/// The depth segments (DepthSegments.h) get every contributing segment, [ta, ta + length],
/// also behind saturation while their open run lasts (T = 0 there adds nothing else).
inline void AccumulateSegment(const IntegrationSettings& s, double va, double vb, double ta,
  double length, double& T, double* att, PixelProxy& out, TauCache& cache)
{
  const bool segments = out.Segments && !out.Segments->Finished();
  if (!(length > 0.0) || !(T > 0.0 || segments))
  {
    return;
  }
  const TransferTables& tables = *s.Tables;
  const double scale = length / tables.GetUnitDistance();
  const double dv = vb - va;
  // Runs this short are constant to the tables (cancellation would cost more than it gains).
  const bool constant = !(std::fabs(dv) > 1e-7 * (tables.Hi() - tables.Lo()));
  const double vm = constant ? 0.5 * (va + vb) : 0.0;
  double rgb[3];
  double depth, alpha, ia = 0.0, di = 0.0;
  if (constant)
  {
    depth = scale * tables.Tau(vm);
    alpha = tables.Opacity(vm) >= 1.0 ? 1.0 : -std::expm1(-depth);
    if (!(alpha > 0.0))
    {
      return;
    }
    float c[3];
    tables.Color(vm, c);
    rgb[0] = c[0];
    rgb[1] = c[1];
    rgb[2] = c[2];
  }
  else
  {
    ia = va == cache.V ? cache.I : tables.TauIntegral(va);
    const double ib = tables.TauIntegral(vb);
    cache.V = vb;
    cache.I = ib;
    di = ib - ia;
    if (!(di > 0.0) && !(di < 0.0))
    {
      return; // a transparent run
    }
    depth = scale * di / dv;
    alpha = -std::expm1(-depth);
    if (!(alpha > 0.0))
    {
      return;
    }
    double ca[3], cb[3];
    tables.ColorTauIntegral(va, ca);
    tables.ColorTauIntegral(vb, cb);
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = std::min(1.0, std::max(0.0, (cb[c] - ca[c]) / di));
    }
  }
  if (segments)
  {
    const double premultiplied[3] = { alpha * rgb[0], alpha * rgb[1], alpha * rgb[2] };
    out.Segments->Add(
      alpha, premultiplied, ta, ta + length, s.Binning->Bin(constant ? vm : 0.5 * (va + vb)));
  }
  if (!(T > 0.0))
  {
    return;
  }
  const double w = T * alpha;
  if (s.ComputeAttenuation)
  {
    if (constant)
    {
      att[s.Binning->Bin(vm)] += w;
    }
    else if (!s.PreIntegratedBinning)
    {
      att[s.Binning->Bin(0.5 * (va + vb))] += w;
    }
    else
    {
      double tp = T, i0 = ia;
      s.Binning->SplitRun(va, vb, [&](int k, double, double x1) {
        const double i1 = x1 == vb ? ia + di : tables.TauIntegral(x1);
        const double a = -std::expm1(-scale * (i1 - i0) / dv);
        att[k] += tp * a;
        tp *= 1.0 - a;
        i0 = i1;
      });
    }
  }
  if (s.ComputeReference)
  {
    out.Reference[0] += w * rgb[0];
    out.Reference[1] += w * rgb[1];
    out.Reference[2] += w * rgb[2];
    out.Reference[3] += w;
  }
  T = alpha >= 1.0 ? 0.0 : T * (1.0 - alpha);
  if (T < 1e-300)
  {
    T = 0.0; // saturated: no underflow into denormals
  }
}

/// The segment between two sample points of a ray (at parameters ta < tb), either of which may
/// be non-finite: two finite ends make a linear run; with one, the half next to it is constant
/// at its value; with none, it adds nothing.
inline void AccumulateBetween(const IntegrationSettings& s, double ta, bool fa, double va,
  double tb, bool fb, double vb, double& T, double* att, PixelProxy& out, TauCache& cache)
{
  if (fa && fb)
  {
    AccumulateSegment(s, va, vb, ta, tb - ta, T, att, out, cache);
  }
  else if (fa || fb)
  {
    const double v = fa ? va : vb;
    const double half = 0.5 * (tb - ta);
    AccumulateSegment(s, v, v, fa ? ta : ta + half, half, T, att, out, cache);
  }
}

/// The ray's crossings of the interior voxel planes of a grid (index space o + t d), in order.
class VoxelPlanes
{
public:
  VoxelPlanes(const GridGeometry& grid, const Ray& ray)
  {
    this->O = grid.WorldToIndex * (ray.Origin - grid.Origin);
    this->D = grid.WorldToIndex * ray.Direction;
    for (int a = 0; a < 3; ++a)
    {
      this->Last[a] = grid.Dims[a] - 2;
      this->Step[a] = std::fabs(this->D[a]) < 1e-15 ? 0 : (this->D[a] > 0.0 ? 1 : -1);
    }
  }
  /// Starts with the first crossing after t (at or after t when `inclusive`).
  void Reset(double t, bool inclusive)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (this->Step[a] == 0)
      {
        this->T[a] = std::numeric_limits<double>::infinity();
        continue;
      }
      const double x = this->O[a] + t * this->D[a];
      this->I[a] = static_cast<long long>(this->Step[a] > 0 ? std::floor(x) : std::ceil(x));
      this->I[a] -= this->Step[a];
      this->Set(a);
      while (this->T[a] < t || (!inclusive && this->T[a] == t))
      {
        this->I[a] += this->Step[a];
        this->Set(a);
      }
    }
  }
  /// No crossings (colour not computed).
  void Disable()
  {
    for (int a = 0; a < 3; ++a)
    {
      this->T[a] = std::numeric_limits<double>::infinity();
    }
  }
  double Next() const { return std::min(this->T[0], std::min(this->T[1], this->T[2])); }
  /// Moves past the crossing t = Next() (every axis crossed there).
  void Advance(double t)
  {
    for (int a = 0; a < 3; ++a)
    {
      while (this->T[a] <= t)
      {
        this->I[a] += this->Step[a];
        this->Set(a);
      }
    }
  }

private:
  /// The crossing of plane I[a], as OwnedInterval computes a piece's boundary (so that a plane
  /// where two pieces meet is the same number); infinite outside the interior planes.
  void Set(int a)
  {
    this->T[a] = this->I[a] < 1 || this->I[a] > this->Last[a]
      ? (this->Step[a] * (this->I[a] - 1) < 0 ? -std::numeric_limits<double>::infinity()
                                               : std::numeric_limits<double>::infinity())
      : (static_cast<double>(this->I[a]) - this->O[a]) / this->D[a];
  }
  glm::dvec3 O, D;
  long long I[3] = { 0, 0, 0 };
  int Last[3] = { 0, 0, 0 }, Step[3] = { 0, 0, 0 };
  double T[3] = { 0.0, 0.0, 0.0 };
};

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

namespace
{
/// Depth layers: the crossings of the isovalues not found yet between (ta, va) and (tb, vb),
/// refined on the field; returns how many were found.
template <typename Scalar>
int FindCrossings(const VolumeSampler<Scalar>& grid, const glm::dvec3& o, const glm::dvec3& d,
  const IntegrationSettings& s, int nIso, double ta, double va, double tb, double vb,
  PixelProxy& out)
{
  int found = 0;
  for (int l = 0; l < nIso; ++l)
  {
    const double iso = s.IsoValues[l];
    const double fa = va - iso, fb = vb - iso;
    if (out.Depth[l] < 0.0 && (fa < 0.0) != (fb < 0.0))
    {
      out.Depth[l] = RefineCrossing(grid, o, d, iso, ta, fa, tb, fb);
      ++found;
    }
  }
  return found;
}

/// Colour and attenuation of one traversal: the segments between consecutive ray points (the
/// entry and exit faces, the samples, the voxel-plane crossings). A segment belongs to the piece
/// that owns its front point, and its far point may lie in the next piece (a ghost layer gives
/// its value). Depth segments record samples behind saturation too, up to the end of the run
/// that was open there (DepthSegments.h), so that the pieces of a distributed ray agree.
template <typename Scalar>
struct ColorWalk
{
  const VolumeSampler<Scalar>& Grid;
  const IntegrationSettings& S;
  const glm::dvec3 O, D;
  const double Own0, Own1;
  PixelProxy& Out;
  double T = 1.0;
  bool Open = false; ///< Prev* hold this piece's last point, the front of the open segment
  double PrevT = 0.0, PrevV = 0.0;
  bool PrevFinite = false;
  TauCache Cache;

  bool GoesOn() const { return this->T > 0.0 || (this->Out.Segments && !this->Out.Segments->Finished()); }
  /// Ends the open segment at point t (value v, `finite`), if colour still goes on.
  void Close(double t, bool finite, double v)
  {
    AccumulateBetween(this->S, this->PrevT, this->PrevFinite, this->PrevV, t, finite, v, this->T,
      this->Out.Attenuation.data(), this->Out, this->Cache);
  }
  void OpenAt(double t, bool finite, double v)
  {
    this->Open = true;
    this->PrevT = t;
    this->PrevV = v;
    this->PrevFinite = finite;
  }
  /// The voxel-plane crossings before `until`: each one closes the open segment and, when
  /// owned, opens the next; the first one this piece does not own ends its colour.
  void CrossPlanes(VoxelPlanes& planes, double until)
  {
    for (double q = planes.Next(); q < until; q = planes.Next())
    {
      planes.Advance(q);
      const bool qOwned = q >= this->Own0 && q < this->Own1;
      const bool close = this->Open && this->GoesOn();
      if (!close && !qOwned)
      {
        this->Open = false;
        continue;
      }
      float vq;
      const bool fq = ValueAt(this->Grid, this->O, this->D, q, vq);
      if (close)
      {
        this->Close(q, fq, vq);
      }
      this->OpenAt(q, fq, vq);
      this->Open = qOwned;
    }
  }
};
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
  ColorWalk<Scalar> color{ grid, s, o, d, own0, own1, out };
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
    remainingIso -= FindCrossings(grid, o, d, s, nIso, prevT, prevV, tb, vb, out);
  };
  bool terminated = false;
  if ((remainingIso > 0 || needColor) && own0 <= t0)
  {
    float v0;
    const bool f0 = ValueAt(grid, o, d, t0, v0);
    if (f0 && remainingIso > 0)
    {
      havePrev = true;
      prevT = t0;
      prevV = v0;
    }
    color.OpenAt(t0, f0, v0);
    color.Open = needColor;
  }
  VoxelPlanes planes(s.Planes ? *s.Planes : static_cast<const GridGeometry&>(grid), ray);
  if (needColor)
  {
    planes.Reset(std::max(t0, own0), own0 > t0);
  }
  else
  {
    planes.Disable();
  }
  auto crossPlanes = [&](double until) {
    if (needColor)
    {
      color.CrossPlanes(planes, until);
    }
  };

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
    crossPlanes(tm);
    const bool closeSegment = color.Open && color.GoesOn();
    if (!owned && !closeSegment && (remainingIso == 0 || !havePrev))
    {
      leftToNext = true;
      break;
    }
    float v;
    const bool finite = ValueAt(grid, o, d, tm, v);
    if (closeSegment)
    {
      color.Close(tm, finite, v);
    }
    if (needColor && owned)
    {
      color.OpenAt(tm, finite, v);
    }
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

    if (remainingIso == 0 && (!needColor || color.T < s.TerminationTransmittance) &&
      !(out.Segments && !out.Segments->Finished()))
    {
      terminated = true;
      break;
    }
    // Empty space (MacroCellGrid.h): jump over samples that would add nothing and cross no
    // isovalue still to find. The last sample of the run is taken as usual, so the proxies are
    // identical; the jumped samples still count in Samples.
    if (s.EmptySpace && n + 2 < nEnd && tm >= noRunBefore)
    {
      const long long from = n;
      n = JumpEmptySpace(s, o, d, n, nEnd, tm, own1, nIso, needColor && color.GoesOn(), out,
        noRunBefore, samples, emptySkipped);
      if (n != from && needColor)
      {
        planes.Reset((n + 0.5) * ds, false); // the planes inside the run add nothing
      }
    }
  }
  if (needColor && !leftToNext && !terminated && color.GoesOn())
  {
    crossPlanes(t1); // also where this piece owns planes behind the last sample
  }
  if (color.Open && !leftToNext && !terminated && color.GoesOn() && color.PrevT < t1)
  {
    // The exit segment, for the piece that owns the last sample.
    float v1;
    const bool f1 = ValueAt(grid, o, d, t1, v1);
    color.Close(t1, f1, v1);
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
  out.Opacity = needColor ? 1.0 - color.T : 0.0;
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
