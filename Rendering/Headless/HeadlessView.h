/**
 * The view a headless frame is drawn from, set up exactly as a ParaView 5.11 render view would
 * have it: a vtkCamera started at the generating camera and moved with Azimuth / Elevation /
 * OrthogonalizeViewUp / Zoom, the clipping range of vtkRenderer::ResetCameraClippingRange over
 * the volume's bounds, and the render view's lights (its vtkLightKit with ParaView's defaults,
 * or a headlight). No render window is made: vtkCamera, vtkRenderer and vtkLightKit need none
 * for this.
 */
#ifndef ProxyImages_HeadlessView_h
#define ProxyImages_HeadlessView_h

#include "FrameInputs.h"
#include "ProxySet.h"

#include <string>

namespace proxyimages
{
namespace headless
{
/// The camera the command line asks for: explicit values replace the generating camera's, then
/// the camera turns by Azimuth (about the view up through the focal point) and Elevation, and
/// zooms by Zoom (view angle or parallel scale divided by it).
struct CameraRequest
{
  bool HasPosition = false, HasFocalPoint = false, HasViewUp = false, HasViewAngle = false,
       HasParallelScale = false;
  double Position[3] = { 0, 0, 1 }, FocalPoint[3] = { 0, 0, 0 }, ViewUp[3] = { 0, 1, 0 };
  double ViewAngle = 30.0, ParallelScale = 1.0;
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
};

enum class LightsMode
{
  LightKit, ///< ParaView's render view default (UseLight = 1): key, fill, back and head lights
  Headlight ///< one light along the view direction towards the eye, intensity 1
};

/// Fills view.Camera (width x height pixels), view.Near / view.Far and view.Lights for the
/// request turned by a further `extraAzimuth` degrees (orbit and bench steps). The viewport is
/// the whole target; TargetFramebuffer is left as it is.
void MakeFrameView(const render::ProxySet& set, const CameraRequest& request, double extraAzimuth,
  int width, int height, LightsMode lights, render::FrameView& view);

/// The bounds the clipping range is reset to: VolumeBounds, else the boxes of the stored hits.
void ClippingBounds(const render::ProxySet& set, double bounds[6]);
} // namespace headless
} // namespace proxyimages

#endif
