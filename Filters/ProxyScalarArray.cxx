#include "ProxyScalarArray.h"

#include "ProxyContract.h"
#include "ProxyScalar.h"

#include "vtkFloatArray.h"
#include "vtkSMPTools.h"

#include <cstring>

namespace proxyimages
{
std::string ProxyScalarArrayName(const char* volumeArrayName)
{
  namespace arrays = contract::arrays;
  const std::string name =
    volumeArrayName && *volumeArrayName ? volumeArrayName : arrays::DefaultScalars;
  for (const char* own : arrays::Reserved)
  {
    if (name == own)
    {
      return name + arrays::ReservedSuffix;
    }
  }
  return name;
}

vtkSmartPointer<vtkFloatArray> MakeProxyScalarArray(const std::string& name,
  vtkFloatArray* attenuation, const std::vector<double>& edges, vtkFloatArray* depth,
  const std::vector<double>& isoValues, const double range[2])
{
  const int L = attenuation ? attenuation->GetNumberOfComponents() : 0;
  const bool useAttenuation = attenuation && static_cast<int>(edges.size()) == L + 1;
  const int layers = depth ? depth->GetNumberOfComponents() : 0;
  const bool useDepth =
    !useAttenuation && depth && static_cast<int>(isoValues.size()) >= layers && layers > 0;
  if (!useAttenuation && !useDepth)
  {
    return nullptr;
  }
  vtkFloatArray* source = useAttenuation ? attenuation : depth;
  const vtkIdType n = source->GetNumberOfTuples();
  auto out = vtkSmartPointer<vtkFloatArray>::New();
  out->SetName(name.c_str());
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(n);
  const float* in = source->GetPointer(0);
  const double lo = range[0], hi = range[1];
  float* o = out->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      o[i] = static_cast<float>(useAttenuation
          ? AttenuationMeanScalar(in + i * L, L, edges.data(), lo, hi)
          : FrontLayerScalar(in + i * layers, layers, isoValues.data(), lo, hi));
    }
  });
  return out;
}
}
