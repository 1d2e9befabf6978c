#include "vtkProxyImageCompositingDepth.h"

#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPass.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

vtkStandardNewMacro(vtkProxyImageCompositingDepth);

namespace
{
// Discards the pixels the proxies left empty (alpha 0: the frame is cleared to (0,0,0,0) before
// IceT's draw) and gives the others one depth; colour writes are masked off by Write().
const char* const DepthFS = R"(//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D colorTexture;
uniform float depth;
//VTK::Output::Dec
void main()
{
  if (texture(colorTexture, texCoord).a <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = vec4(0.0);
  gl_FragDepth = depth;
}
)";
}

vtkProxyImageCompositingDepth::vtkProxyImageCompositingDepth() = default;

vtkProxyImageCompositingDepth::~vtkProxyImageCompositingDepth() = default;

bool vtkProxyImageCompositingDepth::Needed(vtkRenderer* ren)
{
  // vtkIceTSynchronizedRenderers sets the renderer's pass to a vtkCameraPass whose delegate is
  // its vtkIceTCompositePass (ParaView 5.11, vtkIceTSynchronizedRenderers.cxx); by name, so that
  // the plugin does not depend on ParaView's IceT module.
  vtkRenderPass* pass = ren ? ren->GetPass() : nullptr;
  for (int hops = 0; pass && hops < 8; ++hops)
  {
    if (pass->IsA("vtkIceTCompositePass"))
    {
      return true;
    }
    auto* camera = vtkCameraPass::SafeDownCast(pass);
    pass = camera ? camera->GetDelegatePass() : nullptr;
  }
  return false;
}

double vtkProxyImageCompositingDepth::NearestDepth(vtkRenderer* ren, const double bounds[6])
{
  if (!vtkMath::AreBoundsInitialized(bounds))
  {
    return 0.0;
  }
  vtkMatrix4x4* m =
    ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  double nearest = 1.0;
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { bounds[c & 1], bounds[2 + ((c >> 1) & 1)], bounds[4 + ((c >> 2) & 1)],
      1.0 };
    double q[4];
    m->MultiplyPoint(p, q);
    if (!(q[3] > 0.0))
    {
      return 0.0;
    }
    nearest = std::min(nearest, 0.5 * (q[2] / q[3]) + 0.5);
  }
  // Below 1 (IceT's background) and not below the near plane.
  return std::max(0.0, std::min(nearest, 1.0 - 1.0 / 65536.0));
}

bool vtkProxyImageCompositingDepth::Write(vtkRenderer* ren, double depth)
{
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    return false;
  }
  int w, h, x, y;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (w < 1 || h < 1)
  {
    return false;
  }
  vtkOpenGLState* ostate = renWin->GetState();
  if (!this->Color)
  {
    this->Color = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Color->SetContext(renWin);
  if (this->Color->GetWidth() != static_cast<unsigned int>(w) ||
    this->Color->GetHeight() != static_cast<unsigned int>(h))
  {
    this->Color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
  }
  // The tile as drawn: read from the framebuffer the frame draws into.
  GLint drawFb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFb);
  ostate->PushReadFramebufferBinding();
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(drawFb));
  this->Color->CopyFromFrameBuffer(x, y, 0, 0, w, h);
  ostate->PopReadFramebufferBinding();

  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(renWin, nullptr, DepthFS, ""));
  }
  // The pass library binds its programs itself: forget VTK's idea of the bound one.
  renWin->GetShaderCache()->ReleaseCurrentShader();
  if (!this->Quad->Program || !renWin->GetShaderCache()->ReadyShaderProgram(this->Quad->Program))
  {
    vtkErrorMacro("the compositing depth shader did not build: server ranks composited by depth "
                  "will not show the proxies.");
    return false;
  }
  vtkOpenGLState::ScopedglViewport viewport(ostate);
  vtkOpenGLState::ScopedglScissor scissor(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMask(ostate);
  vtkOpenGLState::ScopedglColorMask colorMask(ostate);
  ostate->vtkglViewport(x, y, w, h);
  ostate->vtkglScissor(x, y, w, h);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  this->Color->Activate();
  this->Quad->Program->SetUniformi("colorTexture", this->Color->GetTextureUnit());
  this->Quad->Program->SetUniformf("depth", static_cast<float>(depth));
  this->Quad->Render();
  this->Color->Deactivate();
  renWin->GetShaderCache()->ReleaseCurrentShader();
  ++this->Writes;
  return true;
}

void vtkProxyImageCompositingDepth::ReleaseGraphicsResources(vtkWindow* win)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(win);
    this->Quad.reset();
  }
  if (this->Color)
  {
    this->Color->ReleaseGraphicsResources(win);
  }
}

void vtkProxyImageCompositingDepth::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Writes: " << this->Writes << "\n";
}
