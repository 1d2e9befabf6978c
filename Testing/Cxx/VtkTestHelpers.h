/**
 * @brief   VTK-side test helpers: analytic volumes and an observer that records errors and
 *          warnings raised through vtkErrorMacro / vtkWarningMacro.
 */
#ifndef VtkTestHelpers_h
#define VtkTestHelpers_h

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>

namespace testing
{
/// Records ErrorEvent and WarningEvent messages of the objects it observes.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->LastError = text;
    }
    else if (event == vtkCommand::WarningEvent)
    {
      ++this->Warnings;
      this->LastWarning = text;
    }
  }
  void Watch(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Clear()
  {
    this->Errors = this->Warnings = 0;
    this->LastError.clear();
    this->LastWarning.clear();
  }
  int Errors = 0;
  int Warnings = 0;
  std::string LastError, LastWarning;
};

/// A float volume of dims points whose value at world point (x, y, z) is f(x, y, z).
inline vtkSmartPointer<vtkImageData> MakeVolume(const int dims[3], const double spacing[3],
  const double origin[3], const std::function<double(double, double, double)>& f,
  const char* name = "Scalars")
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(dims[0], dims[1], dims[2]);
  img->SetSpacing(spacing[0], spacing[1], spacing[2]);
  img->SetOrigin(origin[0], origin[1], origin[2]);
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        a->SetValue(id++, static_cast<float>(f(origin[0] + i * spacing[0],
                            origin[1] + j * spacing[1], origin[2] + k * spacing[2])));
      }
    }
  }
  img->GetPointData()->SetScalars(a);
  return img;
}
}

#endif
