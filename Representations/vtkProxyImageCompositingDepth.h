/**
 * @class vtkProxyImageCompositingDepth
 * @brief Gives the proxies' pixels a depth where ParaView composites server ranks by depth.
 *
 * The pass library's composite draws colour only (no depth test, no depth writes), which is
 * right within one render window. With several render-server ranks ParaView 5.11 composites the
 * ranks' frames with IceT in Z-buffer mode (vtkIceTCompositePass::SetupContext: not ordered
 * compositing -> ICET_IMAGE_DEPTH_FLOAT, ICET_COMPOSITE_MODE_Z_BUFFER), reading back colour and
 * depth (vtkIceTCompositePass::Draw, glReadPixels of GL_DEPTH_COMPONENT), and IceT keeps only
 * pixels whose depth is below 1 (compress_func_body.h: CT_ACTIVE() is `_depth[0] < 1.0` in
 * Z-buffer mode): a frame whose depth stays cleared to 1 is all background, so the proxies
 * vanished from every server-rendered view (0 pixels lit).
 *
 * Write() copies the renderer's tile of the bound framebuffer and, where its alpha is not 0 (the
 * proxies drew), writes one depth (colour untouched). Only where Needed(): the renderer is
 * driven by a vtkIceTCompositePass (a builtin session and a single server rank have none, and
 * cost nothing).
 */
#ifndef vtkProxyImageCompositingDepth_h
#define vtkProxyImageCompositingDepth_h

#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <memory>

class vtkOpenGLQuadHelper;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class vtkProxyImageCompositingDepth : public vtkObject
{
public:
  static vtkProxyImageCompositingDepth* New();
  vtkTypeMacro(vtkProxyImageCompositingDepth, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when `ren` is composited across ranks by IceT (its pass chain holds a
  /// vtkIceTCompositePass).
  static bool Needed(vtkRenderer* ren);

  /// The window depth (0..1, below 1) of the nearest corner of `bounds` seen by `ren`'s
  /// camera; 0 where a corner is at or behind the eye. Uninitialized bounds give 0.
  static double NearestDepth(vtkRenderer* ren, const double bounds[6]);

  /// Writes `depth` into the bound draw framebuffer's depth buffer wherever the colour in
  /// `ren`'s tile has alpha > 0; false (with an error) when its shader cannot be built.
  bool Write(vtkRenderer* ren, double depth);

  void ReleaseGraphicsResources(vtkWindow* win);

  /// Frames whose depth was written (tests).
  vtkGetMacro(Writes, int);

protected:
  vtkProxyImageCompositingDepth();
  ~vtkProxyImageCompositingDepth() override;

private:
  vtkProxyImageCompositingDepth(const vtkProxyImageCompositingDepth&) = delete;
  void operator=(const vtkProxyImageCompositingDepth&) = delete;

  vtkSmartPointer<vtkTextureObject> Color;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  int Writes = 0;
};

#endif
