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
class vtkPiecewiseFunction;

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
  enum IntervalSpacings
  {
    UNIFORM = 0,
    EQUAL_COUNT = 1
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
  /// UNIFORM (equal-width) or EQUAL_COUNT (quantiles of the volume's histogram) intervals.
  vtkSetMacro(IntervalSpacing, int);
  vtkGetMacro(IntervalSpacing, int);
  ///@}

  ///@{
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
  int ImageSize[2] = { 512, 512 };
  std::vector<double> IsoValues;
  int NumberOfIntervals = 16;
  double IntervalRange[2] = { 0.0, 0.0 };
  int IntervalSpacing = UNIFORM;
  int AttenuationBinning = PRE_INTEGRATED;
  vtkPiecewiseFunction* ScalarOpacityFunction = nullptr;
  vtkColorTransferFunction* ColorTransferFunction = nullptr;
  double ScalarOpacityUnitDistance = 1.0;
  double SampleDistance = 0.0;
  bool GenerateDepth = true;
  bool GenerateAttenuation = true;
  bool GenerateReference = true;

  vtkIdType NumberOfNonFiniteVoxels = 0;
  long long NumberOfSamples = 0;
  double TraversalSeconds = 0.0;

private:
  vtkProxyImageGenerator(const vtkProxyImageGenerator&) = delete;
  void operator=(const vtkProxyImageGenerator&) = delete;

  bool ValidateParameters();

  // The steps of RequestData (each fails with an error message).
  struct Generation;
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
  bool AllocateProxies(Generation& g, vtkImageData* output);
  /// The trace (ProxyTracer) and, distributed, the composition: 2 to write the output, else
  /// the RequestData result (aborted, failed, or a rank other than 0).
  int TraceProxies(Generation& g, vtkImageData* output);
  /// Output writing.
  void WriteProxyArrays(Generation& g, vtkImageData* output);
  void WriteFieldData(Generation& g, vtkImageData* output);
  void WritePieceFieldData(Generation& g, vtkFieldData* fd);
};

#endif
