// Bad input to the Proxy Images generator. Each case must give a clear vtkErrorMacro message
// (checked for its key words through MessageObserver), no crash, a failed update with an empty
// output, and an untouched input. Fixing the cause and updating again must give exactly the
// output of a fresh generator run on good input (the filter recovers).
// Beyond the refused cases: int8, int64 and unsigned long scalars give exactly the proxies of the
// same values stored as float; a string array selected as the scalars is refused by name; a 1x1
// image equals the centre pixel of a 3x3 one; ImageSize at the maximum (16384 x 16384) is refused
// before anything is allocated (peak memory measured) and 16384 x 2 works; a volume with a
// (90 degree) direction matrix gives the proxies of the same samples stored axis-aligned; spacing
// 1e-6 and 1e6 give the unit-spacing proxies scaled (depth times the spacing scale).
#include "GeneratorCaseHelpers.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkLongLongArray.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkSignedCharArray.h"
#include "vtkStringArray.h"
#include "vtkUnsignedLongArray.h"

#include <sys/resource.h>

#include <sstream>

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
  gen->SetAttenuationBinning(vtkProxyImageGenerator::PRE_INTEGRATED);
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
        this->ArraysMTime = std::max(this->ArraysMTime, fd->GetAbstractArray(a)->GetMTime());
        vtkDataArray* arr = fd->GetArray(a);
        if (!arr)
        {
          continue; // a string array: its MTime is compared
        }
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

/// The good volume plus a point string array "Labels" (the case selects it as the scalars).
vtkSmartPointer<vtkImageData> WithLabels()
{
  auto img = GoodVolume();
  vtkNew<vtkStringArray> labels;
  labels->SetName("Labels");
  labels->SetNumberOfValues(img->GetNumberOfPoints());
  for (vtkIdType i = 0; i < img->GetNumberOfPoints(); ++i)
  {
    labels->SetValue(i, i % 2 ? "bone" : "skin");
  }
  img->GetPointData()->AddArray(labels);
  return img;
}

/// Only a string array, as the point scalars' only candidate.
vtkSmartPointer<vtkImageData> LabelsOnly()
{
  auto img = WithLabels();
  img->GetPointData()->RemoveArray("Scalars");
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

namespace
{
/// Runs `gen` expecting success with no error and no warning; false otherwise.
bool RunClean(vtkProxyImageGenerator* gen, const char* what)
{
  vtkNew<MessageObserver> obs;
  obs->Watch(gen);
  const bool ok = Run(gen) && obs->Errors == 0 && obs->Warnings == 0;
  if (!ok)
  {
    ++testing::Failures();
    std::cerr << what << ": run failed or warned: " << obs->LastError << obs->LastWarning
              << std::endl;
  }
  return ok;
}

/// Max |a - b| over the array `name` of two proxy images (infinity when they differ in shape).
double MaxDifference(vtkImageData* a, vtkImageData* b, const char* name, double scaleB = 1.0)
{
  vtkDataArray* x = a->GetPointData()->GetArray(name);
  vtkDataArray* y = b->GetPointData()->GetArray(name);
  if (!x || !y || x->GetNumberOfValues() != y->GetNumberOfValues())
  {
    return HUGE_VAL;
  }
  double d = 0.0;
  const int nc = x->GetNumberOfComponents();
  for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
  {
    const double p = x->GetComponent(v / nc, static_cast<int>(v % nc));
    const double q = y->GetComponent(v / nc, static_cast<int>(v % nc));
    if (!std::isfinite(p) || !std::isfinite(q))
    {
      return HUGE_VAL;
    }
    // Depth: -1 (no hit) is not scaled.
    d = std::max(d, std::fabs(p - (q < 0 ? q : q * scaleB)));
  }
  return d;
}

/// int8, int64 and unsigned long volumes equal the float volume of the same values, bit for bit.
void ScalarTypes()
{
  auto rounded = [](double x, double y, double z) { return std::floor(5.0 * Field(x, y, z) + 0.5); };
  auto asFloat = testing::MakeVolume(Dims, Spacing, Origin, rounded);
  vtkNew<vtkProxyImageGenerator> ref;
  GoodParameters(ref);
  ref->SetIsoValue(0, 15.0);
  ref->SetInputData(asFloat);
  CHECK(RunClean(ref, "float reference"));
  vtkNew<vtkSignedCharArray> i8;
  vtkNew<vtkLongLongArray> i64;
  vtkNew<vtkUnsignedLongArray> ul;
  for (vtkDataArray* arr : { static_cast<vtkDataArray*>(i8), static_cast<vtkDataArray*>(i64),
         static_cast<vtkDataArray*>(ul) })
  {
    vtkDataArray* src = asFloat->GetPointData()->GetScalars();
    arr->SetName("Scalars");
    arr->SetNumberOfTuples(src->GetNumberOfTuples());
    for (vtkIdType i = 0; i < src->GetNumberOfTuples(); ++i)
    {
      arr->SetComponent(i, 0, src->GetComponent(i, 0));
    }
    auto vol = vtkSmartPointer<vtkImageData>::New();
    vol->CopyStructure(asFloat);
    vol->GetPointData()->SetScalars(arr);
    vtkNew<vtkProxyImageGenerator> gen;
    GoodParameters(gen);
    gen->SetIsoValue(0, 15.0);
    gen->SetInputData(vol);
    const std::string what = std::string("scalar type ") + arr->GetDataTypeAsString();
    if (RunClean(gen, what.c_str()))
    {
      CheckInvariants(gen->GetOutput(), what.c_str());
      const bool same = SameProxies(gen->GetOutput(), ref->GetOutput());
      CHECK(same);
      std::cout << what << ": " << (same ? "same proxies as float" : "DIFFERENT from float")
                << std::endl;
    }
  }
}

/// A 1x1 proxy image: the centre pixel of a 3x3 one (same camera, same view angle).
void TinyImage()
{
  auto good = GoodVolume();
  vtkNew<vtkProxyImageGenerator> one, three;
  GoodParameters(one);
  GoodParameters(three);
  one->SetImageSize(1, 1);
  three->SetImageSize(3, 3);
  one->SetCameraPosition(2.5, 9.0, 30); // the centre ray hits the volume
  three->SetCameraPosition(2.5, 9.0, 30);
  one->SetInputData(good);
  three->SetInputData(good);
  if (RunClean(one, "1x1") && RunClean(three, "3x3"))
  {
    CHECK(one->GetOutput()->GetNumberOfPoints() == 1);
    CheckInvariants(one->GetOutput(), "1x1");
    for (const char* name : { "Depth", "Attenuation", "Opacity", "Reference" })
    {
      vtkDataArray* a = one->GetOutput()->GetPointData()->GetArray(name);
      vtkDataArray* b = three->GetOutput()->GetPointData()->GetArray(name);
      CHECK(a && b && a->GetNumberOfComponents() == b->GetNumberOfComponents());
      for (int c = 0; a && b && c < a->GetNumberOfComponents(); ++c)
      {
        CHECK_NEAR(a->GetComponent(0, c), b->GetComponent(4, c), 1e-5);
      }
    }
    std::cout << "1x1: depth " << one->GetOutput()->GetPointData()->GetArray("Depth")->GetComponent(0, 0)
              << " = centre of 3x3" << std::endl;
  }
}

long PeakRssKiB()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

/// ImageSize at the documented maximum, 16384 x 16384 (default intervals): 23.6 GB of proxies,
/// refused before any allocation; 16384 x 2 (the maximum on one side) works.
void MaximumImageSize()
{
  auto good = GoodVolume();
  vtkNew<vtkProxyImageGenerator> gen;
  vtkNew<MessageObserver> obs;
  obs->Watch(gen);
  GoodParameters(gen);
  gen->SetNumberOfIntervals(16);
  gen->SetImageSize(vtkProxyImageGenerator::MaximumImageSize, vtkProxyImageGenerator::MaximumImageSize);
  gen->SetInputData(good);
  const long before = PeakRssKiB();
  vtkNew<MessageObserver> exec;
  exec->Watch(gen->GetExecutive());
  const bool ok = Run(gen);
  const long grown = PeakRssKiB() - before;
  std::cout << "ImageSize 16384 x 16384: " << (ok ? "ran" : "refused") << ", peak memory grew by "
            << grown / 1024 << " MiB: " << obs->LastError << std::endl;
  CHECK(!ok && obs->Errors == 1 && obs->LastError.find("GiB") != std::string::npos);
  CHECK(grown < 64 * 1024);
  CHECK(gen->GetOutput()->GetNumberOfPoints() == 0);
  obs->Clear();
  gen->SetImageSize(vtkProxyImageGenerator::MaximumImageSize, 2);
  if (RunClean(gen, "16384 x 2"))
  {
    CHECK(gen->GetOutput()->GetNumberOfPoints() == 2 * vtkProxyImageGenerator::MaximumImageSize);
    CheckInvariants(gen->GetOutput(), "16384 x 2");
  }
}

/// A volume with a direction matrix (90 degrees about z) against the same world samples stored
/// axis-aligned: the same proxies.
void DirectionMatrix()
{
  const int n[3] = { Dims[0], Dims[1], Dims[2] };
  auto directed = vtkSmartPointer<vtkImageData>::New();
  directed->SetDimensions(n[0], n[1], n[2]);
  directed->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  directed->SetOrigin(Origin[0], Origin[1], Origin[2]);
  const double rot[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 };
  directed->SetDirectionMatrix(rot);
  vtkNew<vtkFloatArray> values;
  values->SetName("Scalars");
  values->SetNumberOfTuples(directed->GetNumberOfPoints());
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        double p[3];
        directed->TransformIndexToPhysicalPoint(i, j, k, p);
        values->SetValue(i + n[0] * (j + n[1] * k), static_cast<float>(Field(p[0], p[1], p[2])));
      }
    }
  }
  directed->GetPointData()->SetScalars(values);
  // World x = Ox - j sy, y = Oy + i sx: axis-aligned, x runs over j reversed, y over i.
  const int d2[3] = { n[1], n[0], n[2] };
  const double s2[3] = { Spacing[1], Spacing[0], Spacing[2] };
  const double o2[3] = { Origin[0] - (n[1] - 1) * Spacing[1], Origin[1], Origin[2] };
  auto aligned = testing::MakeVolume(d2, s2, o2, Field);
  double b1[6], b2[6];
  directed->GetBounds(b1);
  aligned->GetBounds(b2);
  for (int a = 0; a < 6; ++a)
  {
    CHECK_NEAR(b1[a], b2[a], 1e-12);
  }
  const double centre[3] = { 0.5 * (b2[0] + b2[1]), 0.5 * (b2[2] + b2[3]), 0.5 * (b2[4] + b2[5]) };
  for (int model : { vtkProxyImageGenerator::PERSPECTIVE, vtkProxyImageGenerator::VOLUME_DISTORTION })
  {
    vtkNew<vtkProxyImageGenerator> g1, g2;
    for (vtkProxyImageGenerator* g : { g1.Get(), g2.Get() })
    {
      GoodParameters(g);
      g->SetCameraModel(model);
      g->SetCameraFocalPoint(centre[0], centre[1], centre[2]);
      g->SetCameraPosition(centre[0] + 12, centre[1] - 9, centre[2] + 25);
    }
    g1->SetInputData(directed);
    g2->SetInputData(aligned);
    if (RunClean(g1, "direction matrix") && RunClean(g2, "resampled"))
    {
      for (const char* name : { "Depth", "Distortion", "Attenuation", "Opacity", "Reference" })
      {
        if (!g2->GetOutput()->GetPointData()->GetArray(name))
        {
          continue;
        }
        const double d = MaxDifference(g1->GetOutput(), g2->GetOutput(), name);
        std::cout << "direction matrix, model " << model << ": " << name
                  << " max |directed - resampled| " << d << std::endl;
        CHECK(d <= 1e-4);
      }
      double opRange[2];
      g1->GetOutput()->GetPointData()->GetArray("Opacity")->GetRange(opRange);
      CHECK(opRange[1] > 0.1);
    }
  }
}

/// Spacing scaled by 1e-6 and 1e6 (origin, camera and opacity unit distance with it): finite
/// proxies equal to the unit run's, depth times the scale.
void SpacingScales()
{
  auto unitVolume = GoodVolume();
  vtkNew<vtkProxyImageGenerator> unit;
  GoodParameters(unit);
  unit->SetCameraModel(vtkProxyImageGenerator::VOLUME_DISTORTION);
  unit->SetInputData(unitVolume);
  CHECK(RunClean(unit, "unit spacing"));
  for (double scale : { 1e-6, 1e6 })
  {
    const double sp[3] = { Spacing[0] * scale, Spacing[1] * scale, Spacing[2] * scale };
    const double org[3] = { Origin[0] * scale, Origin[1] * scale, Origin[2] * scale };
    auto vol = testing::MakeVolume(Dims, sp, org,
      [scale](double x, double y, double z) { return Field(x / scale, y / scale, z / scale); });
    vtkNew<vtkProxyImageGenerator> gen;
    GoodParameters(gen);
    gen->SetCameraModel(vtkProxyImageGenerator::VOLUME_DISTORTION);
    gen->SetCameraPosition(2.5 * scale, 8.75 * scale, 30 * scale);
    gen->SetCameraFocalPoint(2.5 * scale, 8.75 * scale, 4 * scale);
    gen->SetScalarOpacityUnitDistance(scale);
    gen->SetInputData(vol);
    std::ostringstream what;
    what << "spacing x " << scale;
    if (!RunClean(gen, what.str().c_str()))
    {
      continue;
    }
    CheckInvariants(gen->GetOutput(), what.str().c_str());
    // Depth relative to the scale; the others are dimensionless.
    const double dDepth =
      MaxDifference(gen->GetOutput(), unit->GetOutput(), "Depth", scale) / scale;
    CHECK(dDepth <= 1e-4);
    std::cout << what.str() << ": Depth max |d - scale d1| / scale " << dDepth;
    for (const char* name : { "Distortion", "Attenuation", "Opacity", "Reference" })
    {
      const double d = MaxDifference(gen->GetOutput(), unit->GetOutput(), name);
      std::cout << ", " << name << " " << d;
      CHECK(d <= 1e-4);
    }
    std::cout << std::endl;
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
    { "AttenuationBinning 2", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetAttenuationBinning(2); },
      { "AttenuationBinning", "Pre-Integrated", "Per Sample", "got 2" } },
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
    { "string array selected as scalars", WithLabels,
      [](vtkProxyImageGenerator* g) {
        g->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Labels");
      },
      { "'Labels'", "vtkStringArray", "numeric" } },
    { "only a string point array", LabelsOnly, nullptr, { "'Labels'", "vtkStringArray" } },
    { "absurdly small SampleDistance", nullptr,
      [](vtkProxyImageGenerator* g) { g->SetSampleDistance(1e-6); },
      { "SampleDistance", "million" } },
  };
  for (const Case& c : cases)
  {
    RunCase(c, reference);
  }
  ScalarTypes();
  TinyImage();
  MaximumImageSize();
  DirectionMatrix();
  SpacingScales();
  return testing::Finish("TestGeneratorBadInput");
}

int main(int argc, char* argv[])
{
  return TestGeneratorBadInput(argc, argv);
}
