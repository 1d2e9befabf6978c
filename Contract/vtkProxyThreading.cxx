#include "vtkProxyThreading.h"

#include "vtkObjectFactory.h"
#include "vtkSMP.h" // for VTK_SMP_ENABLE_STDTHREAD
#include "vtkSMPTools.h"

#include <cstdlib>
#include <cstring>

vtkStandardNewMacro(vtkProxyThreading);

const char* vtkProxyThreading::GetParallelBackend()
{
  const char* current = vtkSMPTools::GetBackend();
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
#if VTK_SMP_ENABLE_STDTHREAD
  if (current && std::strcmp(current, "Sequential") == 0 && !(chosen && *chosen))
  {
    return "STDThread";
  }
#endif
  (void)chosen;
  return current ? current : "Sequential";
}

void vtkProxyThreading::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ParallelBackend: " << vtkProxyThreading::GetParallelBackend() << "\n";
}
