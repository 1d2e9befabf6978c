/**
 * @class   vtkProxyImageBundleWriter
 * @brief   Writes a proxy image data set as a proxy image bundle (*.pxi.exr, multi-part OpenEXR).
 *
 * Each point-data array becomes one part of the EXR file (Depth -> `depth` with channels
 * `depth.00`.., Distortion -> `distortion`, Attenuation -> `attenuation.00`..`attenuation.<L-1>`,
 * Opacity -> `opacity.A`, Reference -> `reference.R/G/B/A`); every field-data entry becomes a
 * typed header attribute of the first part, with the format version `pxi.version`. The image is
 * stored top row first, as image viewers expect, so the bundle opens upright in any EXR viewer.
 *
 * Precision is Float (exact) or Half. Half channels are scaled by a power of two stored in
 * `pxi.scale` whenever a value would exceed 65504, so nothing overflows and sentinels such as
 * the -1 of a missed ray come back exactly. Compression is None, ZIP, PIZ (lossless) or DWAA
 * (lossy for the colour channels `reference.R/G/B`; the others stay lossless).
 *
 * The input may also be a camera set (a vtkMultiBlockDataSet of proxy image data sets, the
 * generator's Ring / Sphere output): every view's parts are stored in the one file, named
 * `v<i>.<part>`, with the set's field data and block names on the first part (format version 2;
 * see ProxyBundleFormat.h). A single data set is written as before (version 1).
 *
 * Writing is atomic: the bundle goes to a temporary file next to FileName, is checked, and only
 * then renamed over FileName. A failure at any point leaves an existing file untouched.
 *
 * Bad input (no image data, a 3D image, no point arrays, non-numeric arrays, NaN or infinite
 * values, clashing part names) is refused with vtkErrorMacro and nothing is written.
 *
 * @sa vtkProxyImageBundleReader
 */
#ifndef vtkProxyImageBundleWriter_h
#define vtkProxyImageBundleWriter_h

#include "vtkProxyImagesIOModule.h" // For export macro
#include "vtkWriter.h"

class vtkImageData;

class VTKPROXYIMAGESIO_EXPORT vtkProxyImageBundleWriter : public vtkWriter
{
public:
  static vtkProxyImageBundleWriter* New();
  vtkTypeMacro(vtkProxyImageBundleWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PrecisionType
  {
    PRECISION_FLOAT = 0,
    PRECISION_HALF = 1
  };
  enum CompressionType
  {
    COMPRESSION_NONE = 0,
    COMPRESSION_ZIP = 1,
    COMPRESSION_PIZ = 2,
    COMPRESSION_DWAA = 3
  };

  ///@{
  /// The bundle to write (conventionally *.pxi.exr).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// Sample precision of every channel: PRECISION_FLOAT (default, exact) or PRECISION_HALF.
  vtkSetClampMacro(Precision, int, PRECISION_FLOAT, PRECISION_HALF);
  vtkGetMacro(Precision, int);
  void SetPrecisionToFloat() { this->SetPrecision(PRECISION_FLOAT); }
  void SetPrecisionToHalf() { this->SetPrecision(PRECISION_HALF); }
  ///@}

  ///@{
  /// Compression of every part: COMPRESSION_NONE, COMPRESSION_ZIP (default), COMPRESSION_PIZ or
  /// COMPRESSION_DWAA (lossy colour).
  vtkSetClampMacro(Compression, int, COMPRESSION_NONE, COMPRESSION_DWAA);
  vtkGetMacro(Compression, int);
  ///@}

  /// The input when it is a proxy image data set (null for a camera set).
  vtkImageData* GetInput();

protected:
  vtkProxyImageBundleWriter();
  ~vtkProxyImageBundleWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int Precision = PRECISION_FLOAT;
  int Compression = COMPRESSION_ZIP;

private:
  vtkProxyImageBundleWriter(const vtkProxyImageBundleWriter&) = delete;
  void operator=(const vtkProxyImageBundleWriter&) = delete;
};

#endif
