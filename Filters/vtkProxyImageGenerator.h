/**
 * @class   vtkProxyImageGenerator
 * @brief   Turns a vtkImageData volume into a proxy image data set (visualization by proxy).
 *
 * One ray traversal per pixel makes every requested proxy (see Documentation/architecture.md
 * for the data contract):
 * - `Depth`: per isovalue, the distance along the ray from its origin to the first crossing,
 *   refined between samples; -1 where the ray does not cross.
 * - `Distortion` (volume distortion camera only): per isovalue, the image-plane distance in
 *   pixels between the pixel and the pinhole projection of the hit (paper eq. 2); -1 = no hit.
 * - `Attenuation`: L components, the accumulated attenuation of each intensity interval
 *   (paper eq. 7). They sum to `Opacity`.
 * - `Opacity`: 1 - final transmittance.
 * - `Reference`: premultiplied linear RGBA volume rendering along the same rays.
 * Field data records the camera, intervals, isovalues and sampling, so that whatever reads the
 * proxies needs nothing else.
 *
 * CameraSet SINGLE (the default) outputs that one proxy image data set (vtkImageData). RING and
 * SPHERE output a vtkMultiBlockDataSet of NumberOfViews of them (block i, "View <i>", is the
 * single-view generation at view i's camera, with its own field data; Filters/Core/CameraSets.h
 * places the cameras, view 0 being the given one), every view widened by Overscan; the
 * multiblock's field data holds CameraSet, NumberOfViews and Overscan. The volume is read and
 * the maps are set up once for the whole set.
 *
 * The opacity map follows ParaView's convention: opacity per ScalarOpacityUnitDistance.
 * The camera uses ParaView's property names; a camera whose position equals its focal point
 * (the default) is placed as ParaView's Reset Camera would place it, looking down -Z.
 */
#ifndef vtkProxyImageGenerator_h
#define vtkProxyImageGenerator_h

#include "vtkImageAlgorithm.h"
#include "vtkProxyImagesFiltersModule.h" // for export macro
#include "ProxyContract.h" // for the camera-model values

#include <vector> // for std::vector

class vtkColorTransferFunction;
class vtkFieldData;
class vtkImageData;
class vtkMultiBlockDataSet;
class vtkPiecewiseFunction;
namespace proxyimages
{
struct CameraSpec;
}

class VTKPROXYIMAGESFILTERS_EXPORT vtkProxyImageGenerator : public vtkImageAlgorithm
{
public:
  static vtkProxyImageGenerator* New();
  vtkTypeMacro(vtkProxyImageGenerator, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CameraModels // proxyimages::CameraModelType's values (ProxyContract.h static_asserts)
  {
    PERSPECTIVE = PROXY_CAMERA_PERSPECTIVE,
    ORTHOGRAPHIC = PROXY_CAMERA_ORTHOGRAPHIC,
    VOLUME_DISTORTION = PROXY_CAMERA_VOLUME_DISTORTION
  };
  enum CameraSets // proxyimages::CameraSetType's values
  {
    SINGLE = 0,
    RING = 1,
    SPHERE = 2
  };
  enum IntervalSpacings
  {
    UNIFORM = 0,
    EQUAL_COUNT = 1,
    EQUAL_ATTENUATION = 2
  };
  enum AttenuationBinnings // contract::AttenuationBinningNames' order
  {
    PRE_INTEGRATED = 0,
    PER_SAMPLE = 1
  };

  /// Largest image side accepted.
  static constexpr int MaximumImageSize = 16384;
  /// Largest number of intervals accepted.
  static constexpr int MaximumNumberOfIntervals = 64;
  /// Largest NumberOfViews of a camera set (proxyimages::MaximumNumberOfViews).
  static constexpr int MaximumNumberOfViews = 256;
  /// Largest Overscan (the frame at most doubles; proxyimages::MaximumOverscan).
  static constexpr double MaximumOverscan = 1.0;

  ///@{
  /// Camera model: PERSPECTIVE, ORTHOGRAPHIC or VOLUME_DISTORTION.
  vtkSetMacro(CameraModel, int);
  vtkGetMacro(CameraModel, int);
  ///@}

  ///@{
  /// Camera, with ParaView's view property names. Position == FocalPoint means "frame the
  /// volume" (Reset Camera, looking down -Z). ViewAngle is vertical, in degrees;
  /// ParallelScale is half the image height (orthographic).
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetMacro(CameraViewAngle, double);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelScale, double);
  vtkGetMacro(CameraParallelScale, double);
  ///@}

  ///@{
  /// SINGLE (default: one proxy image data set, vtkImageData), RING (NumberOfViews views turned
  /// about the view up through the focal point by multiples of 360 / NumberOfViews degrees,
  /// starting at the given camera) or SPHERE (NumberOfViews views spread over the sphere about
  /// the focal point, the given camera first): a vtkMultiBlockDataSet of proxy image data sets.
  vtkSetMacro(CameraSet, int);
  vtkGetMacro(CameraSet, int);
  ///@}

  ///@{
  /// Number of views of a RING or SPHERE set, 1..256 (default 6); ignored by SINGLE.
  vtkSetMacro(NumberOfViews, int);
  vtkGetMacro(NumberOfViews, int);
  ///@}

  ///@{
  /// Widening of every view of a RING or SPHERE set, a fraction of the frame in [0, 1] (default
  /// 0.1): round(Overscan * W / 2) pixels are added on the left and right, round(Overscan * H /
  /// 2) at the bottom and top, and the view angle (parallel scale) grows with them, so the pixel
  /// pitch stays and the inner W x H pixels keep their rays. Ignored by SINGLE.
  vtkSetMacro(Overscan, double);
  vtkGetMacro(Overscan, double);
  ///@}

  ///@{
  /// Strength k >= 0 of the volume distortion camera; 0 is a pinhole camera.
  vtkSetMacro(DistortionStrength, double);
  vtkGetMacro(DistortionStrength, double);
  ///@}

  ///@{
  /// Output image size in pixels, 1..16384 on each side (default 512 x 512).
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /// Isovalues of the depth layers (zero or more).
  void SetNumberOfIsoValues(int n);
  int GetNumberOfIsoValues() const { return static_cast<int>(this->IsoValues.size()); }
  void SetIsoValue(int i, double value);
  double GetIsoValue(int i) const;
  ///@}

  ///@{
  /// Number L of intensity intervals of the attenuation proxy, 1..64 (default 16).
  vtkSetMacro(NumberOfIntervals, int);
  vtkGetMacro(NumberOfIntervals, int);
  ///@}

  ///@{
  /// Scalar range covered by the intervals. An empty or inverted range (the default, 0 0)
  /// means the input's scalar range.
  vtkSetVector2Macro(IntervalRange, double);
  vtkGetVector2Macro(IntervalRange, double);
  ///@}

  ///@{
  /// UNIFORM (equal-width), EQUAL_COUNT (quantiles of the histogram of the voxels the opacity
  /// map makes visible) or EQUAL_ATTENUATION (quantiles of the histogram weighted by the alpha a
  /// sample of each value spends: intervals sit where the rendering spends opacity).
  vtkSetMacro(IntervalSpacing, int);
  vtkGetMacro(IntervalSpacing, int);
  ///@}

  ///@{
  /// Adaptive spacings only: the share, in [0, 1), of the intervals' weight spread uniformly
  /// over the volume's values, so that values the generating map hides (a later map may show
  /// them) still get about UniformIntervalShare * L intervals of their own. 0: none; default 0.2
  /// (measured with AttenuationExponent 0.25: Documentation/user-guide-generator.md).
  vtkSetMacro(UniformIntervalShare, double);
  vtkGetMacro(UniformIntervalShare, double);
  ///@}

  ///@{
  /// Equal Attenuation only: the edges sit at quantiles of the attenuation density raised to
  /// this exponent, in (0, 1]. 1: equal attenuation per interval, which makes the intervals over
  /// sparsely weighted values so wide that their error dominates (measured: 8 to 19 dB worse
  /// than uniform intervals). The default 0.25 was chosen by measurement, near 1/3 (the
  /// squared-error optimum for a colour that changes smoothly with the value).
  vtkSetMacro(AttenuationExponent, double);
  vtkGetMacro(AttenuationExponent, double);
  /// How Attenuation shares each ray segment's opacity among the intervals: PRE_INTEGRATED
  /// (the default) splits it over the intervals its linear scalar run crosses, PER_SAMPLE
  /// gives it all to the interval of the segment's mean value (Core/RayIntegrator.h).
  vtkSetMacro(AttenuationBinning, int);
  vtkGetMacro(AttenuationBinning, int);
  ///@}

  ///@{
  /// Opacity and colour maps, the objects ParaView's volume display uses. When none is set,
  /// a linear opacity ramp and a cool-to-warm colour map over the scalar range are used.
  void SetScalarOpacityFunction(vtkPiecewiseFunction* f);
  vtkGetObjectMacro(ScalarOpacityFunction, vtkPiecewiseFunction);
  void SetColorTransferFunction(vtkColorTransferFunction* f);
  vtkGetObjectMacro(ColorTransferFunction, vtkColorTransferFunction);
  ///@}

  ///@{
  /// Distance over which the opacity map's opacity applies (ParaView's meaning), > 0.
  vtkSetMacro(ScalarOpacityUnitDistance, double);
  vtkGetMacro(ScalarOpacityUnitDistance, double);
  ///@}

  ///@{
  /// Distance between samples along a ray. 0 (the default) means half the smallest spacing.
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /// Which proxies to make. Depth (and Distortion) need at least one isovalue; Opacity comes
  /// with Attenuation or Reference.
  vtkSetMacro(GenerateDepth, bool);
  vtkGetMacro(GenerateDepth, bool);
  vtkBooleanMacro(GenerateDepth, bool);
  vtkSetMacro(GenerateAttenuation, bool);
  vtkGetMacro(GenerateAttenuation, bool);
  vtkBooleanMacro(GenerateAttenuation, bool);
  vtkSetMacro(GenerateReference, bool);
  vtkGetMacro(GenerateReference, bool);
  vtkBooleanMacro(GenerateReference, bool);
  ///@}

  ///@{
  /// Depth-resolved proxies (Filters/Core/DepthSegments.h): OFF (the default), INTERVAL_RUNS
  /// (a segment per run of consecutive samples in one interval) or EQUAL_OPACITY (segments of
  /// about equal opacity). Each pixel keeps at most MaximumSegments (1..64, default 16) in the
  /// arrays SegmentColor, SegmentDepth and SegmentCount; more runs merge their closest
  /// neighbours. Segments come with Opacity.
  enum DepthSegmentModes
  {
    SEGMENTS_OFF = 0,
    INTERVAL_RUNS = 1,
    EQUAL_OPACITY = 2
  };
  vtkSetMacro(DepthSegments, int);
  vtkGetMacro(DepthSegments, int);
  vtkSetMacro(MaximumSegments, int);
  vtkGetMacro(MaximumSegments, int);
  ///@}

  ///@{
  /// Statistics of the last execution: non-finite voxels skipped, samples taken, seconds spent
  /// in the ray traversal.
  vtkGetMacro(NumberOfNonFiniteVoxels, vtkIdType);
  vtkGetMacro(NumberOfSamples, long long);
  vtkGetMacro(TraversalSeconds, double);
  ///@}

  /// Includes the transfer functions' modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkProxyImageGenerator();
  ~vtkProxyImageGenerator() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// vtkDataObject: the type is RequestDataObject's (the executive would replace another type).
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  /// vtkImageData for SINGLE, vtkMultiBlockDataSet for a camera set.
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int CameraModel = PERSPECTIVE;
  double CameraPosition[3] = { 0.0, 0.0, 0.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double CameraViewAngle = 30.0;
  double CameraParallelScale = 1.0;
  double DistortionStrength = 0.5;
  int CameraSet = SINGLE;
  int NumberOfViews = 6;
  double Overscan = 0.1;
  int ImageSize[2] = { 512, 512 };
  std::vector<double> IsoValues;
  int NumberOfIntervals = 16;
  double IntervalRange[2] = { 0.0, 0.0 };
  int IntervalSpacing = UNIFORM;
  double UniformIntervalShare = 0.2;
  double AttenuationExponent = 0.25;
  int AttenuationBinning = PRE_INTEGRATED;
  vtkPiecewiseFunction* ScalarOpacityFunction = nullptr;
  vtkColorTransferFunction* ColorTransferFunction = nullptr;
  double ScalarOpacityUnitDistance = 1.0;
  double SampleDistance = 0.0;
  bool GenerateDepth = true;
  bool GenerateAttenuation = true;
  bool GenerateReference = true;
  int DepthSegments = SEGMENTS_OFF;
  int MaximumSegments = 16;

  vtkIdType NumberOfNonFiniteVoxels = 0;
  long long NumberOfSamples = 0;
  double TraversalSeconds = 0.0;

private:
  vtkProxyImageGenerator(const vtkProxyImageGenerator&) = delete;
  void operator=(const vtkProxyImageGenerator&) = delete;

  bool ValidateParameters();

  // The steps of RequestData (each fails with an error message).
  struct Generation;
  /// Resets the run's statistics; the controller, output information and whether the request
  /// is distributed, into g (single views and camera sets alike).
  void BeginGeneration(Generation& g, vtkInformationVector* outputVector);
  /// BeginGeneration, then validation and framing (steps 1 and 2), shared by a single view and a
  /// camera set; false when a step failed (it said why).
  bool PrepareGeneration(
    Generation& g, vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  /// Validation: parameters, the input's type and volume.
  bool CheckInput(Generation& g, vtkInformationVector** inputVector);
  bool CheckVolume(Generation& g, vtkInformationVector** inputVector);
  /// Redistribution (distributed), the voxels, non-finite count and scalar range.
  bool PrepareVolume(Generation& g);
  bool ReadVoxels(Generation& g);
  /// Framing: grids, bounds, sample distance, camera.
  bool SetUpGeometry(Generation& g);
  /// Intervals and transfer tables.
  bool SetUpMaps(Generation& g);
  /// The interval edges of the adaptive spacings (after the tables: they weigh by the opacity).
  void SetUpAdaptiveIntervals(Generation& g, const double range[2]);
  bool AllocateProxies(Generation& g, vtkImageData* output);
  /// Steps 2c to 4 for the camera in g.Camera (g.ProxyCamera built): the proxies, the trace and
  /// the output; RequestData's result (1 with an empty output when aborted or not rank 0).
  int GenerateView(Generation& g, vtkImageData* output);
  /// A RING or SPHERE set: steps 1 to 2b once, then GenerateView per view into `output`.
  int RequestCameraSet(vtkMultiBlockDataSet* output, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);
  /// The camera of one view of a set (its DistortionNearDepth framed to the volume), into g.
  bool SetUpViewCamera(Generation& g, const proxyimages::CameraSpec& camera);
  /// The trace (ProxyTracer) and, distributed, the composition: 2 to write the output, else
  /// the RequestData result (aborted, failed, or a rank other than 0).
  int TraceProxies(Generation& g, vtkImageData* output);
  /// Output writing.
  void WriteProxyArrays(Generation& g, vtkImageData* output);
  void WriteFieldData(Generation& g, vtkImageData* output);
  void WritePieceFieldData(Generation& g, vtkFieldData* fd);
};

#endif
