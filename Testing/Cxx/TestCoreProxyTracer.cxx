// The VTK-free trace of a proxy image (ProxyTracer) and the framing of a volume
// (ProxyCamera::FrameBounds):
// - progress is reported once per chunk of rows (min(height, 40) chunks), increasing, ending at 1;
// - the abort callback is asked after every chunk; when it says stop, Trace returns false right
//   after that chunk and the rows of later chunks are not written;
// - a ParallelFor callback that hands the rows out in other pieces and orders gives the same
//   buffers, bit for bit, as the tracer's own serial loop;
// - the volume sampled in its own scalar type (uint8, int16, double) gives the same buffers, bit
//   for bit, as its float copy, and ScalarStatistics counts a double too large for a float as
//   non-finite, as the float copy held it;
// - FrameBounds places a missing camera as vtkRenderer::ResetCamera does and sets the
//   distortion camera's near depth to the nearest corner.
#include "ProxyCamera.h"
#include "ProxyTracer.h"
#include "TestHelpers.h"
#include "VolumeSampler.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace proxyimages;

namespace
{
const int Dims[3] = { 24, 20, 18 };

double Field(int i, int j, int k)
{
  const double x = i - 11.5, y = j - 9.5, z = k - 8.5;
  return 200.0 - 18.0 * std::sqrt(x * x + y * y + z * z) + 5.0 * std::sin(0.7 * i);
}

/// The field rounded to integers, in type T.
template <typename T>
std::vector<T> Volume()
{
  std::vector<T> v;
  for (int k = 0; k < Dims[2]; ++k)
    for (int j = 0; j < Dims[1]; ++j)
      for (int i = 0; i < Dims[0]; ++i)
        v.push_back(static_cast<T>(std::max(0.0, std::floor(Field(i, j, k) + 0.5))));
  return v;
}

struct Scene
{
  GridGeometry Geometry;
  CameraSpec Spec;
  TransferTables Tables;
  IntervalBinning Binning = IntervalBinning::Uniform(0.0, 255.0, 8);
  IntegrationSettings Settings;

  Scene(int width, int height)
  {
    const double origin[3] = { -3.0, 1.0, 2.0 };
    const double spacing[3] = { 1.0, 1.2, 0.9 };
    const double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    for (int a = 0; a < 3; ++a)
      Geometry.Dims[a] = Dims[a];
    Geometry.SetGeometry(origin, spacing, direction);
    Spec.Width = width;
    Spec.Height = height;
    Spec.Position = Spec.FocalPoint = glm::dvec3(0.0); // framed by FrameBounds
    Spec.ViewUp = glm::dvec3(0.3, 1.0, 0.1);
    ProxyCamera::FrameBounds(Spec, Geometry.WorldCorners());
    std::vector<float> opacity(256), rgb(3 * 256);
    for (int i = 0; i < 256; ++i)
    {
      opacity[i] = i < 60 ? 0.0f : 0.02f * (i - 60) / 195.0f;
      rgb[3 * i] = i / 255.0f;
      rgb[3 * i + 1] = 0.5f;
      rgb[3 * i + 2] = 1.0f - i / 255.0f;
    }
    Tables.Set(0.0, 255.0, opacity, rgb, 1.0, 0.5);
    Settings.SampleDistance = 0.5;
    Settings.Tables = &Tables;
    Settings.Binning = &Binning;
    Settings.IsoValues = { 120.0, 170.0 };
  }
};

struct Buffers
{
  std::vector<float> Depth, Attenuation, Opacity, Reference;
  explicit Buffers(int pixels, float fill = -7.0f)
    : Depth(2 * pixels, fill)
    , Attenuation(8 * pixels, fill)
    , Opacity(pixels, fill)
    , Reference(4 * pixels, fill)
  {
  }
  ProxyImageBuffers Pointers()
  {
    ProxyImageBuffers b;
    b.Depth = Depth.data();
    b.Attenuation = Attenuation.data();
    b.Opacity = Opacity.data();
    b.Reference = Reference.data();
    return b;
  }
  bool operator==(const Buffers& o) const
  {
    auto same = [](const std::vector<float>& a, const std::vector<float>& b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
    };
    return same(Depth, o.Depth) && same(Attenuation, o.Attenuation) && same(Opacity, o.Opacity) &&
      same(Reference, o.Reference);
  }
};

template <typename T>
Buffers Trace(const Scene& scene, const std::vector<T>& values, long long* samples = nullptr,
  const ProxyTracer::ParallelForCallback& parallelFor = nullptr)
{
  const ProxyCamera camera(scene.Spec);
  VolumeSampler<T> sampler;
  static_cast<GridGeometry&>(sampler) = scene.Geometry;
  sampler.Values = values.data();
  Buffers out(scene.Spec.Width * scene.Spec.Height);
  ProxyTracer tracer(camera, scene.Geometry, scene.Settings);
  tracer.SetOutput(out.Pointers(), 8);
  tracer.SetVolume(sampler);
  if (parallelFor)
  {
    tracer.SetParallelFor(parallelFor);
  }
  CHECK(tracer.Trace());
  if (samples)
  {
    *samples = tracer.GetNumberOfSamples();
  }
  return out;
}

void TestProgressAndAbort()
{
  const int W = 16, H = 57; // 40 chunks of 1 or 2 rows
  const Scene scene(W, H);
  const ProxyCamera camera(scene.Spec);
  const std::vector<float> values = Volume<float>();
  VolumeGrid grid;
  static_cast<GridGeometry&>(grid) = scene.Geometry;
  grid.Values = values.data();

  // Progress: one call per chunk, increasing, ending at exactly 1; the buffers as without it.
  Buffers out(W * H);
  ProxyTracer tracer(camera, scene.Geometry, scene.Settings);
  tracer.SetOutput(out.Pointers(), 8);
  tracer.SetVolume(grid);
  std::vector<double> progress;
  int asked = 0;
  tracer.SetProgressCallback([&](double f) { progress.push_back(f); });
  tracer.SetAbortCallback([&]() {
    ++asked;
    return false;
  });
  CHECK(tracer.Trace());
  CHECK(static_cast<int>(progress.size()) == ProxyTracer::MaximumChunks);
  CHECK(asked == ProxyTracer::MaximumChunks);
  bool increasing = true;
  for (std::size_t i = 1; i < progress.size(); ++i)
  {
    increasing = increasing && progress[i] > progress[i - 1];
  }
  CHECK(increasing);
  CHECK(!progress.empty() && progress.front() > 0.0 && progress.back() == 1.0);
  long long samples = 0;
  CHECK(out == Trace(scene, values, &samples));
  CHECK(samples > 0 && tracer.GetNumberOfSamples() == samples);
  bool hit = false;
  for (float o : out.Opacity)
  {
    hit = hit || o > 0.0f;
  }
  CHECK(hit);

  // Fewer rows than chunks: one chunk per row.
  {
    const Scene small(W, 5);
    const ProxyCamera smallCamera(small.Spec);
    Buffers b(W * 5);
    ProxyTracer t(smallCamera, small.Geometry, small.Settings);
    t.SetOutput(b.Pointers(), 8);
    t.SetVolume(grid);
    int calls = 0;
    t.SetProgressCallback([&](double) { ++calls; });
    CHECK(t.Trace());
    CHECK(calls == 5);
  }

  // Abort after the third chunk: Trace returns false, no further chunk is traced or reported.
  Buffers aborted(W * H);
  ProxyTracer stopped(camera, scene.Geometry, scene.Settings);
  stopped.SetOutput(aborted.Pointers(), 8);
  stopped.SetVolume(grid);
  progress.clear();
  asked = 0;
  stopped.SetProgressCallback([&](double f) { progress.push_back(f); });
  stopped.SetAbortCallback([&]() { return ++asked == 3; });
  CHECK(!stopped.Trace());
  CHECK(progress.size() == 3 && asked == 3);
  const long long rowsDone = static_cast<long long>(H) * 3 / ProxyTracer::MaximumChunks;
  bool doneWritten = true, restUntouched = true;
  for (long long id = 0; id < static_cast<long long>(W) * H; ++id)
  {
    if (id < rowsDone * W)
    {
      doneWritten = doneWritten && aborted.Opacity[id] == out.Opacity[id];
    }
    else
    {
      restUntouched = restUntouched && aborted.Opacity[id] == -7.0f;
    }
  }
  CHECK(doneWritten);
  CHECK(restUntouched);
  CHECK(stopped.GetNumberOfSamples() < samples); // only the first chunks (their rows may miss the volume)

  // A ParallelFor that hands the rows out one at a time, last first: the same buffers.
  int pieces = 0;
  const Buffers parallel = Trace(scene, values, nullptr,
    [&](long long begin, long long end, const ProxyTracer::RowsFunction& rows) {
      for (long long r = end - 1; r >= begin; --r)
      {
        rows(r, r + 1);
        ++pieces;
      }
    });
  CHECK(pieces == H);
  CHECK(parallel == out);
}

void TestScalarTypes()
{
  const Scene scene(20, 18);
  const Buffers asFloat = Trace(scene, Volume<float>());
  CHECK(Trace(scene, Volume<unsigned char>()) == asFloat);
  CHECK(Trace(scene, Volume<short>()) == asFloat);
  CHECK(Trace(scene, Volume<double>()) == asFloat);
  CHECK(Trace(scene, Volume<unsigned long long>()) == asFloat);

  // The statistics read voxels as the float copy held them.
  const std::vector<double> big = { 1.0, -2.5, 1e300, std::numeric_limits<double>::quiet_NaN(), 7.0 };
  ScalarStatistics stats;
  stats.Add(big.data(), big.size());
  CHECK(stats.NonFinite == 2);
  CHECK(stats.Range[0] == -2.5 && stats.Range[1] == 7.0);
  const std::vector<unsigned char> bytes = { 3, 250, 9 };
  ScalarStatistics byteStats;
  byteStats.Add(bytes.data(), bytes.size());
  CHECK(byteStats.NonFinite == 0 && byteStats.Range[0] == 3.0 && byteStats.Range[1] == 250.0);
  CHECK(VoxelValue(16777217) == 16777216.0f); // as a float copy rounds it
}

void TestFrameBounds()
{
  std::array<glm::dvec3, 8> corners;
  for (int c = 0; c < 8; ++c)
  {
    corners[c] = glm::dvec3((c & 1) ? 10.0 : 0.0, (c & 2) ? 20.0 : 0.0, (c & 4) ? 30.0 : 0.0);
  }
  double bounds[6];
  CornerBounds(corners, bounds);
  CHECK(bounds[0] == 0.0 && bounds[1] == 10.0 && bounds[2] == 0.0 && bounds[3] == 20.0 &&
    bounds[4] == 0.0 && bounds[5] == 30.0);
  const double diagonal = std::sqrt(100.0 + 400.0 + 900.0);
  CHECK(std::fabs(BoundsDiagonal(bounds) - diagonal) < 1e-12);

  // No camera (Position == FocalPoint): vtkRenderer::ResetCamera's placement, looking down -Z.
  CameraSpec spec;
  spec.Position = spec.FocalPoint = glm::dvec3(1.0, 2.0, 3.0);
  spec.ViewUp = glm::dvec3(0.0, 0.0, 2.0); // parallel to the view direction: replaced by +Y
  spec.ViewAngle = 30.0;
  ProxyCamera::FrameBounds(spec, corners);
  const double radius = 0.5 * diagonal;
  const double distance = radius / std::sin(15.0 * 3.14159265358979323846 / 180.0);
  CHECK(spec.FocalPoint == glm::dvec3(5.0, 10.0, 15.0));
  CHECK(std::fabs(spec.Position.z - (15.0 + distance)) < 1e-9);
  CHECK(spec.Position.x == 5.0 && spec.Position.y == 10.0);
  CHECK(std::fabs(spec.ParallelScale - radius) < 1e-12);
  CHECK(spec.ViewUp == glm::dvec3(0.0, 1.0, 0.0));
  // z0 is the farthest corner's depth (the distortion camera covers the pinhole frame).
  CHECK(std::fabs(spec.DistortionNearDepth - (distance + 15.0)) < 1e-9);

  // An invalid view angle frames with 30 degrees.
  CameraSpec wide;
  wide.Position = wide.FocalPoint = glm::dvec3(0.0);
  wide.ViewAngle = 200.0;
  ProxyCamera::FrameBounds(wide, corners);
  CHECK(std::fabs(wide.Position.z - (15.0 + distance)) < 1e-9);

  // A given camera is kept; z0 is the depth of the farthest corner.
  CameraSpec given;
  given.Position = glm::dvec3(5.0, 10.0, -50.0);
  given.FocalPoint = glm::dvec3(5.0, 10.0, 0.0);
  given.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  ProxyCamera::FrameBounds(given, corners);
  CHECK(given.Position == glm::dvec3(5.0, 10.0, -50.0));
  CHECK(given.FocalPoint == glm::dvec3(5.0, 10.0, 0.0));
  CHECK(std::fabs(given.DistortionNearDepth - 80.0) < 1e-12);

  // A camera inside the box: the farthest corner, 15 ahead.
  CameraSpec inside = given;
  inside.Position = glm::dvec3(5.0, 10.0, 15.0);
  inside.FocalPoint = glm::dvec3(5.0, 10.0, 20.0);
  ProxyCamera::FrameBounds(inside, corners);
  CHECK(std::fabs(inside.DistortionNearDepth - 15.0) < 1e-12);
  std::string why;
  CHECK(ProxyCamera::Validate(inside, &why));
  // The box wholly behind the camera: z0 stays positive (1e-3 of the diagonal).
  CameraSpec behind = given;
  behind.Position = glm::dvec3(5.0, 10.0, 40.0);
  behind.FocalPoint = glm::dvec3(5.0, 10.0, 50.0);
  ProxyCamera::FrameBounds(behind, corners);
  CHECK(std::fabs(behind.DistortionNearDepth - 1e-3 * diagonal) < 1e-15);
  CHECK(ProxyCamera::Validate(behind, &why));
}
}

int main()
{
  TestProgressAndAbort();
  TestScalarTypes();
  TestFrameBounds();
  return testing::Finish("TestCoreProxyTracer");
}
