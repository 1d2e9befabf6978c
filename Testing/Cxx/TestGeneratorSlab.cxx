/**
 * Closed-form attenuation of slabs viewed orthographically along -z (ParaView's opacity
 * convention: opacity a per ScalarOpacityUnitDistance u, so a path of length D of constant
 * value s has opacity 1 - (1 - a(s))^(D / u)).
 *
 * 1. Scalar varying only across the image, s = x: each pixel's ray sees the constant value
 *    s = x(pixel) over the slab thickness D, so Attenuation[bin(s)] = Opacity =
 *    1 - (1 - a(s))^(D / u), every other component 0, and Reference = rgb(s) * Opacity
 *    (premultiplied), alpha = Opacity. Pixels outside the slab's footprint are all 0.
 *    Tolerance: float32 tables and outputs, a few 1e-7; we allow 2e-6.
 *
 * 2. Two layers: value s1 in the front half (high z) and s2 in the back half. The grid stores
 *    s1 on points k >= km and s2 below, so trilinear interpolation makes a one-cell transition
 *    [z(km-1), z(km)] where the value runs from s2 to s1. The layered closed form splits that
 *    cell at its middle: front length D1, back length D2,
 *        A1 = 1 - (1 - a1)^(D1/u),  A2 = (1 - A1) (1 - (1 - a2)^(D2/u)).
 *    Sampling (cells of length ds fixed to the ray, value at the cell's middle) differs from
 *    that piecewise-constant medium only inside Delta = the transition cell widened by ds on
 *    each side, length l = h + 2 ds. With eps = 1 - (1 - amax)^(l / u) (amax the largest
 *    opacity between s1 and s2), front-to-back compositing bounds the difference of each
 *    component by eps (1 + B_k), B_k the back layer's own attenuation of that component
 *    (Delta's own contribution and its transmittance each differ by at most eps), the opacity
 *    by eps, and the intervals strictly between bin(s1) and bin(s2) hold at most eps in all.
 *    With equal opacities in both layers the opacity does not depend on the split and must
 *    match 1 - (1 - a)^(D / u) to float precision.
 */
#include "IntervalBinning.h"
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

#include <algorithm>
#include <cmath>
#include <vector>

using namespace proxyimages;

namespace
{
struct Outputs
{
  vtkFloatArray* Att = nullptr;
  vtkFloatArray* Op = nullptr;
  vtkFloatArray* Ref = nullptr;
  std::vector<double> Edges;
  int W = 0, H = 0;
};

Outputs Get(vtkImageData* out, int L)
{
  Outputs o;
  o.Att = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Attenuation"));
  o.Op = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Opacity"));
  o.Ref = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Reference"));
  CHECK(o.Att && o.Op && o.Ref);
  CHECK(o.Att && o.Att->GetNumberOfComponents() == L);
  vtkDataArray* e = vtkDataArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("IntervalEdges"));
  CHECK(e && e->GetNumberOfTuples() == L + 1);
  for (vtkIdType i = 0; e && i < e->GetNumberOfTuples(); ++i)
  {
    o.Edges.push_back(e->GetComponent(i, 0));
  }
  int dims[3];
  out->GetDimensions(dims);
  o.W = dims[0];
  o.H = dims[1];
  return o;
}

ProxyCamera CameraOf(vtkImageData* out)
{
  CameraSpec s;
  std::string error;
  CHECK(proxyimages::fielddata::ReadCamera(out, s, error));
  CHECK(s.Model == CameraModelType::Orthographic);
  return ProxyCamera(s);
}

void SetupOrthoAlongZ(vtkProxyImageGenerator* gen, double cx, double cy, double scale, int w, int h)
{
  gen->SetCameraModel(vtkProxyImageGenerator::ORTHOGRAPHIC);
  gen->SetCameraPosition(cx, cy, 500.0);
  gen->SetCameraFocalPoint(cx, cy, 0.0);
  gen->SetCameraViewUp(0.0, 1.0, 0.0);
  gen->SetCameraParallelScale(scale);
  gen->SetImageSize(w, h);
}

// ---- 1. s = x --------------------------------------------------------------------------------
void SlabAcrossImage()
{
  const int dims[3] = { 64, 16, 24 };
  const double spacing[3] = { 1.0, 1.0, 0.75 };
  const double origin[3] = { -10.0, 5.0, 2.0 };
  auto img = testing::MakeVolume(dims, spacing, origin, [](double x, double, double) { return x; });
  const double xmin = -10.0, xmax = 53.0, ymin = 5.0, ymax = 20.0;
  const double D = (dims[2] - 1) * spacing[2];
  const double unit = 2.0;
  const int L = 8;

  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(xmin, 0.02);
  otf->AddPoint(20.0, 0.10);
  otf->AddPoint(xmax, 0.35);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToRGB();
  ctf->AddRGBPoint(xmin, 0.1, 0.2, 0.9);
  ctf->AddRGBPoint(xmax, 0.9, 0.6, 0.1);

  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<testing::MessageObserver> messages;
  messages->Watch(gen);
  gen->SetInputData(img);
  SetupOrthoAlongZ(gen, 21.5, 12.5, 12.0, 140, 40);
  gen->SetScalarOpacityFunction(otf);
  gen->SetColorTransferFunction(ctf);
  gen->SetScalarOpacityUnitDistance(unit);
  gen->SetNumberOfIntervals(L);
  gen->Update();
  CHECK(messages->Errors == 0);
  vtkImageData* out = gen->GetOutput();
  const Outputs o = Get(out, L);
  if (!o.Att || !o.Op || !o.Ref)
  {
    return;
  }
  const IntervalBinning binning = IntervalBinning::FromEdges(o.Edges);
  CHECK_NEAR(o.Edges.front(), xmin, 1e-9);
  CHECK_NEAR(o.Edges.back(), xmax, 1e-9);
  const ProxyCamera cam = CameraOf(out);

  double maxAtt = 0.0, sumAtt = 0.0, maxOther = 0.0, maxRef = 0.0, maxBg = 0.0;
  int inside = 0, background = 0, nearEdge = 0;
  for (int j = 0; j < o.H; ++j)
  {
    for (int i = 0; i < o.W; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * o.W + i;
      const Ray ray = cam.PixelRay(i + 0.5, j + 0.5);
      const double x = ray.Origin.x, y = ray.Origin.y;
      const double margin = 1e-6;
      const bool in = x > xmin + margin && x < xmax - margin && y > ymin + margin && y < ymax - margin;
      const bool out_ = x < xmin - margin || x > xmax + margin || y < ymin - margin || y > ymax + margin;
      if (out_)
      {
        ++background;
        double m = std::fabs(o.Op->GetValue(id));
        for (int k = 0; k < L; ++k)
          m = std::max(m, std::fabs(static_cast<double>(o.Att->GetComponent(id, k))));
        for (int c = 0; c < 4; ++c)
          m = std::max(m, std::fabs(static_cast<double>(o.Ref->GetComponent(id, c))));
        maxBg = std::max(maxBg, m);
        continue;
      }
      if (!in)
      {
        continue;
      }
      bool onEdge = false;
      for (int k = 1; k < L; ++k)
        onEdge = onEdge || std::fabs(x - o.Edges[k]) < 1e-4;
      if (onEdge)
      {
        ++nearEdge;
        continue;
      }
      ++inside;
      const double a = otf->GetValue(x);
      const double A = 1.0 - std::pow(1.0 - a, D / unit);
      const int kb = binning.Bin(x);
      for (int k = 0; k < L; ++k)
      {
        const double got = o.Att->GetComponent(id, k);
        if (k == kb)
        {
          const double e = std::fabs(got - A);
          maxAtt = std::max(maxAtt, e);
          sumAtt += e;
        }
        else
        {
          maxOther = std::max(maxOther, std::fabs(got));
        }
      }
      maxAtt = std::max(maxAtt, std::fabs(o.Op->GetValue(id) - A));
      double rgb[3];
      ctf->GetColor(x, rgb);
      for (int c = 0; c < 3; ++c)
        maxRef = std::max(maxRef, std::fabs(o.Ref->GetComponent(id, c) - rgb[c] * A));
      maxRef = std::max(maxRef, std::fabs(o.Ref->GetComponent(id, 3) - A));
    }
  }
  std::cout << "slab s = x, D = " << D << ", unit " << unit << ": " << inside
            << " pixels inside (" << nearEdge << " skipped within 1e-4 of an interval edge), "
            << background << " background; attenuation/opacity error max " << maxAtt << " mean "
            << (inside ? sumAtt / inside : 0.0) << ", other intervals max " << maxOther
            << ", reference error max " << maxRef << ", background max " << maxBg << std::endl;
  CHECK(inside > 2000);
  CHECK(background > 1000);
  CHECK(maxAtt <= 2e-6);
  CHECK(maxOther == 0.0);
  CHECK(maxRef <= 2e-6);
  CHECK(maxBg == 0.0);
}

// ---- 2. two layers ---------------------------------------------------------------------------
void TwoLayers(double a1, double a2, const char* name)
{
  const int nz = 201, km = 100;
  const int dims[3] = { 16, 8, nz };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double s1 = 0.2, s2 = 0.9; // front (high z), back
  auto img = testing::MakeVolume(
    dims, spacing, origin, [&](double, double, double z) { return z >= km - 0.5 ? s1 : s2; });
  const double h = spacing[2];
  const double zTop = (nz - 1) * h;
  const double zMid = (km - 0.5) * h; // the middle of the transition cell [km-1, km]
  const double D1 = zTop - zMid, D2 = zMid;
  const double unit = 25.0;
  const double ds = 0.1;
  const int L = 7;

  vtkNew<vtkPiecewiseFunction> otf;
  otf->AddPoint(s1, a1);
  otf->AddPoint(s2, a2);
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToRGB();
  ctf->AddRGBPoint(s1, 0.9, 0.3, 0.1);
  ctf->AddRGBPoint(s2, 0.2, 0.5, 1.0);

  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<testing::MessageObserver> messages;
  messages->Watch(gen);
  gen->SetInputData(img);
  SetupOrthoAlongZ(gen, 7.5, 3.5, 3.0, 24, 12); // every pixel inside the footprint
  gen->SetScalarOpacityFunction(otf);
  gen->SetColorTransferFunction(ctf);
  gen->SetScalarOpacityUnitDistance(unit);
  gen->SetSampleDistance(ds);
  gen->SetNumberOfIntervals(L);
  gen->Update();
  CHECK(messages->Errors == 0);
  const Outputs o = Get(gen->GetOutput(), L);
  if (!o.Att || !o.Op || !o.Ref)
  {
    return;
  }
  const IntervalBinning binning = IntervalBinning::FromEdges(o.Edges);
  const int k1 = binning.Bin(s1), k2 = binning.Bin(s2);
  CHECK(k1 == 0 && k2 == L - 1);

  const double A1 = 1.0 - std::pow(1.0 - a1, D1 / unit);
  const double B2 = 1.0 - std::pow(1.0 - a2, D2 / unit); // the back layer's own attenuation
  const double A2 = (1.0 - A1) * B2;
  const double amax = std::max(a1, a2);
  const double eps = 1.0 - std::pow(1.0 - amax, (h + 2.0 * ds) / unit);
  const double tol1 = eps;            // front component: B_k = 0 for it
  const double tol2 = eps * (1.0 + B2);
  double rgb1[3], rgb2[3];
  ctf->GetColor(s1, rgb1);
  ctf->GetColor(s2, rgb2);

  double e1 = 0.0, e2 = 0.0, eMid = 0.0, eOp = 0.0, eRef = 0.0;
  for (vtkIdType id = 0; id < static_cast<vtkIdType>(o.W) * o.H; ++id)
  {
    e1 = std::max(e1, std::fabs(o.Att->GetComponent(id, k1) - A1));
    e2 = std::max(e2, std::fabs(o.Att->GetComponent(id, k2) - A2));
    double mid = 0.0;
    for (int k = 0; k < L; ++k)
      if (k != k1 && k != k2)
        mid += o.Att->GetComponent(id, k);
    eMid = std::max(eMid, mid);
    eOp = std::max(eOp, std::fabs(o.Op->GetValue(id) - (A1 + A2)));
    for (int c = 0; c < 3; ++c)
      eRef = std::max(eRef, std::fabs(o.Ref->GetComponent(id, c) - (rgb1[c] * A1 + rgb2[c] * A2)));
    eRef = std::max(eRef, std::fabs(o.Ref->GetComponent(id, 3) - (A1 + A2)));
  }
  std::cout << "two layers (" << name << "), a1 " << a1 << " a2 " << a2 << ", D1 " << D1 << " D2 "
            << D2 << ", unit " << unit << ", ds " << ds << ": closed form A1 " << A1 << " A2 "
            << A2 << "; errors: front " << e1 << " back " << e2 << " between " << eMid
            << " opacity " << eOp << " reference " << eRef << "; transition bound eps " << eps
            << std::endl;
  CHECK(e1 <= tol1);
  CHECK(e2 <= tol2);
  CHECK(eMid <= eps);
  CHECK(eRef <= tol2);
  if (a1 == a2)
  {
    // The opacity does not depend on where the layers meet.
    CHECK(eOp <= 2e-6);
  }
  else
  {
    CHECK(eOp <= eps);
  }
  // The closed form is discriminating at this tolerance: a back layer not attenuated by the
  // front one would be off by A1 * B2.
  CHECK(A1 * B2 > 3.0 * tol2);
}
}

int main()
{
  SlabAcrossImage();
  TwoLayers(0.1, 0.1, "equal opacities");
  TwoLayers(0.05, 0.3, "transparent front, dense back");
  TwoLayers(0.3, 0.05, "dense front, transparent back");
  return testing::Finish("TestGeneratorSlab");
}
