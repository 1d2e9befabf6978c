#include "vtkProxyColorModel.h"

#include "AttenuationPropagation.h"
#include "ColorModel.h"
#include "ProxyFieldData.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <chrono>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkProxyColorModel);

using namespace proxyimages;

vtkProxyColorModel::vtkProxyColorModel()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkProxyColorModel::~vtkProxyColorModel() = default;

int vtkProxyColorModel::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
    return 1;
  }
  return 0;
}

int vtkProxyColorModel::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->FitSeconds = 0.0;
  this->FittedClusters = 0;
  const int nInputs = inputVector[0]->GetNumberOfInformationObjects();
  if (nInputs < 1)
  {
    vtkErrorMacro("Color Model needs at least one training proxy data set.");
    return 1;
  }
  std::vector<vtkImageData*> inputs(nInputs);
  for (int i = 0; i < nInputs; ++i)
  {
    inputs[i] = vtkImageData::GetData(inputVector[0], i);
    if (!inputs[i] || inputs[i]->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("Training input " << i << " is empty or not image data.");
      return 1;
    }
  }
  std::string error;
  fielddata::GenerationMaps base;
  if (!fielddata::ReadGenerationMaps(inputs[0]->GetFieldData(), base, error))
  {
    vtkErrorMacro("Training input 0: " << error);
    return 1;
  }
  const int L = static_cast<int>(base.Edges.size()) - 1;
  const std::size_t nPixels = static_cast<std::size_t>(inputs[0]->GetNumberOfPoints());
  std::vector<std::vector<float>> propagated(nInputs);
  std::vector<ColorModel::TrainingImage> images(nInputs);
  const float* baseAtt = nullptr;
  bool colourMapsDiffer = false;
  for (int i = 0; i < nInputs; ++i)
  {
    if (i > 0 && !fielddata::SameViewAndIntervals(inputs[0], inputs[i], error))
    {
      vtkErrorMacro("Training input " << i << ": " << error << ".");
      return 1;
    }
    const float* att = fielddata::Attenuation(inputs[i], L, error);
    if (!att)
    {
      vtkErrorMacro("Training input " << i << ": " << error << ".");
      return 1;
    }
    auto* ref = vtkFloatArray::SafeDownCast(inputs[i]->GetPointData()->GetArray(contract::arrays::Reference));
    if (!ref || ref->GetNumberOfComponents() != 4 ||
      ref->GetNumberOfTuples() != static_cast<vtkIdType>(nPixels))
    {
      vtkErrorMacro("Training input " << i
                                      << " has no float RGBA Reference point array (generate "
                                         "it with Proxy Images, Generate Reference on).");
      return 1;
    }
    if (i == 0)
    {
      baseAtt = att;
    }
    images[i].Attenuation = att;
    images[i].Color = ref->GetPointer(0);
    images[i].ColorStride = 4;
    images[i].Pixels = nPixels;
    if (i > 0)
    {
      vtkDataArray* c0 = inputs[0]->GetFieldData()->GetArray(contract::fields::GenerationColorTable);
      vtkDataArray* ci = inputs[i]->GetFieldData()->GetArray(contract::fields::GenerationColorTable);
      if (c0 && ci && c0->GetNumberOfValues() == ci->GetNumberOfValues())
      {
        for (vtkIdType v = 0; v < c0->GetNumberOfValues(); ++v)
        {
          const int nc = c0->GetNumberOfComponents();
          if (std::fabs(c0->GetComponent(v / nc, v % nc) - ci->GetComponent(v / nc, v % nc)) > 1e-6)
          {
            colourMapsDiffer = true;
            break;
          }
        }
      }
    }
    if (i > 0 && this->TrainingAttenuation == PROPAGATED)
    {
      fielddata::GenerationMaps mi;
      if (!fielddata::ReadGenerationMaps(inputs[i]->GetFieldData(), mi, error))
      {
        vtkErrorMacro("Training input " << i << ": " << error);
        return 1;
      }
      // The new map tabulated over the base table's range.
      std::vector<float> table(base.Opacity.size());
      const int n = static_cast<int>(table.size());
      for (int t = 0; t < n; ++t)
      {
        const double s = base.Range[0] + (base.Range[1] - base.Range[0]) * t / (n - 1);
        const double x = (s - mi.Range[0]) / (mi.Range[1] - mi.Range[0]) * (mi.Opacity.size() - 1);
        const int last = static_cast<int>(mi.Opacity.size()) - 1;
        const int j = std::min(last - 1, std::max(0, static_cast<int>(std::floor(x))));
        const double f = std::min(1.0, std::max(0.0, x - j));
        table[t] = static_cast<float>(mi.Opacity[j] + f * (mi.Opacity[j + 1] - mi.Opacity[j]));
      }
      AttenuationPropagation prop;
      if (!prop.SetMaps(base.Edges, base.Range[0], base.Range[1], base.Opacity, table, &error))
      {
        vtkErrorMacro("Training input " << i << ": " << error);
        return 1;
      }
      prop.SetMethod(static_cast<PropagationMethod>(this->Propagation));
      propagated[i].resize(nPixels * L);
      for (std::size_t p = 0; p < nPixels; ++p)
      {
        prop.Propagate(baseAtt + p * L, propagated[i].data() + p * L);
      }
      images[i].Attenuation = propagated[i].data();
    }
  }
  if (colourMapsDiffer)
  {
    vtkWarningMacro("The training images were made with different colour maps; the colour model "
                    "assumes one colour map and only the opacity map changing.");
  }
  ColorModel model;
  ColorModel::FitOptions options;
  options.Clusters = this->NumberOfClusters;
  options.Seed = static_cast<std::uint32_t>(this->RandomSeed);
  options.MaxIterations = this->MaximumIterations;
  options.SampleSize = static_cast<std::size_t>(this->SampleSize);
  options.Ridge = this->Ridge;
  ColorModel::FitReport report;
  this->UpdateProgress(0.1);
  if (!model.Fit(L, images, options, &report))
  {
    vtkErrorMacro("Color Model: " << report.Error << ".");
    return 1;
  }
  this->FitSeconds = report.TotalSeconds;
  this->FittedClusters = report.Clusters;
  if (report.Clusters < options.Clusters)
  {
    vtkWarningMacro("Only " << report.Clusters << " of the " << options.Clusters
                            << " clusters requested were kept: the training set has fewer "
                               "distinct attenuation distributions.");
  }
  output->ShallowCopy(inputs[0]);
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(inputs[0]->GetFieldData());
  fielddata::WriteModel(fd, model, base.Edges, nInputs, this->TrainingAttenuation,
    this->Propagation, report.TotalSeconds, report.ClusterSizes);
  output->SetFieldData(fd);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkProxyColorModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfClusters: " << this->NumberOfClusters << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "SampleSize: " << this->SampleSize << "\n";
  os << indent << "Ridge: " << this->Ridge << "\n";
  os << indent << "TrainingAttenuation: " << this->TrainingAttenuation << "\n";
  os << indent << "Propagation: " << this->Propagation << "\n";
  os << indent << "FitSeconds: " << this->FitSeconds << "\n";
  os << indent << "FittedClusters: " << this->FittedClusters << "\n";
}
