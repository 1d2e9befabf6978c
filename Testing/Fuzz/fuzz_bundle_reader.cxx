// libFuzzer target for vtkProxyImageBundleReader: every input is read from memory. The reader
// must refuse bad input with an error and an empty output, never crash, hang or leak. Built and
// run only by scripts/fuzz-reader.sh (clang, -fsanitize=fuzzer,address,undefined), not by ctest.
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkProxyImageBundleReader.h"

#include <ImfHeader.h>

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff(); // errors are expected; keep the log readable
  // OpenEXR sizes its chunk tables from the header before the reader sees it: bound them like
  // the reader's own limit so that the fuzzer explores our checks rather than huge allocations.
  Imf::Header::setMaxImageSize(16384, 16384);
  Imf::Header::setMaxTileSize(16384, 16384);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkNew<vtkProxyImageBundleReader> reader;
  reader->SetMemoryBuffer(data);
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(size));
  reader->SetMaximumNumberOfValues(vtkIdType(1) << 24); // 64 MiB of floats at most
  const bool ok = reader->GetExecutive()->Update() != 0;
  vtkImageData* out = reader->GetOutput();
  if (!ok && (out->GetNumberOfPoints() != 0 || out->GetPointData()->GetNumberOfArrays() != 0))
  {
    std::abort(); // a failed read presented data
  }
  return 0;
}
