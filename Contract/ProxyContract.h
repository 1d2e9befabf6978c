/**
 * @brief   The proxy image data set's contract, without VTK: the names of every point array and
 *          field-data entry, and THE camera-model enum (Documentation/architecture.md, "The proxy
 *          image data set (contract)").
 *
 * Everything that writes or reads proxies (the generator, the bundle writer and reader, the
 * colour model, the representation and its shaders) takes the names from here. The camera
 * model values live in ProxyCameraModels.glsl, which is valid C/C++ preprocessor input and
 * GLSL: the shader library splices that file into the GLSL, and the static_asserts below tie the
 * enum to it. Reading and writing the field data (VTK) is ProxyFieldData.h.
 */
#ifndef ProxyContract_h
#define ProxyContract_h

#include "ProxyCameraModels.glsl"

#include <cstring>

namespace proxyimages
{

/// The camera models of a proxy image (ProxyCamera.h describes them).
enum class CameraModelType : int
{
  Perspective = 0,
  Orthographic = 1,
  VolumeDistortion = 2
};

static_assert(static_cast<int>(CameraModelType::Perspective) == PROXY_CAMERA_PERSPECTIVE,
  "CameraModelType and ProxyCameraModels.glsl disagree");
static_assert(static_cast<int>(CameraModelType::Orthographic) == PROXY_CAMERA_ORTHOGRAPHIC,
  "CameraModelType and ProxyCameraModels.glsl disagree");
static_assert(static_cast<int>(CameraModelType::VolumeDistortion) == PROXY_CAMERA_VOLUME_DISTORTION,
  "CameraModelType and ProxyCameraModels.glsl disagree");

/// Number of camera models; valid values are 0 .. CameraModelCount - 1.
constexpr int CameraModelCount = 3;

/// The names of the camera models, indexed by value, as stored in the `CameraModel` field data
/// and used in the server-manager XML.
constexpr const char* CameraModelNames[CameraModelCount] = { "Perspective", "Orthographic",
  "Volume Distortion" };

/// The name of a camera model ("Unknown" for a value outside the enum).
constexpr const char* CameraModelString(CameraModelType model)
{
  return (static_cast<int>(model) >= 0 && static_cast<int>(model) < CameraModelCount)
    ? CameraModelNames[static_cast<int>(model)]
    : "Unknown";
}

/// The camera model of a name; false (and `model` unchanged) for an unknown name.
inline bool CameraModelFromString(const char* name, CameraModelType& model)
{
  for (int m = 0; name && m < CameraModelCount; ++m)
  {
    if (std::strcmp(name, CameraModelNames[m]) == 0)
    {
      model = static_cast<CameraModelType>(m);
      return true;
    }
  }
  return false;
}

/// The camera sets of the generator (CameraSets.h), indexed by value: the `CameraSet` field data
/// of a set's vtkMultiBlockDataSet and the XML's entries.
constexpr int CameraSetCount = 3;
constexpr const char* CameraSetNames[CameraSetCount] = { "Single", "Ring", "Sphere" };

namespace contract
{
/// Point arrays (float32, one tuple per pixel; architecture.md's table).
namespace arrays
{
constexpr const char* Depth = "Depth";             ///< one component per isovalue, -1 = no hit
constexpr const char* Distortion = "Distortion";   ///< one per isovalue, volume distortion only
constexpr const char* Attenuation = "Attenuation"; ///< L components (intervals), sums to Opacity
constexpr const char* Opacity = "Opacity";         ///< 1 component
constexpr const char* Reference = "Reference";     ///< 4 components, premultiplied linear RGBA
constexpr const char* Predicted = "Predicted";     ///< Predict Colors' output, 4 components
/// Depth segments (DepthSegments != Off; S = MaximumSegments): segment k's premultiplied RGBA
/// composited alone at 4k..4k+3 (unused 0), its near and far depth at 2k, 2k+1 (Depth's
/// measure, unused -1), and the number of used segments (front to back in slot order).
constexpr const char* SegmentColor = "SegmentColor"; ///< 4S components
constexpr const char* SegmentDepth = "SegmentDepth"; ///< 2S components
constexpr const char* SegmentCount = "SegmentCount"; ///< 1 component, 0..S
/// The arrays above, whose names the volume's array may not take (ProxyScalarArrayName).
constexpr const char* Reserved[] = { Depth, Distortion, Attenuation, Opacity, Reference,
  Predicted, SegmentColor, SegmentDepth, SegmentCount };
/// The name of the array in volume units when the volume's array has none.
constexpr const char* DefaultScalars = "Scalars";
/// Appended to the volume's array name when it is one of `Reserved`.
constexpr const char* ReservedSuffix = " (volume)";
}

/// Field-data entries written by the generator.
namespace fields
{
constexpr const char* CameraModel = "CameraModel"; ///< string, CameraModelNames
constexpr const char* CameraPosition = "CameraPosition";     ///< 3 doubles
constexpr const char* CameraFocalPoint = "CameraFocalPoint"; ///< 3 doubles
constexpr const char* CameraViewUp = "CameraViewUp"; ///< 3 doubles, the orthogonalised up used
constexpr const char* CameraViewAngle = "CameraViewAngle";         ///< degrees, vertical
constexpr const char* CameraParallelScale = "CameraParallelScale"; ///< half image height
constexpr const char* DistortionStrength = "DistortionStrength";   ///< k
constexpr const char* DistortionNearDepth = "DistortionNearDepth"; ///< z0
constexpr const char* IntervalEdges = "IntervalEdges";             ///< L + 1 doubles
constexpr const char* IsoValues = "IsoValues";                     ///< one per Depth layer
constexpr const char* ScalarRange = "ScalarRange";                 ///< 2 doubles, finite
constexpr const char* ScalarArrayName = "ScalarArrayName"; ///< string, the array in volume units
constexpr const char* ScalarOpacityUnitDistance = "ScalarOpacityUnitDistance";
constexpr const char* SampleDistance = "SampleDistance";
constexpr const char* VolumeBounds = "VolumeBounds";       ///< 6 doubles
constexpr const char* NonFiniteVoxels = "NonFiniteVoxels"; ///< 1 double (a count)
/// string, one of AttenuationBinningNames; written with Attenuation (absent in proxies made
/// before it existed, whose attenuation was binned per sample).
constexpr const char* AttenuationBinning = "AttenuationBinning";
constexpr const char* GenerationOpacityTable = "GenerationOpacityTable"; ///< float, 256 values
constexpr const char* GenerationColorTable = "GenerationColorTable"; ///< float, 256 x 3
constexpr const char* GenerationTableRange = "GenerationTableRange"; ///< 2 doubles
/// Depth segments (written only when DepthSegments is not Off; absent means Off).
constexpr const char* DepthSegments = "DepthSegments";     ///< string, DepthSegmentNames
constexpr const char* MaximumSegments = "MaximumSegments"; ///< int, S
/// Distributed runs only (what each rank contributed).
constexpr const char* PieceOwnedExtents = "PieceOwnedExtents";
constexpr const char* PiecePixels = "PiecePixels";
constexpr const char* PieceBytesSent = "PieceBytesSent";
constexpr const char* PieceBytesScattered = "PieceBytesScattered";
constexpr const char* BoundaryCrossings = "BoundaryCrossings";
constexpr const char* ComposedPixelCounts = "ComposedPixelCounts";

/// Camera sets (the generator with CameraSet != Single): field data of the vtkMultiBlockDataSet
/// whose block i ("View <i>") is view i's complete proxy image data set.
constexpr const char* CameraSet = "CameraSet";         ///< string, CameraSetNames
constexpr const char* NumberOfViews = "NumberOfViews"; ///< int, the number of blocks
constexpr const char* Overscan = "Overscan"; ///< double, the frame's widening (CameraSets.h)

/// The colour model (Color Model; Documentation/colour-model.md).
constexpr const char* ColorModel = "ColorModel"; ///< float, K tuples of 4L+3: a_k, c_k, J_k (3xL)
constexpr const char* ColorModelShape = "ColorModelShape";                 ///< int [L, K]
constexpr const char* ColorModelIntervalEdges = "ColorModelIntervalEdges"; ///< L + 1 doubles
constexpr const char* ColorModelTrainingImages = "ColorModelTrainingImages";
constexpr const char* ColorModelTrainingAttenuation = "ColorModelTrainingAttenuation"; ///< 0/1
constexpr const char* ColorModelPropagation = "ColorModelPropagation";
constexpr const char* ColorModelFitSeconds = "ColorModelFitSeconds";
constexpr const char* ColorModelClusterSizes = "ColorModelClusterSizes";
/// int: 0 the paper's model, 1 residual to the interval-colour rebuild (absent in bundles from
/// before it: those models are the paper's). Prediction reads the same packed form for both.
constexpr const char* ColorModelForm = "ColorModelForm";
constexpr const char* ColorModelShrinkage = "ColorModelShrinkage"; ///< double (residual form)
/// double, tuples [K, held-out PSNR dB] of the K validation (only when it ran).
constexpr const char* ColorModelValidation = "ColorModelValidation";

/// The prediction (Predict Colors).
constexpr const char* PredictionClampedFraction = "PredictionClampedFraction";
constexpr const char* PredictionSeconds = "PredictionSeconds";
constexpr const char* PredictionEvaluationsPerPixel = "PredictionEvaluationsPerPixel";
constexpr const char* PredictionUnknownIntervals = "PredictionUnknownIntervals";
constexpr const char* PredictionOpacityTable = "PredictionOpacityTable";
}

/// The names of the DepthSegments values (0 Off, 1 Interval Runs, 2 Equal Opacity), as stored in
/// the `DepthSegments` field data and used in the server-manager XML.
constexpr int DepthSegmentModeCount = 3;
constexpr const char* DepthSegmentNames[DepthSegmentModeCount] = { "Off", "Interval Runs",
  "Equal Opacity" };
/// Largest MaximumSegments the generator accepts.
constexpr int MaximumSegmentsLimit = 64;
/// The values of fields::AttenuationBinning, in the generator's enum order.
constexpr const char* AttenuationBinningNames[] = { "Pre-Integrated", "Per Sample" };

/// Entries of the generating-map tables.
constexpr int GenerationTableSize = 256;
/// Stored when a field is missing (ReadCamera).
constexpr double DefaultViewAngle = 30.0;
}
}

#endif
