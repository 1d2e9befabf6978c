/**
 * Depth segments (DepthSegments.h), both modes:
 * - merge exactness: compositing a pixel's segments front to back equals compositing its samples
 *   (the Reference), to 1e-12 without saturation and to 1e-6 (the dropped hidden matter) with it,
 *   for S = 1, 2, 4, 16, 64; segments in slot order do not overlap; S = 1 spans the whole ray;
 * - more runs than S: exactly S segments; fewer: the runs unchanged;
 * - saturated opacity (a sample of alpha 1): nothing behind it; a ray that sees nothing: count 0,
 *   colours 0, depths -1;
 * - RayIntegrator on a volume with NaN voxels: the segments of a ray split into 2, 3 and 7 pieces
 *   (each piece its own accumulator, joined with AppendRuns) equal the serial ones (count exact,
 *   values to 1e-12) and composite to the serial Reference;
 * - the wire format round-trips the run lists, and ComposePartialImages of the pieces gives the
 *   serial slots; a malformed run count is refused.
 */
#include "DepthSegments.h"
#include "IntervalBinning.h"
#include "PieceComposition.h"
#include "ProxyCamera.h"
#include "ProxyCompositing.h"
#include "RayIntegrator.h"
#include "TestHelpers.h"
#include "TransferTables.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
struct Sample
{
  double Alpha;
  double Rgb[3]; // premultiplied
  double Near, Far;
  int Interval;
};

/// Front-to-back composite of the samples themselves (what Reference holds).
void CompositeSamples(const std::vector<Sample>& samples, double rgba[4])
{
  std::fill(rgba, rgba + 4, 0.0);
  for (const Sample& s : samples)
  {
    const double t = 1.0 - rgba[3];
    for (int c = 0; c < 3; ++c)
    {
      rgba[c] += t * s.Rgb[c];
    }
    rgba[3] += t * s.Alpha;
  }
}

/// A ray of n cells of length ds, some transparent (gaps), random intervals in runs.
std::vector<Sample> RandomRay(std::mt19937& rng, int n, double ds, double maxAlpha, int intervals)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Sample> out;
  int interval = 0;
  for (int i = 0; i < n; ++i)
  {
    if (u(rng) < 0.15)
    {
      continue; // transparent: a gap
    }
    if (u(rng) < 0.3)
    {
      interval = static_cast<int>(u(rng) * intervals);
    }
    Sample s;
    s.Alpha = maxAlpha * (0.05 + 0.95 * u(rng));
    for (double& c : s.Rgb)
    {
      c = s.Alpha * u(rng);
    }
    s.Near = 3.0 + i * ds;
    s.Far = 3.0 + (i + 1) * ds;
    s.Interval = interval;
    out.push_back(s);
  }
  return out;
}

std::vector<DepthSegment> Segments(const std::vector<Sample>& samples, const SegmentSettings& ss,
  std::size_t* runs = nullptr)
{
  SegmentAccumulator acc;
  acc.Configure(ss);
  for (const Sample& s : samples)
  {
    acc.Add(s.Alpha, s.Rgb, s.Near, s.Far, s.Interval);
  }
  std::vector<DepthSegment> list = acc.Runs();
  if (runs)
  {
    *runs = list.size();
  }
  ReduceRuns(list, ss);
  return list;
}

double CompositeError(const std::vector<DepthSegment>& segs, const std::vector<Sample>& samples)
{
  double a[4], b[4];
  CompositeSegments(segs.data(), segs.size(), a);
  CompositeSamples(samples, b);
  double m = 0.0;
  for (int c = 0; c < 4; ++c)
  {
    m = std::max(m, std::fabs(a[c] - b[c]));
  }
  return m;
}

void CheckOrdered(const std::vector<DepthSegment>& segs)
{
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    CHECK(segs[k].Near <= segs[k].Far);
    CHECK(segs[k].Color[3] > 0.0 && segs[k].Color[3] <= 1.0 + 1e-12);
    for (int c = 0; c < 3; ++c)
    {
      CHECK(segs[k].Color[c] >= 0.0 && segs[k].Color[c] <= segs[k].Color[3] + 1e-12);
    }
    if (k > 0)
    {
      CHECK(segs[k - 1].Far <= segs[k].Near + 1e-9);
    }
  }
}

const DepthSegmentMode Modes[] = { DepthSegmentMode::IntervalRuns, DepthSegmentMode::EqualOpacity };
const char* ModeName(DepthSegmentMode m)
{
  return m == DepthSegmentMode::IntervalRuns ? "Interval Runs" : "Equal Opacity";
}

/// The Interval Runs reduction by plain scanning (the definition): merge the adjacent pair of
/// least cost, the front one on ties, until S remain.
std::vector<DepthSegment> ScanReduce(std::vector<DepthSegment> runs, std::size_t S, double termination)
{
  double T = 1.0;
  std::size_t keep = 0;
  for (; keep < runs.size() && T >= termination; ++keep)
  {
    T *= 1.0 - runs[keep].Color[3];
  }
  runs.resize(keep);
  std::vector<double> front;
  T = 1.0;
  for (const auto& r : runs)
  {
    front.push_back(T);
    T *= 1.0 - r.Color[3];
  }
  while (runs.size() > S)
  {
    std::size_t best = 0;
    double bestCost = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < runs.size(); ++i)
    {
      const double a = 1.0 - (1.0 - runs[i].Color[3]) * (1.0 - runs[i + 1].Color[3]);
      const double c = front[i] * a * (runs[i + 1].Far - runs[i].Near);
      if (c < bestCost)
      {
        bestCost = c;
        best = i;
      }
    }
    MergeBehind(runs[best], runs[best + 1]);
    runs.erase(runs.begin() + static_cast<std::ptrdiff_t>(best + 1));
    front.erase(front.begin() + static_cast<std::ptrdiff_t>(best + 1));
  }
  return runs;
}

void SyntheticChecks(std::mt19937& rng)
{
  // The heap reduction makes exactly the merges of the scanning definition (ties included:
  // equal samples give equal costs).
  {
    SegmentSettings ss;
    ss.Mode = DepthSegmentMode::IntervalRuns;
    ss.SampleDistance = 0.5;
    int differ = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
      auto ray = RandomRay(rng, 150, 0.5, trial % 2 ? 0.3 : 0.02, 6);
      if (trial % 5 == 0)
      {
        for (auto& s : ray)
        {
          s.Alpha = 0.01;
          s.Rgb[0] = s.Rgb[1] = s.Rgb[2] = 0.005; // ties everywhere
        }
      }
      for (int S : { 1, 3, 8 })
      {
        ss.MaximumSegments = S;
        SegmentAccumulator acc;
        acc.Configure(ss);
        for (const Sample& s : ray)
        {
          acc.Add(s.Alpha, s.Rgb, s.Near, s.Far, s.Interval);
        }
        std::vector<DepthSegment> heap = acc.Runs();
        ReduceRuns(heap, ss);
        const auto scan = ScanReduce(acc.Runs(), S, ss.Termination);
        bool same = heap.size() == scan.size();
        for (std::size_t k = 0; same && k < heap.size(); ++k)
        {
          same = heap[k].Near == scan[k].Near && heap[k].Far == scan[k].Far &&
            std::equal(heap[k].Color, heap[k].Color + 4, scan[k].Color);
        }
        differ += !same;
      }
    }
    std::cout << "Interval Runs: heap reduction vs scanning definition: " << differ
              << " of 1200 rays differ" << std::endl;
    CHECK(differ == 0);
  }

  const double ds = 0.5;
  for (DepthSegmentMode mode : Modes)
  {
    double worstLight = 0.0, worstDense = 0.0;
    for (int S : { 1, 2, 4, 16, 64 })
    {
      SegmentSettings ss;
      ss.Mode = mode;
      ss.MaximumSegments = S;
      ss.SampleDistance = ds;
      for (int trial = 0; trial < 300; ++trial)
      {
        // Light rays (transmittance stays above 1e-6): exact to rounding.
        const auto light = RandomRay(rng, 200, ds, 0.02, 8);
        std::size_t runs = 0;
        const auto segs = Segments(light, ss, &runs);
        CHECK(segs.size() == std::min<std::size_t>(runs, S) || mode == DepthSegmentMode::EqualOpacity);
        CHECK(segs.size() <= static_cast<std::size_t>(S));
        CheckOrdered(segs);
        worstLight = std::max(worstLight, CompositeError(segs, light));
        if (S == 1 && !segs.empty())
        {
          CHECK(segs[0].Near == light.front().Near);
          CHECK(segs[0].Far == light.back().Far);
        }
        if (runs <= static_cast<std::size_t>(S))
        {
          CHECK(segs.size() == runs); // nothing merged
        }
        // Dense rays (saturate): hidden matter (< 1e-6) is dropped.
        const auto dense = RandomRay(rng, 200, ds, 0.4, 8);
        const auto segsDense = Segments(dense, ss);
        CHECK(segsDense.size() <= static_cast<std::size_t>(S));
        CheckOrdered(segsDense);
        worstDense = std::max(worstDense, CompositeError(segsDense, dense));
      }
    }
    std::cout << ModeName(mode) << ": |composite(segments) - composite(samples)| light "
              << worstLight << ", saturating " << worstDense << std::endl;
    CHECK(worstLight <= 1e-12);
    CHECK(worstDense <= 1.001e-6);
  }
}

void EdgeCases()
{
  const double ds = 0.5;
  for (DepthSegmentMode mode : Modes)
  {
    SegmentSettings ss;
    ss.Mode = mode;
    ss.MaximumSegments = 4;
    ss.SampleDistance = ds;
    // More runs than S: every sample its own interval (Interval Runs) / block (Equal Opacity).
    std::vector<Sample> alternating;
    for (int i = 0; i < 120; ++i)
    {
      const double a = 0.03;
      const Sample s{ a, { a * 0.2, a * 0.5, a * 0.9 }, i * ds, (i + 1) * ds, i % 2 };
      alternating.push_back(s);
    }
    std::size_t runs = 0;
    const auto many = Segments(alternating, ss, &runs);
    CHECK(runs >= 30);
    CHECK(many.size() == 4);
    CHECK(CompositeError(many, alternating) <= 1e-12);
    CHECK(many.front().Near == 0.0 && many.back().Far == 120 * ds);
    // Saturated opacity: alpha 1 at sample 10, more matter behind in other intervals.
    std::vector<Sample> saturated;
    for (int i = 0; i < 40; ++i)
    {
      const double a = i == 10 ? 1.0 : 0.1;
      const Sample s{ a, { a * 0.5, a * 0.5, a * 0.5 }, i * ds, (i + 1) * ds, i < 10 ? 0 : 1 + i % 3 };
      saturated.push_back(s);
    }
    ss.MaximumSegments = 16;
    const auto sat = Segments(saturated, ss);
    CHECK(!sat.empty());
    CHECK(sat.back().Far <= 12 * ds + 1e-12); // nothing behind the opaque sample's run (block)
    double rgba[4];
    CompositeSegments(sat.data(), sat.size(), rgba);
    CHECK(rgba[3] == 1.0);
    CHECK(CompositeError(sat, saturated) <= 1e-15);
    // A ray that sees nothing.
    const auto none = Segments({}, ss);
    CHECK(none.empty());
    std::vector<float> color(4 * 16, 7.0f), depth(2 * 16, 7.0f);
    float count = 7.0f;
    WriteSegmentSlots(none, 16, color.data(), depth.data(), &count);
    CHECK(count == 0.0f);
    CHECK(std::all_of(color.begin(), color.end(), [](float v) { return v == 0.0f; }));
    CHECK(std::all_of(depth.begin(), depth.end(), [](float v) { return v == -1.0f; }));
    // Slots of a used pixel.
    WriteSegmentSlots(many, 16, color.data(), depth.data(), &count);
    CHECK(count == 4.0f);
    CHECK(depth[0] == 0.0f && depth[7] == static_cast<float>(120 * ds) && depth[8] == -1.0f);
    CHECK(color[4 * 4] == 0.0f && color[3] > 0.0f);
    // Equal Opacity: segments of about equal opacity share on a long uniform ray.
    if (mode == DepthSegmentMode::EqualOpacity)
    {
      ss.MaximumSegments = 4;
      std::vector<Sample> uniform;
      for (int i = 0; i < 400; ++i)
      {
        const double a = 0.01;
        uniform.push_back(Sample{ a, { a, a, a }, i * ds, (i + 1) * ds, 0 });
      }
      const auto eq = Segments(uniform, ss);
      CHECK(eq.size() == 4);
      double T = 1.0, total = 1.0;
      for (const auto& s : uniform)
      {
        total *= 1.0 - s.Alpha;
      }
      for (const auto& s : eq)
      {
        const double share = T * s.Color[3] / (1.0 - total);
        // Block granularity: the front block (4 samples of alpha 0.01) holds 3.9 % of the
        // opacity seen, so a share is 1/4 within one block's share.
        std::cout << "Equal Opacity share " << share << std::endl;
        CHECK(std::fabs(share - 0.25) <= 0.04);
        T *= 1.0 - s.Color[3];
      }
    }
  }
}

/// A smooth field with NaN voxels.
struct NanVolume
{
  std::vector<float> Values;
  VolumeGrid Grid;
  NanVolume()
  {
    const int dims[3] = { 30, 28, 26 };
    const double spacing[3] = { 1.0, 1.1, 0.9 };
    const double origin[3] = { 0.0, 0.0, 0.0 };
    const double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    Values.resize(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
    std::size_t id = 0;
    for (int k = 0; k < dims[2]; ++k)
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i, ++id)
        {
          const double x = i - 15.0, y = j * 1.1 - 15.0, z = k * 0.9 - 12.0;
          Values[id] = static_cast<float>(std::sqrt(x * x + y * y + z * z) + 2.0 * std::sin(0.5 * x));
          if ((i * 7 + j * 3 + k * 5) % 23 == 0 || (i > 12 && i < 15 && j > 10 && j < 14))
          {
            Values[id] = std::numeric_limits<float>::quiet_NaN();
          }
        }
    for (int a = 0; a < 3; ++a)
      Grid.Dims[a] = dims[a];
    Grid.Values = Values.data();
    Grid.SetGeometry(origin, spacing, direction);
    Grid.HasNonFinite = true;
  }
};

struct Traced
{
  PixelProxy Px;
  std::vector<DepthSegment> Runs;
};

Traced Integrate(const VolumeGrid& grid, const Ray& r, double t0, double t1, double own0,
  double own1, const IntegrationSettings& s, const SegmentSettings& ss)
{
  Traced out;
  SegmentAccumulator acc;
  acc.Configure(ss);
  out.Px.Reset(s.Binning->Count(), 0);
  out.Px.Segments = &acc;
  RayIntegrator::Integrate(grid, r, t0, t1, own0, own1, s, out.Px, nullptr);
  out.Runs = acc.Runs();
  out.Px.Segments = nullptr;
  return out;
}

void SplitChecks()
{
  NanVolume vol;
  const int L = 6;
  const IntervalBinning binning = IntervalBinning::Uniform(0.0, 25.0, L);
  const int tableSize = 256;
  std::vector<float> rgb(3 * tableSize), light(tableSize), dense(tableSize);
  for (int i = 0; i < tableSize; ++i)
  {
    const double f = static_cast<double>(i) / (tableSize - 1);
    rgb[3 * i] = static_cast<float>(f);
    rgb[3 * i + 1] = static_cast<float>(0.5 + 0.5 * std::sin(6.0 * f));
    rgb[3 * i + 2] = static_cast<float>(1.0 - f);
    light[i] = static_cast<float>(0.03 * f + 0.002);
    dense[i] = static_cast<float>(f < 0.35 ? 0.9 : 0.02);
  }
  const double ds = 0.41;
  TransferTables lightTables, denseTables;
  lightTables.Set(0.0, 25.0, light, rgb, 1.0, ds);
  denseTables.Set(0.0, 25.0, dense, rgb, 1.0, ds);
  CameraSpec spec;
  spec.Model = CameraModelType::Perspective;
  spec.Position = glm::dvec3(-30.0, -20.0, 50.0);
  spec.FocalPoint = glm::dvec3(15.0, 15.0, 11.0);
  spec.ViewUp = glm::dvec3(0, 0, 1);
  spec.ViewAngle = 30.0;
  spec.Width = 16;
  spec.Height = 14;
  const ProxyCamera camera(spec);
  ProxyLayout layout;
  layout.Opacity = true;
  layout.Reference = true;
  for (const TransferTables* tables : { &lightTables, &denseTables })
  {
    IntegrationSettings s;
    s.SampleDistance = ds;
    s.Tables = tables;
    s.Binning = &binning;
    s.ComputeAttenuation = false;
    s.ComputeDepth = false;
    for (DepthSegmentMode mode : Modes)
    {
      for (int S : { 4, 16 })
      {
        SegmentSettings ss;
        ss.Mode = mode;
        ss.MaximumSegments = S;
        ss.SampleDistance = ds;
        layout.Segments = ss;
        int rays = 0, countMismatch = 0;
        double worstValue = 0.0, worstReference = 0.0, worstComposed = 0.0;
        std::vector<PartialProxyImage> pieces(7);
        std::vector<std::vector<DepthSegment>> serialSegments;
        for (int j = 0; j < spec.Height; ++j)
        {
          for (int i = 0; i < spec.Width; ++i)
          {
            const Ray r = camera.PixelRay(i + 0.5, j + 0.5);
            double t0, t1;
            if (!RayIntegrator::IntersectGrid(vol.Grid, r, t0, t1))
            {
              continue;
            }
            const std::int32_t pixel = static_cast<std::int32_t>(serialSegments.size());
            const double inf = std::numeric_limits<double>::infinity();
            Traced serial = Integrate(vol.Grid, r, t0, t1, t0, inf, s, ss);
            std::vector<DepthSegment> reduced = serial.Runs;
            ReduceRuns(reduced, ss);
            double rgba[4];
            CompositeSegments(reduced.data(), reduced.size(), rgba);
            for (int c = 0; c < 4; ++c)
            {
              worstReference = std::max(worstReference, std::fabs(rgba[c] - serial.Px.Reference[c]));
            }
            serialSegments.push_back(reduced);
            ++rays;
            for (int parts : { 2, 3, 7 })
            {
              std::vector<double> bounds{ t0 };
              for (int p = 1; p < parts; ++p)
              {
                bounds.push_back(t0 + (t1 - t0) * p / parts + 0.013 * p);
              }
              bounds.push_back(inf);
              std::vector<DepthSegment> joined;
              for (int p = 0; p < parts; ++p)
              {
                Traced piece = Integrate(vol.Grid, r, t0, t1, bounds[p], bounds[p + 1], s, ss);
                AppendRuns(joined, piece.Runs.data(), piece.Runs.size(), ss);
                if (parts == 7)
                {
                  PartialProxyImage& part = pieces[p];
                  part.Pixels.push_back(pixel);
                  part.Entry.push_back(bounds[p]);
                  part.Values.push_back(static_cast<float>(piece.Px.Opacity));
                  for (int c = 0; c < 4; ++c)
                  {
                    part.Values.push_back(static_cast<float>(piece.Px.Reference[c]));
                  }
                  part.SegmentCounts.push_back(static_cast<std::int32_t>(piece.Runs.size()));
                  part.SegmentRuns.insert(part.SegmentRuns.end(), piece.Runs.begin(), piece.Runs.end());
                }
              }
              ReduceRuns(joined, ss);
              if (joined.size() != reduced.size())
              {
                ++countMismatch;
                continue;
              }
              for (std::size_t k = 0; k < joined.size(); ++k)
              {
                for (int c = 0; c < 4; ++c)
                {
                  worstValue = std::max(worstValue, std::fabs(joined[k].Color[c] - reduced[k].Color[c]));
                }
                worstValue = std::max(worstValue, std::fabs(joined[k].Near - reduced[k].Near));
                worstValue = std::max(worstValue, std::fabs(joined[k].Far - reduced[k].Far));
              }
            }
          }
        }
        // Through the wire format and the composition of seven pieces.
        std::vector<PartialProxyImage> received(pieces.size());
        for (std::size_t p = 0; p < pieces.size(); ++p)
        {
          std::vector<char> bytes;
          pieces[p].Serialize(layout, bytes);
          std::string why;
          CHECK(received[p].Deserialize(layout, bytes.data(), bytes.size(), serialSegments.size(), &why));
          CHECK(received[p].SegmentRuns.size() == pieces[p].SegmentRuns.size());
          if (p == 0 && !pieces[p].SegmentCounts.empty())
          {
            // A run count that does not match the bytes is refused.
            std::vector<char> bad = bytes;
            const std::size_t countAt = bad.size() - pieces[p].SegmentRuns.size() * sizeof(DepthSegment) -
              pieces[p].SegmentCounts.size() * sizeof(std::int32_t);
            std::int32_t c;
            std::memcpy(&c, bad.data() + countAt, 4);
            c += 1;
            std::memcpy(bad.data() + countAt, &c, 4);
            PartialProxyImage refused;
            CHECK(!refused.Deserialize(layout, bad.data(), bad.size(), serialSegments.size(), &why));
          }
        }
        const std::size_t n = serialSegments.size();
        std::vector<float> color(n * 4 * S), depth(n * 2 * S), count(n), op(n), ref(4 * n);
        ProxyImageBuffers out;
        out.Opacity = op.data();
        out.Reference = ref.data();
        out.SegmentColor = color.data();
        out.SegmentDepth = depth.data();
        out.SegmentCount = count.data();
        ComposePartialImages(received, layout, n, out);
        for (std::size_t p = 0; p < n; ++p)
        {
          std::vector<float> sc(4 * S), sd(2 * S);
          float scount;
          WriteSegmentSlots(serialSegments[p], S, sc.data(), sd.data(), &scount);
          if (scount != count[p])
          {
            ++countMismatch;
            continue;
          }
          for (int k = 0; k < 4 * S; ++k)
          {
            worstComposed = std::max(worstComposed, std::fabs(double(sc[k]) - color[p * 4 * S + k]));
          }
          for (int k = 0; k < 2 * S; ++k)
          {
            worstComposed = std::max(worstComposed,
              std::fabs(double(sd[k]) - depth[p * 2 * S + k]) / std::max(1.0, std::fabs(double(sd[k]))));
          }
        }
        std::cout << (tables == &lightTables ? "light" : "dense") << ", " << ModeName(mode)
                  << ", S = " << S << ": " << rays << " rays with NaN voxels, split 2/3/7: count "
                  << "mismatches " << countMismatch << ", max |pieces - serial| " << worstValue
                  << ", composed (float slots) " << worstComposed
                  << ", |composite - Reference| " << worstReference << std::endl;
        CHECK(rays > 100);
        CHECK(countMismatch == 0);
        CHECK(worstValue <= 1e-12);
        CHECK(worstComposed <= 2e-7);
        CHECK(worstReference <= 1.001e-6);
      }
    }
  }
}
}

int main()
{
  std::mt19937 rng(11);
  SyntheticChecks(rng);
  EdgeCases();
  SplitChecks();
  return testing::Finish("TestCoreDepthSegments");
}
