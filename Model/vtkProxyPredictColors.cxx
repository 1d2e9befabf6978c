#include "vtkProxyPredictColors.h"
#include "vtkProxyThreading.h"

#include "AttenuationPropagation.h"
#include "ColorModel.h"
#include "ProxyFieldData.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numeric>

vtkStandardNewMacro(vtkProxyPredictColors);
vtkCxxSetObjectMacro(vtkProxyPredictColors, ScalarOpacityFunction, vtkPiecewiseFunction);

using namespace proxyimages;

vtkProxyPredictColors::vtkProxyPredictColors()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkProxyPredictColors::~vtkProxyPredictColors()
{
  this->SetScalarOpacityFunction(nullptr);
}

vtkMTimeType vtkProxyPredictColors::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ScalarOpacityFunction)
  {
    t = std::max(t, this->ScalarOpacityFunction->GetMTime());
  }
  return t;
}

int vtkProxyPredictColors::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    return 1;
  }
  return 0;
}

int vtkProxyPredictColors::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->ClampedFraction = 0.0;
  this->PredictionSeconds = 0.0;
  this->EvaluationsPerPixel = 0.0;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Predict Colors needs a non-empty proxy data set with a colour model.");
    return 1;
  }
  std::string error;
  ColorModel model;
  std::vector<double> modelEdges;
  if (!fielddata::ReadModel(input->GetFieldData(), model, modelEdges, error))
  {
    vtkErrorMacro("Predict Colors: " << error << ".");
    return 1;
  }
  fielddata::GenerationMaps maps;
  if (!fielddata::ReadGenerationMaps(input->GetFieldData(), maps, error))
  {
    vtkErrorMacro("Predict Colors: " << error << ".");
    return 1;
  }
  const int L = model.Intervals();
  if (static_cast<int>(maps.Edges.size()) != L + 1)
  {
    vtkErrorMacro("Predict Colors: the colour model has L = " << L << " intervals but the proxies "
                                                              << maps.Edges.size() - 1 << ".");
    return 1;
  }
  for (int k = 0; k <= L; ++k)
  {
    if (std::fabs(maps.Edges[k] - modelEdges[k]) > 1e-9 * std::max(1.0, std::fabs(modelEdges[k])))
    {
      vtkErrorMacro("Predict Colors: the colour model was fitted on other interval edges than "
                    "these proxies'.");
      return 1;
    }
  }
  const float* att = fielddata::Attenuation(input, L, error);
  if (!att)
  {
    vtkErrorMacro("Predict Colors: " << error << ".");
    return 1;
  }
  std::vector<float> table = maps.Opacity;
  if (this->ScalarOpacityFunction && this->ScalarOpacityFunction->GetSize() > 0)
  {
    this->ScalarOpacityFunction->GetTable(
      maps.Range[0], maps.Range[1], static_cast<int>(table.size()), table.data());
  }
  AttenuationPropagation prop;
  if (!prop.SetMaps(maps.Edges, maps.Range[0], maps.Range[1], maps.Opacity, table, &error))
  {
    vtkErrorMacro("Predict Colors: " << error << ".");
    return 1;
  }
  prop.SetMethod(static_cast<PropagationMethod>(this->Propagation));
  if (this->LayerOrder == 1)
  {
    std::vector<int> order(L);
    std::iota(order.rbegin(), order.rend(), 0);
    prop.SetLayerOrder(order);
  }
  if (!prop.UnknownIntervals().empty())
  {
    vtkWarningMacro("Predict Colors: " << prop.UnknownIntervals().size()
                                       << " interval(s) were transparent in the generating map "
                                          "but are not in the new one; what they hold cannot be "
                                          "predicted from these proxies (they stay transparent).");
  }
  auto* field = input->GetFieldData()->GetArray(contract::fields::ColorModelTrainingAttenuation);
  auto* fieldProp = input->GetFieldData()->GetArray(contract::fields::ColorModelPropagation);
  if (field && fieldProp && field->GetComponent(0, 0) == 1 &&
    static_cast<int>(fieldProp->GetComponent(0, 0)) != this->Propagation)
  {
    vtkWarningMacro("Predict Colors: the model was trained on attenuation propagated with method "
      << fieldProp->GetComponent(0, 0) << ", and predicts with method " << this->Propagation
      << "; the same method predicts best.");
  }

  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkFloatArray> predicted;
  predicted->SetName(contract::arrays::Predicted);
  predicted->SetNumberOfComponents(4);
  predicted->SetNumberOfTuples(n);
  // Rows in blocks of 8 over vtkSMPTools threads (small blocks balance the load when other
  // work shares the cores); each block predicts on its own thread.
  ColorModel::PredictionStats stats;
  std::atomic<long long> background(0), clamped(0), evaluations(0);
  int dims[3];
  input->GetDimensions(dims);
  const vtkIdType rowLength = std::max(1, dims[0]);
  const vtkIdType rows = (n + rowLength - 1) / rowLength;
  float* out = predicted->GetPointer(0);
  const bool pruned = this->PrunedSearch != 0;
  const auto t0 = std::chrono::steady_clock::now();
  vtkSMPTools::LocalScope(vtkSMPTools::Config(vtkProxyThreading::GetParallelBackend()), [&]() {
    vtkSMPTools::For(0, rows, 8, [&](vtkIdType r0, vtkIdType r1) {
      const vtkIdType b = r0 * rowLength, e = std::min(n, r1 * rowLength);
      ColorModel::PredictionStats s;
      model.Predict(att + b * L, static_cast<std::size_t>(e - b), &prop, out + 4 * b, &s, pruned,
        false);
      background += s.Background;
      clamped += s.Clamped;
      evaluations += s.DistanceEvaluations;
    });
  });
  stats.Pixels = n;
  stats.Background = background;
  stats.Clamped = clamped;
  stats.DistanceEvaluations = evaluations;
  stats.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  this->ClampedFraction = stats.ClampedFraction();
  this->PredictionSeconds = stats.Seconds;
  const long long visible = stats.Pixels - stats.Background;
  this->EvaluationsPerPixel =
    visible > 0 ? static_cast<double>(stats.DistanceEvaluations) / visible : 0.0;

  output->ShallowCopy(input);
  output->GetPointData()->RemoveArray(contract::arrays::Predicted);
  output->GetPointData()->AddArray(predicted);
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(input->GetFieldData());
  auto addDouble = [&fd](const char* name, double v) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(1);
    a->SetValue(0, v);
    fd->RemoveArray(name);
    fd->AddArray(a);
  };
  addDouble(contract::fields::PredictionClampedFraction, this->ClampedFraction);
  addDouble(contract::fields::PredictionSeconds, this->PredictionSeconds);
  addDouble(contract::fields::PredictionEvaluationsPerPixel, this->EvaluationsPerPixel);
  vtkNew<vtkIntArray> unknown;
  unknown->SetName(contract::fields::PredictionUnknownIntervals);
  for (int k : prop.UnknownIntervals())
  {
    unknown->InsertNextValue(k);
  }
  fd->RemoveArray(contract::fields::PredictionUnknownIntervals);
  fd->AddArray(unknown);
  vtkNew<vtkFloatArray> newTable;
  newTable->SetName(contract::fields::PredictionOpacityTable);
  newTable->SetNumberOfValues(static_cast<vtkIdType>(table.size()));
  std::copy(table.begin(), table.end(), newTable->GetPointer(0));
  fd->RemoveArray(contract::fields::PredictionOpacityTable);
  fd->AddArray(newTable);
  output->SetFieldData(fd);
  return 1;
}

void vtkProxyPredictColors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ScalarOpacityFunction: " << this->ScalarOpacityFunction << "\n";
  os << indent << "Propagation: " << this->Propagation << "\n";
  os << indent << "LayerOrder: " << this->LayerOrder << "\n";
  os << indent << "PrunedSearch: " << this->PrunedSearch << "\n";
  os << indent << "ClampedFraction: " << this->ClampedFraction << "\n";
  os << indent << "PredictionSeconds: " << this->PredictionSeconds << "\n";
  os << indent << "EvaluationsPerPixel: " << this->EvaluationsPerPixel << "\n";
}
