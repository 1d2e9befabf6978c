/**
 * The pass library's FrameView from VTK's camera and lights, for both clients: the ParaView
 * mapper (the view's vtkRenderer) and the headless renderer (its own vtkCamera and vtkLightKit),
 * so both hand the passes the same camera, clipping range and lights.
 */
#ifndef ProxyImages_VtkFrameView_h
#define ProxyImages_VtkFrameView_h

#include "FrameInputs.h"

class vtkCamera;
class vtkRenderer;

namespace proxyimages
{
namespace render
{
/// The view camera (model, position, focal point, view up, view angle, parallel scale) at
/// `width` x `height` pixels and its clipping range.
void CameraFromVTK(vtkCamera* camera, int width, int height, FrameView& view);

/// The renderer's lights that are on (at most 8), each as the world direction from its
/// transformed focal point to its transformed position and its intensity times the mean of its
/// diffuse colour (the light kit's camera lights and the headlight alike).
void LightsFromVTK(vtkRenderer* renderer, std::vector<Light>& lights);
} // namespace render
} // namespace proxyimages

#endif
