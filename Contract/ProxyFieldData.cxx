#include "ProxyFieldData.h"

#include "ColorModel.h"
#include "ProxyCamera.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>

namespace proxyimages
{
namespace fielddata
{
namespace fields = contract::fields;

namespace
{
/// Replaces the entry of the same name, or appends.
void Put(vtkFieldData* fd, vtkAbstractArray* a)
{
  fd->RemoveArray(a->GetName());
  fd->AddArray(a);
}

/// The first n values of a numeric entry (component-major as stored); false if shorter.
bool Get(vtkFieldData* fd, const char* name, int n, double* v)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfValues() < n)
  {
    return false;
  }
  const int nc = a->GetNumberOfComponents();
  for (int i = 0; i < n; ++i)
  {
    v[i] = a->GetComponent(i / nc, i % nc);
  }
  return true;
}

void PutString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> s;
  s->SetName(name);
  s->InsertNextValue(value);
  Put(fd, s);
}

std::string Missing(const char* name)
{
  return std::string("the proxies' field data has no valid ") + name +
    " (is it the output of Proxy Images?)";
}
}

//--------------------------------------------------------------------------------------------
bool ReadCameraSetFields(vtkFieldData* fd, CameraSetFields& f, std::string& error)
{
  auto* set = vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(fields::CameraSet) : nullptr);
  double views = 0.0, overscan = 0.0;
  if (!set || set->GetNumberOfValues() < 1 || !Get(fd, fields::NumberOfViews, 1, &views) ||
    !Get(fd, fields::Overscan, 1, &overscan))
  {
    error = "the field data has no valid CameraSet, NumberOfViews and Overscan (is it a camera "
            "set of Proxy Images?)";
    return false;
  }
  bool known = false;
  for (const char* name : CameraSetNames)
  {
    known = known || set->GetValue(0) == name;
  }
  if (!known || !(views >= 1.0) || views != std::floor(views) || !std::isfinite(overscan) ||
    overscan < 0.0)
  {
    std::ostringstream os;
    os << "the camera set field data is invalid (CameraSet '" << set->GetValue(0)
       << "', NumberOfViews " << views << ", Overscan " << overscan << ")";
    error = os.str();
    return false;
  }
  f.CameraSet = set->GetValue(0);
  f.NumberOfViews = static_cast<int>(views);
  f.Overscan = overscan;
  return true;
}

void WriteCameraSetFields(vtkFieldData* fd, const CameraSetFields& f)
{
  PutString(fd, fields::CameraSet, f.CameraSet);
  vtkNew<vtkIntArray> views;
  views->SetName(fields::NumberOfViews);
  views->InsertNextValue(f.NumberOfViews);
  Put(fd, views);
  WriteScalar(fd, fields::Overscan, f.Overscan);
}

//--------------------------------------------------------------------------------------------
bool ReadCamera(vtkImageData* proxies, CameraSpec& spec, std::string& error)
{
  vtkFieldData* fd = proxies ? proxies->GetFieldData() : nullptr;
  auto* model =
    vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(fields::CameraModel) : nullptr);
  double pos[3], fp[3], up[3];
  if (!model || model->GetNumberOfValues() < 1 || !Get(fd, fields::CameraPosition, 3, pos) ||
    !Get(fd, fields::CameraFocalPoint, 3, fp) || !Get(fd, fields::CameraViewUp, 3, up))
  {
    error = "the input is not a proxy image data set (camera field data missing)";
    return false;
  }
  spec.Model = CameraModelType::Perspective;
  CameraModelFromString(model->GetValue(0).c_str(), spec.Model);
  spec.Position = glm::dvec3(pos[0], pos[1], pos[2]);
  spec.FocalPoint = glm::dvec3(fp[0], fp[1], fp[2]);
  spec.ViewUp = glm::dvec3(up[0], up[1], up[2]);
  double angle = contract::DefaultViewAngle, scale = 1.0, k = 0.0, z0 = 1.0;
  Get(fd, fields::CameraViewAngle, 1, &angle);
  Get(fd, fields::CameraParallelScale, 1, &scale);
  Get(fd, fields::DistortionStrength, 1, &k);
  Get(fd, fields::DistortionNearDepth, 1, &z0);
  spec.ViewAngle = angle;
  spec.ParallelScale = scale;
  spec.DistortionStrength = k;
  spec.DistortionNearDepth = z0 > 0.0 ? z0 : 1.0;
  int dims[3];
  proxies->GetDimensions(dims);
  spec.Width = dims[0];
  spec.Height = dims[1];
  return true;
}

void WriteCamera(vtkFieldData* fd, const CameraSpec& spec)
{
  PutString(fd, fields::CameraModel, CameraModelString(spec.Model));
  const double pos[3] = { spec.Position.x, spec.Position.y, spec.Position.z };
  const double foc[3] = { spec.FocalPoint.x, spec.FocalPoint.y, spec.FocalPoint.z };
  const double up[3] = { spec.ViewUp.x, spec.ViewUp.y, spec.ViewUp.z };
  WriteDoubles(fd, fields::CameraPosition, pos, 3);
  WriteDoubles(fd, fields::CameraFocalPoint, foc, 3);
  WriteDoubles(fd, fields::CameraViewUp, up, 3);
  WriteScalar(fd, fields::CameraViewAngle, spec.ViewAngle);
  WriteScalar(fd, fields::CameraParallelScale, spec.ParallelScale);
  WriteScalar(fd, fields::DistortionStrength, spec.DistortionStrength);
  WriteScalar(fd, fields::DistortionNearDepth, spec.DistortionNearDepth);
}

//--------------------------------------------------------------------------------------------
bool ReadDoubles(vtkFieldData* fd, const char* name, std::vector<double>& values, std::string& error)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a)
  {
    error = Missing(name);
    return false;
  }
  const vtkIdType n = a->GetNumberOfValues();
  const int nc = a->GetNumberOfComponents();
  values.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    values[static_cast<std::size_t>(i)] = a->GetComponent(i / nc, static_cast<int>(i % nc));
  }
  return true;
}

void WriteDoubles(vtkFieldData* fd, const char* name, const double* values, int n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(n);
  for (int i = 0; i < n; ++i)
  {
    a->SetValue(i, values[i]);
  }
  Put(fd, a);
}

bool ReadScalar(vtkFieldData* fd, const char* name, double& value, std::string& error)
{
  if (!Get(fd, name, 1, &value))
  {
    error = Missing(name);
    return false;
  }
  return true;
}

void WriteScalar(vtkFieldData* fd, const char* name, double value)
{
  WriteDoubles(fd, name, &value, 1);
}

bool ReadIntervalEdges(vtkFieldData* fd, std::vector<double>& edges, std::string& error)
{
  if (!ReadDoubles(fd, fields::IntervalEdges, edges, error))
  {
    return false;
  }
  if (edges.size() < 2)
  {
    error = "IntervalEdges is too short (an interval needs two edges)";
    return false;
  }
  return true;
}

void WriteIntervalEdges(vtkFieldData* fd, const std::vector<double>& edges)
{
  WriteDoubles(fd, fields::IntervalEdges, edges.data(), static_cast<int>(edges.size()));
}

bool ReadIsoValues(vtkFieldData* fd, std::vector<double>& values, std::string& error)
{
  return ReadDoubles(fd, fields::IsoValues, values, error);
}

void WriteIsoValues(vtkFieldData* fd, const std::vector<double>& values)
{
  WriteDoubles(fd, fields::IsoValues, values.data(), static_cast<int>(values.size()));
}

bool ReadScalarRange(vtkFieldData* fd, double range[2], std::string& error)
{
  if (!Get(fd, fields::ScalarRange, 2, range) || !std::isfinite(range[0]) ||
    !std::isfinite(range[1]) || range[0] > range[1])
  {
    error = Missing(fields::ScalarRange);
    return false;
  }
  return true;
}

void WriteScalarRange(vtkFieldData* fd, const double range[2])
{
  WriteDoubles(fd, fields::ScalarRange, range, 2);
}

bool ReadScalarArrayName(vtkFieldData* fd, std::string& name, std::string& error)
{
  auto* s =
    vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(fields::ScalarArrayName) : nullptr);
  if (!s || s->GetNumberOfValues() < 1 || s->GetValue(0).empty())
  {
    error = Missing(fields::ScalarArrayName);
    return false;
  }
  name = s->GetValue(0);
  return true;
}

void WriteScalarArrayName(vtkFieldData* fd, const std::string& name)
{
  PutString(fd, fields::ScalarArrayName, name);
}

bool ReadDepthSegments(vtkFieldData* fd, int& mode, int& maximum, std::string& error)
{
  mode = 0;
  maximum = 0;
  vtkAbstractArray* a = fd ? fd->GetAbstractArray(fields::DepthSegments) : nullptr;
  if (!a)
  {
    return true;
  }
  auto* s = vtkStringArray::SafeDownCast(a);
  int found = -1;
  for (int m = 0; s && s->GetNumberOfValues() == 1 && m < contract::DepthSegmentModeCount; ++m)
  {
    if (s->GetValue(0) == contract::DepthSegmentNames[m])
    {
      found = m;
    }
  }
  if (found < 0)
  {
    error = std::string("the proxies' field data has an unknown ") + fields::DepthSegments +
      " (expected Off, Interval Runs or Equal Opacity)";
    return false;
  }
  mode = found;
  if (mode == 0)
  {
    return true;
  }
  double v = 0.0;
  if (!Get(fd, fields::MaximumSegments, 1, &v) || !(v >= 1.0) ||
    v > contract::MaximumSegmentsLimit || v != std::floor(v))
  {
    error = Missing(fields::MaximumSegments);
    return false;
  }
  maximum = static_cast<int>(v);
  return true;
}

void WriteDepthSegments(vtkFieldData* fd, int mode, int maximum)
{
  if (mode <= 0 || mode >= contract::DepthSegmentModeCount)
  {
    return;
  }
  PutString(fd, fields::DepthSegments, contract::DepthSegmentNames[mode]);
  vtkNew<vtkIntArray> s;
  s->SetName(fields::MaximumSegments);
  s->InsertNextValue(maximum);
  Put(fd, s);
}

bool ReadSegmentArrays(vtkImageData* proxies, int& mode, int& maximum, const float*& color,
  const float*& depth, const float*& count, std::string& error)
{
  color = depth = count = nullptr;
  if (!proxies || !ReadDepthSegments(proxies->GetFieldData(), mode, maximum, error))
  {
    if (!proxies)
    {
      error = "no proxy data set";
    }
    return false;
  }
  if (mode == 0)
  {
    return true;
  }
  const struct
  {
    const char* Name;
    int Components;
    const float** Out;
  } wanted[] = { { contract::arrays::SegmentColor, 4 * maximum, &color },
    { contract::arrays::SegmentDepth, 2 * maximum, &depth },
    { contract::arrays::SegmentCount, 1, &count } };
  for (const auto& w : wanted)
  {
    auto* a = vtkFloatArray::SafeDownCast(proxies->GetPointData()->GetArray(w.Name));
    if (!a || a->GetNumberOfComponents() != w.Components ||
      a->GetNumberOfTuples() != proxies->GetNumberOfPoints())
    {
      std::ostringstream os;
      os << "the proxies have DepthSegments " << contract::DepthSegmentNames[mode]
         << " with MaximumSegments " << maximum << " but no float " << w.Name << " array of "
         << w.Components << " components and one tuple per pixel";
      error = os.str();
      color = depth = count = nullptr;
      return false;
    }
    *w.Out = a->GetPointer(0);
  }
  return true;
}

bool ReadVolumeBounds(vtkFieldData* fd, double bounds[6], std::string& error)
{
  if (!Get(fd, fields::VolumeBounds, 6, bounds))
  {
    error = Missing(fields::VolumeBounds);
    return false;
  }
  return true;
}

void WriteVolumeBounds(vtkFieldData* fd, const double bounds[6])
{
  WriteDoubles(fd, fields::VolumeBounds, bounds, 6);
}

//--------------------------------------------------------------------------------------------
bool ReadGenerationMaps(vtkFieldData* fd, GenerationMaps& maps, std::string& error)
{
  if (!fd)
  {
    error = "the input has no field data (is it the output of Proxy Images?)";
    return false;
  }
  vtkDataArray* op = fd->GetArray(fields::GenerationOpacityTable);
  vtkDataArray* range = fd->GetArray(fields::GenerationTableRange);
  vtkDataArray* edges = fd->GetArray(fields::IntervalEdges);
  vtkDataArray* color = fd->GetArray(fields::GenerationColorTable);
  if (!op || !range || !edges)
  {
    error = "the input lacks GenerationOpacityTable, GenerationTableRange or IntervalEdges in its "
            "field data (is it the output of Proxy Images?)";
    return false;
  }
  if (op->GetNumberOfTuples() < 2 || range->GetNumberOfTuples() < 2 || edges->GetNumberOfTuples() < 2)
  {
    error = "GenerationOpacityTable, GenerationTableRange or IntervalEdges is too short";
    return false;
  }
  maps.Opacity.resize(op->GetNumberOfTuples());
  for (vtkIdType i = 0; i < op->GetNumberOfTuples(); ++i)
  {
    maps.Opacity[i] = static_cast<float>(op->GetComponent(i, 0));
  }
  maps.Range[0] = range->GetComponent(0, 0);
  maps.Range[1] = range->GetComponent(1, 0);
  maps.Edges.resize(edges->GetNumberOfTuples());
  for (vtkIdType i = 0; i < edges->GetNumberOfTuples(); ++i)
  {
    maps.Edges[i] = edges->GetComponent(i, 0);
  }
  maps.Color.clear();
  if (color && color->GetNumberOfComponents() == 3)
  {
    maps.Color.resize(static_cast<std::size_t>(color->GetNumberOfTuples()) * 3);
    for (vtkIdType i = 0; i < color->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        maps.Color[static_cast<std::size_t>(i) * 3 + c] = static_cast<float>(color->GetComponent(i, c));
      }
    }
  }
  return true;
}

void WriteGenerationMaps(vtkFieldData* fd, const GenerationMaps& maps)
{
  vtkNew<vtkFloatArray> op;
  op->SetName(fields::GenerationOpacityTable);
  op->SetNumberOfComponents(1);
  op->SetNumberOfTuples(static_cast<vtkIdType>(maps.Opacity.size()));
  std::copy(maps.Opacity.begin(), maps.Opacity.end(), op->GetPointer(0));
  Put(fd, op);
  if (!maps.Color.empty())
  {
    vtkNew<vtkFloatArray> rgb;
    rgb->SetName(fields::GenerationColorTable);
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(maps.Color.size() / 3));
    std::copy(maps.Color.begin(), maps.Color.begin() + (maps.Color.size() / 3) * 3, rgb->GetPointer(0));
    Put(fd, rgb);
  }
  WriteDoubles(fd, fields::GenerationTableRange, maps.Range, 2);
}

//--------------------------------------------------------------------------------------------
bool ReadGeneratorFields(vtkImageData* proxies, GeneratorFields& f, std::string& error)
{
  vtkFieldData* fd = proxies ? proxies->GetFieldData() : nullptr;
  if (!ReadCamera(proxies, f.Camera, error) || !ReadIntervalEdges(fd, f.IntervalEdges, error) ||
    !ReadIsoValues(fd, f.IsoValues, error) || !ReadScalarRange(fd, f.ScalarRange, error) ||
    !ReadScalar(fd, fields::ScalarOpacityUnitDistance, f.ScalarOpacityUnitDistance, error) ||
    !ReadScalar(fd, fields::SampleDistance, f.SampleDistance, error) ||
    !ReadVolumeBounds(fd, f.VolumeBounds, error) ||
    !ReadScalar(fd, fields::NonFiniteVoxels, f.NonFiniteVoxels, error) ||
    !ReadGenerationMaps(fd, f.Maps, error))
  {
    return false;
  }
  std::string ignored;
  if (!ReadScalarArrayName(fd, f.ScalarArrayName, ignored))
  {
    f.ScalarArrayName.clear();
  }
  auto* binning =
    vtkStringArray::SafeDownCast(fd->GetAbstractArray(fields::AttenuationBinning));
  f.AttenuationBinning =
    binning && binning->GetNumberOfValues() > 0 ? binning->GetValue(0) : std::string();
  return true;
}

void WriteGeneratorFields(vtkFieldData* fd, const GeneratorFields& f)
{
  WriteCamera(fd, f.Camera);
  WriteIntervalEdges(fd, f.IntervalEdges);
  WriteIsoValues(fd, f.IsoValues);
  WriteScalarRange(fd, f.ScalarRange);
  if (!f.ScalarArrayName.empty())
  {
    WriteScalarArrayName(fd, f.ScalarArrayName);
  }
  WriteScalar(fd, fields::ScalarOpacityUnitDistance, f.ScalarOpacityUnitDistance);
  WriteScalar(fd, fields::SampleDistance, f.SampleDistance);
  WriteVolumeBounds(fd, f.VolumeBounds);
  WriteScalar(fd, fields::NonFiniteVoxels, f.NonFiniteVoxels);
  WriteGenerationMaps(fd, f.Maps);
  if (!f.AttenuationBinning.empty())
  {
    PutString(fd, fields::AttenuationBinning, f.AttenuationBinning);
  }
}

const float* Attenuation(vtkImageData* image, int L, std::string& error)
{
  vtkDataArray* a = image ? image->GetPointData()->GetArray(contract::arrays::Attenuation) : nullptr;
  auto* f = vtkFloatArray::SafeDownCast(a);
  if (!f)
  {
    error = "the input has no float Attenuation point array (generate it with Proxy Images)";
    return nullptr;
  }
  if (f->GetNumberOfComponents() != L)
  {
    std::ostringstream os;
    os << "Attenuation has " << f->GetNumberOfComponents() << " components but IntervalEdges "
       << "gives L = " << L;
    error = os.str();
    return nullptr;
  }
  if (f->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = "Attenuation does not have one tuple per pixel";
    return nullptr;
  }
  return f->GetPointer(0);
}

namespace
{
bool SameArray(vtkFieldData* a, vtkFieldData* b, const char* name, double relTol, std::string& error)
{
  vtkAbstractArray* x = a ? a->GetAbstractArray(name) : nullptr;
  vtkAbstractArray* y = b ? b->GetAbstractArray(name) : nullptr;
  if (!x && !y)
  {
    return true;
  }
  if (!x || !y)
  {
    error = std::string("only one input has the field-data entry ") + name;
    return false;
  }
  auto* sx = vtkStringArray::SafeDownCast(x);
  auto* sy = vtkStringArray::SafeDownCast(y);
  if (sx || sy)
  {
    if (!sx || !sy || sx->GetNumberOfValues() != sy->GetNumberOfValues() ||
      (sx->GetNumberOfValues() > 0 && sx->GetValue(0) != sy->GetValue(0)))
    {
      error = std::string("the inputs differ in ") + name;
      return false;
    }
    return true;
  }
  auto* dx = vtkDataArray::SafeDownCast(x);
  auto* dy = vtkDataArray::SafeDownCast(y);
  if (!dx || !dy || dx->GetNumberOfValues() != dy->GetNumberOfValues())
  {
    error = std::string("the inputs differ in the size of ") + name;
    return false;
  }
  const int nc = dx->GetNumberOfComponents();
  double scale = 0.0;
  for (vtkIdType i = 0; i < dx->GetNumberOfValues(); ++i)
  {
    scale = std::max(scale, std::fabs(dx->GetComponent(i / nc, i % nc)));
  }
  for (vtkIdType i = 0; i < dx->GetNumberOfValues(); ++i)
  {
    const double u = dx->GetComponent(i / nc, i % nc), v = dy->GetComponent(i / nc, i % nc);
    if (!(std::fabs(u - v) <= relTol * std::max(1.0, scale)))
    {
      std::ostringstream os;
      os << "the inputs differ in " << name << " (value " << i << ": " << u << " vs " << v
         << "); a colour model needs training images from the same camera and intervals";
      error = os.str();
      return false;
    }
  }
  return true;
}
}

bool SameViewAndIntervals(vtkImageData* a, vtkImageData* b, std::string& error)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] || da[2] != db[2])
  {
    std::ostringstream os;
    os << "the inputs differ in image size (" << da[0] << "x" << da[1] << " vs " << db[0] << "x"
       << db[1] << ")";
    error = os.str();
    return false;
  }
  for (const char* name : { fields::CameraModel, fields::CameraPosition, fields::CameraFocalPoint,
         fields::CameraViewUp, fields::CameraViewAngle, fields::CameraParallelScale,
         fields::DistortionStrength, fields::DistortionNearDepth, fields::IntervalEdges })
  {
    if (!SameArray(a->GetFieldData(), b->GetFieldData(), name, 1e-9, error))
    {
      return false;
    }
  }
  return true;
}

bool ReadModel(vtkFieldData* fd, ColorModel& model, std::vector<double>& edges, std::string& error)
{
  auto* m = fd ? vtkFloatArray::SafeDownCast(fd->GetAbstractArray(fields::ColorModel)) : nullptr;
  vtkDataArray* shape = fd ? fd->GetArray(fields::ColorModelShape) : nullptr;
  vtkDataArray* e = fd ? fd->GetArray(fields::ColorModelIntervalEdges) : nullptr;
  if (!m || !shape || !e || shape->GetNumberOfValues() < 2)
  {
    error = "the input carries no colour model (ColorModel, ColorModelShape and "
            "ColorModelIntervalEdges field data); train one with Color Model";
    return false;
  }
  const int L = static_cast<int>(shape->GetComponent(0, 0));
  const int K = static_cast<int>(shape->GetComponent(1, 0));
  if (L < 1 || K < 1 || m->GetNumberOfComponents() != 4 * L + 3 || m->GetNumberOfTuples() != K ||
    e->GetNumberOfTuples() != L + 1)
  {
    error = "the colour model's ColorModelShape, ColorModel and ColorModelIntervalEdges disagree";
    return false;
  }
  std::vector<float> data(m->GetPointer(0), m->GetPointer(0) + m->GetNumberOfValues());
  if (!model.SetPacked(L, K, data, &error))
  {
    return false;
  }
  edges.resize(L + 1);
  for (int i = 0; i <= L; ++i)
  {
    edges[i] = e->GetComponent(i, 0);
  }
  return true;
}

void WriteModel(vtkFieldData* fd, const ColorModel& model, const std::vector<double>& edges,
  int trainingImages, int trainingAttenuation, int propagation, double fitSeconds,
  const std::vector<long long>& clusterSizes)
{
  const int L = model.Intervals(), K = model.Clusters();
  vtkNew<vtkFloatArray> m;
  m->SetName(fields::ColorModel);
  m->SetNumberOfComponents(4 * L + 3);
  m->SetNumberOfTuples(K);
  std::copy(model.Packed().begin(), model.Packed().end(), m->GetPointer(0));
  vtkNew<vtkIntArray> shape;
  shape->SetName(fields::ColorModelShape);
  shape->SetNumberOfValues(2);
  shape->SetValue(0, L);
  shape->SetValue(1, K);
  vtkNew<vtkDoubleArray> e;
  e->SetName(fields::ColorModelIntervalEdges);
  e->SetNumberOfValues(static_cast<vtkIdType>(edges.size()));
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    e->SetValue(static_cast<vtkIdType>(i), edges[i]);
  }
  vtkNew<vtkIntArray> info;
  info->SetName(fields::ColorModelTrainingImages);
  info->SetNumberOfValues(1);
  info->SetValue(0, trainingImages);
  vtkNew<vtkIntArray> ta;
  ta->SetName(fields::ColorModelTrainingAttenuation);
  ta->SetNumberOfValues(1);
  ta->SetValue(0, trainingAttenuation);
  vtkNew<vtkIntArray> pr;
  pr->SetName(fields::ColorModelPropagation);
  pr->SetNumberOfValues(1);
  pr->SetValue(0, propagation);
  vtkNew<vtkDoubleArray> fs;
  fs->SetName(fields::ColorModelFitSeconds);
  fs->SetNumberOfValues(1);
  fs->SetValue(0, fitSeconds);
  vtkNew<vtkDoubleArray> sizes;
  sizes->SetName(fields::ColorModelClusterSizes);
  sizes->SetNumberOfValues(static_cast<vtkIdType>(clusterSizes.size()));
  for (std::size_t i = 0; i < clusterSizes.size(); ++i)
  {
    sizes->SetValue(static_cast<vtkIdType>(i), static_cast<double>(clusterSizes[i]));
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ m, shape, e, info, ta, pr, fs, sizes })
  {
    Put(fd, a);
  }
}

void WriteModelForm(vtkFieldData* fd, int form, double shrinkage,
  const std::vector<std::pair<int, double>>& validation)
{
  vtkNew<vtkIntArray> f;
  f->SetName(fields::ColorModelForm);
  f->SetNumberOfValues(1);
  f->SetValue(0, form);
  Put(fd, f);
  vtkNew<vtkDoubleArray> sh;
  sh->SetName(fields::ColorModelShrinkage);
  sh->SetNumberOfValues(1);
  sh->SetValue(0, shrinkage);
  Put(fd, sh);
  fd->RemoveArray(fields::ColorModelValidation);
  if (!validation.empty())
  {
    vtkNew<vtkDoubleArray> v;
    v->SetName(fields::ColorModelValidation);
    v->SetNumberOfComponents(2);
    v->SetNumberOfTuples(static_cast<vtkIdType>(validation.size()));
    for (std::size_t i = 0; i < validation.size(); ++i)
    {
      v->SetComponent(static_cast<vtkIdType>(i), 0, validation[i].first);
      v->SetComponent(static_cast<vtkIdType>(i), 1, validation[i].second);
    }
    Put(fd, v);
  }
}

}
}
