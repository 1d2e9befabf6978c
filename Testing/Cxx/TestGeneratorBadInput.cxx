// Bad input to the Proxy Images generator. Each case must give a clear vtkErrorMacro message
// (checked for its key words through MessageObserver), no crash, a failed update with an empty
// output, and an untouched input. Fixing the cause and updating again must give exactly the
// output of a fresh generator run on good input (the filter recovers).
#include "GeneratorCaseHelpers.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using testing::CheckInvariants;
using testing::MessageObserver;
using testing::Run;

namespace
{
const int Dims[3] = { 12, 10, 9 };
const double Spacing[3] = { 1.0, 1.5, 0.75 };
const double Origin[3] = { -3, 2, 1 };

double Field(double x, double y, double z)
{
  return std::sqrt((x - 2.5) * (x - 2.5) + (y - 9) * (y - 9) + (z - 4) * (z - 4));
}

vtkSmartPointer<vtkImageData> GoodVolume()
{
  return testing::MakeVolume(Dims, Spacing, Origin, Field);
}

/// The parameters every case starts from (and returns to when fixed).
void GoodParameters(vtkProxyImageGenerator* gen)
{
  gen->SetImageSize(20, 16);
  gen->SetCameraModel(vtkProxyImageGenerator::PERSPECTIVE);
  gen->SetCameraPosition(2.5, 8.75, 30);
  gen->SetCameraFocalPoint(2.5, 8.75, 4);
  gen->SetCameraViewUp(0, 1, 0);
  gen->SetCameraViewAngle(30);
  gen->SetNumberOfIntervals(8);
  gen->SetSampleDistance(0.0);
  gen->SetScalarOpacityUnitDistance(1.0);
  gen->SetNumberOfIsoValues(1);
  gen->SetIsoValue(0, 3.0);
}

/// Everything a filter could change in its input, to compare before and after.
struct Snapshot
{
  vtkMTimeType MTime = 0, ArraysMTime = 0;
  int Extent[6];
  double Spacing[3], Origin[3];
  std::vector<double> Values;

  explicit Snapshot(vtkImageData* img)
  {
    this->MTime = img->GetMTime();
    img->GetExtent(this->Extent);
    img->GetSpacing(this->Spacing);
    img->GetOrigin(this->Origin);
    for (vtkFieldData* fd : { static_cast<vtkFieldData*>(img->GetPointData()),
           static_cast<vtkFieldData*>(img->GetCellData()) })
    {
      for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* arr = fd->GetArray(a);
        this->ArraysMTime = std::max(this->ArraysMTime, arr->GetMTime());
        for (vtkIdType v = 0; v < arr->GetNumberOfValues(); ++v)
        {
          this->Values.push_back(arr->GetComponent(
            v / arr->GetNumberOfComponents(), static_cast<int>(v % arr->GetNumberOfComponents())));
        }
      }
    }
  }

  bool Same(const Snapshot& o) const
  {
    bool same = this->MTime == o.MTime && this->ArraysMTime == o.ArraysMTime &&
      this->Values.size() == o.Values.size();
    for (int k = 0; k < 6; ++k)
    {
      same = same && this->Extent[k] == o.Extent[k];
    }
    for (int k = 0; k < 3; ++k)
    {
      same = same && this->Spacing[k] == o.Spacing[k] && this->Origin[k] == o.Origin[k];
    }
    for (std::size_t i = 0; same && i < this->Values.size(); ++i)
    {
      // NaN-aware equality.
      same = (this->Values[i] == o.Values[i]) ||
        (std::isnan(this->Values[i]) && std::isnan(o.Values[i]));
    }
    return same;
  }
};

/// Whether two proxy images hold the same point arrays with the same values.
bool SameProxies(vtkImageData* a, vtkImageData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return false;
  }
  for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y || x->GetNumberOfValues() != y->GetNumberOfValues())
    {
      return false;
    }
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      const int nc = x->GetNumberOfComponents();
      if (x->GetComponent(v / nc, static_cast<int>(v % nc)) !=
        y->GetComponent(v / nc, static_cast<int>(v % nc)))
      {
        return false;
      }
    }
  }
  return true;
}

struct Case
{
  const char* Name;
  /// Makes the bad input (null: the good volume).
  std::function<vtkSmartPointer<vtkImageData>()> Input;
  /// Breaks a parameter (may be empty).
  std::function<void(vtkProxyImageGenerator*)> Break;
  /// Words the error message must contain.
  std::vector<std::string> Words;
};

vtkSmartPointer<vtkImageData> TwoD()
{
  const int d[3] = { 12, 10, 1 };
  return testing::MakeVolume(d, Spacing, Origin, Field);
}

vtkSmartPointer<vtkImageData> CellDataOnly()
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(Dims[0], Dims[1], Dims[2]);
  img->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  img->SetOrigin(Origin[0], Origin[1], Origin[2]);
  vtkNew<vtkDoubleArray> cells;
  cells->SetName("CellScalars");
  cells->SetNumberOfTuples(img->GetNumberOfCells());
  for (vtkIdType c = 0; c < img->GetNumberOfCells(); ++c)
  {
    cells->SetValue(c, static_cast<double>(c % 17));
  }
  img->GetCellData()->SetScalars(cells);
  return img;
}

vtkSmartPointer<vtkImageData> EmptyExtent()
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(0, -1, 0, -1, 0, -1);
  vtkNew<vtkFloatArray> a;
  a->SetName("Scalars");
  img->GetPointData()->SetScalars(a);
  return img;
}

vtkSmartPointer<vtkImageData> ThreeComponents()
{
  auto img = GoodVolume();
  vtkNew<vtkFloatArray> a;
  a->SetName("Vectors");
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(img->GetNumberOfPoints());
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i)
  {
    a->SetTuple3(i, i % 5, i % 7, i % 11);
  }
  img->GetPointData()->SetScalars(a);
  return img;
}

void RunCase(const Case& c, vtkImageData* reference)
{
  std::cout << "case: " << c.Name << std::endl;
  const int failuresBefore = testing::Failures();
  auto good = GoodVolume();
  vtkSmartPointer<vtkImageData> input = c.Input ? c.Input() : good;
  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<MessageObserver> obs;
  obs->Watch(gen);
  // The executive reports the failed request too; record it rather than print it.
  vtkNew<MessageObserver> exec;
  exec->Watch(gen->GetExecutive());
  GoodParameters(gen);
  if (c.Break)
  {
    c.Break(gen);
  }
  gen->SetInputData(input);
  const Snapshot before(input);
  CHECK(!Run(gen));
  CHECK(obs->Errors == 1);
  CHECK(exec->Errors >= 1 && exec->LastError.find("failure") != std::string::npos);
  for (const std::string& w : c.Words)
  {
    CHECK(obs->LastError.find(w) != std::string::npos);
  }
  vtkImageData* out = gen->GetOutput();
  CHECK(out->GetNumberOfPoints() == 0);
  CHECK(out->GetPointData()->GetNumberOfArrays() == 0);
  CHECK(Snapshot(input).Same(before));

  // A second update with nothing changed fails the same way (no stale output appears).
  obs->Clear();
  gen->Modified();
  CHECK(!Run(gen));
  CHECK(obs->Errors == 1 && gen->GetOutput()->GetNumberOfPoints() == 0);

  // Fix the cause: the same filter object now gives the good output.
  obs->Clear();
  exec->Clear();
  GoodParameters(gen);
  gen->SetInputData(good);
  CHECK(Run(gen));
  CHECK(obs->Errors == 0 && obs->Warnings == 0 && exec->Errors == 0);
  CHECK(gen->GetOutput()->GetNumberOfPoints() == 20 * 16);
  CheckInvariants(gen->GetOutput(), c.Name);
  CHECK(SameProxies(gen->GetOutput(), reference));
  if (testing::Failures() != failuresBefore)
  {
    std::cerr << "  case '" << c.Name << "' failed; last error: " << obs->LastError << std::endl;
  }
}
}

int TestGeneratorBadInput(int, char*[])
{
  // The reference: a fresh generator on good input.
  auto good = GoodVolume();
  vtkNew<vtkProxyImageGenerator> ref;
  GoodParameters(ref);
  ref->SetInputData(good);
  CHECK(Run(ref));
  vtkImageData* reference = ref->GetOutput();
  CHECK(reference->GetNumberOfPoints() == 20 * 16);
  CHECK(testing::PointArray(reference, "Depth") != nullptr);
  // The reference must itself be a real rendering, or "same as reference" would prove little.
  double opRange[2] = { 0, 0 };
  if (vtkFloatArray* op = testing::PointArray(reference, "Opacity"))
  {
    op->GetRange(opRange);
  }
  CHECK(opRange[1] > 0.1);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Case> cases = {
    { "2D image", TwoD, nullptr, { "3D", "12 x 10 x 1" } },
    { "no point scalars (cell data only)", CellDataOnly, nullptr, { "no point scalars" } },
    { "empty extent", EmptyExtent, nullptr, { "empty" } },
    { "three-component scalars", ThreeComponents, nullptr, { "3 components" } },
    { "ImageSize 0", nullptr, [](vtkProxyImageGenerator* g) { g->SetImageSize(0, 16); },
      { "ImageSize", "0 x 16" } },
    { "ImageSize 16385", nullptr, [](vtkProxyImageGenerator* g) { g->SetImageSize(20, 16385); },
      { "ImageSize", "16384", "16385" } },
    { "NumberOfIntervals 0", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetNumberOfIntervals(0); },
      { "NumberOfIntervals", "64", "got 0" } },
    { "NumberOfIntervals 65", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetNumberOfIntervals(65); },
      { "NumberOfIntervals", "64", "got 65" } },
    { "negative SampleDistance", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetSampleDistance(-0.5); },
      { "SampleDistance", "-0.5" } },
    { "NaN SampleDistance", nullptr, [=](vtkProxyImageGenerator* g) { g->SetSampleDistance(nan); },
      { "SampleDistance" } },
    { "zero ScalarOpacityUnitDistance", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetScalarOpacityUnitDistance(0.0); },
      { "ScalarOpacityUnitDistance", "positive" } },
    { "negative ScalarOpacityUnitDistance", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetScalarOpacityUnitDistance(-2.0); },
      { "ScalarOpacityUnitDistance", "-2" } },
    { "NaN camera position", nullptr,
      [=](vtkProxyImageGenerator* g) { g->SetCameraPosition(nan, 8.75, 30); },
      { "camera", "finite" } },
    { "NaN camera view up", nullptr,
      [=](vtkProxyImageGenerator* g) { g->SetCameraViewUp(0, nan, 0); }, { "camera", "finite" } },
    { "absurdly small SampleDistance", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetSampleDistance(1e-6); },
      { "SampleDistance", "million" } },
  };
  for (const Case& c : cases)
  {
    RunCase(c, reference);
  }
  return testing::Finish("TestGeneratorBadInput");
}

int main(int argc, char* argv[])
{
  return TestGeneratorBadInput(argc, argv);
}
