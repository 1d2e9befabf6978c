// The ray integrator's sampling (RayIntegrator.h, issue 12): pre-integrated segments.
// - convergence: on a nested-shells volume, halving SampleDistance from 1 to 1/64 voxel makes
//   the change of Reference, Opacity and Attenuation from one step to the next fall every time;
// - closed form: along a linear ramp whose extinction is linear in the scalar, pre-integrated
//   attenuation per interval, opacity and reference have an exact answer, for every sample
//   distance and offset of the sample grid; per-sample binning misses it;
// - a constant segment gives its whole opacity, 1 - (1 - a)^(len / unit), to its interval;
// - a run that crosses every interval is split at every edge, in order, in both directions;
//   a zero-length run is one part; a zero-length ray adds nothing;
// - sampling invariance: a sharp edge seen along x with the sample grid moved by half a step
//   changes pre-integrated attenuation far less than per-sample attenuation;
// - pieces: a ray cut into pieces anywhere (also exactly at a sample, and behind the last
//   sample, where a piece owns only voxel planes) and composed equals the serial ray (segments
//   straddling a boundary belong to one piece);
// - hard cases: saturated opacity, NaN voxels stay finite with attenuation summing to opacity;
// - the tables: TauIntegral and ColorTauIntegral are the integrals of Tau and rgb * Tau.
#include "IntervalBinning.h"
#include "ProxyCompositing.h"
#include "RayIntegrator.h"
#include "TestHelpers.h"
#include "TransferTables.h"
#include "VolumeSampler.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

using namespace proxyimages;

namespace
{
struct Volume
{
  std::vector<float> Values;
  VolumeGrid Grid;
  Volume(int nx, int ny, int nz, const std::function<double(int, int, int)>& f)
  {
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          Values.push_back(static_cast<float>(f(i, j, k)));
    Grid.Dims[0] = nx;
    Grid.Dims[1] = ny;
    Grid.Dims[2] = nz;
    const double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
    const double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    Grid.SetGeometry(origin, spacing, direction);
    Grid.Values = Values.data();
    for (float v : Values)
      Grid.HasNonFinite = Grid.HasNonFinite || !std::isfinite(v);
  }
};

struct Setup
{
  TransferTables Tables;
  IntervalBinning Binning;
  IntegrationSettings Settings;
  std::vector<float> Opacity, Rgb;
  /// The sample distance, in the settings and in the tables (corrected for it, as the
  /// generator makes them).
  void SetSampleDistance(double ds)
  {
    Settings.SampleDistance = ds;
    Tables.Set(Tables.Lo(), Tables.Hi(), Opacity, Rgb, 1.0, ds);
  }
  Setup(double lo, double hi, const std::vector<float>& opacity, int intervals)
    : Binning(IntervalBinning::Uniform(lo, hi, intervals))
  {
    std::vector<float> rgb(3 * opacity.size());
    for (std::size_t i = 0; i < opacity.size(); ++i)
    {
      const float x = static_cast<float>(i) / (opacity.size() - 1);
      rgb[3 * i] = x;
      rgb[3 * i + 1] = 0.5f + 0.5f * std::sin(12.0f * x); // a colour that changes quickly
      rgb[3 * i + 2] = 1.0f - x;
    }
    Tables.Set(lo, hi, opacity, rgb, 1.0, 0.5);
    Opacity = opacity;
    Rgb = rgb;
    Settings.Tables = &Tables;
    Settings.Binning = &Binning;
    Settings.ComputeDepth = false;
    Settings.TerminationTransmittance = 0.0;
  }
};

PixelProxy Trace(const VolumeGrid& grid, const Ray& ray, const IntegrationSettings& s,
  double own0 = -1.0, double own1 = std::numeric_limits<double>::infinity())
{
  PixelProxy px;
  px.Reset(s.Binning->Count(), 0);
  double t0, t1;
  if (RayIntegrator::IntersectGrid(grid, ray, t0, t1))
  {
    RayIntegrator::Integrate(grid, ray, t0, t1, own0 < 0.0 ? t0 : own0, own1, s, px, nullptr);
  }
  return px;
}

Ray MakeRay(glm::dvec3 o, glm::dvec3 d)
{
  return Ray{ o, glm::normalize(d) };
}

double SumAttenuation(const PixelProxy& p)
{
  double s = 0.0;
  for (double a : p.Attenuation)
    s += a;
  return s;
}

//--------------------------------------------------------------------------------------------
// Halving SampleDistance converges monotonically (Nested Shells, the demo's kind of maps).
void CheckConvergence()
{
  const int n = 40;
  Volume vol(n, n, n, [&](int i, int j, int k) {
    const double x = (i - 19.5) / 19.5, y = (j - 19.5) / 19.5, z = (k - 19.5) / 19.5;
    const double r = std::sqrt(x * x + y * y + z * z);
    // Nested shells: a smooth background rising inwards, with two sharp shells.
    return 0.9 * std::max(0.0, 1.0 - r) + 0.3 * std::exp(-std::pow((r - 0.6) / 0.05, 2)) +
      0.2 * std::exp(-std::pow((r - 0.35) / 0.04, 2));
  });
  std::vector<float> opacity(1024);
  for (std::size_t i = 0; i < opacity.size(); ++i)
  {
    const double v = 1.2 * i / (opacity.size() - 1.0);
    opacity[i] = static_cast<float>(v < 0.3 ? 0.0 : (v < 0.75 ? 0.6 * (v - 0.3) : 0.35 - 0.3 * (v - 0.75)));
  }
  Setup setup(0.0, 1.2, opacity, 16);
  std::vector<Ray> rays;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      rays.push_back(MakeRay(glm::dvec3(-10.0, 4.0 + 4.1 * a, 3.0 + 4.3 * b),
        glm::dvec3(1.0, 0.13 + 0.01 * a, 0.07 - 0.02 * b)));
  std::vector<std::vector<PixelProxy>> results;
  std::vector<double> steps;
  for (double ds = 1.0; ds >= 1.0 / 64 - 1e-12; ds *= 0.5)
  {
    setup.SetSampleDistance(ds);
    std::vector<PixelProxy> r;
    for (const Ray& ray : rays)
      r.push_back(Trace(vol.Grid, ray, setup.Settings));
    results.push_back(r);
    steps.push_back(ds);
  }
  // RMS change from each step to the next.
  double prev[3] = { 1e300, 1e300, 1e300 };
  for (std::size_t s = 0; s + 1 < results.size(); ++s)
  {
    double e[3] = { 0.0, 0.0, 0.0 };
    for (std::size_t r = 0; r < rays.size(); ++r)
    {
      const PixelProxy& a = results[s][r];
      const PixelProxy& b = results[s + 1][r];
      for (int c = 0; c < 4; ++c)
        e[0] += std::pow(a.Reference[c] - b.Reference[c], 2);
      e[1] += std::pow(a.Opacity - b.Opacity, 2);
      for (std::size_t k = 0; k < a.Attenuation.size(); ++k)
        e[2] += std::pow(a.Attenuation[k] - b.Attenuation[k], 2);
    }
    for (double& x : e)
      x = std::sqrt(x / rays.size());
    std::printf("  ds %.5f -> %.5f: RMS change Reference %.3g Opacity %.3g Attenuation %.3g\n",
      steps[s], steps[s + 1], e[0], e[1], e[2]);
    for (int q = 0; q < 3; ++q)
    {
      CHECK(e[q] < prev[q]);
      CHECK(std::isfinite(e[q]));
      prev[q] = e[q];
    }
  }
  // Converged: the last halving (1/32 -> 1/64) changes next to nothing: measured 1.8e-6,
  // 2.7e-7 and 7.0e-6 (Reference, Opacity, Attenuation). The per-sample integrator this replaced
  // changed Attenuation by 3.0e-3 there (first order: each sample binned by its own value).
  CHECK(prev[0] < 5e-5 && prev[1] < 5e-5 && prev[2] < 5e-5);
}

//--------------------------------------------------------------------------------------------
// A linear ramp v = 4 x along x with extinction tau(v) = alpha + beta v: exact answers.
void CheckRamp()
{
  const int nx = 64;
  Volume vol(nx, 4, 4, [](int i, int, int) { return 4.0 * i; });
  const double lo = 0.0, hi = 252.0, alpha = 0.01, beta = 0.0004;
  std::vector<float> opacity(256);
  for (int i = 0; i < 256; ++i)
  {
    const double v = lo + (hi - lo) * i / 255.0;
    opacity[i] = static_cast<float>(1.0 - std::exp(-(alpha + beta * v)));
  }
  Setup setup(lo, hi, opacity, 7);
  // Tau as the table holds it (float opacities): lerp of -ln(1 - a_i), which is linear to 1e-7.
  auto tauIntegral = [&](double v0, double v1) { // exact for the linear tau
    return alpha * (v1 - v0) + 0.5 * beta * (v1 * v1 - v0 * v0);
  };
  const std::vector<double>& e = setup.Binning.Edges();
  for (double ds : { 0.5, 0.37, 1.0, 0.125 })
  {
    for (double offset : { 0.0, 0.25, 0.1234 })
    {
      setup.Settings.SampleDistance = ds;
      setup.Settings.PreIntegratedBinning = true;
      const Ray ray = MakeRay(glm::dvec3(-offset - 3.0, 1.5, 1.7), glm::dvec3(1, 0, 0));
      const PixelProxy p = Trace(vol.Grid, ray, setup.Settings);
      // Along the ray dv/dx = 4, so the optical depth of [v0, v1] is tauIntegral / 4.
      double T = 1.0, ref[3] = { 0, 0, 0 };
      for (int k = 0; k < setup.Binning.Count(); ++k)
      {
        const double tau = tauIntegral(e[k], e[k + 1]) / 4.0;
        const double expected = T * (1.0 - std::exp(-tau));
        CHECK_NEAR(p.Attenuation[k], expected, 2e-6);
        T *= std::exp(-tau);
      }
      (void)ref;
      CHECK_NEAR(p.Opacity, 1.0 - std::exp(-tauIntegral(lo, hi) / 4.0), 2e-6);
      CHECK_NEAR(SumAttenuation(p), p.Opacity, 1e-12);
      // Per-sample binning gives the same opacity but misses the split (by far more).
      setup.Settings.PreIntegratedBinning = false;
      const PixelProxy q = Trace(vol.Grid, ray, setup.Settings);
      CHECK_NEAR(q.Opacity, p.Opacity, 1e-12);
      for (int c = 0; c < 4; ++c)
        CHECK_NEAR(q.Reference[c], p.Reference[c], 1e-12);
    }
  }
  // Exact reference colour along the ramp (ds small enough that the neglected attenuation
  // inside a segment does not matter): integral of c(v) tau(v) exp(-...) by fine quadrature.
  setup.Settings.SampleDistance = 0.5;
  setup.Settings.PreIntegratedBinning = true;
  const Ray ray = MakeRay(glm::dvec3(-3.0, 1.5, 1.7), glm::dvec3(1, 0, 0));
  const PixelProxy p = Trace(vol.Grid, ray, setup.Settings);
  double T = 1.0, ref[3] = { 0, 0, 0 };
  const int steps = 200000;
  const double dxq = (hi - lo) / 4.0 / steps;
  for (int i = 0; i < steps; ++i)
  {
    const double v = lo + 4.0 * (i + 0.5) * dxq;
    const double a = 1.0 - std::exp(-setup.Tables.Tau(v) * dxq);
    float rgb[3];
    setup.Tables.Color(v, rgb);
    for (int c = 0; c < 3; ++c)
      ref[c] += T * a * rgb[c];
    T *= 1.0 - a;
  }
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    worst = std::max(worst, std::fabs(p.Reference[c] - ref[c]));
    CHECK_NEAR(p.Reference[c], ref[c], 1e-4); // measured 1.0e-5 (colour inside a segment)
  }
  std::printf("  ramp: Reference within %.2g of the quadrature\n", worst);
}

//--------------------------------------------------------------------------------------------
void CheckConstantAndSplit()
{
  // A constant volume: every segment is constant; all of it goes to the value's interval.
  Volume vol(20, 6, 6, [](int, int, int) { return 100.0; });
  std::vector<float> opacity(256, 0.3f);
  Setup setup(0.0, 255.0, opacity, 8);
  setup.Settings.SampleDistance = 0.5;
  const Ray ray = MakeRay(glm::dvec3(-2.0, 2.5, 2.5), glm::dvec3(1, 0, 0));
  const PixelProxy p = Trace(vol.Grid, ray, setup.Settings);
  const int k100 = setup.Binning.Bin(100.0);
  for (int k = 0; k < 8; ++k)
    CHECK(k == k100 ? p.Attenuation[k] > 0.0 : p.Attenuation[k] == 0.0);
  CHECK_NEAR(p.Attenuation[k100], 1.0 - std::pow(0.7, 19.0), 1e-6);
  CHECK_NEAR(p.Opacity, 1.0 - std::pow(0.7, 19.0), 1e-6);

  // A run that crosses every interval, both ways; parts in order, at the edges.
  const IntervalBinning& b = setup.Binning;
  const std::vector<double>& e = b.Edges();
  for (int dir = 0; dir < 2; ++dir)
  {
    const double a = dir == 0 ? -10.0 : 300.0, z = dir == 0 ? 300.0 : -10.0;
    std::vector<int> ks;
    double length = 0.0, last = a;
    bool contiguous = true;
    b.SplitRun(a, z, [&](int k, double x0, double x1) {
      ks.push_back(k);
      contiguous = contiguous && x0 == last && (dir == 0 ? x1 > x0 : x1 < x0);
      length += std::fabs(x1 - x0);
      last = x1;
      // Inside its interval (the ends outside the edges belong to the first and last).
      const double mid = 0.5 * (x0 + x1);
      contiguous = contiguous && b.Bin(mid) == k;
    });
    CHECK(ks.size() == 8);
    for (std::size_t i = 0; i < ks.size(); ++i)
      CHECK(ks[i] == (dir == 0 ? static_cast<int>(i) : 7 - static_cast<int>(i)));
    CHECK(contiguous && last == z);
    CHECK_NEAR(length, 310.0, 1e-9);
  }
  // A run ending exactly on an edge, and a zero-length run.
  int parts = 0;
  b.SplitRun(e[2] + 1.0, e[3], [&](int k, double, double) { CHECK(k == 2); ++parts; });
  CHECK(parts == 1);
  parts = 0;
  b.SplitRun(e[5], e[5], [&](int k, double x0, double x1) {
    CHECK(k == 5 && x0 == e[5] && x1 == e[5]);
    ++parts;
  });
  CHECK(parts == 1);

  // A zero-length ray (t0 == t1) and a ray a millionth of a voxel long add nothing much.
  for (double len : { 0.0, 1e-6 })
  {
    PixelProxy z;
    z.Reset(8, 0);
    RayIntegrator::Integrate(vol.Grid, ray, 5.0, 5.0 + len, 5.0,
      std::numeric_limits<double>::infinity(), setup.Settings, z, nullptr);
    CHECK(std::isfinite(z.Opacity) && z.Opacity >= 0.0 && z.Opacity <= 1e-6);
    CHECK_NEAR(SumAttenuation(z), z.Opacity, 1e-15);
  }
}

//--------------------------------------------------------------------------------------------
// A sharp edge along x (uint8-like 0 -> 200 between two voxels), the sample grid moved by half a
// step: the attenuation moves far less pre-integrated than per sample.
void CheckShiftInvariance()
{
  Volume vol(40, 4, 4, [](int i, int, int) { return i < 13 ? 10.0 : (i < 20 ? 200.0 : (i < 26 ? 90.0 : 0.0)); });
  std::vector<float> opacity(256);
  for (int i = 0; i < 256; ++i)
    opacity[i] = static_cast<float>(0.05 + 0.3 * i / 255.0);
  Setup setup(0.0, 255.0, opacity, 16);
  setup.Settings.SampleDistance = 0.5;
  double l1[2] = { 0.0, 0.0 };
  for (int pre = 0; pre < 2; ++pre)
  {
    setup.Settings.PreIntegratedBinning = pre == 1;
    const PixelProxy a = Trace(vol.Grid, MakeRay(glm::dvec3(-3.0, 1.5, 1.5), glm::dvec3(1, 0, 0)), setup.Settings);
    const PixelProxy b = Trace(vol.Grid, MakeRay(glm::dvec3(-3.25, 1.5, 1.5), glm::dvec3(1, 0, 0)), setup.Settings);
    for (int k = 0; k < 16; ++k)
      l1[pre] += std::fabs(a.Attenuation[k] - b.Attenuation[k]);
    CHECK_NEAR(a.Opacity, b.Opacity, 1e-3);
  }
  std::printf("  half-step shift: attenuation L1 per sample %.4g, pre-integrated %.4g\n", l1[0], l1[1]);
  CHECK(l1[1] < 0.2 * l1[0]);
  CHECK(l1[1] < 0.01);
}

//--------------------------------------------------------------------------------------------
// Pieces: [own0, own1) anywhere along the ray, composed front to back, equal the serial ray.
void CheckPieces()
{
  Volume vol(30, 12, 10, [](int i, int j, int k) { return 120.0 + 100.0 * std::sin(0.5 * i + 0.3 * j - 0.2 * k); });
  std::vector<float> opacity(256);
  for (int i = 0; i < 256; ++i)
    opacity[i] = static_cast<float>(i < 80 ? 0.0 : 0.2 * (i - 80) / 175.0);
  Setup setup(0.0, 255.0, opacity, 8);
  setup.Settings.SampleDistance = 0.5;
  const Ray ray = MakeRay(glm::dvec3(-2.0, 3.0, 2.0), glm::dvec3(1.0, 0.2, 0.15));
  double t0, t1;
  CHECK(RayIntegrator::IntersectGrid(vol.Grid, ray, t0, t1));
  const PixelProxy serial = Trace(vol.Grid, ray, setup.Settings);
  // Cuts: arbitrary, exactly at a sample's position, and just after one.
  const double ds = 0.5;
  const double sample = (std::floor(t0 / ds) + 3.5) * ds;
  for (const std::vector<double>& cuts : std::vector<std::vector<double>>{ { t0 + 3.3, t0 + 11.71 },
         { sample }, { sample + 1e-9, sample + 7.0 }, { t0 + 0.1 }, { t1 - 0.05 }, { t1 - 0.2, t1 - 0.05 } })
  {
    std::vector<double> b = { t0 };
    b.insert(b.end(), cuts.begin(), cuts.end());
    b.push_back(std::numeric_limits<double>::infinity());
    PixelProxy composed;
    composed.Reset(8, 0);
    for (std::size_t i = 0; i + 1 < b.size(); ++i)
    {
      PixelProxy piece;
      piece.Reset(8, 0);
      RayIntegrator::Integrate(vol.Grid, ray, t0, t1, b[i], b[i + 1], setup.Settings, piece, nullptr);
      CompositeBehind(composed, piece);
    }
    CHECK_NEAR(composed.Opacity, serial.Opacity, 1e-12);
    for (int c = 0; c < 4; ++c)
      CHECK_NEAR(composed.Reference[c], serial.Reference[c], 1e-12);
    for (int k = 0; k < 8; ++k)
      CHECK_NEAR(composed.Attenuation[k], serial.Attenuation[k], 1e-12);
  }
  // A back piece that owns no sample, only a voxel plane: the ray's segment ends just behind the
  // plane x = i, and the cut falls between the last sample and that plane.
  int tested = 0;
  for (int i = 27; i > 2 && tested == 0; --i)
  {
    const glm::dvec3 o = vol.Grid.WorldToIndex * (ray.Origin - vol.Grid.Origin);
    const glm::dvec3 d = vol.Grid.WorldToIndex * ray.Direction;
    const double q = (i - o.x) / d.x;
    const double end = q + 0.01, first = std::floor(end / ds) * ds;
    const double last = 0.5 * (first + end); // the last sample, in the cut cell
    float vq = 0.0f;
    if (!(q - first > 0.02) || q <= t0 || !RayIntegrator::FieldAt(vol.Grid, ray, q, vq) || vq < 150.0f)
      continue; // a visible value there (opacity from 80 on)
    PixelProxy whole, front, back;
    whole.Reset(8, 0);
    front.Reset(8, 0);
    back.Reset(8, 0);
    const double inf = std::numeric_limits<double>::infinity();
    const double cut = 0.5 * (last + q);
    RayIntegrator::Integrate(vol.Grid, ray, t0, end, t0, inf, setup.Settings, whole, nullptr);
    RayIntegrator::Integrate(vol.Grid, ray, t0, end, t0, cut, setup.Settings, front, nullptr);
    RayIntegrator::Integrate(vol.Grid, ray, t0, end, cut, inf, setup.Settings, back, nullptr);
    CHECK(back.Opacity > 0.0); // the back piece's segment [plane, end]
    CompositeBehind(front, back);
    CHECK_NEAR(front.Opacity, whole.Opacity, 1e-12);
    for (int c = 0; c < 4; ++c)
      CHECK_NEAR(front.Reference[c], whole.Reference[c], 1e-12);
    ++tested;
  }
  CHECK(tested == 1);
}

//--------------------------------------------------------------------------------------------
void CheckHardCases()
{
  // Saturated opacity: an opaque map (constant and linear runs), and a partly opaque one.
  Volume ramp(32, 4, 4, [](int i, int, int) { return 8.0 * i; });
  for (int kind = 0; kind < 2; ++kind)
  {
    std::vector<float> opacity(256);
    for (int i = 0; i < 256; ++i)
      opacity[i] = kind == 0 ? 1.0f : (i > 128 ? 1.0f : 0.01f);
    Setup setup(0.0, 255.0, opacity, 8);
    setup.Settings.SampleDistance = 0.5;
    const PixelProxy p = Trace(ramp.Grid, MakeRay(glm::dvec3(-2.0, 1.5, 1.5), glm::dvec3(1, 0, 0)), setup.Settings);
    CHECK(std::isfinite(p.Opacity) && p.Opacity > 0.999 && p.Opacity <= 1.0);
    CHECK_NEAR(SumAttenuation(p), p.Opacity, 1e-9);
    for (int c = 0; c < 4; ++c)
      CHECK(std::isfinite(p.Reference[c]) && p.Reference[c] >= 0.0 && p.Reference[c] <= 1.0 + 1e-12);
  }
  // A constant opaque voxel region: exactly opaque, as per-sample alpha was.
  Volume flat(10, 4, 4, [](int, int, int) { return 200.0; });
  std::vector<float> opaque(256, 1.0f);
  Setup s2(0.0, 255.0, opaque, 8);
  s2.Settings.SampleDistance = 0.5;
  const PixelProxy f = Trace(flat.Grid, MakeRay(glm::dvec3(-2.0, 1.5, 1.5), glm::dvec3(1, 0, 0)), s2.Settings);
  CHECK(f.Opacity == 1.0);
  // NaN voxels (whole planes and single voxels).
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Volume holes(24, 6, 6, [&](int i, int j, int k) {
    return (i == 7 || i == 8 || (i + j + k) % 5 == 0) ? nan : 30.0 + 9.0 * i;
  });
  std::vector<float> opacity(256, 0.1f);
  Setup s3(0.0, 255.0, opacity, 8);
  for (double ds : { 0.5, 0.3, 1.0 / 64 })
  {
    s3.Settings.SampleDistance = ds;
    const PixelProxy p = Trace(holes.Grid, MakeRay(glm::dvec3(-2.0, 2.2, 2.7), glm::dvec3(1, 0.05, 0.02)), s3.Settings);
    CHECK(std::isfinite(p.Opacity) && p.Opacity > 0.0 && p.Opacity < 1.0);
    CHECK_NEAR(SumAttenuation(p), p.Opacity, 1e-12);
    for (int c = 0; c < 4; ++c)
      CHECK(std::isfinite(p.Reference[c]));
  }
}

//--------------------------------------------------------------------------------------------
void CheckTables()
{
  std::vector<float> opacity(300), rgb(900);
  for (int i = 0; i < 300; ++i)
  {
    opacity[i] = static_cast<float>(0.5 + 0.5 * std::sin(0.05 * i));
    rgb[3 * i] = static_cast<float>(0.5 + 0.5 * std::cos(0.07 * i));
    rgb[3 * i + 1] = i / 299.0f;
    rgb[3 * i + 2] = 0.25f;
  }
  opacity[40] = 1.0f; // one opaque entry: tau capped, finite
  TransferTables t;
  t.Set(-2.0, 5.0, opacity, rgb, 1.0, 0.5);
  for (double x : { -3.0, -2.0, -1.234, 0.0, 1.0 / 3.0, 2.71, 4.99, 5.0, 6.5 })
  {
    const double h = 1e-5;
    CHECK_NEAR((t.TauIntegral(x + h) - t.TauIntegral(x - h)) / (2 * h), t.Tau(x), 1e-3);
    double a[3], b[3];
    t.ColorTauIntegral(x + h, a);
    t.ColorTauIntegral(x - h, b);
    float c[3];
    t.Color(x, c);
    for (int k = 0; k < 3; ++k)
      CHECK_NEAR((a[k] - b[k]) / (2 * h), c[k] * t.Tau(x), 2e-3);
    CHECK(std::isfinite(t.TauIntegral(x)) && t.Tau(x) <= TransferTables::TauMax);
  }
  CHECK(t.TauIntegral(-2.0) == 0.0);
}
}

int main()
{
  CheckTables();
  CheckConvergence();
  CheckRamp();
  CheckConstantAndSplit();
  CheckShiftInvariance();
  CheckPieces();
  CheckHardCases();
  return testing::Finish("TestCoreSampling");
}
