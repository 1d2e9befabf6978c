// Camera sets of the generator (CameraSet Ring / Sphere, NumberOfViews, Overscan), on the
// asymmetric blobs (so that every turn shows something else):
// - the output is a vtkMultiBlockDataSet of NumberOfViews blocks "View <i>", each a complete proxy
//   image data set, with CameraSet, NumberOfViews and Overscan on the multiblock; Single is still a
//   vtkImageData, also after a set (the output type follows CameraSet);
// - Ring of 4 (Overscan 0): view 0 is the Single generator at the given camera, every array and
//   every field-data value bit for bit; view i is the Single generator at the camera turned by
//   i * 90 degrees (exact pixels); Ring of 2 (180 degrees) likewise; Ring of 1 is one block equal
//   to Single;
// - Ring of 6 of a skew camera: view i's recorded camera is the analytic turn by i * 60 degrees
//   (1e-9), and its pixels are those of the Single generator at the recorded camera (measured max
//   difference below; floor 1e-4 on any value and 0.1% of pixels above 1e-6);
// - Sphere of 6 with Overscan 0.1: the views are an octahedron (smallest separation 90 degrees
//   within 0.2), every view is (W + 2 pad) x (H + 2 pad) with the widened view angle in its field
//   data, and view 0's centred W x H crop equals the Single image (max difference 1e-4);
// - hard cases: a camera inside the volume (Ring of 3), every output value finite and the
//   contract's invariants hold in every view;
// - bad input: NumberOfViews 0 and 257, Overscan -0.1, 1.5 and NaN, CameraSet 3, an Overscan that
//   widens the image past 16384 pixels: an error naming the property, an empty output.
#include "GeneratorCaseHelpers.h"
#include "TestHelpers.h"
#include "VtkTestHelpers.h"

#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProxyAnalyticVolume.h"
#include "vtkProxyImageGenerator.h"
#include "vtkStringArray.h"

#include <cmath>
#include <string>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int W = 40, H = 32;

struct Camera
{
  double Position[3], FocalPoint[3], ViewUp[3];
};

void Configure(vtkProxyImageGenerator* gen, vtkAlgorithm* volume)
{
  gen->SetInputConnection(volume->GetOutputPort());
  gen->SetImageSize(W, H);
  gen->SetNumberOfIsoValues(2);
  gen->SetIsoValue(0, 0.3);
  gen->SetIsoValue(1, 0.6);
  gen->SetNumberOfIntervals(8);
  gen->SetCameraViewAngle(40.0);
}

void SetCamera(vtkProxyImageGenerator* gen, const Camera& c)
{
  gen->SetCameraPosition(c.Position[0], c.Position[1], c.Position[2]);
  gen->SetCameraFocalPoint(c.FocalPoint[0], c.FocalPoint[1], c.FocalPoint[2]);
  gen->SetCameraViewUp(c.ViewUp[0], c.ViewUp[1], c.ViewUp[2]);
}

/// The Single generator's output at camera c (a copy).
vtkSmartPointer<vtkImageData> SingleAt(vtkAlgorithm* volume, const Camera& c, int w = W, int h = H,
  double angle = 40.0)
{
  vtkNew<vtkProxyImageGenerator> gen;
  Configure(gen, volume);
  SetCamera(gen, c);
  gen->SetImageSize(w, h);
  gen->SetCameraViewAngle(angle);
  gen->Update();
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(gen->GetOutput());
  return copy;
}

/// Max |a - b| over every point array (by name) and the count of values differing by more than
/// `tol`; -1 when the arrays differ in name, size or components.
double MaxDifference(vtkImageData* a, vtkImageData* b, long long* above = nullptr, double tol = 0)
{
  if (!a || !b || a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays() ||
    a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return -1.0;
  }
  double worst = 0.0;
  long long count = 0;
  for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y || y->GetNumberOfValues() != x->GetNumberOfValues())
    {
      return -1.0;
    }
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      const double d = std::fabs(x->GetComponent(v / x->GetNumberOfComponents(),
                                   v % x->GetNumberOfComponents()) -
        y->GetComponent(v / y->GetNumberOfComponents(), v % y->GetNumberOfComponents()));
      worst = std::max(worst, d);
      count += d > tol ? 1 : 0;
    }
  }
  if (above)
  {
    *above = count;
  }
  return worst;
}

/// Whether two data sets have the same field data, value for value.
bool SameFieldData(vtkImageData* a, vtkImageData* b)
{
  vtkFieldData* fa = a->GetFieldData();
  vtkFieldData* fb = b->GetFieldData();
  if (fa->GetNumberOfArrays() != fb->GetNumberOfArrays())
  {
    return false;
  }
  for (int k = 0; k < fa->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* x = fa->GetAbstractArray(k);
    vtkAbstractArray* y = fb->GetAbstractArray(x->GetName());
    if (!y || x->GetNumberOfValues() != y->GetNumberOfValues())
    {
      return false;
    }
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      if (x->GetVariantValue(v) != y->GetVariantValue(v))
      {
        return false;
      }
    }
  }
  return true;
}

vtkImageData* View(vtkDataObject* set, int i)
{
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(set);
  return mb ? vtkImageData::SafeDownCast(mb->GetBlock(i)) : nullptr;
}

bool AllFinite(vtkImageData* img)
{
  for (int k = 0; k < img->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = img->GetPointData()->GetArray(k);
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      if (!std::isfinite(x->GetComponent(v / x->GetNumberOfComponents(), v % x->GetNumberOfComponents())))
      {
        return false;
      }
    }
  }
  return true;
}

Camera Recorded(vtkImageData* view)
{
  Camera c;
  for (int a = 0; a < 3; ++a)
  {
    c.Position[a] = testing::Field(view, "CameraPosition", a);
    c.FocalPoint[a] = testing::Field(view, "CameraFocalPoint", a);
    c.ViewUp[a] = testing::Field(view, "CameraViewUp", a);
  }
  return c;
}

void CheckSetFields(vtkDataObject* out, const char* set, int n, double overscan)
{
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(out);
  CHECK(mb != nullptr);
  if (!mb)
  {
    return;
  }
  CHECK(static_cast<int>(mb->GetNumberOfBlocks()) == n);
  auto* name = vtkStringArray::SafeDownCast(mb->GetFieldData()->GetAbstractArray("CameraSet"));
  CHECK(name && name->GetValue(0) == set);
  auto* views = vtkIntArray::SafeDownCast(mb->GetFieldData()->GetArray("NumberOfViews"));
  CHECK(views && views->GetValue(0) == n);
  vtkDataArray* over = mb->GetFieldData()->GetArray("Overscan");
  CHECK(over && over->GetComponent(0, 0) == overscan);
  for (int i = 0; i < n; ++i)
  {
    const char* blockName =
      mb->HasMetaData(i) ? mb->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()) : nullptr;
    CHECK(blockName && std::string(blockName) == "View " + std::to_string(i));
    CHECK(View(mb, i) && View(mb, i)->GetNumberOfPoints() > 0);
  }
}

void CheckBadInput(vtkAlgorithm* volume)
{
  struct Case
  {
    const char* What;
    int Set, Views;
    double Overscan;
    int Size;
  };
  const Case cases[] = { { "NumberOfViews", 1, 0, 0.1, W }, { "NumberOfViews", 2, 257, 0.1, W },
    { "Overscan", 1, 4, -0.1, W }, { "Overscan", 1, 4, 1.5, W },
    { "Overscan", 2, 4, std::nan(""), W }, { "CameraSet", 3, 4, 0.1, W },
    { "Overscan", 1, 2, 0.1, 16000 } };
  for (const Case& c : cases)
  {
    vtkNew<vtkProxyImageGenerator> gen;
    Configure(gen, volume);
    gen->SetCameraSet(c.Set);
    gen->SetNumberOfViews(c.Views);
    gen->SetOverscan(c.Overscan);
    gen->SetImageSize(c.Size, 8);
    vtkNew<testing::MessageObserver> messages;
    messages->Watch(gen);
    testing::Run(gen);
    const bool named = messages->LastError.find(c.What) != std::string::npos;
    std::cout << "bad " << c.What << ": " << messages->LastError.substr(0, 160) << std::endl;
    CHECK(messages->Errors >= 1 && named);
    vtkDataObject* out = gen->GetOutputDataObject(0);
    auto* mb = vtkMultiBlockDataSet::SafeDownCast(out);
    auto* img = vtkImageData::SafeDownCast(out);
    CHECK((mb && mb->GetNumberOfBlocks() == 0) || (img && img->GetNumberOfPoints() == 0));
  }
}
}

int main()
{
  vtkNew<vtkProxyAnalyticVolume> volume;
  volume->SetShape(vtkProxyAnalyticVolume::ASYMMETRIC_BLOBS);
  volume->SetDimensions(33, 33, 33);
  volume->SetOrigin(-16.0, -16.0, -16.0);
  const Camera front = { { 0.0, 0.0, 70.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 } };

  // ---- Ring of 4 (quarter turns), Overscan 0: exact against Single ----------------------------
  vtkNew<vtkProxyImageGenerator> gen;
  Configure(gen, volume);
  SetCamera(gen, front);
  gen->SetCameraSet(vtkProxyImageGenerator::RING);
  gen->SetNumberOfViews(4);
  gen->SetOverscan(0.0);
  CHECK(testing::Run(gen));
  CheckSetFields(gen->GetOutputDataObject(0), "Ring", 4, 0.0);
  const Camera quarter[4] = { front, { { 70.0, 0.0, 0.0 }, { 0, 0, 0 }, { 0, 1, 0 } },
    { { 0.0, 0.0, -70.0 }, { 0, 0, 0 }, { 0, 1, 0 } },
    { { -70.0, 0.0, 0.0 }, { 0, 0, 0 }, { 0, 1, 0 } } };
  for (int i = 0; i < 4; ++i)
  {
    auto single = SingleAt(volume, quarter[i]);
    vtkImageData* view = View(gen->GetOutputDataObject(0), i);
    const double d = MaxDifference(view, single);
    std::cout << "Ring of 4, view " << i << ": max difference to Single " << d << std::endl;
    CHECK(d == 0.0);
    CHECK(view && SameFieldData(view, single));
  }
  // Views 0 and 2 look at different sides of the asymmetric volume.
  CHECK(MaxDifference(View(gen->GetOutputDataObject(0), 0), View(gen->GetOutputDataObject(0), 2)) > 0.1);

  // ---- Ring of 2 (180 degrees) and Ring of 1 ----------------------------------------------------
  gen->SetNumberOfViews(2);
  CHECK(testing::Run(gen));
  CheckSetFields(gen->GetOutputDataObject(0), "Ring", 2, 0.0);
  CHECK(MaxDifference(View(gen->GetOutputDataObject(0), 1), SingleAt(volume, quarter[2])) == 0.0);
  gen->SetNumberOfViews(1);
  CHECK(testing::Run(gen));
  CheckSetFields(gen->GetOutputDataObject(0), "Ring", 1, 0.0);
  CHECK(MaxDifference(View(gen->GetOutputDataObject(0), 0), SingleAt(volume, front)) == 0.0);

  // ---- Back to Single: an image again ---------------------------------------------------------
  gen->SetCameraSet(vtkProxyImageGenerator::SINGLE);
  CHECK(testing::Run(gen));
  CHECK(vtkImageData::SafeDownCast(gen->GetOutputDataObject(0)) != nullptr);
  CHECK(MaxDifference(gen->GetOutput(), SingleAt(volume, front)) == 0.0);

  // ---- Ring of 6 of a skew camera ---------------------------------------------------------------
  const Camera skew = { { 30.0, 25.0, 55.0 }, { 1.0, -2.0, 0.5 }, { 0.1, 1.0, -0.2 } };
  SetCamera(gen, skew);
  gen->SetCameraSet(vtkProxyImageGenerator::RING);
  gen->SetNumberOfViews(6);
  CHECK(testing::Run(gen));
  CheckSetFields(gen->GetOutputDataObject(0), "Ring", 6, 0.0);
  {
    double back[3], up[3], bb = 0, ub = 0;
    for (int a = 0; a < 3; ++a)
    {
      back[a] = skew.Position[a] - skew.FocalPoint[a];
      bb += back[a] * back[a];
    }
    for (int a = 0; a < 3; ++a)
    {
      ub += skew.ViewUp[a] * back[a] / std::sqrt(bb);
    }
    double un = 0;
    for (int a = 0; a < 3; ++a)
    {
      up[a] = skew.ViewUp[a] - ub * back[a] / std::sqrt(bb);
      un += up[a] * up[a];
    }
    for (double& x : up)
    {
      x /= std::sqrt(un);
    }
    for (int i = 0; i < 6; ++i)
    {
      vtkImageData* view = View(gen->GetOutputDataObject(0), i);
      const Camera rec = Recorded(view);
      // Rodrigues: back turned by i * 60 degrees about up.
      const double t = i * Pi / 3.0, c = std::cos(t), s = std::sin(t);
      const double kxv[3] = { up[1] * back[2] - up[2] * back[1], up[2] * back[0] - up[0] * back[2],
        up[0] * back[1] - up[1] * back[0] };
      double err = 0.0;
      for (int a = 0; a < 3; ++a)
      {
        const double expected = skew.FocalPoint[a] + back[a] * c + kxv[a] * s;
        err = std::max(err, std::fabs(rec.Position[a] - expected));
      }
      CHECK(err < 1e-9);
      long long above = 0;
      auto single = SingleAt(volume, i == 0 ? skew : rec);
      const double d = MaxDifference(view, single, &above, 1e-6);
      std::cout << "Ring of 6, view " << i << ": camera error " << err
                << ", max difference to Single at the recorded camera " << d << " (" << above
                << " values above 1e-6)" << std::endl;
      CHECK(d >= 0.0 && d <= 1e-4);
      CHECK(above <= W * H / 1000);
      CHECK(i != 0 || d == 0.0);
    }
  }

  // ---- Sphere of 6, Overscan 0.1 ------------------------------------------------------------------
  SetCamera(gen, front);
  gen->SetCameraSet(vtkProxyImageGenerator::SPHERE);
  gen->SetOverscan(0.1);
  CHECK(testing::Run(gen));
  CheckSetFields(gen->GetOutputDataObject(0), "Sphere", 6, 0.1);
  {
    const int px = 2, py = 2; // round(0.1 * 40 / 2), round(0.1 * 32 / 2)
    double minSeparation = 180.0;
    for (int i = 0; i < 6; ++i)
    {
      vtkImageData* view = View(gen->GetOutputDataObject(0), i);
      int dims[3];
      view->GetDimensions(dims);
      CHECK(dims[0] == W + 2 * px && dims[1] == H + 2 * py);
      const double angle = 2.0 * std::atan(std::tan(20.0 * Pi / 180.0) * (H + 2.0 * py) / H) * 180.0 / Pi;
      CHECK_NEAR(testing::Field(view, "CameraViewAngle"), angle, 1e-9);
      CHECK(AllFinite(view));
      CHECK(testing::CheckInvariants(view, "Sphere view") == 0);
      const Camera a = Recorded(view);
      for (int j = 0; j < i; ++j)
      {
        const Camera b = Recorded(View(gen->GetOutputDataObject(0), j));
        double dot = 0, na = 0, nb = 0;
        for (int k = 0; k < 3; ++k)
        {
          dot += a.Position[k] * b.Position[k];
          na += a.Position[k] * a.Position[k];
          nb += b.Position[k] * b.Position[k];
        }
        minSeparation = std::min(minSeparation, std::acos(dot / std::sqrt(na * nb)) * 180.0 / Pi);
      }
    }
    std::cout << "Sphere of 6: smallest separation " << minSeparation << " degrees" << std::endl;
    CHECK_NEAR(minSeparation, 90.0, 0.2);
    // View 0's centred crop is the Single view.
    vtkImageData* wide = View(gen->GetOutputDataObject(0), 0);
    auto single = SingleAt(volume, front);
    vtkNew<vtkImageData> crop;
    crop->SetDimensions(W, H, 1);
    for (int k = 0; k < wide->GetPointData()->GetNumberOfArrays(); ++k)
    {
      vtkDataArray* src = wide->GetPointData()->GetArray(k);
      vtkNew<vtkFloatArray> dst;
      dst->SetName(src->GetName());
      dst->SetNumberOfComponents(src->GetNumberOfComponents());
      dst->SetNumberOfTuples(W * H);
      for (int j = 0; j < H; ++j)
      {
        for (int i = 0; i < W; ++i)
        {
          dst->SetTuple(j * W + i, src->GetTuple((j + py) * (W + 2 * px) + i + px));
        }
      }
      crop->GetPointData()->AddArray(dst);
    }
    long long above = 0;
    const double d = MaxDifference(crop, single, &above, 1e-6);
    std::cout << "Sphere view 0 crop against Single: max difference " << d << " (" << above
              << " values above 1e-6)" << std::endl;
    CHECK(d >= 0.0 && d <= 1e-4);
  }

  // ---- A camera inside the volume ------------------------------------------------------------------
  const Camera inside = { { 3.0, 2.0, 5.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 1.0, 0.0 } };
  SetCamera(gen, inside);
  gen->SetCameraSet(vtkProxyImageGenerator::RING);
  gen->SetNumberOfViews(3);
  CHECK(testing::Run(gen));
  CheckSetFields(gen->GetOutputDataObject(0), "Ring", 3, 0.1);
  for (int i = 0; i < 3; ++i)
  {
    vtkImageData* view = View(gen->GetOutputDataObject(0), i);
    CHECK(view && AllFinite(view));
    CHECK(view && testing::CheckInvariants(view, "inside view") == 0);
  }

  CheckBadInput(volume);
  return testing::Finish("TestGeneratorCameraSets");
}
