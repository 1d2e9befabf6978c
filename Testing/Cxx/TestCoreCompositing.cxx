/**
 * Front-to-back composition of partial proxies (ProxyCompositing) and the scale-out property of
 * the ray traversal (RayIntegrator):
 * - CompositeFrontToBack keeps the invariants (attenuation sums to opacity, reference alpha ==
 *   opacity, values in [0, 1]), has the empty proxy as identity, takes the nearest hit, and is
 *   associative: (a over b) over c == a over (b over c);
 * - integrating a ray over its whole segment [t0, t1] equals composing the partial proxies of 2,
 *   3 and 7 consecutive owned sub-ranges [own0, own1), to 1e-9 for attenuation, opacity and
 *   reference and with exactly the same depth hits, also with a sub-range boundary right next to
 *   an isosurface crossing, with empty pieces and with a tree-shaped (MPI-like) reduction.
 */
#include "IntervalBinning.h"
#include "ProxyCamera.h"
#include "ProxyCompositing.h"
#include "RayIntegrator.h"
#include "TestHelpers.h"
#include "TransferTables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
constexpr int L = 8;
constexpr int NIso = 3;

PixelProxy RandomProxy(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PixelProxy p;
  p.Reset(L, NIso);
  const double pick = u(rng);
  const double opacity = pick < 0.1 ? 0.0 : (pick < 0.2 ? 1.0 : u(rng));
  std::vector<double> w(L);
  double sum = 0.0;
  for (double& x : w)
  {
    x = u(rng) < 0.3 ? 0.0 : u(rng);
    sum += x;
  }
  for (int k = 0; k < L; ++k)
  {
    p.Attenuation[k] = sum > 0.0 ? opacity * w[k] / sum : (k == 0 ? opacity : 0.0);
  }
  p.Opacity = opacity;
  for (int c = 0; c < 3; ++c)
  {
    p.Reference[c] = opacity * u(rng); // premultiplied: <= alpha
  }
  p.Reference[3] = opacity;
  for (int l = 0; l < NIso; ++l)
  {
    if (u(rng) < 0.6)
    {
      p.Depth[l] = 100.0 * u(rng);
      p.Distortion[l] = 5.0 * u(rng);
    }
  }
  return p;
}

double MaxDiff(const PixelProxy& a, const PixelProxy& b, bool& depthSame)
{
  double m = std::fabs(a.Opacity - b.Opacity);
  for (std::size_t k = 0; k < a.Attenuation.size(); ++k)
  {
    m = std::max(m, std::fabs(a.Attenuation[k] - b.Attenuation[k]));
  }
  for (int c = 0; c < 4; ++c)
  {
    m = std::max(m, std::fabs(a.Reference[c] - b.Reference[c]));
  }
  depthSame = a.Depth == b.Depth && a.Distortion == b.Distortion;
  return m;
}

void CheckInvariants(const PixelProxy& p, double tol)
{
  double sum = 0.0;
  for (double a : p.Attenuation)
  {
    CHECK(a >= -tol && a <= 1.0 + tol);
    sum += a;
  }
  CHECK_NEAR(sum, p.Opacity, tol);
  CHECK(p.Opacity >= -tol && p.Opacity <= 1.0 + tol);
  CHECK_NEAR(p.Reference[3], p.Opacity, tol);
  for (int c = 0; c < 3; ++c)
  {
    CHECK(p.Reference[c] >= -tol && p.Reference[c] <= p.Reference[3] + tol);
  }
  for (std::size_t l = 0; l < p.Depth.size(); ++l)
  {
    CHECK(p.Depth[l] == -1.0 || p.Depth[l] >= 0.0);
  }
}

/// A smooth synthetic field with several isosurface crossings along most rays.
struct SyntheticVolume
{
  std::vector<float> Values;
  VolumeGrid Grid;
  SyntheticVolume()
  {
    const int dims[3] = { 40, 36, 32 };
    const double spacing[3] = { 1.0, 1.3, 0.8 };
    const double origin[3] = { -5.0, 2.0, 10.0 };
    const double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    Values.resize(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
    std::size_t id = 0;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i)
        {
          const double x = origin[0] + i * spacing[0], y = origin[1] + j * spacing[1],
                       z = origin[2] + k * spacing[2];
          const double r = std::sqrt((x - 14) * (x - 14) + (y - 25) * (y - 25) + (z - 22) * (z - 22));
          Values[id++] = static_cast<float>(
            r + 3.0 * std::sin(0.3 * x) * std::cos(0.25 * y) + 2.0 * std::sin(0.2 * z + 1.0));
        }
    for (int a = 0; a < 3; ++a)
      Grid.Dims[a] = dims[a];
    Grid.Values = Values.data();
    Grid.SetGeometry(origin, spacing, direction);
  }
};

struct RayCase
{
  Ray R;
  double T0, T1;
};

/// Serial result and the composition of the pieces cut at `cuts` (sorted, inside [t0, t1]).
PixelProxy Pieces(const VolumeGrid& grid, const RayCase& rc, const std::vector<double>& cuts,
  const IntegrationSettings& s, bool tree)
{
  std::vector<double> bounds;
  bounds.push_back(rc.T0);
  bounds.insert(bounds.end(), cuts.begin(), cuts.end());
  bounds.push_back(std::numeric_limits<double>::infinity());
  std::vector<PixelProxy> parts;
  for (std::size_t i = 0; i + 1 < bounds.size(); ++i)
  {
    PixelProxy p;
    p.Reset(L, static_cast<int>(s.IsoValues.size()));
    RayIntegrator::Integrate(grid, rc.R, rc.T0, rc.T1, bounds[i], bounds[i + 1], s, p, nullptr);
    CheckInvariants(p, 1e-12);
    parts.push_back(p);
  }
  if (!tree)
  {
    PixelProxy out = parts[0];
    for (std::size_t i = 1; i < parts.size(); ++i)
    {
      CompositeBehind(out, parts[i]);
    }
    return out;
  }
  // Pairwise reduction, as a binary-swap / tree composite would do it.
  while (parts.size() > 1)
  {
    std::vector<PixelProxy> next;
    for (std::size_t i = 0; i < parts.size(); i += 2)
    {
      next.push_back(i + 1 < parts.size() ? CompositeFrontToBack(parts[i], parts[i + 1]) : parts[i]);
    }
    parts.swap(next);
  }
  return parts[0];
}
}

int main()
{
  std::mt19937 rng(2024);

  // ---- Over-operator invariants and associativity ---------------------------------------------
  {
    double maxAssoc = 0.0;
    int depthMismatch = 0;
    PixelProxy empty;
    empty.Reset(L, NIso);
    for (int n = 0; n < 20000; ++n)
    {
      const PixelProxy a = RandomProxy(rng), b = RandomProxy(rng), c = RandomProxy(rng);
      CheckInvariants(a, 1e-12);
      const PixelProxy ab = CompositeFrontToBack(a, b);
      CheckInvariants(ab, 1e-12);
      CHECK(ab.Opacity >= std::max(a.Opacity, b.Opacity) - 1e-12);
      CHECK_NEAR(1.0 - ab.Opacity, (1.0 - a.Opacity) * (1.0 - b.Opacity), 1e-12);
      for (int k = 0; k < L; ++k)
      {
        CHECK_NEAR(ab.Attenuation[k], a.Attenuation[k] + (1.0 - a.Opacity) * b.Attenuation[k], 1e-12);
      }
      for (int c4 = 0; c4 < 4; ++c4)
      {
        CHECK_NEAR(ab.Reference[c4], a.Reference[c4] + (1.0 - a.Reference[3]) * b.Reference[c4], 1e-12);
      }
      // Nearest hit, and the distortion that goes with it.
      for (int l = 0; l < NIso; ++l)
      {
        double expect = -1.0, expectD = -1.0;
        if (a.Depth[l] >= 0.0 && (b.Depth[l] < 0.0 || a.Depth[l] <= b.Depth[l]))
        {
          expect = a.Depth[l];
          expectD = a.Distortion[l];
        }
        else if (b.Depth[l] >= 0.0)
        {
          expect = b.Depth[l];
          expectD = b.Distortion[l];
        }
        CHECK(ab.Depth[l] == expect);
        CHECK(ab.Distortion[l] == expectD);
      }
      // In place == returned.
      PixelProxy inPlace = a;
      CompositeBehind(inPlace, b);
      bool same;
      CHECK(MaxDiff(inPlace, ab, same) == 0.0 && same);
      // Identity.
      CHECK(MaxDiff(CompositeFrontToBack(empty, a), a, same) <= 1e-15 && same);
      CHECK(MaxDiff(CompositeFrontToBack(a, empty), a, same) <= 1e-15 && same);
      // Associativity.
      const PixelProxy left = CompositeFrontToBack(ab, c);
      const PixelProxy right = CompositeFrontToBack(a, CompositeFrontToBack(b, c));
      maxAssoc = std::max(maxAssoc, MaxDiff(left, right, same));
      depthMismatch += !same;
      CheckInvariants(left, 1e-12);
    }
    std::cout << "over operator: 20000 random triples, max |(a over b) over c - a over (b over c)| = "
              << maxAssoc << ", depth mismatches " << depthMismatch << std::endl;
    CHECK(maxAssoc <= 1e-12);
    CHECK(depthMismatch == 0);
    // An opaque front hides the back's attenuation and colour (but the nearest hit is kept).
    PixelProxy front = RandomProxy(rng), back = RandomProxy(rng);
    std::fill(front.Attenuation.begin(), front.Attenuation.end(), 0.0);
    front.Attenuation[2] = 1.0;
    front.Opacity = 1.0;
    front.Reference[3] = 1.0;
    const PixelProxy fb = CompositeFrontToBack(front, back);
    bool same;
    PixelProxy frontOnly = front;
    frontOnly.Depth = fb.Depth;
    frontOnly.Distortion = fb.Distortion;
    CHECK(MaxDiff(fb, frontOnly, same) == 0.0);
  }

  // ---- Scale-out: serial traversal == composition of the pieces' partial proxies ---------------
  SyntheticVolume vol;
  const VolumeGrid& grid = vol.Grid;
  float vmin = vol.Values[0], vmax = vol.Values[0];
  for (float v : vol.Values)
  {
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  const IntervalBinning binning = IntervalBinning::Uniform(vmin, vmax, L);
  const int tableSize = 256;
  std::vector<float> rgb(3 * tableSize);
  for (int i = 0; i < tableSize; ++i)
  {
    const double f = static_cast<double>(i) / (tableSize - 1);
    rgb[3 * i] = static_cast<float>(f);
    rgb[3 * i + 1] = static_cast<float>(0.5 + 0.5 * std::sin(6.0 * f));
    rgb[3 * i + 2] = static_cast<float>(1.0 - f);
  }
  // Light map (transmittance stays far above the termination threshold) and dense map
  // (rays saturate).
  std::vector<float> light(tableSize), dense(tableSize);
  for (int i = 0; i < tableSize; ++i)
  {
    const double f = static_cast<double>(i) / (tableSize - 1);
    light[i] = static_cast<float>(0.02 * f * f + 0.003);
    dense[i] = static_cast<float>(f > 0.3 ? 0.6 : 0.05);
  }
  const double sampleDistance = 0.37; // not a divisor of any spacing on purpose
  TransferTables lightTables, denseTables;
  lightTables.Set(vmin, vmax, light, rgb, 1.5, sampleDistance);
  denseTables.Set(vmin, vmax, dense, rgb, 1.5, sampleDistance);

  // Rays from a perspective camera outside the volume.
  CameraSpec spec;
  spec.Model = CameraModelType::Perspective;
  spec.Position = glm::dvec3(-40.0, -30.0, 70.0);
  spec.FocalPoint = glm::dvec3(14.0, 25.0, 22.0);
  spec.ViewUp = glm::dvec3(0, 0, 1);
  spec.ViewAngle = 30.0;
  spec.Width = 24;
  spec.Height = 20;
  const ProxyCamera camera(spec);
  std::vector<RayCase> rays;
  for (int j = 0; j < spec.Height; ++j)
  {
    for (int i = 0; i < spec.Width; ++i)
    {
      RayCase rc;
      rc.R = camera.PixelRay(i + 0.5, j + 0.5);
      if (RayIntegrator::IntersectGrid(grid, rc.R, rc.T0, rc.T1))
      {
        rays.push_back(rc);
      }
    }
  }
  CHECK(rays.size() > 200);

  const std::vector<double> iso = { vmin + 0.3 * (vmax - vmin), vmin + 0.55 * (vmax - vmin),
    vmin + 0.8 * (vmax - vmin) };
  struct Config
  {
    const char* Name;
    const TransferTables* Tables;
    double Termination;
  };
  const Config configs[] = { { "light map", &lightTables, 1e-6 },
    { "dense map, no early termination", &denseTables, 0.0 } };
  for (const Config& cfg : configs)
  {
    IntegrationSettings s;
    s.SampleDistance = sampleDistance;
    s.Tables = cfg.Tables;
    s.Binning = &binning;
    s.IsoValues = iso;
    s.TerminationTransmittance = cfg.Termination;
    double maxErr = 0.0;
    long long compared = 0, depthMismatch = 0, hits = 0, nearCrossing = 0;
    double minOpacity = 1.0, maxOpacity = 0.0;
    for (const RayCase& rc : rays)
    {
      PixelProxy serial;
      serial.Reset(L, NIso);
      RayIntegrator::Integrate(grid, rc.R, rc.T0, rc.T1, rc.T0,
        std::numeric_limits<double>::infinity(), s, serial, nullptr);
      CheckInvariants(serial, 1e-12);
      minOpacity = std::min(minOpacity, serial.Opacity);
      maxOpacity = std::max(maxOpacity, serial.Opacity);
      std::vector<std::vector<double>> splits;
      std::uniform_real_distribution<double> u(rc.T0, rc.T1);
      for (int pieces : { 2, 3, 7 })
      {
        std::vector<double> cuts;
        for (int c = 0; c < pieces - 1; ++c)
          cuts.push_back(u(rng));
        std::sort(cuts.begin(), cuts.end());
        splits.push_back(cuts);
      }
      // Equal pieces, and one with an empty piece (two cuts at the same place).
      splits.push_back({ rc.T0 + (rc.T1 - rc.T0) / 3, rc.T0 + 2 * (rc.T1 - rc.T0) / 3 });
      {
        const double c = u(rng);
        splits.push_back({ c, c, std::min(rc.T1, c + 1e-3) });
      }
      // Boundaries right next to each isosurface crossing.
      for (int l = 0; l < NIso; ++l)
      {
        const double ts = serial.Depth[l];
        if (ts < 0.0)
          continue;
        ++hits;
        const double ds = sampleDistance;
        const double m = std::floor(ts / ds - 0.5);
        const double before = (m + 0.5) * ds; // the sample in front of the crossing
        const double after = (m + 1.5) * ds;  // the sample behind it, which detects it
        for (double c : { ts, ts - 1e-9, ts + 1e-9, before, before + 1e-12, before - 1e-12, after,
               after - 1e-12, after + 1e-12 })
        {
          if (c > rc.T0 && c < rc.T1)
          {
            splits.push_back({ c });
            ++nearCrossing;
          }
        }
        if (before - ds > rc.T0 && after + ds < rc.T1)
        {
          // Three pieces with the crossing's pair of samples in the middle one, or split.
          splits.push_back({ before - 1e-12, after + 1e-12 });
          splits.push_back({ before, after });
          splits.push_back({ before + 1e-12, after - 1e-12, after + 1e-12 });
        }
      }
      for (const auto& cuts : splits)
      {
        for (bool tree : { false, true })
        {
          if (tree && cuts.size() < 2)
            continue;
          const PixelProxy composed = Pieces(grid, rc, cuts, s, tree);
          bool same;
          maxErr = std::max(maxErr, MaxDiff(serial, composed, same));
          if (!same)
          {
            ++depthMismatch;
            if (depthMismatch < 5)
            {
              std::cerr << "depth mismatch: serial";
              for (double d : serial.Depth)
                std::cerr << " " << d;
              std::cerr << " composed";
              for (double d : composed.Depth)
                std::cerr << " " << d;
              std::cerr << " cuts";
              for (double c : cuts)
                std::cerr << " " << c;
              std::cerr << std::endl;
            }
          }
          ++compared;
        }
      }
    }
    std::cout << "scale-out, " << cfg.Name << ": " << rays.size() << " rays, " << compared
              << " splittings (" << nearCrossing << " with a boundary next to a crossing, "
              << hits << " hits), serial opacity in [" << minOpacity << ", " << maxOpacity
              << "], max |serial - composed| = " << maxErr << ", depth mismatches "
              << depthMismatch << std::endl;
    CHECK(maxErr <= 1e-9);
    CHECK(depthMismatch == 0);
    CHECK(hits > 100);
    if (cfg.Tables == &denseTables)
    {
      CHECK(maxOpacity > 0.999); // the dense map really saturates some rays
    }
  }

  // ---- Early termination bounds the difference by the termination threshold --------------------
  {
    IntegrationSettings s;
    s.SampleDistance = sampleDistance;
    s.Tables = &denseTables;
    s.Binning = &binning;
    s.IsoValues = iso;
    s.TerminationTransmittance = 1e-6;
    double maxErr = 0.0;
    int depthMismatch = 0;
    for (const RayCase& rc : rays)
    {
      PixelProxy serial;
      serial.Reset(L, NIso);
      RayIntegrator::Integrate(grid, rc.R, rc.T0, rc.T1, rc.T0,
        std::numeric_limits<double>::infinity(), s, serial, nullptr);
      std::uniform_real_distribution<double> u(rc.T0, rc.T1);
      std::vector<double> cuts;
      for (int c = 0; c < 6; ++c)
        cuts.push_back(u(rng));
      std::sort(cuts.begin(), cuts.end());
      bool same;
      maxErr = std::max(maxErr, MaxDiff(serial, Pieces(grid, rc, cuts, s, false), same));
      depthMismatch += !same;
    }
    std::cout << "dense map with early termination at T < 1e-6: max |serial - composed| = "
              << maxErr << " (bounded by the threshold), depth mismatches " << depthMismatch
              << std::endl;
    CHECK(maxErr <= 1e-6);
    CHECK(depthMismatch == 0);
  }
  return testing::Finish("TestCoreCompositing");
}
