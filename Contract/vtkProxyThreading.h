/**
 * @class   vtkProxyThreading
 * @brief   The vtkSMPTools backend that ProxyImages' threaded loops run on.
 *
 * Debian's ParaView 5.11 builds VTK with Sequential as the default vtkSMPTools backend (STDThread
 * is built too), so vtkSMPTools::For would use one core. Unless the user chose a backend with
 * VTK_SMP_BACKEND_IN_USE, or the default is already parallel, ProxyImages runs its loops on
 * STDThread inside vtkSMPTools::LocalScope, which leaves ParaView's global setting untouched.
 */
#ifndef vtkProxyThreading_h
#define vtkProxyThreading_h

#include "vtkObject.h"
#include "vtkProxyImagesContractModule.h" // for export macro

class VTKPROXYIMAGESCONTRACT_EXPORT vtkProxyThreading : public vtkObject
{
public:
  static vtkProxyThreading* New();
  vtkTypeMacro(vtkProxyThreading, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Name of the backend for vtkSMPTools::Config: "STDThread" when the default is Sequential and
  /// the user chose none, otherwise the current backend.
  static const char* GetParallelBackend();

protected:
  vtkProxyThreading() = default;
  ~vtkProxyThreading() override = default;

private:
  vtkProxyThreading(const vtkProxyThreading&) = delete;
  void operator=(const vtkProxyThreading&) = delete;
};

#endif
