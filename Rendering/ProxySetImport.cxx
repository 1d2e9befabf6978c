#include "ProxySetImport.h"

#include "ProxyContract.h"
#include "ProxyFieldData.h"

#include "vtkCompositeDataIterator.h"
#include "vtkDataArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{
namespace render
{
namespace
{
namespace arrays = contract::arrays;
namespace fields = contract::fields;

// Four floats a pixel from `comps` components of `a` (pad where missing).
void FillRGBA(vtkDataArray* a, int comps, float pad, vtkIdType n, std::vector<float>& out)
{
  out.assign(4 * static_cast<size_t>(n), pad);
  if (!a)
  {
    return;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < comps && c < 4; ++c)
    {
      out[4 * i + c] = static_cast<float>(a->GetComponent(i, c));
    }
  }
}

// The depth segment arrays (TEAM.md's shared decision; the names will move to
// Contract/ProxyContract.h with the generator's DepthSegments).
constexpr const char* SegmentColorName = "SegmentColor";
constexpr const char* SegmentDepthName = "SegmentDepth";
constexpr const char* SegmentCountName = "SegmentCount";

// Copies `a` (n tuples of `comps` components) as floats; false when its shape differs.
bool CopyFloats(vtkDataArray* a, vtkIdType n, int comps, std::vector<float>& out)
{
  if (!a || a->GetNumberOfTuples() != n || a->GetNumberOfComponents() != comps)
  {
    return false;
  }
  out.resize(static_cast<size_t>(n) * comps);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < comps; ++c)
    {
      const float v = static_cast<float>(a->GetComponent(i, c));
      out[static_cast<size_t>(i) * comps + c] = std::isfinite(v) ? v : 0.0f;
    }
  }
  return true;
}

// Segments, when all three arrays are there with consistent shapes (else none, with a warning).
void ImportSegments(vtkImageData* proxies, ProxySet& set, std::string& warning)
{
  vtkPointData* pd = proxies->GetPointData();
  vtkDataArray* color = pd->GetArray(SegmentColorName);
  vtkDataArray* depth = pd->GetArray(SegmentDepthName);
  vtkDataArray* count = pd->GetArray(SegmentCountName);
  set.HasSegments = false;
  if (!color && !depth && !count)
  {
    return;
  }
  const vtkIdType n = proxies->GetNumberOfPoints();
  const int slots = color ? color->GetNumberOfComponents() / 4 : 0;
  if (slots < 1 || !CopyFloats(color, n, 4 * slots, set.SegmentColor) ||
    !CopyFloats(depth, n, 2 * slots, set.SegmentDepth) || !CopyFloats(count, n, 1, set.SegmentCount))
  {
    warning = "Depth segments are not used: SegmentColor (4 S), SegmentDepth (2 S) and "
              "SegmentCount (1) must all be there for every pixel.";
    set.SegmentColor.clear();
    set.SegmentDepth.clear();
    set.SegmentCount.clear();
    return;
  }
  set.HasSegments = true;
  set.NumSegments = slots;
  std::string ignored;
  double ds = 0.0;
  set.SampleDistance =
    fielddata::ReadScalar(proxies->GetFieldData(), fields::SampleDistance, ds, ignored) && ds > 0.0
    ? ds
    : 0.0;
}

// The colour model, when the proxies carry one fitted on their own intervals.
void ImportModel(vtkImageData* proxies, ProxySet& set, std::string& warning)
{
  vtkFieldData* fd = proxies->GetFieldData();
  set.HasModel = false;
  if (!fd || !fd->GetAbstractArray(fields::ColorModel))
  {
    return;
  }
  fielddata::GenerationMaps maps;
  std::vector<double> modelEdges;
  std::string error;
  bool ok = fielddata::ReadGenerationMaps(fd, maps, error) &&
    fielddata::ReadModel(fd, set.Model, modelEdges, error);
  bool same = ok && modelEdges.size() == maps.Edges.size();
  for (std::size_t i = 0; same && i < modelEdges.size(); ++i)
  {
    same = std::fabs(modelEdges[i] - maps.Edges[i]) <=
      1e-6 * std::max(1.0, std::fabs(maps.Edges[i]));
  }
  if (ok && !same)
  {
    ok = false;
    error = "the colour model was fitted on other intervals than these proxies'";
  }
  const int L = static_cast<int>(maps.Edges.size()) - 1;
  const float* att = ok ? fielddata::Attenuation(proxies, L, error) : nullptr;
  if (!att)
  {
    warning = "Colour prediction is off for these proxies: " + error + ".";
    return;
  }
  set.HasModel = true;
  set.OpacityRange[0] = maps.Range[0];
  set.OpacityRange[1] = maps.Range[1];
  set.GenerationOpacity = maps.Opacity;
  set.Edges = maps.Edges;
  set.PropagationMethod = 2;
  double method = 2.0;
  std::string ignored;
  if (fielddata::ReadScalar(fd, fields::ColorModelPropagation, method, ignored) &&
    method >= 0.0 && method <= 2.0)
  {
    set.PropagationMethod = static_cast<int>(method);
  }
  set.Attenuation.assign(att, att + static_cast<size_t>(proxies->GetNumberOfPoints()) * L);
}
} // namespace

bool ImportProxySet(vtkImageData* proxies, ProxySet& set, std::string& error, std::string& warning)
{
  const double version = set.Version;
  set = ProxySet();
  set.Version = version;
  int dims[3] = { 0, 0, 0 };
  if (proxies)
  {
    proxies->GetDimensions(dims);
  }
  if (!proxies || !fielddata::ReadCamera(proxies, set.Camera, error) || dims[0] < 2 ||
    dims[1] < 2)
  {
    error = "input is not a proxy image data set (camera field data missing)";
    return false;
  }
  set.Width = dims[0];
  set.Height = dims[1];
  vtkFieldData* fd = proxies->GetFieldData();
  std::string ignored; // the entries below are optional
  set.HasBounds = fielddata::ReadVolumeBounds(fd, set.VolumeBounds, ignored);

  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1];
  vtkPointData* pd = proxies->GetPointData();
  vtkDataArray* depth = pd->GetArray(arrays::Depth);
  vtkDataArray* dist = pd->GetArray(arrays::Distortion);
  vtkDataArray* ref = pd->GetArray(arrays::Reference);
  set.NumLayers = depth ? std::min(depth->GetNumberOfComponents(), MaxLayers) : 0;
  set.HasDistortion =
    dist && set.NumLayers > 0 && set.Camera.Model == CameraModelType::VolumeDistortion;
  set.HasReference = ref && ref->GetNumberOfComponents() == 4;
  FillRGBA(depth, set.NumLayers, -1.0f, n, set.Depth);
  FillRGBA(set.HasDistortion ? dist : nullptr, set.NumLayers, 0.0f, n, set.Distortion);
  FillRGBA(set.HasReference ? ref : nullptr, 4, 0.0f, n, set.Reference);

  if (!fielddata::ReadIsoValues(fd, set.IsoValues, ignored))
  {
    set.IsoValues.clear();
  }
  if (!fielddata::ReadScalarArrayName(fd, set.ScalarArrayName, ignored))
  {
    set.ScalarArrayName.clear();
  }
  // The generating colour map (GenerationColorTable over GenerationTableRange), for the layer
  // colours of a Solid Color display.
  fielddata::GenerationMaps maps;
  if (fielddata::ReadGenerationMaps(fd, maps, ignored))
  {
    set.GenerationColors.assign(maps.Color.begin(), maps.Color.end());
    set.GenerationRange[0] = maps.Range[0];
    set.GenerationRange[1] = maps.Range[1];
  }
  else
  {
    set.GenerationColors.clear();
    set.GenerationRange[0] = 0.0;
    set.GenerationRange[1] = 1.0;
  }
  ImportModel(proxies, set, warning);
  ImportSegments(proxies, set, warning);
  return true;
}

bool ImportProxyViewSet(
  vtkDataObject* input, double version, ProxyViewSet& set, std::string& error, std::string& warning)
{
  set = ProxyViewSet();
  std::vector<vtkImageData*> leaves;
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    leaves.push_back(image);
  }
  else if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(blocks->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      vtkImageData* leaf = vtkImageData::SafeDownCast(it->GetCurrentDataObject());
      if (!leaf)
      {
        error = "a camera set's blocks must be proxy image data sets (vtkImageData)";
        return false;
      }
      leaves.push_back(leaf);
    }
    if (auto* name = vtkStringArray::SafeDownCast(
          blocks->GetFieldData() ? blocks->GetFieldData()->GetAbstractArray("CameraSet") : nullptr))
    {
      set.CameraSet = name->GetNumberOfValues() > 0 ? name->GetValue(0) : std::string();
    }
  }
  if (leaves.empty())
  {
    error = "input is neither a proxy image data set nor a camera set of them";
    return false;
  }
  int withSegments = 0;
  set.Views.resize(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i)
  {
    set.Views[i].Version = version * 4096.0 + static_cast<double>(i + 1);
    std::string e;
    if (!ImportProxySet(leaves[i], set.Views[i], e, warning))
    {
      error = "view " + std::to_string(i) + ": " + e;
      return false;
    }
    withSegments += set.Views[i].HasSegments ? 1 : 0;
  }
  if (withSegments != 0 && withSegments != static_cast<int>(leaves.size()))
  {
    error = "the views of a camera set must all have depth segments or all lack them (" +
      std::to_string(withSegments) + " of " + std::to_string(leaves.size()) + " have them)";
    return false;
  }
  return true;
}
} // namespace render
} // namespace proxyimages
