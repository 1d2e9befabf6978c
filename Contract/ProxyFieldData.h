/**
 * @brief   The one reader and writer of a proxy data set's field data (VTK in, plain structs
 *          out): the camera, the generator's records (interval edges, isovalues, scalar range
 *          and array name, volume bounds, sampling), the generating maps, the colour model and
 *          access to the Attenuation point array. The names are ProxyContract.h's.
 *
 * Readers return false with a message in `error` when an entry is missing or malformed; they
 * leave their output unspecified then. Writers replace an existing entry of the same name and
 * append new ones at the end, so writing the generator's records in WriteGeneratorFields' order
 * gives the field-data order of the generator (and so of bundles).
 *
 * Used by the generator (WriteGeneratorFields), ProxyImages::Model, the proxy-set import of both
 * renderers (Rendering/ProxySetImport), the representation and the C++ tests.
 */
#ifndef ProxyFieldData_h
#define ProxyFieldData_h

#include "ProxyCamera.h" // CameraSpec (Filters/Core)
#include "ProxyContract.h"

#include <string>
#include <utility>
#include <vector>

class vtkFieldData;
class vtkImageData;

namespace proxyimages
{
class ColorModel;

namespace fielddata
{
//--------------------------------------------------------------------------------------------
// Camera

/// The camera the proxies were made with (CameraModel, CameraPosition, CameraFocalPoint,
/// CameraViewUp, CameraViewAngle, CameraParallelScale, DistortionStrength, DistortionNearDepth)
/// and the image size; false with `error` when the camera arrays are missing. Missing scalars
/// take their defaults (30 degrees, scale 1, k = 0, z0 = 1), an unknown model name Perspective.
bool ReadCamera(vtkImageData* proxies, CameraSpec& spec, std::string& error);

/// Writes the eight camera entries (not the image size). `spec.ViewUp` is written as given:
/// pass the orthogonalised up that the rays used (ProxyCamera::Up()).
void WriteCamera(vtkFieldData* fd, const CameraSpec& spec);

//--------------------------------------------------------------------------------------------
// The generator's records

/// IntervalEdges (L + 1 >= 2 values).
bool ReadIntervalEdges(vtkFieldData* fd, std::vector<double>& edges, std::string& error);
void WriteIntervalEdges(vtkFieldData* fd, const std::vector<double>& edges);

/// IsoValues (one per Depth component; may be empty).
bool ReadIsoValues(vtkFieldData* fd, std::vector<double>& values, std::string& error);
void WriteIsoValues(vtkFieldData* fd, const std::vector<double>& values);

/// ScalarRange (2 finite values, low <= high).
bool ReadScalarRange(vtkFieldData* fd, double range[2], std::string& error);
void WriteScalarRange(vtkFieldData* fd, const double range[2]);

/// ScalarArrayName (a string array with one non-empty value).
bool ReadScalarArrayName(vtkFieldData* fd, std::string& name, std::string& error);
void WriteScalarArrayName(vtkFieldData* fd, const std::string& name);

/// VolumeBounds (xmin, xmax, ymin, ymax, zmin, zmax).
bool ReadVolumeBounds(vtkFieldData* fd, double bounds[6], std::string& error);
void WriteVolumeBounds(vtkFieldData* fd, const double bounds[6]);

/// A one-value numeric entry (ScalarOpacityUnitDistance, SampleDistance, NonFiniteVoxels, ...).
bool ReadScalar(vtkFieldData* fd, const char* name, double& value, std::string& error);
void WriteScalar(vtkFieldData* fd, const char* name, double value);

/// A numeric entry of any length, as doubles (the generator's MakeField: 1 component).
bool ReadDoubles(vtkFieldData* fd, const char* name, std::vector<double>& values, std::string& error);
void WriteDoubles(vtkFieldData* fd, const char* name, const double* values, int n);

/// DepthSegments (a string of contract::DepthSegmentNames) and MaximumSegments (int >= 1):
/// `mode` 0 (Off) and `maximum` 0 when DepthSegments is absent (proxies without segments);
/// false with `error` when it is present but unknown, or MaximumSegments is missing or invalid.
bool ReadDepthSegments(vtkFieldData* fd, int& mode, int& maximum, std::string& error);
/// Writes both entries (`mode` 1 or 2; nothing for 0, Off).
void WriteDepthSegments(vtkFieldData* fd, int mode, int maximum);

/// The segment arrays of a proxy data set, checked against its field data: `mode` and
/// `maximum` as ReadDepthSegments; when on, SegmentColor (4S), SegmentDepth (2S) and
/// SegmentCount (1) must be float arrays with one tuple per pixel (null pointers when Off).
/// False with `error` naming what is wrong (for readers of segments: the merged synthesis).
bool ReadSegmentArrays(vtkImageData* proxies, int& mode, int& maximum, const float*& color,
  const float*& depth, const float*& count, std::string& error);

//--------------------------------------------------------------------------------------------
// The generating maps

/// The generating opacity table (256 values), the colour table (256 x 3 RGB, empty when the
/// proxies have none), their range and the interval edges.
struct GenerationMaps
{
  std::vector<float> Opacity;
  std::vector<float> Color;
  double Range[2] = { 0.0, 1.0 };
  std::vector<double> Edges;
};

/// Reads GenerationOpacityTable, GenerationTableRange and IntervalEdges (required) and
/// GenerationColorTable (optional); false with `error`.
bool ReadGenerationMaps(vtkFieldData* fd, GenerationMaps& maps, std::string& error);

/// Writes GenerationOpacityTable, GenerationColorTable (when `maps.Color` is not empty) and
/// GenerationTableRange; not the edges (WriteIntervalEdges, which comes earlier in the order).
void WriteGenerationMaps(vtkFieldData* fd, const GenerationMaps& maps);

//--------------------------------------------------------------------------------------------
// Everything the generator records, in one struct

struct GeneratorFields
{
  CameraSpec Camera; ///< ViewUp: the orthogonalised up; Width/Height: the image size (read)
  std::vector<double> IntervalEdges;
  std::vector<double> IsoValues;
  double ScalarRange[2] = { 0.0, 1.0 };
  std::string ScalarArrayName; ///< empty: not written (no array in volume units)
  double ScalarOpacityUnitDistance = 1.0;
  double SampleDistance = 1.0;
  double VolumeBounds[6] = { 0, 0, 0, 0, 0, 0 };
  double NonFiniteVoxels = 0.0;
  GenerationMaps Maps; ///< Maps.Edges is not written (IntervalEdges is)
  /// AttenuationBinning; empty: not written (no Attenuation, or proxies made before it).
  std::string AttenuationBinning;
};

/// Reads every entry the generator writes (ScalarArrayName is optional); false with `error`.
bool ReadGeneratorFields(vtkImageData* proxies, GeneratorFields& fields, std::string& error);

/// Writes them in the generator's order: the camera, IntervalEdges, IsoValues, ScalarRange,
/// ScalarArrayName, ScalarOpacityUnitDistance, SampleDistance, VolumeBounds, NonFiniteVoxels,
/// GenerationOpacityTable, GenerationColorTable, GenerationTableRange, AttenuationBinning.
void WriteGeneratorFields(vtkFieldData* fd, const GeneratorFields& fields);

//--------------------------------------------------------------------------------------------
// Camera sets (the field data of a set's vtkMultiBlockDataSet)

struct CameraSetFields
{
  std::string CameraSet = "Single"; ///< CameraSetNames
  int NumberOfViews = 1;
  double Overscan = 0.0;
};

/// Reads CameraSet, NumberOfViews and Overscan; false with `error` when one is missing, the set
/// name is unknown, NumberOfViews < 1 or Overscan is not finite and >= 0.
bool ReadCameraSetFields(vtkFieldData* fd, CameraSetFields& fields, std::string& error);
/// Writes them in that order.
void WriteCameraSetFields(vtkFieldData* fd, const CameraSetFields& fields);

//--------------------------------------------------------------------------------------------
// Point arrays and comparisons

/// Reads the float array `Attenuation` (L = edges - 1 components) of `image`; null with `error`.
const float* Attenuation(vtkImageData* image, int L, std::string& error);

/// Checks that two proxy data sets share image size, camera and interval edges.
bool SameViewAndIntervals(vtkImageData* a, vtkImageData* b, std::string& error);

//--------------------------------------------------------------------------------------------
// The colour model

/// Reads the model (and its interval edges); false with `error` when missing or inconsistent.
bool ReadModel(vtkFieldData* fd, ColorModel& model, std::vector<double>& edges, std::string& error);

/// Adds the model arrays to `fd` (replacing existing ones).
void WriteModel(vtkFieldData* fd, const ColorModel& model, const std::vector<double>& edges,
  int trainingImages, int trainingAttenuation, int propagation, double fitSeconds,
  const std::vector<long long>& clusterSizes);

/// Adds ColorModelForm, ColorModelShrinkage and (when `validation` is not empty: pairs K,
/// held-out PSNR) ColorModelValidation, replacing existing ones.
void WriteModelForm(vtkFieldData* fd, int form, double shrinkage,
  const std::vector<std::pair<int, double>>& validation);
}
}

#endif
