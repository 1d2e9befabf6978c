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
#include <algorithm>
#include <sstream>

vtkStandardNewMacro(vtkProxyColorModel);

using namespace proxyimages;

namespace
{
/// The generating colour map at each interval's centre (3L floats, linear interpolation in
/// GenerationColorTable as the generator's tables); empty when the proxies carry no colour map.
std::vector<float> IntervalCentreColors(const fielddata::GenerationMaps& maps)
{
  const int n = static_cast<int>(maps.Color.size() / 3);
  const int L = static_cast<int>(maps.Edges.size()) - 1;
  std::vector<float> base;
  if (n < 2 || L < 1 || !(maps.Range[1] > maps.Range[0]))
  {
    return base;
  }
  base.resize(3 * static_cast<std::size_t>(L));
  for (int k = 0; k < L; ++k)
  {
    const double s = 0.5 * (maps.Edges[k] + maps.Edges[k + 1]);
    const double x = std::min(static_cast<double>(n - 1),
      std::max(0.0, (s - maps.Range[0]) / (maps.Range[1] - maps.Range[0]) * (n - 1)));
    const int i = std::min(n - 2, static_cast<int>(x));
    const double f = x - i;
    for (int r = 0; r < 3; ++r)
    {
      base[3 * k + r] = static_cast<float>(
        maps.Color[3 * i + r] + f * (maps.Color[3 * (i + 1) + r] - maps.Color[3 * i + r]));
    }
  }
  return base;
}

/// ValidateClusters: sets options.Clusters to the K with the best held-out PSNR among 1, 2,
/// 4, ..., 48 below NumberOfClusters and NumberOfClusters itself, and fills `validation`
/// (K, PSNR). False with `error` when a validation fit fails; `warning` when it cannot run.
bool ChooseClusters(int L, const std::vector<ColorModel::TrainingImage>& images,
  ColorModel::FitOptions& options, std::vector<std::pair<int, double>>& validation,
  std::string& error, std::string& warning)
{
  if (images.size() < 2)
  {
    warning = "ValidateClusters needs at least two training images; K = " +
      std::to_string(options.Clusters) + " is used.";
    return true;
  }
  std::vector<int> candidates;
  for (int k : { 1, 2, 4, 8, 16, 24, 32, 48 })
  {
    if (k < options.Clusters)
    {
      candidates.push_back(k);
    }
  }
  candidates.push_back(options.Clusters);
  std::vector<double> psnr;
  ColorModel::FitReport vr;
  const int best = ColorModel::ValidateClusters(L, images, options, candidates, &psnr, &vr);
  if (best < 1)
  {
    error = vr.Error;
    return false;
  }
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    validation.emplace_back(candidates[i], psnr[i]);
  }
  options.Clusters = best;
  return true;
}

}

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
  options.ModelForm = this->ModelForm == PAPER ? ColorModel::Form::Paper : ColorModel::Form::Residual;
  options.Shrinkage = this->Shrinkage;
  if (this->ModelForm == RESIDUAL)
  {
    options.BaseColors = IntervalCentreColors(base);
    if (options.BaseColors.empty())
    {
      vtkWarningMacro("Training input 0 has no GenerationColorTable: the residual form corrects "
                      "a zero rebuild (the paper's model with shrinkage).");
    }
  }
  const auto tFit = std::chrono::steady_clock::now();
  std::vector<std::pair<int, double>> validation;
  this->UpdateProgress(0.05);
  if (this->ValidateClusters)
  {
    std::string warning;
    if (!ChooseClusters(L, images, options, validation, error, warning))
    {
      vtkErrorMacro("Color Model: " << error << ".");
      return 1;
    }
    if (!warning.empty())
    {
      vtkWarningMacro(<< warning);
    }
  }
  ColorModel::FitReport report;
  this->UpdateProgress(0.1);
  if (!model.Fit(L, images, options, &report))
  {
    vtkErrorMacro("Color Model: " << report.Error << ".");
    return 1;
  }
  report.TotalSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - tFit).count();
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
  fielddata::WriteModelForm(fd, this->ModelForm, this->ModelForm == RESIDUAL ? this->Shrinkage : 0.0,
    validation);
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
  os << indent << "ModelForm: " << (this->ModelForm == PAPER ? "Paper" : "Residual") << "\n";
  os << indent << "Shrinkage: " << this->Shrinkage << "\n";
  os << indent << "ValidateClusters: " << this->ValidateClusters << "\n";
  os << indent << "FitSeconds: " << this->FitSeconds << "\n";
  os << indent << "FittedClusters: " << this->FittedClusters << "\n";
}
