/**
 * The CPU geometry of the pass graph, VTK- and GL-free (unit tested on its own in
 * TestCoreRenderingGeometry): the layer meshes the synthesis pass draws, the radiality of the front
 * layer (the rotation warning), the columns and back face of the volume synthesis shell, and the
 * view boxes the later passes are scissored to.
 */
#ifndef ProxyImages_ProxyGeometry_h
#define ProxyImages_ProxyGeometry_h

#include "ProxyCamera.h"
#include "ProxySet.h"

#include <glm/glm.hpp>

#include <vector>

namespace proxyimages
{
namespace render
{
/// The layer index of the front-most hit over all layers (one mesh of its own).
constexpr int FrontLayer = MaxLayers;

/// One depth layer as a mesh with a vertex per proxy pixel: per pixel its depth `T` (-1: no hit)
/// and world point `Xyz` (eq. 3 undistortion, camera depth, eq. 4 unprojection, in double), and
/// the indices of the triangles kept: two per 2x2 block, (a, a+1, a+w+1) and (a, a+w+1, a+w),
/// each kept when its three pixels hit and their depth range is within `threshold` pixel
/// footprints of the nearest. Lo/Hi: the world box of the kept vertices (empty: Lo > Hi).
struct LayerSurface
{
  std::vector<float> T, Xyz;
  std::vector<unsigned int> Indices;
  glm::dvec3 Lo{ 0.0 }, Hi{ -1.0 };
};
/// `layer` is 0..MaxLayers-1 or FrontLayer. `mergeTolerance` > 0 (an approximation, off by
/// default: FrameSettings::MeshMergeTolerance) draws a cell of 2^m x 2^m blocks (at multiples of
/// 2^m, m = 1..`mergeLevels`, the largest that qualifies, quadtree order) whose triangles are all
/// kept as two triangles over its corners, with the same diagonal, when each of its points lies
/// within `mergeTolerance` pixel footprints (world distance) of those two triangles at its grid
/// position; the points strictly inside the edges of such a cell are moved onto the edge (Xyz,
/// coarser cells first) so that the finer triangles beside it meet the coarse edge there (no
/// T-junction crack). mergeLevels 1 is the 2x2-block merging of earlier versions.
///
/// Volume distortion proxies (their own camera model and a Distortion array): the footprint is
/// the distortion rays' own spacing (they meet k z0 behind the eye), the edge vertices move to
/// close the gaps that dropped triangles and the warp leave in the pinhole image
/// (CloseDistortionGaps), and with `fillJumps` the triangles the silhouette test dropped whose
/// three pixels hit are appended after the kept ones (Indices: kept, then those): between the
/// two sides of a depth jump the pinhole camera sees the same layer (the near side going on,
/// or the far one under it), so drawing them fills the holes through which an inner layer
/// showed (layer synthesis; MNI152 at 256^2, Layers at the own camera: +0.5 to +1 dB, and +2
/// to +5 dB turned by 15 and 30 degrees). Then, also with `fillJumps`, the outline triangles:
/// per 2x2 block with three hits whose missing pixel is an end of the diagonal (both block
/// triangles hold it), the triangle of the three hits over the other diagonal (a, a+1, a+w)
/// or (a+1, a+w+1, a+w), so that the outline has no half-pixel notch at each step of its
/// staircase (MNI152 256^2 at the own camera: +0.13 to +0.23 dB). Only layer synthesis draws
/// these lists; they are not the two-triangles-per-block layout the other users decode.
LayerSurface BuildLayerSurface(const ProxySet& proxies, const ProxyCamera& proxyCamera, int layer,
  double threshold, double mergeTolerance = 0.0, int mergeLevels = 1, bool fillJumps = false);

/// The depth layer whose surface is the front-most one at every pixel (it hits wherever any
/// layer hits, nearer than the layers before it and no farther than those after it, as
/// BuildLayerSurface's FrontLayer picks): then BuildLayerSurface(FrontLayer) is exactly
/// BuildLayerSurface(that layer), same points and triangles, and synthesis draws it once. -1
/// when no layer is (or there is none).
int FrontSourceLayer(const ProxySet& proxies);

/// Radiality of the front depth layer: per pixel with a hit, the angle (degrees) between the
/// surface normal and the proxy ray, 90 at silhouettes (a depth jump steeper than `threshold`
/// footprints, or no neighbour with a hit on an axis). Sorted.
std::vector<double> RadialityAngles(
  const ProxySet& proxies, const ProxyCamera& proxyCamera, double threshold);
/// The fraction of `angles` above 90 - degrees (0 at 0 degrees): the predicted error of a
/// rotation by `degrees`.
double PredictedRotationError(const std::vector<double>& angles, double degrees);

/// The volume synthesis shell's edge: the pixels with a hit whose square the front mesh does not
/// cover (not all eight triangles of its four blocks kept), as columns of four vertices
/// (pinhole pixel x, y, pinhole distance, index k, or -1-k when a corner leaves `bounds`) and
/// two triangles each; Lo/Hi: the shell's world box (front and pushed-back points, widened by
/// a texel at the far end).
struct ShellColumns
{
  std::vector<float> Vertices;
  std::vector<unsigned int> Indices;
  int Count = 0;
  glm::dvec3 Lo{ 0.0 }, Hi{ -1.0 };
};
ShellColumns BuildShellColumns(const ProxyCamera& proxyCamera, const LayerSurface& front, int width,
  int height, double thickness, const double bounds[6]);

/// Every pixel's point pushed back by `thickness` along its proxy (pinhole) ray (pixels
/// without a hit keep their point), 4 floats each (x, y, z, index): the shell's back face, drawn
/// with the front mesh's indices.
std::vector<float> BuildShellBack(
  const ProxyCamera& proxyCamera, const LayerSurface& front, double thickness);

/// How far behind the stored surface a point still meets it: three steps of a march of
/// `steps` steps across the bounds' diagonal.
double ShellThickness(const double bounds[6], int steps);
/// Whether a view ray can meet the shell's back face first (some ray moves towards the proxy
/// camera: the angle between the cameras plus their half fields of view, or the cones about the
/// bounds' sphere, exceed 90 degrees).
bool BackFaceReachable(const ProxyCamera& view, const ProxyCamera& proxy, const double bounds[6]);

/// Grows `rect` (x0, y0, x1, y1, exclusive, view pixels) by the view box of the world box
/// [lo, hi] projected into `view` (2 pixels margin); the whole view when a corner is behind the
/// eye. An empty world box leaves it as it is. Returns whether it changed anything.
bool GrowViewBox(const ProxyCamera& view, const glm::dvec3& lo, const glm::dvec3& hi, int rect[4]);
} // namespace render
} // namespace proxyimages

#endif
