#include "vtkProxyImageRepresentation.h"

#include "ProxyCamera.h"
#include "ProxyContract.h"
#include "ProxyFieldData.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkCompositeDataIterator.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPVRenderView.h"
#include "vtkPVSession.h"
#include "vtkProcessModule.h"
#include "vtkProxyImageMapper.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkProxyImageRepresentation);

namespace
{
// Client-server transport of proxies (issue 11 item 3). Data delivery
// (vtkPVRenderViewDataDeliveryManager::MoveData) gives each process's vtkMPIMoveData the type of
// that process's own piece, so the client, which has no input, must hold a piece of the type the
// server sends before anything arrives. In a client-server session the server therefore always
// sends a vtkMultiBlockDataSet: a camera set as it is, one proxy image wrapped as the single
// block named TransportBlockName (unwrapped before drawing); the client's empty piece is a
// multiblock. The server ranks without proxies (a distributed run composes them on rank 0) keep
// an empty vtkImageData, which sends nothing, so rank 0's piece is delivered as it is (no merge).
const char* const TransportBlockName = "ProxyImages transport";

int SessionRoles()
{
  vtkProcessModule* pm = vtkProcessModule::GetProcessModule();
  vtkPVSession* session = pm ? vtkPVSession::SafeDownCast(pm->GetActiveSession()) : nullptr;
  return session ? session->GetProcessRoles() : 0;
}

/// The client of a remote server (not the builtin session, not pvbatch).
bool RemoteClient()
{
  const int roles = SessionRoles();
  return (roles & vtkPVSession::CLIENT) && !(roles & vtkPVSession::DATA_SERVER);
}

/// A data server of a remote client.
bool RemoteServer()
{
  const int roles = SessionRoles();
  return (roles & vtkPVSession::DATA_SERVER) && !(roles & vtkPVSession::CLIENT);
}

/// The proxies as the server sends them to a remote client (see TransportBlockName).
vtkSmartPointer<vtkDataObject> WrapForTransport(vtkImageData* proxies)
{
  auto mb = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  mb->SetNumberOfBlocks(1);
  mb->SetBlock(0, proxies);
  mb->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), TransportBlockName);
  return mb;
}

/// What the mapper draws of a delivered piece: a transported proxy image unwrapped, an empty
/// multiblock (nothing delivered) as `empty`, anything else as it is.
vtkDataObject* Unwrapped(vtkDataObject* piece, vtkImageData* empty)
{
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(piece);
  if (!mb)
  {
    return piece;
  }
  if (mb->GetNumberOfBlocks() == 0)
  {
    return empty;
  }
  const char* name = mb->HasMetaData(0u)
    ? mb->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME())
    : nullptr;
  if (mb->GetNumberOfBlocks() == 1 && name && std::string(name) == TransportBlockName)
  {
    vtkDataObject* image = mb->GetBlock(0);
    return image ? image : empty;
  }
  return piece;
}

/// The world bounds of the depth hits of proxies (every layer); false when there is none.
bool HitBounds(vtkImageData* proxies, const proxyimages::CameraSpec& spec, double bounds[6])
{
  vtkDataArray* depth = proxies->GetPointData()->GetArray(proxyimages::contract::arrays::Depth);
  std::string why;
  if (!depth || !proxyimages::ProxyCamera::Validate(spec, &why))
  {
    return false;
  }
  const proxyimages::ProxyCamera camera(spec);
  int dims[3];
  proxies->GetDimensions(dims);
  vtkMath::UninitializeBounds(bounds);
  bool any = false;
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * dims[0] + i;
      for (int c = 0; c < depth->GetNumberOfComponents(); ++c)
      {
        const double d = depth->GetComponent(id, c);
        if (!(d >= 0.0) || !std::isfinite(d))
        {
          continue;
        }
        const proxyimages::Ray ray = camera.PixelRay(i + 0.5, j + 0.5);
        const glm::dvec3 p = ray.Origin + d * ray.Direction;
        for (int a = 0; a < 3; ++a)
        {
          bounds[2 * a] = any ? std::min(bounds[2 * a], p[a]) : p[a];
          bounds[2 * a + 1] = any ? std::max(bounds[2 * a + 1], p[a]) : p[a];
        }
        any = true;
      }
    }
  }
  return any;
}
}

vtkProxyImageRepresentation::vtkProxyImageRepresentation()
{
  this->Mapper = vtkProxyImageMapper::New();
  this->Actor = vtkActor::New();
  this->Actor->SetMapper(this->Mapper);
  vtkMath::UninitializeBounds(this->DataBounds);
  // The rotation warning (radiality histogram), shown by the mapper when it applies.
  this->WarningText = vtkTextActor::New();
  this->WarningText->SetInput("");
  this->WarningText->GetTextProperty()->SetFontSize(14);
  this->WarningText->GetTextProperty()->SetColor(1.0, 1.0, 0.0);
  this->WarningText->GetTextProperty()->SetBold(1);
  this->WarningText->GetTextProperty()->SetVerticalJustificationToTop();
  this->WarningText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  this->WarningText->SetPosition(0.01, 0.99);
  this->Mapper->SetWarningActor(this->WarningText);
}

vtkProxyImageRepresentation::~vtkProxyImageRepresentation()
{
  this->Mapper->SetWarningActor(nullptr);
  this->Mapper->Delete();
  this->Actor->Delete();
  this->WarningText->Delete();
}

int vtkProxyImageRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  // A proxy image data set, or a camera set of them (the generator's Ring / Sphere): without
  // vtkMultiBlockDataSet here the executive would iterate the blocks and fail obscurely.
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkMultiBlockDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkProxyImageRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  // An empty placeholder where there is no input (the client, or a render server): data delivery
  // (vtkPVDataDeliveryManager::Deliver) skips a representation whose piece is null, so the client
  // would not take part in the transfer the server starts (issue 7, client-server).
  this->Cache = vtkSmartPointer<vtkImageData>::New();
  if (inputVector[0]->GetNumberOfInformationObjects() == 0 && RemoteClient())
  {
    this->Cache = vtkSmartPointer<vtkMultiBlockDataSet>::New(); // see TransportBlockName
  }
  if (inputVector[0]->GetNumberOfInformationObjects() == 1 &&
    vtkMultiBlockDataSet::GetData(inputVector[0], 0))
  {
    this->CacheCameraSet(vtkMultiBlockDataSet::GetData(inputVector[0], 0));
  }
  else if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
    // A distributed Proxy Images run leaves the image on rank 0; the other ranks' empty pieces
    // are not proxy images with missing field data.
    // What cannot be drawn as proxies is refused here, by name, and nothing of it is drawn
    // (an empty piece, as on the ranks without data).
    std::string why;
    proxyimages::CameraSpec camera;
    if (input && input->GetNumberOfPoints() > 0 &&
      !proxyimages::fielddata::ReadCamera(input, camera, why))
    {
      int dims[3];
      input->GetDimensions(dims);
      vtkErrorMacro("the input (" << dims[0] << " x " << dims[1] << " x " << dims[2]
                                  << ") cannot be drawn as proxies: " << why
                                  << ". Show it with another representation, or make proxies "
                                     "of it with the Proxy Images filter.");
      input = nullptr;
    }
    else if (input && input->GetNumberOfPoints() > 0 &&
      !input->GetPointData()->GetArray(proxyimages::contract::arrays::Depth))
    {
      vtkErrorMacro("the proxies have no Depth array (they were made with no isovalue, or it "
                    "was removed): there is no depth layer to draw. Give the Proxy Images "
                    "filter at least one isovalue.");
      input = nullptr;
    }
    if (input && input->GetNumberOfPoints() > 0)
    {
      auto cache = vtkSmartPointer<vtkImageData>::New();
      cache->ShallowCopy(input);
      this->Cache = RemoteServer() ? WrapForTransport(cache) : vtkSmartPointer<vtkDataObject>(cache);
      std::string error;
      if (!proxyimages::fielddata::ReadVolumeBounds(input->GetFieldData(), this->DataBounds, error))
      {
        // Without VolumeBounds the mapper has no bounds and the view culls it: the bounds of the
        // depth hits stand in, on this display's copy only (the input is not changed).
        const bool found = HitBounds(input, camera, this->DataBounds);
        vtkWarningMacro("the input has no VolumeBounds field data (proxies saved without it?); "
          << (found ? "the bounds of its depth hits are used instead"
                    : "it has no depth hit, nothing is drawn")
          << ".");
        if (found)
        {
          vtkNew<vtkFieldData> fd;
          fd->ShallowCopy(input->GetFieldData());
          proxyimages::fielddata::WriteVolumeBounds(fd, this->DataBounds);
          cache->SetFieldData(fd);
        }
        else
        {
          input->GetBounds(this->DataBounds);
        }
      }
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

void vtkProxyImageRepresentation::CacheCameraSet(vtkMultiBlockDataSet* input)
{
  // The views are checked by the mapper's import (every leaf proxies; segments in all or none);
  // here only the bounds: the union of the views' VolumeBounds (all from one volume).
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(input->NewIterator());
  bool any = false, points = false;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataSet* view = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    points = points || (view && view->GetNumberOfPoints() > 0);
  }
  if (!points && input->GetNumberOfBlocks() > 0)
  {
    // A server rank without proxies (a distributed set is composed on rank 0): nothing to
    // draw, and an empty image piece (see TransportBlockName).
    return;
  }
  auto cache = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  cache->ShallowCopy(input);
  this->Cache = cache;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkImageData* view = vtkImageData::SafeDownCast(it->GetCurrentDataObject());
    double b[6];
    std::string error;
    if (!view || !proxyimages::fielddata::ReadVolumeBounds(view->GetFieldData(), b, error))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      this->DataBounds[2 * k] = any ? std::min(this->DataBounds[2 * k], b[2 * k]) : b[2 * k];
      this->DataBounds[2 * k + 1] =
        any ? std::max(this->DataBounds[2 * k + 1], b[2 * k + 1]) : b[2 * k + 1];
    }
    any = true;
  }
  if (!any && input->GetNumberOfBlocks() > 0)
  {
    vtkErrorMacro("the camera set's views have no VolumeBounds field data: nothing is drawn.");
    this->Cache = vtkSmartPointer<vtkImageData>::New();
  }
}

int vtkProxyImageRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0;
  }
  if (request == vtkPVView::REQUEST_UPDATE())
  {
    vtkPVRenderView::SetPiece(inInfo, this, this->Cache);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds);
  }
  else if (request == vtkPVView::REQUEST_RENDER())
  {
    this->Mapper->SetInputDataObject(
      Unwrapped(vtkPVView::GetDeliveredPiece(inInfo, this), this->EmptyPiece));
  }
  return 1;
}

bool vtkProxyImageRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview)
  {
    rview->GetRenderer()->AddActor(this->Actor);
    rview->GetRenderer()->AddActor2D(this->WarningText);
    return this->Superclass::AddToView(view);
  }
  return false;
}

bool vtkProxyImageRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview)
  {
    rview->GetRenderer()->RemoveActor(this->Actor);
    rview->GetRenderer()->RemoveActor2D(this->WarningText);
    return this->Superclass::RemoveFromView(view);
  }
  return false;
}

void vtkProxyImageRepresentation::SetVisibility(bool val)
{
  this->Superclass::SetVisibility(val);
  this->Actor->SetVisibility(val ? 1 : 0);
  // A hidden display shows no rotation warning either.
  this->WarningText->SetVisibility(val ? 1 : 0);
}

// clang-format off
void vtkProxyImageRepresentation::SetColoring(int v) { this->Mapper->SetColoring(v); }
void vtkProxyImageRepresentation::SetNumberOfLayerColors(int n) { this->Mapper->SetNumberOfLayerColors(n); }
void vtkProxyImageRepresentation::SetLayerColor(int i, double r, double g, double b) { this->Mapper->SetLayerColor(i, r, g, b); }
void vtkProxyImageRepresentation::SetNumberOfLayerOpacities(int n) { this->Mapper->SetNumberOfLayerOpacities(n); }
void vtkProxyImageRepresentation::SetLayerOpacity(int i, double a) { this->Mapper->SetLayerOpacity(i, a); }
void vtkProxyImageRepresentation::SetRelighting(int v) { this->Mapper->SetRelighting(v != 0); }
void vtkProxyImageRepresentation::SetRelightReference(int v) { this->Mapper->SetRelightReference(v != 0); }
void vtkProxyImageRepresentation::SetAmbient(double v) { this->Mapper->SetAmbient(v); }
void vtkProxyImageRepresentation::SetDiffuse(double v) { this->Mapper->SetDiffuse(v); }
void vtkProxyImageRepresentation::SetSpecular(double v) { this->Mapper->SetSpecular(v); }
void vtkProxyImageRepresentation::SetSpecularPower(double v) { this->Mapper->SetSpecularPower(v); }
void vtkProxyImageRepresentation::SetAmbientOcclusion(int v) { this->Mapper->SetAmbientOcclusion(v != 0); }
void vtkProxyImageRepresentation::SetAOMethod(int v) { this->Mapper->SetAOMethod(v); }
void vtkProxyImageRepresentation::SetAORadius(double v) { this->Mapper->SetAORadius(v); }
void vtkProxyImageRepresentation::SetAOStrength(double v) { this->Mapper->SetAOStrength(v); }
void vtkProxyImageRepresentation::SetEnhancement(int v) { this->Mapper->SetEnhancement(v != 0); }
void vtkProxyImageRepresentation::SetEnhancementStrength(double v) { this->Mapper->SetEnhancementStrength(v); }
void vtkProxyImageRepresentation::SetEnhancementContrast(double v) { this->Mapper->SetEnhancementContrast(v); }
void vtkProxyImageRepresentation::SetEnhancementRadius(double v) { this->Mapper->SetEnhancementRadius(v); }
void vtkProxyImageRepresentation::SetSilhouetteThreshold(double v) { this->Mapper->SetSilhouetteThreshold(v); }
void vtkProxyImageRepresentation::SetVolumeSynthesis(int v) { this->Mapper->SetVolumeSynthesis(v != 0); }
void vtkProxyImageRepresentation::SetVolumeSteps(int v) { this->Mapper->SetVolumeSteps(v); }
void vtkProxyImageRepresentation::SetMeshMergeTolerance(double v)
{
  this->Mapper->SetMeshMergeTolerance(v);
}
void vtkProxyImageRepresentation::SetMeshMergeLevels(int v) { this->Mapper->SetMeshMergeLevels(v); }
int vtkProxyImageRepresentation::GetVolumeSynthesisPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::VolumeSynthesisPass); }
int vtkProxyImageRepresentation::GetPredictionPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::PredictionPass); }
int vtkProxyImageRepresentation::GetPredictionActive() { return this->Mapper->GetPredictionActive(); }
double vtkProxyImageRepresentation::GetPredictionMaxDifference() { return this->Mapper->GetPredictionMaxDifference(); }
int vtkProxyImageRepresentation::GetPredictionMismatches() { return this->Mapper->GetPredictionMismatches(); }
void vtkProxyImageRepresentation::SetScalarOpacityFunction(vtkPiecewiseFunction* f) { this->Mapper->SetScalarOpacityFunction(f); }
void vtkProxyImageRepresentation::SetLookupTable(vtkScalarsToColors* lut) { this->Mapper->SetLookupTable(lut); }

void vtkProxyImageRepresentation::SetInputArrayToProcess(
  int idx, int port, int connection, int fieldAssociation, const char* name)
{
  this->Superclass::SetInputArrayToProcess(idx, port, connection, fieldAssociation, name);
  if (idx != 0)
  {
    return;
  }
  // As vtkGeometryRepresentation does: a named point array turns scalar colouring on.
  const bool coloured = name && name[0] && fieldAssociation == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  this->Mapper->SetScalarVisibility(coloured ? 1 : 0);
  this->Mapper->SelectColorArray(coloured ? name : nullptr);
}
void vtkProxyImageRepresentation::SetColorPrediction(int v) { this->Mapper->SetColorPrediction(v != 0); }
void vtkProxyImageRepresentation::SetOutput(int v) { this->Mapper->SetOutput(v); }
void vtkProxyImageRepresentation::SetDepthEncodingRange(double lo, double hi) { this->Mapper->SetDepthEncodingRange(lo, hi); }
int vtkProxyImageRepresentation::GetSynthesisPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::SynthesisPass); }
int vtkProxyImageRepresentation::GetNormalsPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::NormalsPass); }
int vtkProxyImageRepresentation::GetAmbientOcclusionPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::AmbientOcclusionPass); }
int vtkProxyImageRepresentation::GetLightingPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::LightingPass); }
int vtkProxyImageRepresentation::GetEnhancementPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::EnhancementPass); }
int vtkProxyImageRepresentation::GetCompositePassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::CompositePass); }
int vtkProxyImageRepresentation::GetPassesRun() { return this->Mapper->GetPassesRun(); }
int vtkProxyImageRepresentation::GetShadersCompiled() { return this->Mapper->GetShadersCompiled(); }
int vtkProxyImageRepresentation::GetLastFramePasses() { return this->Mapper->GetLastFramePasses(); }
void vtkProxyImageRepresentation::ResetPassCounters() { this->Mapper->ResetCounters(); }
void vtkProxyImageRepresentation::SetRotationErrorThreshold(double v) { this->Mapper->SetRotationErrorThreshold(v); }
void vtkProxyImageRepresentation::CheckRenderTargets() { this->Mapper->RequestTargetCheck(); }
double* vtkProxyImageRepresentation::GetRadialityHistogram()
{
  std::copy(this->Mapper->GetRadialityHistogram(), this->Mapper->GetRadialityHistogram() + 18,
    this->Radiality);
  return this->Radiality;
}
double vtkProxyImageRepresentation::GetWarningAngle() { return this->Mapper->GetWarningAngle(); }
double vtkProxyImageRepresentation::GetViewRotation() { return this->Mapper->GetViewRotation(); }
int vtkProxyImageRepresentation::GetRotationWarningShown() { return this->Mapper->GetRotationWarningShown(); }
int vtkProxyImageRepresentation::GetNonFiniteTargetValues() { return this->Mapper->GetNonFiniteTargetValues(); }
int vtkProxyImageRepresentation::GetTargetChecks() { return this->Mapper->GetTargetChecks(); }
void vtkProxyImageRepresentation::SetTimePasses(int v) { this->Mapper->SetTimePasses(v != 0); }
void vtkProxyImageRepresentation::SetShowConfidence(int v) { this->Mapper->SetShowConfidence(v != 0); }
void vtkProxyImageRepresentation::SetSegmentSteps(int v) { this->Mapper->SetSegmentSteps(v); }
void vtkProxyImageRepresentation::SetSegmentReduction(int v) { this->Mapper->SetSegmentReduction(v); }
void vtkProxyImageRepresentation::SetInteractiveSegmentSteps(int v) { this->Mapper->SetInteractiveSegmentSteps(v); }
void vtkProxyImageRepresentation::SetInteractiveSegmentReduction(int v) { this->Mapper->SetInteractiveSegmentReduction(v); }
int vtkProxyImageRepresentation::GetLastSegmentSteps() { return this->Mapper->GetLastSegmentSteps(); }
int vtkProxyImageRepresentation::GetLastSegmentReduction() { return this->Mapper->GetLastSegmentReduction(); }
void vtkProxyImageRepresentation::SetMaxMergedViews(int v) { this->Mapper->SetMaxMergedViews(v); }
int vtkProxyImageRepresentation::GetSegmentSynthesisPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::SegmentSynthesisPass); }
int vtkProxyImageRepresentation::GetConfidencePassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::ConfidencePass); }
int vtkProxyImageRepresentation::GetSetLayersPassRuns() { return this->Mapper->GetPassRuns(vtkProxyImageMapper::SetLayersPass); }
int vtkProxyImageRepresentation::GetLastNumberOfChosenViews() { return this->Mapper->GetLastNumberOfChosenViews(); }
int vtkProxyImageRepresentation::GetLastNearestView() { return this->Mapper->GetLastNearestView(); }
double* vtkProxyImageRepresentation::GetPassTimes()
{
  std::copy(this->Mapper->GetPassTimes(),
    this->Mapper->GetPassTimes() + vtkProxyImageMapper::NumberOfPasses, this->PassTimes);
  return this->PassTimes;
}
// clang-format on

void vtkProxyImageRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->Mapper->PrintSelf(os, indent.GetNextIndent());
}
