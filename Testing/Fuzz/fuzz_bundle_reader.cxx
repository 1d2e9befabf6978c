// libFuzzer target for vtkProxyImageBundleReader: every input is read from memory, with the
// reader's DEFAULT limits (MaximumNumberOfValues 2^30, OpenEXR's own header limits untouched), so
// that what the fuzzer finds is what a user opening a hostile file would hit. The reader must
// refuse bad input with an error message and an empty output, never crash, hang or leak.
// Built and run by scripts/fuzz-reader.sh (clang, -fsanitize=fuzzer,address,undefined), not by
// ctest; see Documentation/reliability.md.
//
// Checks beyond the sanitizers (each a std::abort(), which libFuzzer records as a crash):
//   - a failed read (Update() == 0) or an empty output must come with an ErrorEvent from the
//     reader (the documented "one clear vtkErrorMacro message");
//   - a failed read must not present data (points or point arrays).
// Inputs of odd length are read with VerifyChecksums off: the attribute checksums reject almost
// every mutated header before the pixels are decoded, so without this half the fuzzer would
// rarely get past them. Even-length inputs exercise the default (verified) path.
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkProxyImageBundleReader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace
{
/// Swallows every message that no observer took (the executive's "returned failure" lines):
/// errors are expected by the thousand and would only slow the fuzzer down.
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
};
vtkStandardNewMacro(QuietOutputWindow);

struct Messages
{
  int Errors = 0;
  int Warnings = 0;
};

void Count(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* m = static_cast<Messages*>(clientData);
  const char* text = static_cast<const char*>(callData);
  const bool empty = !text || !*text;
  if (event == vtkCommand::ErrorEvent)
  {
    m->Errors += empty ? 0 : 1;
  }
  else
  {
    m->Warnings += empty ? 0 : 1;
  }
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // Messages must stay on (vtkErrorMacro does nothing, not even the ErrorEvent, when global
  // warning display is off); the quiet window drops the ones no observer handles.
  vtkObject::GlobalWarningDisplayOn();
  vtkNew<QuietOutputWindow> quiet;
  vtkOutputWindow::SetInstance(quiet);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK 9.2 also logs every error

  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  Messages messages;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(Count);
  observer->SetClientData(&messages);

  vtkNew<vtkProxyImageBundleReader> reader; // default limits: nothing is tightened here
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->AddObserver(vtkCommand::WarningEvent, observer);
  reader->SetMemoryBuffer(data);
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(size));
  reader->SetVerifyChecksums(size % 2 == 0);
  const bool ok = reader->GetExecutive()->Update() != 0;
  // A camera-set bundle reads as a vtkMultiBlockDataSet: empty when no view presents data.
  auto presents = [](vtkDataObject* d) {
    auto* image = vtkImageData::SafeDownCast(d);
    return image && image->GetNumberOfPoints() > 0 && image->GetPointData()->GetNumberOfArrays() > 0;
  };
  vtkDataObject* result = reader->GetOutputDataObject(0);
  bool empty = !presents(result);
  if (auto* set = vtkMultiBlockDataSet::SafeDownCast(result))
  {
    for (unsigned int v = 0; v < set->GetNumberOfBlocks(); ++v)
    {
      empty = empty && !presents(set->GetBlock(v));
    }
  }
  if (!ok && !empty)
  {
    std::fprintf(stderr, "fuzz_bundle_reader: a failed read presented data\n");
    std::abort();
  }
  if ((!ok || empty) && messages.Errors == 0)
  {
    std::fprintf(stderr, "fuzz_bundle_reader: %s without an error message\n",
      ok ? "an empty output" : "a failed read");
    std::abort();
  }
  return 0;
}
