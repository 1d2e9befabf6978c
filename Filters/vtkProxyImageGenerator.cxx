#include "vtkProxyImageGenerator.h"
#include "vtkProxyThreading.h"

#include "CameraSets.h"
#include "DepthSegments.h"
#include "IntervalBinning.h"
#include "ProxyCamera.h"
#include "ProxyCompositing.h"
#include "MacroCellGrid.h"
#include "PieceComposition.h"
#include "ProxyContract.h"
#include "ProxyDistributed.h"
#include "ProxyFieldData.h"
#include "ProxyScalarArray.h"
#include "ProxyTracer.h"
#include "RayIntegrator.h"
#include "TransferTables.h"
#include "VolumeSampler.h"

#include "vtkCallbackCommand.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <sstream>

vtkStandardNewMacro(vtkProxyImageGenerator);
vtkCxxSetObjectMacro(vtkProxyImageGenerator, ScalarOpacityFunction, vtkPiecewiseFunction);
vtkCxxSetObjectMacro(vtkProxyImageGenerator, ColorTransferFunction, vtkColorTransferFunction);

namespace
{
using namespace proxyimages;

/// Whether this request is distributed: pieces requested and several ranks (scale-out.md).
bool IsDistributedOutput(vtkInformation* outInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int pieces = outInfo && outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
    : 1;
  return IsDistributedRequest(vtkMultiProcessController::GetGlobalController(), pieces);
}

/// Size of the tabulated transfer functions.
constexpr int TableSize = 4096;

static_assert(vtkProxyImageGenerator::MaximumNumberOfViews == MaximumNumberOfViews &&
    vtkProxyImageGenerator::MaximumOverscan == MaximumOverscan &&
    vtkProxyImageGenerator::SPHERE == static_cast<int>(CameraSetType::Sphere) &&
    vtkProxyImageGenerator::RING == static_cast<int>(CameraSetType::Ring),
  "the generator's camera-set limits and values are CameraSets.h's");

/// TraceProxies' result when the output is to be written (0 and 1 are RequestData results).
constexpr int WriteTheOutput = 2;

vtkSmartPointer<vtkFloatArray> MakeOutputArray(const char* name, int comps, vtkIdType tuples)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(tuples);
  return a;
}
}

//------------------------------------------------------------------------------
vtkProxyImageGenerator::vtkProxyImageGenerator()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  // Default input array: the active point scalars.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkProxyImageGenerator::~vtkProxyImageGenerator()
{
  this->SetScalarOpacityFunction(nullptr);
  this->SetColorTransferFunction(nullptr);
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::SetNumberOfIsoValues(int n)
{
  n = std::max(0, n);
  if (n != static_cast<int>(this->IsoValues.size()))
  {
    this->IsoValues.resize(n, 0.0);
    this->Modified();
  }
}

void vtkProxyImageGenerator::SetIsoValue(int i, double value)
{
  if (i < 0)
  {
    return;
  }
  if (i >= static_cast<int>(this->IsoValues.size()))
  {
    this->IsoValues.resize(i + 1, 0.0);
  }
  else if (this->IsoValues[i] == value)
  {
    return;
  }
  this->IsoValues[i] = value;
  this->Modified();
}

double vtkProxyImageGenerator::GetIsoValue(int i) const
{
  return (i >= 0 && i < static_cast<int>(this->IsoValues.size())) ? this->IsoValues[i] : 0.0;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkProxyImageGenerator::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ScalarOpacityFunction)
  {
    t = std::max(t, this->ScalarOpacityFunction->GetMTime());
  }
  if (this->ColorTransferFunction)
  {
    t = std::max(t, this->ColorTransferFunction->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::FillInputPortInformation(int, vtkInformation* info)
{
  // vtkDataObject, not vtkImageData: under MPI a serial source (a TrivialProducer) gives the ranks
  // without data a bare vtkDataObject, and the executive would then not run the filter there,
  // leaving rank 0 alone in the collectives. RequestData checks the type itself (the proxy's
  // InputDataType domain still offers it image data only).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::FillOutputPortInformation(int, vtkInformation* info)
{
  // vtkImageData or vtkMultiBlockDataSet (a camera set), made by REQUEST_DATA_OBJECT.
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkProxyImageGenerator::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The output type follows CameraSet: a set is a vtkMultiBlockDataSet of proxy image data sets
  // (an unknown CameraSet makes an image, and RequestData reports the value).
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool set = this->CameraSet == RING || this->CameraSet == SPHERE;
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  const bool fits =
    set ? vtkMultiBlockDataSet::SafeDownCast(current) != nullptr : vtkImageData::SafeDownCast(current) != nullptr;
  if (!fits)
  {
    vtkSmartPointer<vtkDataObject> made;
    if (set)
    {
      made = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    }
    else
    {
      made = vtkSmartPointer<vtkImageData>::New();
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), made);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->CameraSet == RING || this->CameraSet == SPHERE)
  {
    // A set is not one image: no extent to announce (each block carries its own).
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    outInfo->Remove(vtkDataObject::SPACING());
    outInfo->Remove(vtkDataObject::ORIGIN());
    return 1;
  }
  const int w = std::min(std::max(this->ImageSize[0], 1), MaximumImageSize);
  const int h = std::min(std::max(this->ImageSize[1], 1), MaximumImageSize);
  int extent[6] = { 0, w - 1, 0, h - 1, 0, 0 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  double origin[3] = { 0.0, 0.0, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Remove(vtkDataObject::DIRECTION());
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 4);
  return 1;
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (!inInfo || !inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1;
  }
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!IsDistributedOutput(outInfo))
  {
    // Serial: every ray may cross the whole volume, ask for all of it.
    inInfo->Set(SDDP::UPDATE_EXTENT(), whole, 6);
    return 1;
  }
  // Distributed (Documentation/scale-out.md): this rank's piece of the volume, with the ghost
  // layers the sampling needs (the sample after the last owned one, and trilinear stencils).
  const int piece = outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  const int requestedGhosts = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  double spacing[3] = { 1.0, 1.0, 1.0 };
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  const double minSpacing =
    std::min(std::fabs(spacing[0]), std::min(std::fabs(spacing[1]), std::fabs(spacing[2])));
  const double ds = proxyimages::EffectiveSampleDistance(this->SampleDistance, spacing);
  const int ghosts = std::max(requestedGhosts, proxyimages::GhostLevelsForSampling(ds, minSpacing));
  // The executive splits the whole extent by piece (vtkExtentTranslator, with the ghost layers)
  // for producers that can make sub-extents, and marks the ghost cells; the generator finds its
  // owned cells from them (Core/PieceComposition.h), so it does not split here itself.
  inInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), piece);
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()));
  inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts);
  inInfo->Set(SDDP::UPDATE_EXTENT(), whole, 6);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::ValidateParameters()
{
  std::ostringstream err;
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1 ||
    this->ImageSize[0] > MaximumImageSize || this->ImageSize[1] > MaximumImageSize)
  {
    err << "ImageSize must be between 1 and " << MaximumImageSize << " on each side, got "
        << this->ImageSize[0] << " x " << this->ImageSize[1] << ".";
  }
  else if (this->NumberOfIntervals < 1 || this->NumberOfIntervals > MaximumNumberOfIntervals)
  {
    err << "NumberOfIntervals must be between 1 and " << MaximumNumberOfIntervals << ", got "
        << this->NumberOfIntervals << ".";
  }
  else if (!std::isfinite(this->SampleDistance) || this->SampleDistance < 0.0)
  {
    err << "SampleDistance must be positive (or 0 for half the smallest spacing), got "
        << this->SampleDistance << ".";
  }
  else if (!std::isfinite(this->ScalarOpacityUnitDistance) ||
    this->ScalarOpacityUnitDistance <= 0.0)
  {
    err << "ScalarOpacityUnitDistance must be positive, got " << this->ScalarOpacityUnitDistance
        << ".";
  }
  else if (this->CameraModel < PERSPECTIVE || this->CameraModel > VOLUME_DISTORTION)
  {
    err << "CameraModel must be 0 (Perspective), 1 (Orthographic) or 2 (Volume Distortion), got "
        << this->CameraModel << ".";
  }
  else if (this->IntervalSpacing < UNIFORM || this->IntervalSpacing > EQUAL_ATTENUATION)
  {
    err << "IntervalSpacing must be 0 (Uniform), 1 (Equal Count) or 2 (Equal Attenuation), got "
        << this->IntervalSpacing << ".";
  }
  else if (!std::isfinite(this->UniformIntervalShare) || this->UniformIntervalShare < 0.0 ||
    this->UniformIntervalShare >= 1.0)
  {
    err << "UniformIntervalShare must be in [0, 1), got " << this->UniformIntervalShare << ".";
  }
  else if (!std::isfinite(this->AttenuationExponent) || this->AttenuationExponent <= 0.0 ||
    this->AttenuationExponent > 1.0)
  {
    err << "AttenuationExponent must be in (0, 1], got " << this->AttenuationExponent << ".";
  }
  else if (this->DepthSegments < SEGMENTS_OFF || this->DepthSegments > EQUAL_OPACITY)
  {
    err << "DepthSegments must be 0 (Off), 1 (Interval Runs) or 2 (Equal Opacity), got "
        << this->DepthSegments << ".";
  }
  else if (this->DepthSegments != SEGMENTS_OFF &&
    (this->MaximumSegments < 1 || this->MaximumSegments > contract::MaximumSegmentsLimit))
  {
    err << "MaximumSegments must be between 1 and " << contract::MaximumSegmentsLimit << ", got "
        << this->MaximumSegments << ".";
  }
  else if (this->AttenuationBinning != PRE_INTEGRATED && this->AttenuationBinning != PER_SAMPLE)
  {
    err << "AttenuationBinning must be 0 (Pre-Integrated) or 1 (Per Sample), got "
        << this->AttenuationBinning << ".";
  }
  else if (!std::isfinite(this->IntervalRange[0]) || !std::isfinite(this->IntervalRange[1]))
  {
    err << "IntervalRange must be finite.";
  }
  else if (this->CameraSet != SINGLE && this->CameraSet != RING && this->CameraSet != SPHERE)
  {
    err << "CameraSet must be 0 (Single), 1 (Ring) or 2 (Sphere), got " << this->CameraSet << ".";
  }
  else if (this->CameraSet != SINGLE &&
    (this->NumberOfViews < 1 || this->NumberOfViews > MaximumNumberOfViews))
  {
    err << "NumberOfViews must be between 1 and " << MaximumNumberOfViews << ", got "
        << this->NumberOfViews << ".";
  }
  else if (this->CameraSet != SINGLE &&
    !(std::isfinite(this->Overscan) && this->Overscan >= 0.0 && this->Overscan <= MaximumOverscan))
  {
    err << "Overscan must lie in [0, " << MaximumOverscan << "] (a fraction of the frame), got "
        << this->Overscan << ".";
  }
  else if (this->CameraSet != SINGLE &&
    (this->ImageSize[0] + 2 * OverscanPadding(this->ImageSize[0], this->Overscan) >
        MaximumImageSize ||
      this->ImageSize[1] + 2 * OverscanPadding(this->ImageSize[1], this->Overscan) >
        MaximumImageSize))
  {
    err << "ImageSize " << this->ImageSize[0] << " x " << this->ImageSize[1] << " widened by "
        << "Overscan " << this->Overscan << " exceeds " << MaximumImageSize
        << " pixels on a side; reduce ImageSize or Overscan.";
  }
  else
  {
    for (double iso : this->IsoValues)
    {
      if (!std::isfinite(iso))
      {
        err << "IsoValues must be finite, got " << iso << ".";
        break;
      }
    }
  }
  if (!err.str().empty())
  {
    vtkErrorMacro(<< err.str());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
// Everything one execution of RequestData works with, passed from step to step.
struct vtkProxyImageGenerator::Generation
{
  // Execution.
  vtkMultiProcessController* Controller = nullptr;
  vtkInformation* OutInfo = nullptr;
  bool Distributed = false;
  // The volume this rank samples (distributed: its piece, ghost layers included).
  vtkImageData* Input = nullptr;
  vtkNew<vtkImageData> EmptyPiece;
  vtkNew<vtkImageData> Redistributed;
  std::vector<double> RedistributedBytes;
  vtkDataArray* Scalars = nullptr;
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  int Dims[3] = { 0, 0, 0 };
  vtkIdType Points = 0;
  bool LocalOk = false;
  bool LocalEmpty = false;
  std::string LocalError; // distributed: this rank's own error, for AgreeOnPieces to pass on
  /// The voxels in their own type (Values, a VTK scalar type); FloatCopy holds a float copy only
  /// for arrays that are not one contiguous block (e.g. structure-of-arrays).
  const void* Values = nullptr;
  int ValueType = VTK_FLOAT;
  std::vector<float> FloatCopy;
  proxyimages::ScalarStatistics LocalStatistics; ///< of this rank's voxels
  // Statistics (global when distributed).
  proxyimages::DistributedVolume DV;
  vtkIdType NonFinite = 0;
  vtkIdType TotalPoints = 0;
  double ScalarRange[2] = { std::numeric_limits<double>::max(),
    -std::numeric_limits<double>::max() };
  double TableRange[2] = { 0.0, 1.0 };
  // Geometry and camera.
  proxyimages::GridGeometry Grid;      ///< this rank's volume (its values: Values)
  proxyimages::GridGeometry WholeGrid; ///< the whole volume
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  double SampleDistance = 0.0;
  proxyimages::CameraSpec Camera;
  std::unique_ptr<proxyimages::ProxyCamera> ProxyCamera;
  // Maps.
  proxyimages::IntervalBinning Binning = proxyimages::IntervalBinning::Uniform(0.0, 1.0, 1);
  proxyimages::TransferTables Tables;
  // Proxies.
  int Layers = 0;
  int Intervals = 0;
  bool WantDistortion = false, WantAttenuation = false, WantOpacity = false, WantReference = false;
  vtkSmartPointer<vtkFloatArray> DepthArray, DistortionArray, AttenuationArray, OpacityArray,
    ReferenceArray;
  int Segments = 0; ///< MaximumSegments when DepthSegments is on, else 0
  vtkSmartPointer<vtkFloatArray> SegmentColorArray, SegmentDepthArray, SegmentCountArray;
  proxyimages::SegmentRunLists PieceRuns; ///< distributed: this piece's runs per pixel
  proxyimages::ProxyImageBuffers Buffers;
  proxyimages::CompositionReport Composition;
  std::string ScalarArrayName;
  // Camera sets: the share of the trace's progress that this view covers, and whether the trace
  // was aborted (the set stops then).
  double ProgressOffset = 0.0;
  double ProgressScale = 1.0;
  bool Aborted = false;

  /// Calls f(const T* values) with the voxels in their own type; false for an unsupported type.
  template <typename F>
  bool DispatchValues(F&& f) const
  {
    switch (this->ValueType)
    {
      vtkTemplateMacro(f(static_cast<const VTK_TT*>(this->Values)));
      default:
        return false;
    }
    return true;
  }

  /// This rank's volume, sampled in its own type.
  template <typename T>
  proxyimages::VolumeSampler<T> Sampler(const T* values) const
  {
    proxyimages::VolumeSampler<T> s;
    static_cast<proxyimages::GridGeometry&>(s) = this->Grid;
    s.Values = values;
    return s;
  }
};

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (this->CameraSet == RING || this->CameraSet == SPHERE)
  {
    return this->RequestCameraSet(
      vtkMultiBlockDataSet::GetData(outputVector), inputVector, outputVector);
  }
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!output)
  {
    vtkErrorMacro("No output image.");
    return 0;
  }
  output->Initialize();
  // Distributed execution (pvbatch / pvserver with MPI, Documentation/scale-out.md): each rank
  // traces the part of every ray inside the cells it owns; rank 0 composes. Every rank must
  // reach the same collective calls, so local failures are agreed on, not returned early.
  Generation g;
  if (!this->PrepareGeneration(g, inputVector, outputVector))
  {
    return 0;
  }
  return this->GenerateView(g, output);
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::PrepareGeneration(
  Generation& g, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->BeginGeneration(g, outputVector);
  // 1. Validation: parameters, the input volume, its statistics.
  if (!this->CheckInput(g, inputVector) || !this->PrepareVolume(g))
  {
    return false;
  }
  this->UpdateProgress(0.05);
  // 2. Framing: the grids, the camera, the maps.
  return this->SetUpGeometry(g) && this->SetUpMaps(g);
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::GenerateView(Generation& g, vtkImageData* output)
{
  if (!this->AllocateProxies(g, output))
  {
    return 0;
  }
  // 3. The trace (and, distributed, the composition on rank 0).
  const int traced = this->TraceProxies(g, output);
  if (traced != WriteTheOutput)
  {
    return traced; // aborted (1), failed (0), or a rank other than 0 (1, empty output)
  }
  // 4. The output.
  this->WriteProxyArrays(g, output);
  this->WriteFieldData(g, output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::BeginGeneration(Generation& g, vtkInformationVector* outputVector)
{
  this->NumberOfNonFiniteVoxels = 0;
  this->NumberOfSamples = 0;
  this->TraversalSeconds = 0.0;
  g.Controller = vtkMultiProcessController::GetGlobalController();
  g.OutInfo = outputVector->GetInformationObject(0);
  g.Distributed = IsDistributedOutput(g.OutInfo);
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::RequestCameraSet(vtkMultiBlockDataSet* output,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!output)
  {
    vtkErrorMacro("No output multiblock data set for the camera set.");
    return 0;
  }
  output->Initialize();
  // Distributed exactly as a single view: every rank runs every view's collectives in turn.
  Generation g;
  // 1 and 2 once for the set: the volume, its statistics, the grids, the maps.
  if (!this->PrepareGeneration(g, inputVector, outputVector))
  {
    return 0;
  }
  // The cameras: the given (or framed) camera widened by Overscan, then the set about it.
  const CameraSpec base = OverscanCamera(g.Camera, this->Overscan);
  const int n = this->NumberOfViews;
  const std::vector<CameraSpec> views =
    SetCameras(base, static_cast<CameraSetType>(this->CameraSet), n);
  const int nIso = this->GenerateDepth ? static_cast<int>(this->IsoValues.size()) : 0;
  const bool opacity = this->GenerateAttenuation || this->GenerateReference;
  const double floatsPerPixel = nIso * (this->CameraModel == VOLUME_DISTORTION ? 2 : 1) +
    (this->GenerateAttenuation ? this->NumberOfIntervals : 0) + (opacity ? 2 : 0) +
    (this->GenerateReference ? 4 : 0);
  const double setBytes = 4.0 * floatsPerPixel * base.Width * base.Height * n;
  if (setBytes > 16.0 * 1024 * 1024 * 1024)
  {
    vtkErrorMacro("The camera set's " << n << " views need " << setBytes / (1024.0 * 1024 * 1024)
                                      << " GiB; reduce NumberOfViews, ImageSize or Overscan.");
    return 0;
  }
  long long samples = 0;
  double seconds = 0.0;
  for (int v = 0; v < n; ++v)
  {
    g.ProgressOffset = static_cast<double>(v) / n;
    g.ProgressScale = 1.0 / n;
    vtkNew<vtkImageData> view;
    if (!this->SetUpViewCamera(g, views[v]))
    {
      output->Initialize();
      return 0;
    }
    const int result = this->GenerateView(g, view);
    if (result == 0 || g.Aborted)
    {
      output->Initialize(); // failed, or aborted (the trace warned): no partial set
      return result;
    }
    samples += this->NumberOfSamples;
    seconds += this->TraversalSeconds;
    // Ranks other than 0 hold empty views (the set lives on rank 0, as a single view does).
    output->SetBlock(static_cast<unsigned int>(v), view);
    output->GetMetaData(static_cast<unsigned int>(v))
      ->Set(vtkCompositeDataSet::NAME(), ("View " + std::to_string(v)).c_str());
  }
  this->NumberOfSamples = samples;
  this->TraversalSeconds = seconds;
  fielddata::CameraSetFields fields;
  fields.CameraSet = CameraSetName(static_cast<CameraSetType>(this->CameraSet));
  fields.NumberOfViews = n;
  fields.Overscan = this->Overscan;
  vtkNew<vtkFieldData> fd;
  fielddata::WriteCameraSetFields(fd, fields);
  output->SetFieldData(fd);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::SetUpViewCamera(Generation& g, const CameraSpec& camera)
{
  g.Camera = camera;
  // Each view's DistortionNearDepth: the nearest depth of the volume from that view.
  ProxyCamera::FrameBounds(g.Camera, g.WholeGrid.WorldCorners());
  std::string why;
  if (!ProxyCamera::Validate(g.Camera, &why))
  {
    vtkErrorMacro("Invalid camera of a view of the set: " << why << ".");
    return false;
  }
  g.ProxyCamera.reset(new ProxyCamera(g.Camera));
  return true;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::CheckInput(Generation& g, vtkInformationVector** inputVector)
{
  vtkDataObject* inputObject = vtkDataObject::GetData(inputVector[0]);
  g.Input = vtkImageData::SafeDownCast(inputObject);
  // Distributed: a rank whose source has no data (no input, or a bare vtkDataObject from a serial
  // source that holds the volume on rank 0 only) takes part as an empty piece; any other
  // non-image input fails on all ranks together (AgreeOnPieces).
  bool inputTypeOk = g.Input != nullptr;
  if (!g.Input && g.Distributed)
  {
    inputTypeOk = !inputObject || !inputObject->IsA("vtkDataSet") ||
      vtkDataSet::SafeDownCast(inputObject)->GetNumberOfPoints() == 0;
    if (!inputTypeOk)
    {
      vtkErrorMacro("Proxy Images needs a vtkImageData volume as input.");
    }
    g.Input = g.EmptyPiece;
  }
  if (!g.Input)
  {
    vtkErrorMacro("Proxy Images needs a vtkImageData volume as input.");
    return false;
  }
  if (!this->ValidateParameters())
  {
    return false;
  }
  if (g.Distributed)
  {
    int e[6];
    g.Input->GetExtent(e);
    g.LocalEmpty =
      g.Input->GetNumberOfPoints() == 0 || e[1] <= e[0] || e[3] <= e[2] || e[5] <= e[4];
  }
  if (g.Distributed && inputTypeOk && !g.LocalEmpty)
  {
    // The volume checks' error is recorded for the other ranks (AgreeOnPieces quotes it on
    // every rank) and still shown here as before.
    struct Recorder
    {
      std::string* Text;
      bool Forward;
    } rec{ &g.LocalError, !this->HasObserver(vtkCommand::ErrorEvent) };
    vtkNew<vtkCallbackCommand> record;
    record->SetClientData(&rec);
    record->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
      const auto* r = static_cast<Recorder*>(clientData);
      const char* msg = static_cast<const char*>(callData);
      if (!msg)
      {
        return;
      }
      if (r->Forward)
      {
        vtkOutputWindowDisplayErrorText(msg);
      }
      std::string text(msg);
      const std::size_t at = text.find("): ");
      text = at == std::string::npos ? text : text.substr(at + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      *r->Text = text;
    });
    const unsigned long tag = this->AddObserver(vtkCommand::ErrorEvent, record);
    g.LocalOk = this->CheckVolume(g, inputVector);
    this->RemoveObserver(tag);
  }
  else
  {
    g.LocalOk = inputTypeOk && (g.LocalEmpty || this->CheckVolume(g, inputVector));
  }
  return g.Distributed || g.LocalOk;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::CheckVolume(Generation& g, vtkInformationVector** inputVector)
{
  int* extent = g.Extent;
  g.Input->GetExtent(extent);
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    vtkErrorMacro("The input volume is empty (extent " << extent[0] << " " << extent[1] << " "
                                                       << extent[2] << " " << extent[3] << " "
                                                       << extent[4] << " " << extent[5] << ").");
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    g.Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
  }
  if (g.Dims[0] < 2 || g.Dims[1] < 2 || g.Dims[2] < 2)
  {
    vtkErrorMacro("Proxy Images needs a 3D volume with at least 2 points along each axis; the "
                  "input is "
      << g.Dims[0] << " x " << g.Dims[1] << " x " << g.Dims[2]
      << " (a 2D image has no thickness to render).");
    return false;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  if (scalars && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("The array '" << (scalars->GetName() ? scalars->GetName() : "")
                                << "' is not a point-data array; Proxy Images needs point data "
                                   "(cell data can be converted with Cell Data to Point Data).");
    return false;
  }
  // A selected array that exists but is not numeric (a vtkStringArray, a vtkVariantArray) is
  // refused by name, never replaced silently by the active scalars.
  vtkInformation* selected = this->GetInputArrayInformation(0);
  const char* selectedName = selected && selected->Has(vtkDataObject::FIELD_NAME())
    ? selected->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  vtkAbstractArray* named = !scalars && selectedName
    ? g.Input->GetPointData()->GetAbstractArray(selectedName)
    : nullptr;
  if (named && !vtkDataArray::SafeDownCast(named))
  {
    vtkErrorMacro("The scalar array '" << selectedName << "' is a " << named->GetClassName()
                                       << " of " << named->GetDataTypeAsString()
                                       << " values, not numeric; Proxy Images renders a numeric "
                                          "point array.");
    return false;
  }
  if (!scalars)
  {
    scalars = g.Input->GetPointData()->GetScalars();
  }
  g.Scalars = scalars;
  if (!scalars)
  {
    vtkPointData* pd = g.Input->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* arr = pd->GetAbstractArray(a);
      if (arr && !vtkDataArray::SafeDownCast(arr))
      {
        vtkErrorMacro("The input volume has no numeric point scalars: its point array '"
          << (arr->GetName() ? arr->GetName() : "") << "' is a " << arr->GetClassName()
          << ", not numeric. Proxy Images needs a numeric point-data array.");
        return false;
      }
    }
    vtkErrorMacro("The input volume has no point scalars to render. Proxy Images needs a "
                  "point-data array (cell data can be converted with Cell Data to Point Data).");
    return false;
  }
  g.Points = static_cast<vtkIdType>(g.Dims[0]) * g.Dims[1] * g.Dims[2];
  if (scalars->GetNumberOfTuples() != g.Points)
  {
    vtkErrorMacro("The scalar array has " << scalars->GetNumberOfTuples() << " tuples but the "
                                          << "volume has " << g.Points << " points.");
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The scalar array '" << (scalars->GetName() ? scalars->GetName() : "")
                                       << "' has " << scalars->GetNumberOfComponents()
                                       << " components; Proxy Images renders one component.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::PrepareVolume(Generation& g)
{
  // Distributed, volume on one rank only (a serial reader or producer): the holder scatters one
  // block per rank, with the ghost layers, and every rank traces its block
  // (Documentation/scale-out.md).
  if (g.Distributed)
  {
    const int requestedGhosts =
      g.OutInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      ? g.OutInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS())
      : 0;
    std::string why;
    const int status = RedistributeSingleHolder(g.Controller, g.LocalEmpty ? nullptr : g.Input,
      g.LocalEmpty ? nullptr : g.Scalars, g.LocalOk, this->SampleDistance, requestedGhosts,
      g.Redistributed, g.RedistributedBytes, why);
    if (status < 0)
    {
      vtkErrorMacro("Distributed proxy generation failed: " << why << ".");
      return false;
    }
    if (status > 0)
    {
      g.Input = g.Redistributed;
      g.Input->GetExtent(g.Extent);
      g.LocalEmpty = g.Input->GetNumberOfPoints() == 0;
      g.Scalars = g.LocalEmpty ? nullptr : g.Input->GetPointData()->GetScalars();
      for (int a = 0; a < 3; ++a)
      {
        g.Dims[a] = g.LocalEmpty ? 0 : g.Extent[2 * a + 1] - g.Extent[2 * a] + 1;
      }
      g.Points = g.LocalEmpty ? 0 : static_cast<vtkIdType>(g.Dims[0]) * g.Dims[1] * g.Dims[2];
    }
    else
    {
      g.RedistributedBytes.clear();
    }
  }
  // The voxels in their own type (when distributed: this rank's piece, ghost layers included).
  const ScalarStatistics& local = g.LocalStatistics;
  if (g.LocalOk && !g.LocalEmpty && !this->ReadVoxels(g))
  {
    if (!g.Distributed)
    {
      return false;
    }
    g.LocalOk = false;
  }
  // Distributed: agree on the pieces (which rank owns which cells), then on the global
  // statistics over owned points, so that every rank bins and maps exactly as a serial run.
  g.TotalPoints = g.Points;
  g.NonFinite = static_cast<vtkIdType>(local.NonFinite);
  g.ScalarRange[0] = local.Range[0];
  g.ScalarRange[1] = local.Range[1];
  if (g.Distributed)
  {
    std::string why;
    if (!AgreeOnPieces(g.Controller, g.LocalOk ? g.Input : nullptr, g.LocalOk,
          this->SampleDistance, g.DV, why, g.LocalError))
    {
      vtkErrorMacro("Distributed proxy generation failed: " << why << ".");
      return false;
    }
    ReduceOwnedStatistics(
      g.Controller, g.LocalEmpty ? nullptr : g.Values, g.ValueType, g.Extent, g.DV);
    g.NonFinite = static_cast<vtkIdType>(g.DV.NonFinite);
    g.TotalPoints = static_cast<vtkIdType>(g.DV.Points);
    g.ScalarRange[0] = g.DV.Range[0];
    g.ScalarRange[1] = g.DV.Range[1];
  }
  const bool reportHere = !g.Distributed || g.DV.Rank == 0; // warnings once, not once per rank
  this->NumberOfNonFiniteVoxels = g.NonFinite;
  if (g.NonFinite == g.TotalPoints)
  {
    if (reportHere)
    {
      vtkErrorMacro("Every voxel of the input is NaN or infinite; there is nothing to render.");
    }
    return false;
  }
  if (g.NonFinite > 0 && reportHere)
  {
    vtkWarningMacro(<< g.NonFinite << " of " << g.TotalPoints
                    << " voxels are NaN or infinite; they are skipped (left out of the "
                       "interpolation).");
  }
  g.TableRange[0] = g.ScalarRange[0];
  g.TableRange[1] = g.ScalarRange[1];
  WidenDegenerateRange(g.TableRange[0], g.TableRange[1]);
  return true;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::ReadVoxels(Generation& g)
{
  ScalarStatistics& statistics = g.LocalStatistics;
  vtkDataArray* scalars = g.Scalars;
  if (scalars->HasStandardMemoryLayout())
  {
    // Sampled in place, in the array's own type: no copy of the volume.
    g.Values = scalars->GetVoidPointer(0);
    g.ValueType = scalars->GetDataType();
    const std::size_t n = static_cast<std::size_t>(g.Points);
    if (!g.DispatchValues([&](const auto* values) { statistics.Add(values, n); }))
    {
      vtkErrorMacro("Unsupported scalar type " << scalars->GetDataTypeAsString() << ".");
      g.Values = nullptr;
      return false;
    }
    return true;
  }
  // Not one contiguous block (structure-of-arrays, implicit arrays): a float copy.
  try
  {
    g.FloatCopy.resize(g.Points);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Not enough memory for a " << g.Points << "-voxel float copy of the volume.");
    return false;
  }
  for (vtkIdType i = 0; i < g.Points; ++i)
  {
    g.FloatCopy[i] = static_cast<float>(scalars->GetComponent(i, 0));
  }
  g.Values = g.FloatCopy.data();
  g.ValueType = VTK_FLOAT;
  statistics.Add(g.FloatCopy.data(), g.FloatCopy.size());
  return true;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::SetUpGeometry(Generation& g)
{
  const bool distributed = g.Distributed;
  const DistributedVolume& dv = g.DV;
  double spacing[3], origin[3], direction[9];
  if (distributed)
  {
    std::copy(dv.Spacing, dv.Spacing + 3, spacing);
    std::copy(dv.Origin, dv.Origin + 3, origin);
  }
  else
  {
    g.Input->GetSpacing(spacing);
    g.Input->GetOrigin(origin);
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(spacing[a]) || spacing[a] == 0.0 || !std::isfinite(origin[a]))
    {
      vtkErrorMacro("The input spacing must be finite and non-zero and its origin finite; got "
                    "spacing "
        << spacing[0] << " " << spacing[1] << " " << spacing[2] << ".");
      return false;
    }
  }
  vtkMatrix3x3* dirMatrix = distributed ? nullptr : g.Input->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = distributed
        ? dv.Direction[3 * r + c]
        : (dirMatrix ? dirMatrix->GetElement(r, c) : (r == c ? 1.0 : 0.0));
    }
  }
  GridGeometry& grid = g.Grid;
  std::copy(g.Dims, g.Dims + 3, grid.Dims);
  grid.HasNonFinite = g.NonFinite > 0;
  {
    // World position of index (extent min).
    double p0[3];
    g.Input->TransformIndexToPhysicalPoint(g.Extent[0], g.Extent[2], g.Extent[4], p0);
    grid.SetGeometry(p0, spacing, direction);
  }
  // The whole volume: rays are cut against it, so that every piece takes the serial samples
  // (the local grid, ghost layers included, is only sampled).
  g.WholeGrid = grid;
  if (distributed)
  {
    double p0[3];
    for (int a = 0; a < 3; ++a)
    {
      g.WholeGrid.Dims[a] = dv.WholeExtent[2 * a + 1] - dv.WholeExtent[2 * a] + 1;
      p0[a] = origin[a];
      for (int c = 0; c < 3; ++c)
      {
        p0[a] += direction[3 * a + c] * spacing[c] * dv.WholeExtent[2 * c];
      }
    }
    if (!g.LocalEmpty)
    {
      g.Input->TransformIndexToPhysicalPoint(
        dv.WholeExtent[0], dv.WholeExtent[2], dv.WholeExtent[4], p0);
    }
    g.WholeGrid.SetGeometry(p0, spacing, direction);
  }
  // World bounds of the volume (all 8 corners).
  const std::array<glm::dvec3, 8> corners = g.WholeGrid.WorldCorners();
  CornerBounds(corners, g.Bounds);
  const double diagonal = BoundsDiagonal(g.Bounds);
  g.SampleDistance = EffectiveSampleDistance(this->SampleDistance, spacing);
  const double ds = g.SampleDistance;
  if (diagonal / ds > 1e6)
  {
    vtkErrorMacro("SampleDistance " << ds << " would take more than a million samples across the "
                                    << "volume (diagonal " << diagonal << "); use a larger one.");
    return false;
  }
  // The camera, framing the volume when none is given.
  CameraSpec& cam = g.Camera;
  cam.Model = static_cast<CameraModelType>(this->CameraModel);
  cam.Width = this->ImageSize[0];
  cam.Height = this->ImageSize[1];
  cam.ViewAngle = this->CameraViewAngle;
  cam.ParallelScale = this->CameraParallelScale;
  cam.ViewUp = glm::dvec3(this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2]);
  cam.Position =
    glm::dvec3(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
  cam.FocalPoint =
    glm::dvec3(this->CameraFocalPoint[0], this->CameraFocalPoint[1], this->CameraFocalPoint[2]);
  cam.DistortionStrength = this->DistortionStrength;
  ProxyCamera::FrameBounds(cam, corners);
  std::string why;
  if (!ProxyCamera::Validate(cam, &why))
  {
    vtkErrorMacro("Invalid camera: " << why << ".");
    return false;
  }
  g.ProxyCamera.reset(new ProxyCamera(cam));
  if (g.ProxyCamera->ViewUpReplaced())
  {
    vtkWarningMacro("CameraViewUp is parallel to the view direction; another up vector was used.");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::SetUpMaps(Generation& g)
{
  double irange[2] = { this->IntervalRange[0], this->IntervalRange[1] };
  if (!(irange[1] > irange[0]))
  {
    irange[0] = g.ScalarRange[0];
    irange[1] = g.ScalarRange[1];
  }
  WidenDegenerateRange(irange[0], irange[1]);
  const int L = this->NumberOfIntervals;
  g.Binning = IntervalBinning::Uniform(irange[0], irange[1], L);
  const double* tableRange = g.TableRange;
  std::vector<float> opacityTable(TableSize), rgbTable(3 * TableSize);
  if (this->ScalarOpacityFunction && this->ScalarOpacityFunction->GetSize() > 0)
  {
    this->ScalarOpacityFunction->GetTable(
      tableRange[0], tableRange[1], TableSize, opacityTable.data());
  }
  else
  {
    for (int i = 0; i < TableSize; ++i)
    {
      opacityTable[i] = static_cast<float>(i) / (TableSize - 1);
    }
  }
  if (this->ColorTransferFunction && this->ColorTransferFunction->GetSize() > 0)
  {
    this->ColorTransferFunction->GetTable(tableRange[0], tableRange[1], TableSize, rgbTable.data());
  }
  else
  {
    vtkNew<vtkColorTransferFunction> coolWarm;
    coolWarm->SetColorSpaceToDiverging();
    coolWarm->AddRGBPoint(tableRange[0], 0.231373, 0.298039, 0.752941);
    coolWarm->AddRGBPoint(tableRange[1], 0.705882, 0.0156863, 0.14902);
    coolWarm->GetTable(tableRange[0], tableRange[1], TableSize, rgbTable.data());
  }
  g.Tables.Set(tableRange[0], tableRange[1], opacityTable, rgbTable,
    this->ScalarOpacityUnitDistance, g.SampleDistance);
  if (this->IntervalSpacing != UNIFORM)
  {
    this->SetUpAdaptiveIntervals(g, irange);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::SetUpAdaptiveIntervals(Generation& g, const double range[2])
{
  // Distributed: the histograms of the owned points add up to the serial one, and the weights
  // depend only on the maps, so every rank places the serial edges.
  IntervalBinning::Histogram histogram(range[0], range[1]);
  if (g.Distributed)
  {
    ReduceHistogram(
      g.Controller, g.LocalEmpty ? nullptr : g.Values, g.ValueType, g.Extent, g.DV, histogram);
  }
  else
  {
    const std::size_t n = static_cast<std::size_t>(g.Points);
    g.DispatchValues([&](const auto* values) {
      for (std::size_t i = 0; i < n; ++i)
      {
        histogram.Add(VoxelValue(values[i]));
      }
    });
  }
  // Equal Count: each voxel the map makes visible counts 1. Equal Attenuation: each voxel
  // counts the alpha a sample of its value spends (where nothing occludes it).
  std::vector<double> weights(IntervalBinning::Histogram::Bins);
  for (int b = 0; b < IntervalBinning::Histogram::Bins; ++b)
  {
    const double alpha = g.Tables.AlphaFull(IntervalBinning::BinCentre(histogram, b));
    weights[b] = this->IntervalSpacing == EQUAL_COUNT ? (alpha > 0.0 ? 1.0 : 0.0) : alpha;
  }
  bool weighed = false;
  IntervalBinning::Weighting weighting;
  weighting.Exponent = this->IntervalSpacing == EQUAL_COUNT ? 1.0 : this->AttenuationExponent;
  weighting.UniformShare = this->UniformIntervalShare;
  g.Binning = IntervalBinning::WeightedQuantilesFromHistogram(
    histogram, weights, weighting, this->NumberOfIntervals, &weighed);
  if (!weighed && histogram.Max > histogram.Min)
  {
    const char* spacing = this->IntervalSpacing == EQUAL_COUNT ? "Equal Count" : "Equal Attenuation";
    vtkWarningMacro("The opacity map is transparent at every value of the volume inside the "
                    "interval range: "
      << spacing << " falls back to uniform intervals.");
  }
}

//------------------------------------------------------------------------------
bool vtkProxyImageGenerator::AllocateProxies(Generation& g, vtkImageData* output)
{
  const int W = g.Camera.Width; // ImageSize, widened by Overscan in a camera set
  const int H = g.Camera.Height;
  const int L = this->NumberOfIntervals;
  const vtkIdType nPixels = static_cast<vtkIdType>(W) * H;
  g.Layers = this->GenerateDepth ? static_cast<int>(this->IsoValues.size()) : 0;
  const int nIso = g.Layers;
  g.WantDistortion = nIso > 0 && g.Camera.Model == CameraModelType::VolumeDistortion;
  g.WantAttenuation = this->GenerateAttenuation;
  g.WantReference = this->GenerateReference;
  g.Segments = this->DepthSegments != SEGMENTS_OFF ? this->MaximumSegments : 0;
  g.WantOpacity = g.WantAttenuation || g.WantReference || g.Segments > 0;
  g.Intervals = g.WantAttenuation ? L : 0;
  const double bytes = 4.0 * nPixels *
    (nIso * (g.WantDistortion ? 2 : 1) + g.Intervals + (g.WantOpacity ? 1 : 0) +
      (g.WantReference ? 4 : 0) + 6.0 * g.Segments + (g.Segments > 0 ? 1 : 0));
  if (bytes > 16.0 * 1024 * 1024 * 1024)
  {
    vtkErrorMacro("The requested proxies need " << bytes / (1024.0 * 1024 * 1024)
                                                << " GiB; reduce ImageSize or NumberOfIntervals.");
    return false;
  }
  if (nIso == 0 && !g.WantOpacity)
  {
    vtkWarningMacro("No proxy requested (no isovalues for depth, and attenuation and reference "
                    "are off); the output has no arrays.");
  }
  output->SetExtent(0, W - 1, 0, H - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  try
  {
    if (nIso > 0)
    {
      g.DepthArray = MakeOutputArray(contract::arrays::Depth, nIso, nPixels);
    }
    if (g.WantDistortion)
    {
      g.DistortionArray = MakeOutputArray(contract::arrays::Distortion, nIso, nPixels);
    }
    if (g.WantAttenuation)
    {
      g.AttenuationArray = MakeOutputArray(contract::arrays::Attenuation, L, nPixels);
    }
    if (g.WantOpacity)
    {
      g.OpacityArray = MakeOutputArray(contract::arrays::Opacity, 1, nPixels);
    }
    if (g.WantReference)
    {
      g.ReferenceArray = MakeOutputArray(contract::arrays::Reference, 4, nPixels);
    }
    if (g.Segments > 0)
    {
      g.SegmentColorArray =
        MakeOutputArray(contract::arrays::SegmentColor, 4 * g.Segments, nPixels);
      g.SegmentDepthArray =
        MakeOutputArray(contract::arrays::SegmentDepth, 2 * g.Segments, nPixels);
      g.SegmentCountArray = MakeOutputArray(contract::arrays::SegmentCount, 1, nPixels);
    }
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro("Not enough memory for the proxy images.");
    output->Initialize();
    return false;
  }
  auto pointer = [](vtkFloatArray* a) { return a ? a->GetPointer(0) : nullptr; };
  g.Buffers.Depth = pointer(g.DepthArray);
  g.Buffers.Distortion = pointer(g.DistortionArray);
  g.Buffers.Attenuation = pointer(g.AttenuationArray);
  g.Buffers.Opacity = pointer(g.OpacityArray);
  g.Buffers.Reference = pointer(g.ReferenceArray);
  g.Buffers.SegmentColor = pointer(g.SegmentColorArray);
  g.Buffers.SegmentDepth = pointer(g.SegmentDepthArray);
  g.Buffers.SegmentCount = pointer(g.SegmentCountArray);
  return true;
}

//------------------------------------------------------------------------------
int vtkProxyImageGenerator::TraceProxies(Generation& g, vtkImageData* output)
{
  const bool distributed = g.Distributed;
  const vtkIdType nPixels = static_cast<vtkIdType>(g.Camera.Width) * g.Camera.Height;
  IntegrationSettings settings;
  settings.SampleDistance = g.SampleDistance;
  settings.Tables = &g.Tables;
  settings.Binning = &g.Binning;
  settings.IsoValues = this->IsoValues;
  settings.ComputeAttenuation = g.WantAttenuation;
  settings.ComputeReference = g.WantReference;
  settings.ComputeDepth = g.Layers > 0;
  settings.PreIntegratedBinning = this->AttenuationBinning == PRE_INTEGRATED;
  settings.Planes = &g.WholeGrid;
  ProxyTracer tracer(*g.ProxyCamera, g.WholeGrid, settings);
  SegmentSettings segments;
  if (g.Segments > 0)
  {
    segments.Mode = static_cast<DepthSegmentMode>(this->DepthSegments);
    segments.MaximumSegments = g.Segments;
    segments.SampleDistance = g.SampleDistance;
    segments.Termination = settings.TerminationTransmittance;
    tracer.SetSegments(segments);
  }
  // Distributed: each pixel's unreduced runs, for the composition on rank 0.
  if (distributed && g.Segments > 0)
  {
    g.PieceRuns.resize(static_cast<std::size_t>(nPixels));
    g.Buffers.PieceRuns = &g.PieceRuns;
  }
  tracer.SetOutput(g.Buffers, g.Intervals);
  // Min/max blocks for exact empty-space skipping (none when there are non-finite voxels), and
  // the volume, both read in the volume's own scalar type.
  MacroCellGrid emptySpace;
  if (!g.LocalEmpty && g.Values)
  {
    g.DispatchValues([&](const auto* values) {
      const auto sampler = g.Sampler(values);
      if (emptySpace.Build(sampler))
      {
        emptySpace.ClassifyOpacity(g.Tables);
        settings.EmptySpace = &emptySpace;
      }
      tracer.SetVolume(sampler);
    });
  }
  // Distributed: where each pixel's ray enters this rank's cells (+inf: it does not), and with
  // non-finite voxels the crossing tests across non-finite runs at this piece's boundaries, left
  // to the composition (Core/PieceComposition.h).
  std::vector<double> entry(distributed ? nPixels : 0, std::numeric_limits<double>::infinity());
  const bool needBoundary = distributed && g.NonFinite > 0 && g.Layers > 0;
  std::vector<PieceBoundary> boundaryOf(needBoundary ? nPixels : 0);
  if (distributed)
  {
    tracer.SetPiece(g.DV.Mine, g.DV.Whole, entry.data(), needBoundary ? boundaryOf.data() : nullptr);
  }
  // Threads inside a chunk of rows; progress and abort between chunks, on this thread.
  const std::string backend = vtkProxyThreading::GetParallelBackend();
  tracer.SetParallelFor([&backend](long long begin, long long end,
                          const ProxyTracer::RowsFunction& rows) {
    vtkSMPTools::LocalScope(vtkSMPTools::Config(backend), [&]() {
      vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end),
        [&](vtkIdType b, vtkIdType e) { rows(b, e); });
    });
  });
  tracer.SetProgressCallback([this, &g](double done) {
    this->UpdateProgress(0.1 + 0.9 * (g.ProgressOffset + g.ProgressScale * done));
  });
  tracer.SetAbortCallback([this, &g]() {
    int abort = this->GetAbortExecute() ? 1 : 0;
    if (g.Distributed)
    {
      // Collective abort: every rank leaves after the same chunk, before the gather, so no rank
      // is left waiting (one small reduction per chunk, 40 per image at most).
      int any = 0;
      g.Controller->AllReduce(&abort, &any, 1, vtkCommunicator::MAX_OP);
      abort = any;
    }
    return abort != 0;
  });
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const bool completed = tracer.Trace();
  timer->StopTimer();
  if (!completed)
  {
    vtkWarningMacro("Proxy generation aborted; the output is empty.");
    output->Initialize();
    g.Aborted = true;
    return 1;
  }
  this->TraversalSeconds = timer->GetElapsedTime();
  this->NumberOfSamples = tracer.GetNumberOfSamples();
  if (!distributed)
  {
    return WriteTheOutput;
  }
  // Distributed: gather the partial proxies on rank 0, compose them there and refine the depth
  // crossings hidden across piece boundaries (ProxyDistributed.h).
  ProxyLayout layout;
  layout.IsoValues = g.Layers;
  layout.Distortion = g.WantDistortion;
  layout.Intervals = g.Intervals;
  layout.Opacity = g.WantOpacity;
  layout.Reference = g.WantReference;
  layout.Segments = segments;
  std::string why;
  if (!ComposeDistributedProxies(g.Controller, g.DV, layout, g.Buffers,
        static_cast<std::size_t>(nPixels), entry, needBoundary ? &boundaryOf : nullptr,
        this->IsoValues, tracer, *g.ProxyCamera, g.WholeGrid, g.Composition, why))
  {
    vtkErrorMacro("Distributed proxy generation failed: " << why << ".");
    output->Initialize();
    return 0;
  }
  if (g.DV.Rank != 0)
  {
    // The full proxy image lives on rank 0. The other ranks output an empty image, so that
    // Fetch and ParaView's delivery bring the image to the client once.
    output->Initialize();
    return 1;
  }
  return WriteTheOutput;
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::WriteProxyArrays(Generation& g, vtkImageData* output)
{
  vtkPointData* pd = output->GetPointData();
  for (vtkFloatArray* a : { g.DepthArray.Get(), g.DistortionArray.Get(), g.AttenuationArray.Get(),
         g.OpacityArray.Get() })
  {
    if (a)
    {
      pd->AddArray(a);
    }
  }
  // The array in the volume's scalar units, named after the volume's array and made the active
  // scalars, so that ParaView colours the proxies by it and their display shares the volume's
  // colour and opacity maps (ProxyScalarArray.h).
  const char* volumeName = g.Scalars ? g.Scalars->GetName() : nullptr;
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  if ((!volumeName || !*volumeName) && arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()))
  {
    volumeName = arrayInfo->Get(vtkDataObject::FIELD_NAME());
  }
  g.ScalarArrayName = ProxyScalarArrayName(volumeName);
  const std::vector<double> edges(g.Binning.Edges().begin(), g.Binning.Edges().end());
  const std::vector<double> iso(this->IsoValues.begin(), this->IsoValues.end());
  if (g.ReferenceArray)
  {
    pd->AddArray(g.ReferenceArray);
  }
  for (vtkFloatArray* a :
    { g.SegmentColorArray.Get(), g.SegmentDepthArray.Get(), g.SegmentCountArray.Get() })
  {
    if (a)
    {
      pd->AddArray(a);
    }
  }
  if (auto seen = MakeProxyScalarArray(
        g.ScalarArrayName, g.AttenuationArray, edges, g.DepthArray, iso, g.ScalarRange))
  {
    pd->AddArray(seen);
  }
  else
  {
    g.ScalarArrayName.clear();
  }
  if (!g.ScalarArrayName.empty())
  {
    pd->SetActiveScalars(g.ScalarArrayName.c_str());
  }
  else if (g.ReferenceArray)
  {
    pd->SetActiveScalars(contract::arrays::Reference);
  }
  else if (g.OpacityArray)
  {
    pd->SetActiveScalars(contract::arrays::Opacity);
  }
  else if (g.DepthArray)
  {
    pd->SetActiveScalars(contract::arrays::Depth);
  }
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::WriteFieldData(Generation& g, vtkImageData* output)
{
  // Everything the generator records, written by the contract's one writer in its order
  // (Contract/ProxyFieldData.h, WriteGeneratorFields).
  fielddata::GeneratorFields f;
  f.Camera = g.Camera;
  f.Camera.ViewUp = g.ProxyCamera->Up(); // the orthogonalised up that the rays used
  f.IntervalEdges = g.Binning.Edges();   // L + 1 edges (NumberOfIntervals >= 1)
  f.IsoValues = this->IsoValues;
  std::copy(g.ScalarRange, g.ScalarRange + 2, f.ScalarRange);
  f.ScalarArrayName = g.ScalarArrayName; // empty: not written
  f.ScalarOpacityUnitDistance = this->ScalarOpacityUnitDistance;
  f.SampleDistance = g.SampleDistance;
  std::copy(g.Bounds, g.Bounds + 6, f.VolumeBounds);
  f.NonFiniteVoxels = static_cast<double>(g.NonFinite);
  if (g.WantAttenuation)
  {
    f.AttenuationBinning = contract::AttenuationBinningNames[this->AttenuationBinning];
  }
  // The maps used, tabulated, so that predictions and comparisons need no proxy objects.
  const int n = contract::GenerationTableSize;
  const double* tableRange = g.TableRange;
  f.Maps.Opacity.resize(n);
  f.Maps.Color.resize(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    const double s = tableRange[0] + (tableRange[1] - tableRange[0]) * i / (n - 1);
    f.Maps.Opacity[i] = g.Tables.Opacity(s);
    g.Tables.Color(s, f.Maps.Color.data() + 3 * static_cast<std::size_t>(i));
  }
  std::copy(tableRange, tableRange + 2, f.Maps.Range);
  vtkNew<vtkFieldData> fd;
  fielddata::WriteGeneratorFields(fd, f);
  fielddata::WriteDepthSegments(fd, this->DepthSegments, g.Segments); // nothing when Off
  if (g.Distributed)
  {
    this->WritePieceFieldData(g, fd);
  }
  output->SetFieldData(fd);
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::WritePieceFieldData(Generation& g, vtkFieldData* fd)
{
  // Distributed runs only: what each rank contributed (tests, benchmarks).
  namespace fields = contract::fields;
  const DistributedVolume& dv = g.DV;
  CompositionReport& report = g.Composition;
  const int n = static_cast<int>(dv.Owned.size());
  std::vector<double> owned(6 * n);
  for (int r = 0; r < n; ++r)
  {
    for (int a = 0; a < 3; ++a)
    {
      owned[6 * r + 2 * a] = dv.Owned[r].Lo[a];
      owned[6 * r + 2 * a + 1] = dv.Owned[r].Hi[a];
    }
  }
  fielddata::WriteDoubles(fd, fields::PieceOwnedExtents, owned.data(), 6 * n);
  fielddata::WriteDoubles(fd, fields::PiecePixels, report.PiecePixels.data(), n);
  fielddata::WriteDoubles(fd, fields::PieceBytesSent, report.PieceBytes.data(), n);
  if (!g.RedistributedBytes.empty())
  {
    fielddata::WriteDoubles(fd, fields::PieceBytesScattered, g.RedistributedBytes.data(), n);
  }
  if (g.NonFinite > 0 && g.Layers > 0)
  {
    report.BoundaryStatistics[2] = report.BoundaryRounds;
    fielddata::WriteDoubles(fd, fields::BoundaryCrossings, report.BoundaryStatistics, 3);
  }
  fielddata::WriteDoubles(fd, fields::ComposedPixelCounts, report.ComposedPixelCounts, 2);
}

//------------------------------------------------------------------------------
void vtkProxyImageGenerator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraModel: " << this->CameraModel << "\n";
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
     << " " << this->CameraPosition[2] << "\n";
  os << indent << "CameraFocalPoint: " << this->CameraFocalPoint[0] << " "
     << this->CameraFocalPoint[1] << " " << this->CameraFocalPoint[2] << "\n";
  os << indent << "CameraViewUp: " << this->CameraViewUp[0] << " " << this->CameraViewUp[1] << " "
     << this->CameraViewUp[2] << "\n";
  os << indent << "CameraViewAngle: " << this->CameraViewAngle << "\n";
  os << indent << "CameraParallelScale: " << this->CameraParallelScale << "\n";
  os << indent << "DistortionStrength: " << this->DistortionStrength << "\n";
  os << indent << "CameraSet: " << CameraSetName(static_cast<CameraSetType>(this->CameraSet))
     << "\n";
  os << indent << "NumberOfViews: " << this->NumberOfViews << "\n";
  os << indent << "Overscan: " << this->Overscan << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " " << this->ImageSize[1] << "\n";
  os << indent << "IsoValues:";
  for (double v : this->IsoValues)
  {
    os << " " << v;
  }
  os << "\n";
  os << indent << "NumberOfIntervals: " << this->NumberOfIntervals << "\n";
  os << indent << "IntervalRange: " << this->IntervalRange[0] << " " << this->IntervalRange[1]
     << "\n";
  os << indent << "IntervalSpacing: " << this->IntervalSpacing << "\n";
  os << indent << "UniformIntervalShare: " << this->UniformIntervalShare << "\n";
  os << indent << "AttenuationExponent: " << this->AttenuationExponent << "\n";
  os << indent << "AttenuationBinning: " << this->AttenuationBinning << "\n";
  os << indent << "ScalarOpacityFunction: " << this->ScalarOpacityFunction << "\n";
  os << indent << "ColorTransferFunction: " << this->ColorTransferFunction << "\n";
  os << indent << "ScalarOpacityUnitDistance: " << this->ScalarOpacityUnitDistance << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "GenerateDepth: " << this->GenerateDepth << "\n";
  os << indent << "GenerateAttenuation: " << this->GenerateAttenuation << "\n";
  os << indent << "GenerateReference: " << this->GenerateReference << "\n";
  os << indent << "DepthSegments: "
     << (this->DepthSegments >= 0 && this->DepthSegments < contract::DepthSegmentModeCount
            ? contract::DepthSegmentNames[this->DepthSegments]
            : "(invalid)")
     << "\n";
  os << indent << "MaximumSegments: " << this->MaximumSegments << "\n";
  os << indent << "NumberOfNonFiniteVoxels: " << this->NumberOfNonFiniteVoxels << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "TraversalSeconds: " << this->TraversalSeconds << "\n";
}
