#include "ProxySetImport.h"

#include "ProxyContract.h"
#include "ProxyFieldData.h"

#include "vtkDataArray.h"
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
  return true;
}
} // namespace render
} // namespace proxyimages
