/**
 * @class   vtkProxyImageBundleReader
 * @brief   Reads a proxy image bundle (*.pxi.exr) back into the proxy image data set.
 *
 * The output is the data set that vtkProxyImageBundleWriter was given: the same dimensions,
 * point arrays (names, component counts, order, active scalars; as float32) and field data
 * (names, types, values). A Float bundle reads back exactly; a Half bundle within half
 * precision. The reader needs no volume and no other file.
 *
 * Everything is checked before the output is filled: the format version (a bundle from a newer
 * version is refused), the parts listed in `pxi.arrays`, each part's channels against its
 * component count, equal data windows and full-resolution channels, complete chunk tables (a
 * truncated file is refused), every field-data attribute, finite pixel values and the checksums
 * of every part's pixels and attributes (VerifyChecksums). On any failure
 * the reader reports one clear vtkErrorMacro message and its output is empty: it never presents
 * half-filled arrays.
 *
 * A bundle of a camera set (written from the generator's Ring / Sphere multiblock, format
 * version 2) reads back as the same vtkMultiBlockDataSet: the views in order with their names,
 * each with its arrays and field data, and the multiblock's field data; the output type follows
 * the file (RequestDataObject). A set whose views, parts or set attributes disagree is refused
 * with a message naming the view. A single data set still reads as a vtkImageData.
 *
 * The bundle can also be read from memory (SetMemoryBuffer / SetMemoryBufferLength), which the
 * fuzz target uses.
 *
 * @sa vtkProxyImageBundleWriter
 */
#ifndef vtkProxyImageBundleReader_h
#define vtkProxyImageBundleReader_h

#include "vtkImageAlgorithm.h"
#include "vtkProxyImagesIOModule.h" // For export macro

#include <string> // For std::string

class vtkDataObject;
class vtkImageData;

class VTKPROXYIMAGESIO_EXPORT vtkProxyImageBundleReader : public vtkImageAlgorithm
{
public:
  static vtkProxyImageBundleReader* New();
  vtkTypeMacro(vtkProxyImageBundleReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The bundle to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Read from this memory buffer (not copied; it must outlive the reads) instead of FileName.
   * Set it back to nullptr to read files again.
   */
  void SetMemoryBuffer(const void* buffer);
  const void* GetMemoryBuffer() const { return this->MemoryBuffer; }
  void SetMemoryBufferLength(vtkIdType length);
  vtkIdType GetMemoryBufferLength() const { return this->MemoryBufferLength; }
  ///@}

  ///@{
  /**
   * Bundles with more stored values than this (width x height x all components) are refused
   * before anything is allocated. Default 2^30 (4 GiB of float32).
   */
  vtkSetClampMacro(MaximumNumberOfValues, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfValues, vtkIdType);
  ///@}

  ///@{
  /**
   * Verify the checksums the writer stores (pxi.checksum.*, of every part's decoded pixels and
   * of every pxi.* attribute): a damaged bundle is refused with a message naming the part and
   * attribute. Bundles without checksums (written before them) read with a warning. Default on;
   * off only to measure what the verification costs.
   */
  vtkSetMacro(VerifyChecksums, bool);
  vtkGetMacro(VerifyChecksums, bool);
  vtkBooleanMacro(VerifyChecksums, bool);
  ///@}

  /// Whether the last bundle read carried checksums.
  vtkGetMacro(HasChecksums, bool);

  /// The format version of the last bundle read (0 before a successful read).
  vtkGetMacro(FormatVersion, int);

  /**
   * 1 when `fname` is an OpenEXR file (the magic number matches), else 0. Whether it is a valid
   * proxy bundle is checked, with a clear message, when it is read.
   */
  virtual int CanReadFile(const char* fname);

protected:
  vtkProxyImageBundleReader();
  ~vtkProxyImageBundleReader() override;

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// vtkDataObject: the type is made in ProcessRequest's REQUEST_DATA_OBJECT (the executive
  /// would replace another type).
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  const void* MemoryBuffer = nullptr;
  vtkIdType MemoryBufferLength = 0;
  vtkIdType MaximumNumberOfValues = vtkIdType(1) << 30;
  int FormatVersion = 0;
  bool VerifyChecksums = true;
  bool HasChecksums = false;

private:
  vtkProxyImageBundleReader(const vtkProxyImageBundleReader&) = delete;
  void operator=(const vtkProxyImageBundleReader&) = delete;

  /// Reads the headers (headerOnly) or the whole bundle into `out`; false with `error` set;
  /// `warning` is set for a bundle without checksums.
  bool Read(bool headerOnly, vtkDataObject* out, std::string& error, std::string& warning);
  /// Whether the bundle holds a camera set (then the output is a vtkMultiBlockDataSet).
  bool IsCameraSet();
};

#endif
