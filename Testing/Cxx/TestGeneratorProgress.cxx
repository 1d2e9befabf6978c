// Long work reports progress: the generator's ProgressEvent values rise monotonically from near 0
// to 1 over many steps, and the output is complete. An abort requested from a progress observer
// stops the work and leaves an empty output with a warning, not a half-filled one.
// A camera set (Ring of 4) reports progress across the whole set: monotonic, at least 20 steps
// per view, and each view's share is a quarter (the value after view v's trace is about
// 0.1 + 0.9 (v + 1) / 4); an abort half way (view 2 of 5) leaves an empty multiblock (no
// partial set).
#include "TestHelpers.h"
#include "VtkTestHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkProxyAnalyticVolume.h"
#include "vtkProxyImageGenerator.h"

#include <vector>

namespace
{
struct ProgressLog
{
  std::vector<double> Values;
  bool AbortAtHalf = false;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* log = static_cast<ProgressLog*>(clientData);
  const double p = *static_cast<double*>(callData);
  log->Values.push_back(p);
  if (log->AbortAtHalf && p >= 0.5)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}
}

int main()
{
  vtkNew<vtkProxyAnalyticVolume> volume;
  volume->SetDimensions(40, 40, 40);

  vtkNew<vtkProxyImageGenerator> gen;
  gen->SetInputConnection(volume->GetOutputPort());
  gen->SetImageSize(80, 80);
  gen->SetNumberOfIsoValues(1);
  gen->SetIsoValue(0, 0.5);

  ProgressLog log;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnProgress);
  cb->SetClientData(&log);
  gen->AddObserver(vtkCommand::ProgressEvent, cb);
  gen->Update();

  std::cout << "progress events: " << log.Values.size() << std::endl;
  CHECK(log.Values.size() >= 20);
  bool monotonic = true;
  for (std::size_t i = 1; i < log.Values.size(); ++i)
  {
    monotonic = monotonic && log.Values[i] >= log.Values[i - 1];
  }
  CHECK(monotonic);
  CHECK(!log.Values.empty() && log.Values.back() == 1.0);
  CHECK(gen->GetOutput()->GetPointData()->GetArray("Reference") != nullptr);
  CHECK(gen->GetNumberOfSamples() > 0);

  // Abort half way: the output must be empty (no half-filled arrays presented as valid).
  testing::MessageObserver* messages = testing::MessageObserver::New();
  messages->Watch(gen);
  log.Values.clear();
  log.AbortAtHalf = true;
  gen->SetImageSize(81, 80); // force a re-execution
  gen->Update();
  CHECK(messages->Warnings >= 1);
  CHECK(gen->GetOutput()->GetPointData()->GetNumberOfArrays() == 0);
  // The traversal stopped right after the abort: no progress reported between the chunk that
  // crossed one half and the executive's closing 1.0.
  int lateSteps = 0;
  for (double p : log.Values)
  {
    lateSteps += (p > 0.5 && p < 1.0) ? 1 : 0;
  }
  CHECK(lateSteps <= 1);
  messages->Delete();

  // The next update after an abort works again.
  log.AbortAtHalf = false;
  gen->SetAbortExecute(0);
  gen->SetImageSize(82, 80);
  gen->Update();
  CHECK(gen->GetOutput()->GetPointData()->GetArray("Reference") != nullptr);

  // A camera set: progress across the views.
  gen->SetCameraSet(vtkProxyImageGenerator::RING);
  gen->SetNumberOfViews(4);
  log.Values.clear();
  gen->Update();
  auto* set = vtkMultiBlockDataSet::SafeDownCast(gen->GetOutputDataObject(0));
  CHECK(set && set->GetNumberOfBlocks() == 4);
  std::cout << "set progress events: " << log.Values.size() << std::endl;
  CHECK(log.Values.size() >= 4 * 20);
  monotonic = true;
  int inFirstQuarter = 0;
  for (std::size_t i = 0; i < log.Values.size(); ++i)
  {
    monotonic = monotonic && (i == 0 || log.Values[i] >= log.Values[i - 1]);
    inFirstQuarter += (log.Values[i] > 0.1 && log.Values[i] <= 0.1 + 0.9 / 4 + 1e-12) ? 1 : 0;
  }
  CHECK(monotonic);
  // View 0's trace covers (0.1, 0.325]: a quarter of the events, not all of them.
  CHECK(inFirstQuarter >= 20 && inFirstQuarter <= static_cast<int>(log.Values.size()) / 2);
  CHECK(!log.Values.empty() && log.Values.back() == 1.0);
  // Abort half way, during view 2 of 5: an empty multiblock and a warning.
  testing::MessageObserver* setMessages = testing::MessageObserver::New();
  setMessages->Watch(gen);
  log.Values.clear();
  log.AbortAtHalf = true;
  gen->SetNumberOfViews(5); // force a re-execution; view 2 of 5 spans 0.46 .. 0.64
  gen->Update();
  set = vtkMultiBlockDataSet::SafeDownCast(gen->GetOutputDataObject(0));
  CHECK(setMessages->Warnings >= 1);
  CHECK(set && set->GetNumberOfBlocks() == 0);
  lateSteps = 0;
  for (double p : log.Values)
  {
    lateSteps += (p > 0.5 && p < 1.0) ? 1 : 0;
  }
  CHECK(lateSteps <= 1);
  setMessages->Delete();
  return testing::Finish("TestGeneratorProgress");
}
