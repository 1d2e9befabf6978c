/**
 * Invariants of every output of the generator, on several volumes (float and integer scalars,
 * anisotropic spacing, non-zero origin, a spike/background distribution with equal-count
 * intervals) and cameras (perspective, orthographic, volume distortion, the default framing):
 * - the output is W x H x 1 with spacing 1 and origin 0; the arrays are float32 with the
 *   contract's component counts;
 * - no NaN or Inf in any point array;
 * - Attenuation components in [0, 1] and summing to Opacity within 1e-5; Opacity and Reference
 *   in [0, 1]; Reference alpha == Opacity; premultiplied colour <= alpha;
 * - Depth is -1 or inside the ray's segment through the volume; Distortion is -1 exactly where
 *   Depth is -1, and >= 0 elsewhere;
 * - background pixels (rays that miss the volume's box, found by an independent slab test):
 *   Depth -1, Distortion -1, Attenuation 0, Opacity 0, Reference 0;
 * - the field data has every entry of the contract (DESIGN.md section 3) with the right sizes
 *   and values: IntervalEdges L+1 strictly increasing, VolumeBounds the input's bounds, etc.
 */
#include "ProxyCamera.h"
#include "ProxyFieldData.h"
#include "TestHelpers.h"
#include "VtkTestHelpers.h"
#include "vtkProxyImageGenerator.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace proxyimages;

namespace
{
vtkDataArray* FieldArray(vtkFieldData* fd, const char* name, vtkIdType size)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  if (!a)
  {
    std::cerr << "field data array " << name << " is missing" << std::endl;
    CHECK(a != nullptr);
    return nullptr;
  }
  if (size >= 0 && a->GetNumberOfTuples() * a->GetNumberOfComponents() != size)
  {
    std::cerr << "field data array " << name << " has " << a->GetNumberOfTuples() << " values, expected "
              << size << std::endl;
    CHECK(false);
  }
  return a;
}

double Value(vtkFieldData* fd, const char* name, int i = 0)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && i < a->GetNumberOfTuples() ? a->GetComponent(i, 0) : std::nan("");
}

/// Ray/box slab test; returns false on a miss. `grow` widens the box on every side.
bool RayBox(const Ray& r, const double b[6], double grow, double& t0, double& t1)
{
  t0 = 0.0;
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const double lo = b[2 * a] - grow, hi = b[2 * a + 1] + grow;
    if (std::fabs(r.Direction[a]) < 1e-14)
    {
      if (r.Origin[a] < lo || r.Origin[a] > hi)
        return false;
      continue;
    }
    double ta = (lo - r.Origin[a]) / r.Direction[a], tb = (hi - r.Origin[a]) / r.Direction[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0;
}

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Volume;
  int Model;
  double K;
  bool DefaultCamera;
  glm::dvec3 Eye, Focal, Up;
  double Angle, Scale;
  int W, H, L;
  int Spacing;
  std::vector<double> Iso;
  bool CustomMaps;
  double SampleDistance;
  double IntervalRange[2] = { 0.0, 0.0 }; ///< (0, 0): the scalar range
};

void Run(const Case& c)
{
  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<testing::MessageObserver> messages;
  messages->Watch(gen);
  gen->SetInputData(c.Volume);
  gen->SetCameraModel(c.Model);
  if (!c.DefaultCamera)
  {
    gen->SetCameraPosition(c.Eye.x, c.Eye.y, c.Eye.z);
    gen->SetCameraFocalPoint(c.Focal.x, c.Focal.y, c.Focal.z);
    gen->SetCameraViewUp(c.Up.x, c.Up.y, c.Up.z);
  }
  gen->SetCameraViewAngle(c.Angle);
  gen->SetCameraParallelScale(c.Scale);
  gen->SetDistortionStrength(c.K);
  gen->SetImageSize(c.W, c.H);
  gen->SetNumberOfIntervals(c.L);
  gen->SetIntervalSpacing(c.Spacing);
  gen->SetNumberOfIsoValues(static_cast<int>(c.Iso.size()));
  for (std::size_t l = 0; l < c.Iso.size(); ++l)
    gen->SetIsoValue(static_cast<int>(l), c.Iso[l]);
  gen->SetSampleDistance(c.SampleDistance);
  gen->SetIntervalRange(c.IntervalRange[0], c.IntervalRange[1]);
  const double unit = 1.7;
  gen->SetScalarOpacityUnitDistance(unit);
  double range[2];
  c.Volume->GetPointData()->GetScalars()->GetRange(range);
  vtkNew<vtkPiecewiseFunction> otf;
  vtkNew<vtkColorTransferFunction> ctf;
  if (c.CustomMaps)
  {
    // Steep and saturating in places: exercises full opacity and early termination.
    otf->AddPoint(range[0], 0.0);
    otf->AddPoint(range[0] + 0.3 * (range[1] - range[0]), 0.02);
    otf->AddPoint(range[0] + 0.6 * (range[1] - range[0]), 1.0);
    otf->AddPoint(range[1], 0.4);
    ctf->AddRGBPoint(range[0], 0, 0, 0);
    ctf->AddRGBPoint(0.5 * (range[0] + range[1]), 1, 1, 1);
    ctf->AddRGBPoint(range[1], 1, 0.2, 0);
    gen->SetScalarOpacityFunction(otf);
    gen->SetColorTransferFunction(ctf);
  }
  gen->Update();
  CHECK(messages->Errors == 0);
  vtkImageData* out = gen->GetOutput();

  // ---- Geometry of the output -----------------------------------------------------------------
  int dims[3];
  out->GetDimensions(dims);
  CHECK(dims[0] == c.W && dims[1] == c.H && dims[2] == 1);
  double sp[3], org[3];
  out->GetSpacing(sp);
  out->GetOrigin(org);
  CHECK(sp[0] == 1.0 && sp[1] == 1.0 && sp[2] == 1.0);
  CHECK(org[0] == 0.0 && org[1] == 0.0 && org[2] == 0.0);
  const vtkIdType n = static_cast<vtkIdType>(c.W) * c.H;
  const int nIso = static_cast<int>(c.Iso.size());
  const bool isVD = c.Model == vtkProxyImageGenerator::VOLUME_DISTORTION;

  vtkPointData* pd = out->GetPointData();
  auto arr = [&](const char* name, int comps) -> vtkFloatArray* {
    vtkDataArray* a = pd->GetArray(name);
    vtkFloatArray* f = vtkFloatArray::SafeDownCast(a);
    if (!f)
    {
      std::cerr << c.Name << ": point array " << name << " missing or not float32" << std::endl;
      CHECK(false);
      return nullptr;
    }
    CHECK(f->GetNumberOfComponents() == comps);
    CHECK(f->GetNumberOfTuples() == n);
    return f;
  };
  vtkFloatArray* depth = nIso > 0 ? arr("Depth", nIso) : nullptr;
  vtkFloatArray* dist = (nIso > 0 && isVD) ? arr("Distortion", nIso) : nullptr;
  if (!isVD || nIso == 0)
    CHECK(pd->GetArray("Distortion") == nullptr);
  if (nIso == 0)
    CHECK(pd->GetArray("Depth") == nullptr);
  vtkFloatArray* att = arr("Attenuation", c.L);
  vtkFloatArray* op = arr("Opacity", 1);
  vtkFloatArray* ref = arr("Reference", 4);
  if (!att || !op || !ref || (nIso > 0 && !depth) || (isVD && nIso > 0 && !dist))
  {
    return;
  }

  // ---- No NaN/Inf anywhere ---------------------------------------------------------------------
  long long nonFinite = 0;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* d = pd->GetArray(a);
    for (vtkIdType t = 0; d && t < d->GetNumberOfTuples(); ++t)
      for (int k = 0; k < d->GetNumberOfComponents(); ++k)
        nonFinite += !std::isfinite(d->GetComponent(t, k));
  }
  CHECK(nonFinite == 0);

  // ---- Field data ------------------------------------------------------------------------------
  vtkFieldData* fd = out->GetFieldData();
  vtkStringArray* model = vtkStringArray::SafeDownCast(fd->GetAbstractArray("CameraModel"));
  CHECK(model && model->GetNumberOfValues() == 1);
  if (model)
    CHECK(model->GetValue(0) == CameraModelName(static_cast<CameraModelType>(c.Model)));
  FieldArray(fd, "CameraPosition", 3);
  FieldArray(fd, "CameraFocalPoint", 3);
  FieldArray(fd, "CameraViewUp", 3);
  FieldArray(fd, "CameraViewAngle", 1);
  FieldArray(fd, "CameraParallelScale", 1);
  FieldArray(fd, "DistortionStrength", 1);
  FieldArray(fd, "DistortionNearDepth", 1);
  FieldArray(fd, "IntervalEdges", c.L + 1);
  FieldArray(fd, "IsoValues", nIso);
  FieldArray(fd, "ScalarRange", 2);
  FieldArray(fd, "ScalarOpacityUnitDistance", 1);
  FieldArray(fd, "SampleDistance", 1);
  FieldArray(fd, "VolumeBounds", 6);
  std::vector<double> edges;
  for (int k = 0; k <= c.L; ++k)
    edges.push_back(Value(fd, "IntervalEdges", k));
  bool increasing = true;
  for (int k = 1; k <= c.L; ++k)
    increasing = increasing && edges[k] > edges[k - 1];
  CHECK(increasing);
  CHECK_NEAR(Value(fd, "ScalarRange", 0), range[0], 1e-6 * (1 + std::fabs(range[0])));
  CHECK_NEAR(Value(fd, "ScalarRange", 1), range[1], 1e-6 * (1 + std::fabs(range[1])));
  if (c.IntervalRange[1] > c.IntervalRange[0])
  {
    CHECK_NEAR(edges.front(), c.IntervalRange[0], 1e-12);
    CHECK_NEAR(edges.back(), c.IntervalRange[1], 1e-12);
  }
  else if (range[1] > range[0])
  {
    CHECK_NEAR(edges.front(), range[0], 1e-6 * (1 + std::fabs(range[0])));
    CHECK_NEAR(edges.back(), range[1], 1e-6 * (1 + std::fabs(range[1])));
  }
  for (int l = 0; l < nIso; ++l)
    CHECK(Value(fd, "IsoValues", l) == c.Iso[l]);
  CHECK(Value(fd, "ScalarOpacityUnitDistance") == unit);
  double spacing[3];
  c.Volume->GetSpacing(spacing);
  const double expectedDs = c.SampleDistance > 0
    ? c.SampleDistance
    : 0.5 * std::min(spacing[0], std::min(spacing[1], spacing[2]));
  CHECK_NEAR(Value(fd, "SampleDistance"), expectedDs, 1e-12);
  CHECK(Value(fd, "DistortionStrength") == c.K);
  double bounds[6];
  c.Volume->GetBounds(bounds);
  for (int i = 0; i < 6; ++i)
    CHECK_NEAR(Value(fd, "VolumeBounds", i), bounds[i], 1e-9 * (1 + std::fabs(bounds[i])));

  CameraSpec spec;
  std::string why;
  CHECK(proxyimages::fielddata::ReadCamera(out, spec, why));
  CHECK(spec.Model == static_cast<CameraModelType>(c.Model));
  CHECK(spec.Width == c.W && spec.Height == c.H);
  CHECK(ProxyCamera::Validate(spec, &why));
  const ProxyCamera cam(spec);
  // The recorded view up is the orthogonalised one.
  CHECK_NEAR(glm::length(spec.ViewUp), 1.0, 1e-9);
  CHECK_NEAR(glm::dot(spec.ViewUp, cam.Forward()), 0.0, 1e-9);
  if (!c.DefaultCamera)
  {
    CHECK(spec.Position == c.Eye && spec.FocalPoint == c.Focal);
  }

  // ---- Per-pixel invariants ------------------------------------------------------------------------
  double maxSumErr = 0.0, maxAlphaErr = 0.0, maxPremul = 0.0;
  double minV = std::numeric_limits<double>::infinity(), maxV = -minV;
  double maxDepthOutside = 0.0;
  long long background = 0, bgWrong = 0, depthWrong = 0, distWrong = 0, hits = 0, inside = 0;
  const double diag = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  for (int j = 0; j < c.H; ++j)
  {
    for (int i = 0; i < c.W; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * c.W + i;
      double sum = 0.0;
      for (int k = 0; k < c.L; ++k)
      {
        const double a = att->GetComponent(id, k);
        minV = std::min(minV, a);
        maxV = std::max(maxV, a);
        sum += a;
      }
      const double o = op->GetValue(id);
      minV = std::min(minV, o);
      maxV = std::max(maxV, o);
      maxSumErr = std::max(maxSumErr, std::fabs(sum - o));
      for (int k = 0; k < 4; ++k)
      {
        const double r = ref->GetComponent(id, k);
        minV = std::min(minV, r);
        maxV = std::max(maxV, r);
      }
      const double alpha = ref->GetComponent(id, 3);
      maxAlphaErr = std::max(maxAlphaErr, std::fabs(alpha - o));
      for (int k = 0; k < 3; ++k)
        maxPremul = std::max(maxPremul, ref->GetComponent(id, k) - alpha);

      const Ray ray = cam.PixelRay(i + 0.5, j + 0.5);
      double t0, t1;
      const bool nearBox = RayBox(ray, bounds, 1e-6 * diag, t0, t1);
      if (!nearBox)
      {
        ++background;
        bool ok = o == 0.0;
        for (int k = 0; k < c.L; ++k)
          ok = ok && att->GetComponent(id, k) == 0.0;
        for (int k = 0; k < 4; ++k)
          ok = ok && ref->GetComponent(id, k) == 0.0;
        for (int l = 0; l < nIso; ++l)
        {
          ok = ok && depth->GetComponent(id, l) == -1.0;
          if (dist)
            ok = ok && dist->GetComponent(id, l) == -1.0;
        }
        bgWrong += !ok;
        continue;
      }
      ++inside;
      for (int l = 0; l < nIso; ++l)
      {
        const double d = depth->GetComponent(id, l);
        if (d == -1.0)
        {
          if (dist && dist->GetComponent(id, l) != -1.0)
            ++distWrong;
          continue;
        }
        if (!(d >= 0.0))
        {
          ++depthWrong;
          continue;
        }
        ++hits;
        // A hit lies on the ray's segment through the volume.
        maxDepthOutside = std::max(maxDepthOutside, std::max(t0 - d, d - t1));
        if (dist && !(dist->GetComponent(id, l) >= 0.0))
          ++distWrong;
      }
    }
  }
  std::cout << c.Name << ": " << c.W << "x" << c.H << ", L=" << c.L << ", " << nIso
            << " isovalues: |sum(att) - opacity| max " << maxSumErr << ", |alpha - opacity| max "
            << maxAlphaErr << ", values in [" << minV << ", " << maxV << "], premultiplied excess "
            << maxPremul << ", " << background << " background pixels (" << bgWrong
            << " wrong), " << inside << " inside, " << hits << " hits (depth outside segment by "
            << maxDepthOutside << ", " << depthWrong << " bad depths, " << distWrong
            << " bad distortions), " << nonFinite << " non-finite" << std::endl;
  CHECK(maxSumErr <= 1e-5);
  CHECK(maxAlphaErr <= 1e-6);
  CHECK(minV >= 0.0);
  CHECK(maxV <= 1.0);
  CHECK(maxPremul <= 1e-6);
  CHECK(bgWrong == 0);
  CHECK(depthWrong == 0);
  CHECK(distWrong == 0);
  CHECK(maxDepthOutside <= 1e-4 * diag);
  if (!c.DefaultCamera)
  {
    CHECK(background > 0); // every case is set up to show some background
  }
  CHECK(inside > 0);
  if (nIso > 0)
  {
    CHECK(hits > 0);
  }
}

vtkSmartPointer<vtkImageData> ToShort(vtkImageData* in)
{
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(in);
  vtkDataArray* src = in->GetPointData()->GetScalars();
  vtkNew<vtkShortArray> s;
  s->SetName("Short");
  s->SetNumberOfTuples(src->GetNumberOfTuples());
  for (vtkIdType i = 0; i < src->GetNumberOfTuples(); ++i)
    s->SetValue(i, static_cast<short>(std::lround(src->GetComponent(i, 0))));
  out->GetPointData()->SetScalars(s);
  return out;
}
}

int main()
{
  // Volumes.
  const int d1[3] = { 48, 48, 48 };
  const double s1[3] = { 1, 1, 1 }, o1[3] = { 0, 0, 0 };
  auto sphere = testing::MakeVolume(d1, s1, o1, [](double x, double y, double z) {
    return std::sqrt((x - 23) * (x - 23) + (y - 24) * (y - 24) + (z - 25) * (z - 25));
  });
  const int d2[3] = { 50, 40, 30 };
  const double s2[3] = { 0.7, 1.1, 1.6 }, o2[3] = { -12.0, 40.0, -7.5 };
  auto waves = testing::MakeVolume(d2, s2, o2, [](double x, double y, double z) {
    return 1000.0 * (std::sin(0.25 * x) * std::cos(0.2 * y) + 0.5 * std::sin(0.15 * z + 0.3 * x));
  });
  auto wavesShort = ToShort(waves);
  // MRI-like: zero background around a bright blob with structure.
  const int d3[3] = { 40, 44, 36 };
  const double s3[3] = { 1, 1, 1 }, o3[3] = { 5, 5, 5 };
  auto mri = testing::MakeVolume(d3, s3, o3, [](double x, double y, double z) {
    const double r = std::sqrt((x - 25) * (x - 25) + (y - 27) * (y - 27) + 1.4 * (z - 23) * (z - 23));
    return r > 15 ? 0.0 : 200.0 + 80.0 * std::sin(0.7 * x) * std::sin(0.5 * y) + 3.0 * (15 - r);
  });

  const glm::dvec3 c1(23.5, 23.5, 23.5);
  const glm::dvec3 c2(-12.0 + 17.15, 40.0 + 21.45, -7.5 + 23.2);
  const glm::dvec3 c3(24.5, 26.5, 22.5);
  std::vector<Case> cases;
  cases.push_back({ "sphere, perspective", sphere, vtkProxyImageGenerator::PERSPECTIVE, 0.0, false,
    c1 + glm::dvec3(40, 50, 90), c1, { 0, 0, 1 }, 35.0, 1.0, 97, 83, 16,
    vtkProxyImageGenerator::UNIFORM, { 10.0, 18.0 }, false, 0.0 });
  cases.push_back({ "sphere, orthographic", sphere, vtkProxyImageGenerator::ORTHOGRAPHIC, 0.0, false,
    c1 + glm::dvec3(-70, 20, 30), c1, { 0, 1, 0 }, 30.0, 45.0, 90, 64, 5,
    vtkProxyImageGenerator::UNIFORM, { 12.0 }, true, 0.0 });
  cases.push_back({ "sphere, volume distortion k=1", sphere, vtkProxyImageGenerator::VOLUME_DISTORTION,
    1.0, false, c1 + glm::dvec3(30, -80, 40), c1, { 0, 0, 1 }, 40.0, 1.0, 101, 77, 8,
    vtkProxyImageGenerator::UNIFORM, { 8.0, 15.0, 21.0 }, true, 0.0 });
  cases.push_back({ "waves (anisotropic, origin), volume distortion k=2", waves,
    vtkProxyImageGenerator::VOLUME_DISTORTION, 2.0, false, c2 + glm::dvec3(10, 30, -90), c2,
    { 1, 0, 0 }, 45.0, 1.0, 80, 96, 12, vtkProxyImageGenerator::EQUAL_COUNT, { 0.0, 500.0 }, false,
    0.0 });
  cases.push_back({ "waves as short, perspective, L=1", wavesShort,
    vtkProxyImageGenerator::PERSPECTIVE, 0.0, false, c2 + glm::dvec3(-60, -60, 40), c2, { 0, 0, 1 },
    50.0, 1.0, 64, 64, 1, vtkProxyImageGenerator::UNIFORM, { -200.0 }, true, 0.9 });
  cases.push_back({ "MRI-like spike, equal count, orthographic", mri,
    vtkProxyImageGenerator::ORTHOGRAPHIC, 0.0, false, c3 + glm::dvec3(0, -100, 0), c3, { 0, 0, 1 },
    30.0, 35.0, 70, 70, 32, vtkProxyImageGenerator::EQUAL_COUNT, { 100.0, 240.0 }, true, 0.0 });
  cases.push_back({ "MRI-like spike, default camera, volume distortion k=0.5", mri,
    vtkProxyImageGenerator::VOLUME_DISTORTION, 0.5, true, {}, {}, { 0, 1, 0 }, 30.0, 1.0, 64, 48, 16,
    vtkProxyImageGenerator::UNIFORM, { 150.0 }, false, 0.0 });
  cases.push_back({ "sphere, no isovalues, perspective", sphere, vtkProxyImageGenerator::PERSPECTIVE,
    0.0, false, c1 + glm::dvec3(0, 0, 120), c1, { 0, 1, 0 }, 30.0, 1.0, 50, 40, 64,
    vtkProxyImageGenerator::UNIFORM, {}, true, 0.0 });
  {
    // Values far outside a narrow IntervalRange go to the end intervals (no int overflow in
    // the interval index).
    const int d4[3] = { 24, 20, 16 };
    auto huge = testing::MakeVolume(d4, s1, o1, [](double x, double y, double z) {
      return 1e12 * (std::sin(0.3 * x) + std::cos(0.2 * y) + 0.1 * z) - 5e11;
    });
    Case h{ "huge values, IntervalRange [0, 10], perspective", huge,
      vtkProxyImageGenerator::PERSPECTIVE, 0.0, false, glm::dvec3(11.5, 9.5, 80.0),
      glm::dvec3(11.5, 9.5, 7.5), { 0, 1, 0 }, 30.0, 1.0, 48, 40, 16,
      vtkProxyImageGenerator::UNIFORM, { 0.0 }, false, 0.0 };
    h.IntervalRange[0] = 0.0;
    h.IntervalRange[1] = 10.0;
    cases.push_back(h);
  }
  for (const Case& c : cases)
  {
    Run(c);
  }
  return testing::Finish("TestGeneratorInvariants");
}
