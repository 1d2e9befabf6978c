/**
 * @class   vtkProxyImageRepresentation
 * @brief   ParaView representation "Proxy Image" of a proxy image data set.
 *
 * Shows the proxies in a render view through vtkProxyImageMapper: at the generating camera it
 * looks like the proxies; when the view moves, the mapper synthesizes the new view from the
 * depth layers alone. Its geometry bounds are the bounds of the volume the proxies were made
 * from (field data VolumeBounds), so Reset Camera, the centre of rotation and the clipping range
 * behave as if the volume were in the view. It follows ParaView 5.11's
 * StreamLinesRepresentation: RequestData caches a shallow copy of the input, ProcessViewRequest
 * delivers it (vtkPVRenderView::SetPiece / GetDeliveredPiece).
 */
#ifndef vtkProxyImageRepresentation_h
#define vtkProxyImageRepresentation_h

#include "vtkPVDataRepresentation.h"
#include "vtkProxyImagesRepresentationsModule.h" // for export macro
#include "vtkNew.h"                             // for vtkNew
#include "vtkSmartPointer.h"                     // for vtkSmartPointer

class vtkActor;
class vtkDataObject;
class vtkImageData;
class vtkMultiBlockDataSet;
class vtkPiecewiseFunction;
class vtkScalarsToColors;
class vtkProxyImageMapper;
class vtkTextActor;

class VTKPROXYIMAGESREPRESENTATIONS_EXPORT vtkProxyImageRepresentation
  : public vtkPVDataRepresentation
{
public:
  static vtkProxyImageRepresentation* New();
  vtkTypeMacro(vtkProxyImageRepresentation, vtkPVDataRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(vtkInformationRequestKey* request, vtkInformation* inInfo,
    vtkInformation* outInfo) override;
  void SetVisibility(bool val) override;

  ///@{
  /// Forwarded to vtkProxyImageMapper (see there).
  void SetColoring(int v);
  void SetNumberOfLayerColors(int n);
  void SetLayerColor(int i, double r, double g, double b);
  void SetNumberOfLayerOpacities(int n);
  void SetLayerOpacity(int i, double a);
  void SetRelighting(int v);
  void SetRelightReference(int v);
  void SetAmbient(double v);
  void SetDiffuse(double v);
  void SetSpecular(double v);
  void SetSpecularPower(double v);
  void SetAmbientOcclusion(int v);
  void SetAOMethod(int v);
  void SetAORadius(double v);
  void SetAOStrength(double v);
  void SetEnhancement(int v);
  void SetEnhancementStrength(double v);
  void SetEnhancementContrast(double v);
  void SetEnhancementRadius(double v);
  void SetSilhouetteThreshold(double v);
  void SetVolumeSynthesis(int v);
  void SetVolumeSteps(int v);
  void SetMeshMergeTolerance(double v);
  void SetMeshMergeLevels(int v);
  void SetRotationErrorThreshold(double v);
  /// Tests: the next frame reads back its float render targets (a command: every call counts).
  void CheckRenderTargets();
  void SetOutput(int v);
  void SetDepthEncodingRange(double lo, double hi);
  /// Colour prediction (paper 6.3): the display's opacity map (ParaView's ScalarOpacityFunction,
  /// shared with the volume representation) and the switch.
  void SetScalarOpacityFunction(vtkPiecewiseFunction* f);
  void SetColorPrediction(int v);
  /// Camera sets and depth segments (issue 11): the confidence map drawn over the view, the
  /// segment synthesis's steps and resolution reduction, and at most how many nearest views are
  /// merged.
  void SetShowConfidence(int v);
  void SetSegmentSteps(int v);
  void SetSegmentReduction(int v);
  void SetInteractiveSegmentSteps(int v);
  void SetInteractiveSegmentReduction(int v);
  int GetLastSegmentSteps();
  int GetLastSegmentReduction();
  void SetMaxMergedViews(int v);
  int GetSegmentSynthesisPassRuns();
  int GetConfidencePassRuns();
  int GetSetLayersPassRuns();
  /// The views the last frame drew from: how many, and the nearest one's block index.
  int GetLastNumberOfChosenViews();
  int GetLastNearestView();
  /// The display's colour map and colour array (shared with the surface display: ParaView sets
  /// them when the display is coloured by an array). When the array is the proxies' array in
  /// the volume's scalar units (field data ScalarArrayName), the map gives the default layer
  /// colours (and opacities, with opacity mapping on).
  void SetLookupTable(vtkScalarsToColors* lut);
  void SetInputArrayToProcess(
    int idx, int port, int connection, int fieldAssociation, const char* name) override;
  using Superclass::SetInputArrayToProcess;
  ///@}

  ///@{
  /// Counters of the pass graph since the last ResetPassCounters() (information only).
  int GetSynthesisPassRuns();
  int GetNormalsPassRuns();
  int GetAmbientOcclusionPassRuns();
  int GetLightingPassRuns();
  int GetEnhancementPassRuns();
  int GetCompositePassRuns();
  int GetVolumeSynthesisPassRuns();
  int GetPredictionPassRuns();
  int GetPredictionActive();
  double GetPredictionMaxDifference();
  int GetPredictionMismatches();
  int GetPassesRun();
  int GetShadersCompiled();
  int GetLastFramePasses();
  void ResetPassCounters();
  /// Profiling (TimePasses): milliseconds of each pass in the last frame, in pass order.
  void SetTimePasses(int v);
  double* GetPassTimes() VTK_SIZEHINT(11);
  /// Radiality histogram (18 bins of 5 degrees) and the rotation it predicts trouble past.
  double* GetRadialityHistogram() VTK_SIZEHINT(18);
  double GetWarningAngle();
  double GetViewRotation();
  int GetRotationWarningShown();
  int GetNonFiniteTargetValues();
  /// Target checks done so far (each CheckRenderTargets gives one on the next frame).
  int GetTargetChecks();
  ///@}

  /// The mapper (C++ tests).
  vtkProxyImageMapper* GetMapper() { return this->Mapper; }

protected:
  vtkProxyImageRepresentation();
  ~vtkProxyImageRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// A camera set: cached as it is, its bounds the union of its views' VolumeBounds.
  void CacheCameraSet(vtkMultiBlockDataSet* input);
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  vtkSmartPointer<vtkDataObject> Cache; // the proxy image data set, or a camera set of them
  vtkNew<vtkImageData> EmptyPiece;        // what is drawn where nothing was delivered
  vtkProxyImageMapper* Mapper;
  vtkActor* Actor;
  double DataBounds[6];
  double PassTimes[11] = {}; // vtkProxyImageMapper::NumberOfPasses
  double Radiality[18] = {};
  vtkTextActor* WarningText;

private:
  vtkProxyImageRepresentation(const vtkProxyImageRepresentation&) = delete;
  void operator=(const vtkProxyImageRepresentation&) = delete;
};

#endif
