// Hard cases of the Proxy Images generator, each with its correct answer asserted: non-finite
// voxels, a constant volume, a one-cell-thick volume along each axis, anisotropic spacing with
// a non-zero origin, grazing rays on a face, a camera inside and behind the volume, isovalues
// outside the range, saturated opacity and a view up parallel to the view direction.
// Every output is also checked against the contract's invariants (finite, in range,
// Attenuation summing to Opacity within 1e-5).
#include "GeneratorCaseHelpers.h"

#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <limits>

using testing::CheckInvariants;
using testing::ClosedFormOpacity;
using testing::ConstantOpacity;
using testing::Field;
using testing::MessageObserver;
using testing::PointArray;
using testing::Run;

namespace
{
const double Up[3] = { 0, 1, 0 };

/// World point of pixel (i, j)'s ray origin for an orthographic camera whose right and up
/// vectors are given (ProxyCamera: pixel centre (i + 0.5, j + 0.5), pole at the image centre,
/// ParallelScale half the image height).
void OrthoOrigin(const double pos[3], const double right[3], const double up[3], double scale,
  int w, int h, int i, int j, double out[3])
{
  const double ppu = h / (2.0 * scale);
  const double qx = (i + 0.5 - 0.5 * w) / ppu;
  const double qy = (j + 0.5 - 0.5 * h) / ppu;
  for (int a = 0; a < 3; ++a)
  {
    out[a] = pos[a] + qx * right[a] + qy * up[a];
  }
}

/// Parameter where a ray (origin o, unit direction d) leaves the box [lo, hi], from inside.
double ExitDistance(const double o[3], const double d[3], const double lo[3], const double hi[3])
{
  double t = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    if (d[a] > 0)
    {
      t = std::min(t, (hi[a] - o[a]) / d[a]);
    }
    else if (d[a] < 0)
    {
      t = std::min(t, (lo[a] - o[a]) / d[a]);
    }
  }
  return t;
}

double Dist(double x, double y, double z, double cx, double cy, double cz)
{
  return std::sqrt((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz));
}

//------------------------------------------------------------------------------------------------
void NonFiniteVoxels()
{
  const int dims[3] = { 12, 12, 12 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 0, 0, 0 };
  const double pos[3] = { 5.5, 5.5, 30 }, foc[3] = { 5.5, 5.5, 0 };
  const double right[3] = { 1, 0, 0 }; // looking down -Z with up +Y
  const int W = 24, H = 24;
  const double scale = 6.0;

  // (a) A constant volume with NaN and +-Inf voxels: skipping them leaves every sample at the
  // constant, so the opacity is the closed form along every ray, as without them.
  {
    auto vol = testing::MakeVolume(dims, sp, org, [](double, double, double) { return 5.0; });
    vtkFloatArray* s = vtkFloatArray::SafeDownCast(vol->GetPointData()->GetScalars());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    int count = 0;
    for (int k = 2; k < 10; k += 3)
    {
      for (int j = 1; j < 11; j += 4)
      {
        for (int i = 3; i < 9; i += 2)
        {
          const float v = (count % 3 == 0) ? nan : ((count % 3 == 1) ? inf : -inf);
          s->SetValue(i + dims[0] * (j + dims[1] * k), v);
          ++count;
        }
      }
    }
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    testing::SetOrthographic(gen, pos, foc, Up, scale, W, H);
    gen->SetScalarOpacityFunction(ConstantOpacity(0.25, 0, 10));
    gen->SetNumberOfIntervals(4);
    CHECK(Run(gen));
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "non-finite (constant)");
    CHECK(obs->Errors == 0);
    CHECK(obs->Warnings == 1);
    const std::string expected = std::to_string(count) + " of " + std::to_string(12 * 12 * 12);
    CHECK(obs->LastWarning.find(expected) != std::string::npos);
    CHECK(gen->GetNumberOfNonFiniteVoxels() == count);
    CHECK(Field(out, "NonFiniteVoxels") == count);
    CHECK(Field(out, "ScalarRange", 0) == 5.0 && Field(out, "ScalarRange", 1) == 5.0);
    vtkFloatArray* op = PointArray(out, "Opacity");
    CHECK(op != nullptr);
    const double expect = ClosedFormOpacity(0.25, 11.0, 1.0);
    int inside = 0;
    for (int j = 0; op && j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        double p[3];
        OrthoOrigin(pos, right, Up, scale, W, H, i, j, p);
        const bool in = p[0] > 1e-6 && p[0] < 11 - 1e-6 && p[1] > 1e-6 && p[1] < 11 - 1e-6;
        const bool outside = p[0] < -1e-6 || p[0] > 11 + 1e-6 || p[1] < -1e-6 || p[1] > 11 + 1e-6;
        if (in)
        {
          ++inside;
          CHECK_NEAR(op->GetValue(j * W + i), expect, 1e-5);
        }
        else if (outside)
        {
          CHECK(op->GetValue(j * W + i) == 0.0f);
        }
      }
    }
    CHECK(inside > 100);
  }

  // (b) A linear field f = z with non-finite voxels: the depth of f = 7.25 is exact on rays
  // whose cells hold no bad voxel near the crossing and within one voxel on rays through them;
  // ScalarRange holds the finite values only.
  {
    auto vol = testing::MakeVolume(dims, sp, org, [](double, double, double z) { return z; });
    vtkFloatArray* s = vtkFloatArray::SafeDownCast(vol->GetPointData()->GetScalars());
    auto set = [&](int i, int j, int k, float v) { s->SetValue(i + dims[0] * (j + dims[1] * k), v); };
    set(8, 8, 7, std::numeric_limits<float>::quiet_NaN());
    set(2, 2, 2, std::numeric_limits<float>::infinity());
    set(3, 9, 11, -std::numeric_limits<float>::infinity());
    set(5, 5, 0, std::numeric_limits<float>::quiet_NaN());
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    testing::SetOrthographic(gen, pos, foc, Up, scale, W, H);
    gen->SetNumberOfIsoValues(1);
    gen->SetIsoValue(0, 7.25);
    CHECK(Run(gen));
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "non-finite (linear)");
    CHECK(obs->Errors == 0 && obs->Warnings == 1);
    CHECK(obs->LastWarning.find("4 of 1728") != std::string::npos);
    CHECK(gen->GetNumberOfNonFiniteVoxels() == 4);
    CHECK(Field(out, "ScalarRange", 0) == 0.0 && Field(out, "ScalarRange", 1) == 11.0);
    vtkFloatArray* depth = PointArray(out, "Depth");
    CHECK(depth != nullptr);
    int exact = 0, near = 0;
    for (int j = 0; depth && j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        double p[3];
        OrthoOrigin(pos, right, Up, scale, W, H, i, j, p);
        if (!(p[0] > 1e-6 && p[0] < 11 - 1e-6 && p[1] > 1e-6 && p[1] < 11 - 1e-6))
        {
          continue;
        }
        const double d = depth->GetValue(j * W + i);
        const bool nearBad = p[0] > 7 && p[0] < 9 && p[1] > 7 && p[1] < 9;
        if (nearBad)
        {
          ++near;
          CHECK(d >= 0.0 && std::fabs(d - (30 - 7.25)) < 1.0);
        }
        else
        {
          ++exact;
          CHECK_NEAR(d, 30 - 7.25, 1e-4);
        }
      }
    }
    CHECK(exact > 100 && near > 0);
  }

  // (c) A volume of nothing but NaN is an error, not an empty rendering.
  {
    auto vol = testing::MakeVolume(
      dims, sp, org, [](double, double, double) { return std::nan(""); });
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    gen->SetImageSize(8, 8);
    CHECK(!Run(gen));
    CHECK(obs->Errors == 1);
    CHECK(obs->LastError.find("NaN") != std::string::npos);
    CHECK(gen->GetOutput()->GetNumberOfPoints() == 0);
    CHECK(gen->GetNumberOfNonFiniteVoxels() == 12 * 12 * 12);
  }
}

//------------------------------------------------------------------------------------------------
void ConstantVolume()
{
  const int dims[3] = { 10, 12, 14 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 2, -3, 1 };
  auto vol = testing::MakeVolume(dims, sp, org, [](double, double, double) { return 5.0; });
  const double lo[3] = { 2, -3, 1 }, hi[3] = { 11, 8, 14 };
  const double pos[3] = { 6.5, 2.5, 40 }, foc[3] = { 6.5, 2.5, 0 };
  const double right[3] = { 1, 0, 0 };
  const int W = 20, H = 24;
  const double scale = 6.0;
  const int L = 8;
  for (int spacing : { vtkProxyImageGenerator::UNIFORM, vtkProxyImageGenerator::EQUAL_COUNT })
  {
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    testing::SetOrthographic(gen, pos, foc, Up, scale, W, H);
    gen->SetScalarOpacityFunction(ConstantOpacity(0.3, 0, 10));
    gen->SetScalarOpacityUnitDistance(2.0);
    gen->SetNumberOfIntervals(L);
    gen->SetIntervalSpacing(spacing);
    gen->SetNumberOfIsoValues(1);
    gen->SetIsoValue(0, 4.0);
    CHECK(Run(gen));
    CHECK(obs->Errors == 0 && obs->Warnings == 0);
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "constant volume");
    CHECK(Field(out, "ScalarRange", 0) == 5.0 && Field(out, "ScalarRange", 1) == 5.0);
    // Intervals: L + 1 finite, strictly increasing edges around the constant.
    vtkDataArray* edges = out->GetFieldData()->GetArray("IntervalEdges");
    CHECK(edges && edges->GetNumberOfTuples() == L + 1);
    int bin = -1;
    for (int k = 0; edges && k <= L; ++k)
    {
      CHECK(std::isfinite(edges->GetTuple1(k)));
      if (k > 0)
      {
        CHECK(edges->GetTuple1(k) > edges->GetTuple1(k - 1));
      }
      if (k < L && edges->GetTuple1(k) <= 5.0 && 5.0 < edges->GetTuple1(k + 1))
      {
        bin = k;
      }
    }
    CHECK(edges && edges->GetTuple1(0) < 5.0 && edges->GetTuple1(L) > 5.0);
    CHECK(bin >= 0);
    vtkFloatArray* att = PointArray(out, "Attenuation");
    vtkFloatArray* op = PointArray(out, "Opacity");
    vtkFloatArray* depth = PointArray(out, "Depth");
    CHECK(att && op && depth);
    const double expect = ClosedFormOpacity(0.3, hi[2] - lo[2], 2.0);
    int inside = 0;
    for (int j = 0; att && op && depth && j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        const vtkIdType id = j * W + i;
        CHECK(depth->GetValue(id) == -1.0f); // nothing in a constant 5 crosses 4
        double p[3];
        OrthoOrigin(pos, right, Up, scale, W, H, i, j, p);
        if (!(p[0] > lo[0] + 1e-6 && p[0] < hi[0] - 1e-6 && p[1] > lo[1] + 1e-6 &&
              p[1] < hi[1] - 1e-6))
        {
          continue;
        }
        ++inside;
        CHECK_NEAR(op->GetValue(id), expect, 1e-5);
        for (int k = 0; k < L; ++k)
        {
          if (k == bin)
          {
            CHECK_NEAR(att->GetComponent(id, k), expect, 1e-5);
          }
          else
          {
            CHECK(att->GetComponent(id, k) == 0.0);
          }
        }
      }
    }
    CHECK(inside > 50);
  }
  // Default maps and default framing camera on a constant volume: finite, no complaint.
  {
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    gen->SetImageSize(16, 16);
    CHECK(Run(gen));
    CHECK(obs->Errors == 0 && obs->Warnings == 0);
    CheckInvariants(gen->GetOutput(), "constant volume, defaults");
    vtkFloatArray* op = PointArray(gen->GetOutput(), "Opacity");
    CHECK(op && op->GetValue(8 * 16 + 8) > 0.0f); // the centre ray sees the volume
  }
}

//------------------------------------------------------------------------------------------------
// A volume one cell thick (two points) along axis `thin`, f = w . x (trilinear-exact, weights
// chosen so that the crossings fall at many places relative to the samples).
// Orthographic views along every axis: opacity is the closed form of the path length inside
// and the depth of an isovalue is exact.
void OneCellThick()
{
  for (int thin = 0; thin < 3; ++thin)
  {
    int dims[3] = { 9, 9, 9 };
    double sp[3] = { 1, 1, 1 };
    dims[thin] = 2;
    sp[thin] = 0.8;
    const double org[3] = { 0, 0, 0 };
    const double hi[3] = { sp[0] * (dims[0] - 1), sp[1] * (dims[1] - 1), sp[2] * (dims[2] - 1) };
    const double w[3] = { 1.0, 0.37, 0.61 };
    auto vol = testing::MakeVolume(
      dims, sp, org, [&](double x, double y, double z) { return w[0] * x + w[1] * y + w[2] * z; });
    for (int view = 0; view < 3; ++view)
    {
      // Look down -e_view from 10 units beyond the volume.
      const int a1 = (view + 1) % 3, a2 = (view + 2) % 3;
      double pos[3], foc[3], up[3] = { 0, 0, 0 }, right[3] = { 0, 0, 0 };
      for (int a = 0; a < 3; ++a)
      {
        pos[a] = foc[a] = 0.5 * hi[a];
      }
      pos[view] = hi[view] + 10.0;
      foc[view] = 0.0;
      up[a2] = 1.0;
      // right = forward x up, forward = -e_view.
      right[a1] = 1.0; // (-e_v) x e_{v+2} = e_{v+1}
      const int W = 25, H = 25;
      const double scale = 5.0; // pixel pitch 0.4: several rows fall inside the thin slab
      vtkNew<vtkProxyImageGenerator> gen;
      vtkNew<MessageObserver> obs;
      obs->Watch(gen);
      gen->SetInputData(vol);
      testing::SetOrthographic(gen, pos, foc, up, scale, W, H);
      gen->SetScalarOpacityFunction(ConstantOpacity(0.4, -100, 100));
      gen->SetNumberOfIntervals(3);
      const double iso = 0.5 * (w[0] * hi[0] + w[1] * hi[1] + w[2] * hi[2]);
      gen->SetNumberOfIsoValues(1);
      gen->SetIsoValue(0, iso);
      CHECK(Run(gen));
      CHECK(obs->Errors == 0 && obs->Warnings == 0);
      vtkImageData* out = gen->GetOutput();
      CheckInvariants(out, "one cell thick");
      vtkFloatArray* op = PointArray(out, "Opacity");
      vtkFloatArray* depth = PointArray(out, "Depth");
      CHECK(op && depth);
      const double expect = ClosedFormOpacity(0.4, hi[view], 1.0);
      int inside = 0, hits = 0;
      for (int j = 0; op && depth && j < H; ++j)
      {
        for (int i = 0; i < W; ++i)
        {
          double p[3];
          OrthoOrigin(pos, right, up, scale, W, H, i, j, p);
          const vtkIdType id = j * W + i;
          const bool in = p[a1] > 1e-6 && p[a1] < hi[a1] - 1e-6 && p[a2] > 1e-6 &&
            p[a2] < hi[a2] - 1e-6;
          const bool outside = p[a1] < -1e-6 || p[a1] > hi[a1] + 1e-6 || p[a2] < -1e-6 ||
            p[a2] > hi[a2] + 1e-6;
          if (outside)
          {
            CHECK(op->GetValue(id) == 0.0f && depth->GetValue(id) == -1.0f);
          }
          if (!in)
          {
            continue;
          }
          ++inside;
          CHECK_NEAR(op->GetValue(id), expect, 1e-5);
          // f along the ray: w1 p1 + w2 p2 + w_v (hi_v - s), s the distance into the volume.
          const double s = (w[a1] * p[a1] + w[a2] * p[a2] + w[view] * hi[view] - iso) / w[view];
          const double d = depth->GetValue(id);
          // Crossings anywhere in the slab, even within half a sample of a face, are found.
          if (s > 1e-3 && s < hi[view] - 1e-3)
          {
            ++hits;
            CHECK_NEAR(d, 10.0 + s, 1e-4);
          }
          else if (s < -1e-6 || s > hi[view] + 1e-6)
          {
            CHECK(d == -1.0f);
          }
        }
      }
      CHECK(inside >= 2 && hits >= 1);
    }
  }
}

//------------------------------------------------------------------------------------------------
// Anisotropic spacing and a non-zero origin against the same physical fields on an isotropic
// grid: VolumeBounds, the depth of a tilted plane (exact under trilinear interpolation on any
// grid) and the depth of a sphere (within the trilinear error bound of each grid).
void Anisotropic()
{
  const double org[3] = { -10, 5, 3 };
  const int dimsA[3] = { 41, 21, 11 };
  const double spA[3] = { 0.5, 1, 2 };
  const int dimsI[3] = { 41, 41, 41 };
  const double spI[3] = { 0.5, 0.5, 0.5 };
  const double c[3] = { 0, 15, 13 };
  const double R = 8.0;
  auto sphere = [&](double x, double y, double z) { return Dist(x, y, z, c[0], c[1], c[2]); };
  auto plane = [](double x, double y, double z) { return 0.3 * x + 0.5 * y + 0.8 * z; };

  const int W = 48, H = 48;
  const double eye[3] = { 1.0, 16.0, 60.0 };
  auto make = [&](vtkImageData* vol) {
    vtkSmartPointer<vtkProxyImageGenerator> gen = vtkSmartPointer<vtkProxyImageGenerator>::New();
    gen->SetInputData(vol);
    gen->SetCameraModel(vtkProxyImageGenerator::PERSPECTIVE);
    gen->SetCameraPosition(eye[0], eye[1], eye[2]);
    gen->SetCameraFocalPoint(c[0], c[1], c[2]);
    gen->SetCameraViewUp(0, 1, 0);
    gen->SetCameraViewAngle(30);
    gen->SetImageSize(W, H);
    gen->SetNumberOfIsoValues(1);
    return gen;
  };
  auto volA = testing::MakeVolume(dimsA, spA, org, sphere);
  auto volI = testing::MakeVolume(dimsI, spI, org, sphere);
  auto genA = make(volA);
  auto genI = make(volI);
  genA->SetIsoValue(0, R);
  genI->SetIsoValue(0, R);
  CHECK(Run(genA) && Run(genI));
  vtkImageData* outA = genA->GetOutput();
  vtkImageData* outI = genI->GetOutput();
  CheckInvariants(outA, "anisotropic sphere");
  CheckInvariants(outI, "isotropic sphere");
  const double bounds[6] = { -10, 10, 5, 25, 3, 23 };
  for (int k = 0; k < 6; ++k)
  {
    CHECK_NEAR(Field(outA, "VolumeBounds", k), bounds[k], 1e-12);
    CHECK_NEAR(Field(outI, "VolumeBounds", k), bounds[k], 1e-12);
  }
  // Trilinear error of a distance field near radius r >= R - max spacing (Hessian <= 1/r):
  // (1/8) sum h_a^2 / r; the depth error is that over cos(ray, normal).
  auto bound = [&](const double h[3]) {
    return (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / (8.0 * (R - std::max(h[0], std::max(h[1], h[2]))));
  };
  const double bA = bound(spA), bI = bound(spI);
  vtkFloatArray* dA = PointArray(outA, "Depth");
  vtkFloatArray* dI = PointArray(outI, "Depth");
  CHECK(dA && dI);
  // Pixel rays, rebuilt from the recorded camera frame.
  const double fwd0[3] = { c[0] - eye[0], c[1] - eye[1], c[2] - eye[2] };
  const double fl = std::sqrt(fwd0[0] * fwd0[0] + fwd0[1] * fwd0[1] + fwd0[2] * fwd0[2]);
  const double F[3] = { fwd0[0] / fl, fwd0[1] / fl, fwd0[2] / fl };
  double U[3], Rt[3];
  for (int a = 0; a < 3; ++a)
  {
    U[a] = Field(outA, "CameraViewUp", a);
  }
  Rt[0] = F[1] * U[2] - F[2] * U[1];
  Rt[1] = F[2] * U[0] - F[0] * U[2];
  Rt[2] = F[0] * U[1] - F[1] * U[0];
  const double ppu = H / (2.0 * std::tan(15.0 * 3.14159265358979323846 / 180.0));
  auto rayDir = [&](int i, int j, double d[3]) {
    const double qx = (i + 0.5 - 0.5 * W) / ppu, qy = (j + 0.5 - 0.5 * H) / ppu;
    double n = 0;
    for (int a = 0; a < 3; ++a)
    {
      d[a] = F[a] + qx * Rt[a] + qy * U[a];
      n += d[a] * d[a];
    }
    for (int a = 0; a < 3; ++a)
    {
      d[a] /= std::sqrt(n);
    }
  };
  int compared = 0;
  for (int j = 0; dA && dI && j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      double d[3];
      rayDir(i, j, d);
      // Ray/sphere: |e + t d - c|^2 = R^2.
      double oc[3] = { eye[0] - c[0], eye[1] - c[1], eye[2] - c[2] };
      const double b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
      const double cc = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - R * R;
      const double disc = b * b - cc;
      const vtkIdType id = j * W + i;
      if (disc < 0)
      {
        continue;
      }
      const double t = -b - std::sqrt(disc);
      double n[3];
      for (int a = 0; a < 3; ++a)
      {
        n[a] = (eye[a] + t * d[a] - c[a]) / R;
      }
      const double cosine = -(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]);
      if (cosine < 0.5)
      {
        continue;
      }
      ++compared;
      CHECK_NEAR(dA->GetValue(id), t, bA / cosine + 1e-3);
      CHECK_NEAR(dI->GetValue(id), t, bI / cosine + 1e-3);
      CHECK_NEAR(dA->GetValue(id), dI->GetValue(id), (bA + bI) / cosine + 1e-3);
    }
  }
  CHECK(compared > 200);

  // The tilted plane: exact on both grids.
  auto volPA = testing::MakeVolume(dimsA, spA, org, plane);
  auto volPI = testing::MakeVolume(dimsI, spI, org, plane);
  auto genPA = make(volPA);
  auto genPI = make(volPI);
  const double iso = plane(c[0], c[1], c[2]);
  genPA->SetIsoValue(0, iso);
  genPI->SetIsoValue(0, iso);
  CHECK(Run(genPA) && Run(genPI));
  CheckInvariants(genPA->GetOutput(), "anisotropic plane");
  vtkFloatArray* pA = PointArray(genPA->GetOutput(), "Depth");
  vtkFloatArray* pI = PointArray(genPI->GetOutput(), "Depth");
  int planeHits = 0;
  for (int j = 0; pA && pI && j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      double d[3];
      rayDir(i, j, d);
      const double g[3] = { 0.3, 0.5, 0.8 };
      const double t = (iso - plane(eye[0], eye[1], eye[2])) / (g[0] * d[0] + g[1] * d[1] + g[2] * d[2]);
      double x[3];
      for (int a = 0; a < 3; ++a)
      {
        x[a] = eye[a] + t * d[a];
      }
      const double m = 0.6; // away from the faces by more than a sample
      if (x[0] < bounds[0] + m || x[0] > bounds[1] - m || x[1] < bounds[2] + m ||
        x[1] > bounds[3] - m || x[2] < bounds[4] + m || x[2] > bounds[5] - m)
      {
        continue;
      }
      ++planeHits;
      const vtkIdType id = j * W + i;
      CHECK_NEAR(pA->GetValue(id), t, 1e-3);
      CHECK_NEAR(pI->GetValue(id), t, 1e-3);
    }
  }
  CHECK(planeHits > 500);
}

//------------------------------------------------------------------------------------------------
// Orthographic rays that lie exactly in the boundary planes x = xmin and x = xmax: inside, so
// they sample the face's own values; the column just outside is background.
void GrazingRays()
{
  struct Case
  {
    double spacing, origin;
  };
  for (const Case& cs : { Case{ 1.0, 0.0 }, Case{ 0.3, -1.7 } })
  {
    const int dims[3] = { 16, 16, 16 };
    const double sp[3] = { cs.spacing, cs.spacing, cs.spacing };
    const double org[3] = { cs.origin, cs.origin, cs.origin };
    const double ext = 15 * cs.spacing;
    auto vol = testing::MakeVolume(dims, sp, org, [&](double x, double, double z) {
      return (z - cs.origin) + 0.25 * (x - cs.origin);
    });
    for (int face = 0; face < 2; ++face)
    {
      vtkNew<vtkProxyImageGenerator> gen;
      vtkNew<MessageObserver> obs;
      obs->Watch(gen);
      gen->SetInputData(vol);
      gen->SetImageSize(8, 8);
      gen->SetNumberOfIsoValues(1);
      CHECK(Run(gen)); // to read the face coordinates exactly as the filter computes them
      const double xface = Field(gen->GetOutput(), "VolumeBounds", face);
      // Looking +Z: right = -X, so column i = 2 of 5 (centre) lies on x = xface, column 1 is
      // one pitch inside for face 0, column 3 one pitch inside for face 1.
      const double yc = cs.origin + 0.5 * ext;
      const double pos[3] = { xface, yc, cs.origin - 5.0 }, foc[3] = { xface, yc, cs.origin };
      const int W = 5, H = 8;
      const double pitch = cs.spacing;
      testing::SetOrthographic(gen, pos, foc, Up, 0.5 * H * pitch, W, H);
      gen->SetScalarOpacityFunction(ConstantOpacity(0.2, -100, 100));
      gen->SetNumberOfIntervals(2);
      const double iso = 0.5 * ext + 0.03;
      gen->SetIsoValue(0, iso);
      CHECK(Run(gen));
      CHECK(obs->Errors == 0 && obs->Warnings == 0);
      vtkImageData* out = gen->GetOutput();
      CheckInvariants(out, "grazing");
      vtkFloatArray* op = PointArray(out, "Opacity");
      vtkFloatArray* depth = PointArray(out, "Depth");
      CHECK(op && depth);
      const int inner = face == 0 ? 1 : 3, outer = face == 0 ? 3 : 1;
      const double xin = face == 0 ? pitch : -pitch; // inner column, relative to the face
      const double fx = 0.25 * (xface - cs.origin);
      for (int j = 0; op && depth && j < H; ++j)
      {
        // On the face: f = (z - origin) + fx.
        CHECK_NEAR(op->GetValue(j * W + 2), ClosedFormOpacity(0.2, ext, 1.0), 1e-5);
        CHECK_NEAR(depth->GetValue(j * W + 2), 5.0 + iso - fx, 1e-4);
        CHECK_NEAR(depth->GetValue(j * W + inner), 5.0 + iso - fx - 0.25 * xin, 1e-4);
        CHECK(op->GetValue(j * W + outer) == 0.0f && depth->GetValue(j * W + outer) == -1.0f);
      }
    }
  }
}

//------------------------------------------------------------------------------------------------
// Cameras inside the volume: rays start at the eye (perspective) or on the camera plane
// (orthographic), and nothing behind them counts.
void CameraInside()
{
  const int dims[3] = { 33, 33, 33 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 0, 0, 0 };
  const double lo[3] = { 0, 0, 0 }, hi[3] = { 32, 32, 32 };
  auto vol = testing::MakeVolume(
    dims, sp, org, [](double x, double y, double z) { return Dist(x, y, z, 16, 16, 16); });
  const double a = 0.05;
  // Perspective from the sphere's centre: every ray meets r = 10 at distance 10.
  {
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    gen->SetCameraPosition(16, 16, 16);
    gen->SetCameraFocalPoint(16, 16, 20);
    gen->SetCameraViewUp(0, 1, 0);
    gen->SetCameraViewAngle(60);
    const int W = 32, H = 32;
    gen->SetImageSize(W, H);
    gen->SetNumberOfIsoValues(1);
    gen->SetIsoValue(0, 10.0);
    gen->SetScalarOpacityFunction(ConstantOpacity(a, -100, 100));
    CHECK(Run(gen));
    CHECK(obs->Errors == 0 && obs->Warnings == 0);
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "camera inside (perspective)");
    vtkFloatArray* depth = PointArray(out, "Depth");
    vtkFloatArray* op = PointArray(out, "Opacity");
    CHECK(depth && op);
    // Trilinear error of the distance field at r = 10 (unit spacing): 3 / (8 * 9).
    const double tol = 3.0 / (8.0 * 9.0) + 1e-3;
    const double ppu = H / (2.0 * std::tan(30.0 * 3.14159265358979323846 / 180.0));
    for (int j = 0; depth && op && j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        const vtkIdType id = j * W + i;
        CHECK_NEAR(depth->GetValue(id), 10.0, tol);
        // Looking +Z with up +Y: right = -X.
        const double qx = (i + 0.5 - 0.5 * W) / ppu, qy = (j + 0.5 - 0.5 * H) / ppu;
        double d[3] = { -qx, qy, 1.0 };
        const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (double& v : d)
        {
          v /= n;
        }
        const double e[3] = { 16, 16, 16 };
        CHECK_NEAR(op->GetValue(id), ClosedFormOpacity(a, ExitDistance(e, d, lo, hi), 1.0), 1e-5);
      }
    }
  }
  // Orthographic with the camera plane at z = 16: depth sqrt(100 - rho^2), path length 16.
  {
    vtkNew<vtkProxyImageGenerator> gen;
    gen->SetInputData(vol);
    const double pos[3] = { 16, 16, 16 }, foc[3] = { 16, 16, 30 }, right[3] = { -1, 0, 0 };
    const int W = 20, H = 20;
    const double scale = 10.0;
    testing::SetOrthographic(gen, pos, foc, Up, scale, W, H);
    gen->SetNumberOfIsoValues(1);
    gen->SetIsoValue(0, 10.0);
    gen->SetScalarOpacityFunction(ConstantOpacity(a, -100, 100));
    CHECK(Run(gen));
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "camera inside (orthographic)");
    vtkFloatArray* depth = PointArray(out, "Depth");
    vtkFloatArray* op = PointArray(out, "Opacity");
    int checked = 0;
    for (int j = 0; depth && op && j < H; ++j)
    {
      for (int i = 0; i < W; ++i)
      {
        double p[3];
        OrthoOrigin(pos, right, Up, scale, W, H, i, j, p);
        const double rho2 = (p[0] - 16) * (p[0] - 16) + (p[1] - 16) * (p[1] - 16);
        const vtkIdType id = j * W + i;
        CHECK_NEAR(op->GetValue(id), ClosedFormOpacity(a, 16.0, 1.0), 1e-5);
        if (rho2 <= 49.0)
        {
          ++checked;
          const double cosine = std::sqrt(100.0 - rho2) / 10.0;
          CHECK_NEAR(depth->GetValue(id), std::sqrt(100.0 - rho2), (3.0 / 72.0) / cosine + 1e-3);
        }
      }
    }
    CHECK(checked > 100);
  }
}

//------------------------------------------------------------------------------------------------
void CameraBehind()
{
  const int dims[3] = { 17, 17, 17 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 0, 0, 0 };
  auto vol = testing::MakeVolume(
    dims, sp, org, [](double x, double y, double z) { return Dist(x, y, z, 8, 8, 8); });
  for (int model : { vtkProxyImageGenerator::PERSPECTIVE, vtkProxyImageGenerator::ORTHOGRAPHIC,
         vtkProxyImageGenerator::VOLUME_DISTORTION })
  {
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    gen->SetCameraModel(model);
    gen->SetCameraPosition(8, 8, -20); // behind the volume's z = 0 face...
    gen->SetCameraFocalPoint(8, 8, -40); // ...looking away from it
    gen->SetCameraParallelScale(10);
    gen->SetCameraViewAngle(90);
    gen->SetImageSize(24, 20);
    gen->SetNumberOfIsoValues(2);
    gen->SetIsoValue(0, 3.0);
    gen->SetIsoValue(1, 6.0);
    CHECK(Run(gen));
    CHECK(obs->Errors == 0);
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "camera behind");
    CHECK(out->GetNumberOfPoints() == 24 * 20);
    vtkPointData* pd = out->GetPointData();
    for (const char* name : { "Depth", "Distortion" })
    {
      vtkFloatArray* d = PointArray(out, name);
      CHECK(d != nullptr || (model != vtkProxyImageGenerator::VOLUME_DISTORTION &&
                              std::string(name) == "Distortion"));
      for (vtkIdType v = 0; d && v < d->GetNumberOfValues(); ++v)
      {
        CHECK(d->GetValue(v) == -1.0f);
      }
    }
    for (const char* name : { "Attenuation", "Opacity", "Reference" })
    {
      vtkDataArray* arr = pd->GetArray(name);
      CHECK(arr != nullptr);
      double r[2] = { 1, 1 };
      if (arr)
      {
        for (int comp = 0; comp < arr->GetNumberOfComponents(); ++comp)
        {
          arr->GetRange(r, comp);
          CHECK(r[0] == 0.0 && r[1] == 0.0);
        }
      }
    }
  }
}

//------------------------------------------------------------------------------------------------
void IsoValuesOutsideRange()
{
  const int dims[3] = { 17, 17, 17 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 0, 0, 0 };
  auto vol = testing::MakeVolume(
    dims, sp, org, [](double x, double y, double z) { return Dist(x, y, z, 8, 8, 8); });
  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<MessageObserver> obs;
  obs->Watch(gen);
  gen->SetInputData(vol);
  gen->SetImageSize(32, 32);
  gen->SetNumberOfIsoValues(3);
  gen->SetIsoValue(0, -5.0);
  gen->SetIsoValue(1, 1e6);
  gen->SetIsoValue(2, 14.0); // range max is 8 sqrt(3) = 13.86
  CHECK(Run(gen));
  CHECK(obs->Errors == 0 && obs->Warnings == 0);
  vtkImageData* out = gen->GetOutput();
  CheckInvariants(out, "isovalues outside the range");
  vtkFloatArray* depth = PointArray(out, "Depth");
  CHECK(depth && depth->GetNumberOfComponents() == 3);
  for (vtkIdType v = 0; depth && v < depth->GetNumberOfValues(); ++v)
  {
    CHECK(depth->GetValue(v) == -1.0f);
  }
  vtkFloatArray* op = PointArray(out, "Opacity");
  CHECK(op && op->GetValue(16 * 32 + 16) > 0.0f); // the volume is still rendered
}

//------------------------------------------------------------------------------------------------
// Opacity 1 (and 0.5) with a tiny unit distance: the sample opacity 1 - (1 - a)^(ds / 1e-6)
// underflows to 1. Opacity is exactly 1 behind the first sample, Attenuation sums to it and the
// reference alpha is 1, with no denormals (CheckInvariants).
void SaturatedOpacity()
{
  const int dims[3] = { 17, 17, 17 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 0, 0, 0 };
  auto vol = testing::MakeVolume(
    dims, sp, org, [](double x, double y, double z) { return Dist(x, y, z, 8, 8, 8); });
  for (double a : { 1.0, 0.5, 1e-3 })
  {
    for (int model : { vtkProxyImageGenerator::PERSPECTIVE, vtkProxyImageGenerator::ORTHOGRAPHIC })
    {
      vtkNew<vtkProxyImageGenerator> gen;
      vtkNew<MessageObserver> obs;
      obs->Watch(gen);
      gen->SetInputData(vol);
      gen->SetCameraModel(model);
      gen->SetCameraPosition(8, 8, 60);
      gen->SetCameraFocalPoint(8, 8, 8);
      gen->SetCameraViewAngle(20);
      gen->SetCameraParallelScale(12);
      const int W = 24, H = 24;
      gen->SetImageSize(W, H);
      gen->SetScalarOpacityFunction(ConstantOpacity(a, -100, 100));
      gen->SetScalarOpacityUnitDistance(1e-6);
      gen->SetNumberOfIntervals(5);
      gen->SetNumberOfIsoValues(1);
      gen->SetIsoValue(0, 5.0);
      CHECK(Run(gen));
      CHECK(obs->Errors == 0 && obs->Warnings == 0);
      vtkImageData* out = gen->GetOutput();
      CheckInvariants(out, "saturated opacity");
      vtkFloatArray* op = PointArray(out, "Opacity");
      vtkFloatArray* ref = PointArray(out, "Reference");
      vtkFloatArray* depth = PointArray(out, "Depth");
      CHECK(op && ref && depth);
      int hit = 0;
      for (vtkIdType id = 0; op && ref && depth && id < W * H; ++id)
      {
        if (op->GetValue(id) == 0.0f)
        {
          continue; // a ray that misses the volume
        }
        ++hit;
        CHECK_NEAR(op->GetValue(id), 1.0, 1e-6);
        CHECK_NEAR(ref->GetComponent(id, 3), 1.0, 1e-6);
      }
      // Saturation must not stop the depth search: the centre ray still finds r = 5.
      const vtkIdType centre = (H / 2) * W + W / 2;
      CHECK(depth && depth->GetValue(centre) > 0.0f);
      CHECK(hit > W * H / 4);
    }
  }
}

//------------------------------------------------------------------------------------------------
void ViewUpParallel()
{
  const int dims[3] = { 33, 33, 33 };
  const double sp[3] = { 1, 1, 1 }, org[3] = { 0, 0, 0 };
  auto vol = testing::MakeVolume(
    dims, sp, org, [](double x, double y, double z) { return Dist(x, y, z, 16, 16, 16); });
  for (int model : { vtkProxyImageGenerator::PERSPECTIVE, vtkProxyImageGenerator::ORTHOGRAPHIC,
         vtkProxyImageGenerator::VOLUME_DISTORTION })
  {
    vtkNew<vtkProxyImageGenerator> gen;
    vtkNew<MessageObserver> obs;
    obs->Watch(gen);
    gen->SetInputData(vol);
    gen->SetCameraModel(model);
    gen->SetCameraPosition(16, 16, 60);
    gen->SetCameraFocalPoint(16, 16, 16);
    gen->SetCameraViewUp(0, 0, 5); // parallel to the view direction
    gen->SetCameraParallelScale(18);
    const int W = 21, H = 21;
    gen->SetImageSize(W, H);
    gen->SetNumberOfIsoValues(1);
    gen->SetIsoValue(0, 10.0);
    CHECK(Run(gen));
    CHECK(obs->Errors == 0 && obs->Warnings == 1);
    CHECK(obs->LastWarning.find("parallel") != std::string::npos);
    vtkImageData* out = gen->GetOutput();
    CheckInvariants(out, "view up parallel");
    // The replacement up is a unit vector normal to the view direction.
    double u[3];
    for (int a = 0; a < 3; ++a)
    {
      u[a] = Field(out, "CameraViewUp", a);
    }
    CHECK_NEAR(u[0] * u[0] + u[1] * u[1] + u[2] * u[2], 1.0, 1e-9);
    CHECK_NEAR(u[2], 0.0, 1e-9);
    vtkFloatArray* depth = PointArray(out, "Depth");
    // The centre pixel's ray is the axis: it meets r = 10 at 60 - 26 = 34.
    CHECK(depth != nullptr);
    if (depth)
    {
      CHECK_NEAR(depth->GetValue((H / 2) * W + W / 2), 34.0, 3.0 / 72.0 + 1e-3);
    }
  }
}
}

int TestGeneratorHardCases(int, char*[])
{
  NonFiniteVoxels();
  ConstantVolume();
  OneCellThick();
  Anisotropic();
  GrazingRays();
  CameraInside();
  CameraBehind();
  IsoValuesOutsideRange();
  SaturatedOpacity();
  ViewUpParallel();
  return testing::Finish("TestGeneratorHardCases");
}

int main(int argc, char* argv[])
{
  return TestGeneratorHardCases(argc, argv);
}
