//=========================================================================
// ProxyCommon.glsl: camera maths shared by the Proxy Image passes.
//
// Each function is the GLSL twin of a C++ function in Filters/Core/ProxyCamera.cxx, which is
// its executable specification (the tests compare the two through rendered results):
//   proxyRay            ProxyCamera::PixelRay
//   proxyUndistort      ProxyCamera::Undistort          (paper eq. 3)
//   proxyCameraDepth    ProxyCamera::CameraDepth
//   proxyUnproject      ProxyCamera::UnprojectPinhole   (paper eq. 4, with the depth above)
//   viewProject         ProxyCamera::ProjectPinhole     (of the view camera)
//   viewCameraPoint     camera-frame point of a view pixel at ray distance t
//   viewRay             the view camera's ray of a pixel (ProxyCamera::PixelRay, pinhole)
//   proxyProjectPinhole ProxyCamera::ProjectPinhole     (of the proxy camera)
// and the proxy-space helpers of the normals, AO and enhancement passes (proxyWorldPoint,
// proxyCameraPoint, proxyCameraToPixel, proxyDepthAt, proxySurfaceZ, the sample kernel).
// Camera models: 0 perspective, 1 orthographic, 2 volume distortion. Pixel coordinates are
// continuous, pixel (i, j) has its centre at (i + 0.5, j + 0.5), row 0 at the bottom.
// This file is spliced into a pass where it says //PROXY::Common::Dec.
//=========================================================================
// The camera models: compile-time constants where the mapper specialises a pass for them
// (PROXY_CAMERAS), else uniforms.
#ifndef PROXY_CAMERAS
uniform int uPModel;
uniform int uVModel;
#endif
uniform vec3 uPPos;
uniform vec3 uPRight;
uniform vec3 uPUp;
uniform vec3 uPFwd;
uniform float uPScale; // pixels per plane unit (perspective) or per world unit (orthographic)
uniform vec2 uPPole;   // image centre in pixels
uniform float uPK;     // DistortionStrength
uniform float uPZ0;    // DistortionNearDepth

uniform vec3 uVPos;
uniform vec3 uVRight;
uniform vec3 uVUp;
uniform vec3 uVFwd;
uniform float uVScale;
uniform vec2 uVPole;

void proxyRay(vec2 px, out vec3 origin, out vec3 dir)
{
  vec2 q = (px - uPPole) / uPScale;
  if (uPModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    origin = uPPos + q.x * uPRight + q.y * uPUp;
    dir = uPFwd;
  }
  else if (uPModel == PROXY_CAMERA_VOLUME_DISTORTION)
  {
    vec2 far = q / (1.0 + uPK);
    vec2 offset = (q - far) * uPZ0;
    origin = uPPos + offset.x * uPRight + offset.y * uPUp;
    dir = normalize(uPFwd + far.x * uPRight + far.y * uPUp);
  }
  else
  {
    origin = uPPos;
    dir = normalize(uPFwd + q.x * uPRight + q.y * uPUp);
  }
}

// Paper eq. 3: the pinhole position of a hit seen at pixel q with distortion d (pixels) at
// camera depth z: towards the pole deeper than z0 (DistortionNearDepth), away from it nearer.
// At the pole pixel the distortion is zero by construction and no division happens.
vec2 proxyUndistort(vec2 q, float d, float z)
{
  vec2 radial = q - uPPole;
  float r = length(radial);
  if (r <= 1e-6 || !(d > 0.0))
  {
    return q;
  }
  return q - ((z < uPZ0 ? -d : d) / r) * radial;
}

float proxyCameraDepth(vec3 origin, vec3 dir, float t)
{
  return dot(origin + t * dir - uPPos, uPFwd);
}

// Paper eq. 4: the world point at pinhole pixel p and camera depth z.
vec3 proxyUnproject(vec2 p, float z)
{
  vec2 q = (p - uPPole) / uPScale;
  if (uPModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    return uPPos + z * uPFwd + q.x * uPRight + q.y * uPUp;
  }
  return uPPos + z * (uPFwd + q.x * uPRight + q.y * uPUp);
}

// View camera projection: pixel coordinates, and the camera depth z in `z`.
vec2 viewProject(vec3 x, out float z)
{
  vec3 v = x - uVPos;
  z = dot(v, uVFwd);
  vec2 lateral = vec2(dot(v, uVRight), dot(v, uVUp));
  if (uVModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    return lateral * uVScale + uVPole;
  }
  return lateral / max(z, 1e-20) * uVScale + uVPole;
}

// Clip-space position of world point x in the view camera, for the synthesis vertex stages that
// rasterize proxy geometry into the view (viewSize in pixels; near and far: the clipping range).
vec4 viewClipPosition(vec3 x, vec2 viewSize, float near, float far)
{
  float vz;
  vec2 pix = viewProject(x, vz);
  vec2 ndc = 2.0 * pix / viewSize - 1.0;
  if (uVModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    return vec4(ndc, 2.0 * (vz - near) / (far - near) - 1.0, 1.0);
  }
  float zc = ((far + near) * vz - 2.0 * far * near) / (far - near);
  return vec4(ndc * vz, zc, vz);
}

// The centre of the proxy pixel with index j * width + i (float maths: integer division is
// scalar in llvmpipe; exact below 2^24).
vec2 proxyPixelOfIndex(float index, float width)
{
  float j = floor((index + 0.5) / width);
  return vec2(index - j * width, j) + vec2(0.5);
}

// World ray of view pixel px (the view camera's own ray: from the eye for perspective, from the
// camera plane for orthographic).
void viewRay(vec2 px, out vec3 origin, out vec3 dir)
{
  vec2 q = (px - uVPole) / uVScale;
  if (uVModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    origin = uVPos + q.x * uVRight + q.y * uVUp;
    dir = uVFwd;
  }
  else
  {
    origin = uVPos;
    dir = normalize(uVFwd + q.x * uVRight + q.y * uVUp);
  }
}

// Pinhole projection of a world point into the proxy camera (ProxyCamera::ProjectPinhole):
// pixel coordinates, and in `dist` the pinhole ray distance (from the eye; from the camera
// plane for orthographic), the distance the pinhole map stores.
vec2 proxyProjectPinhole(vec3 x, out float dist)
{
  vec3 v = x - uPPos;
  float z = dot(v, uPFwd);
  vec2 lateral = vec2(dot(v, uPRight), dot(v, uPUp));
  if (uPModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    dist = z;
    return lateral * uPScale + uPPole;
  }
  dist = z > 0.0 ? length(v) : -1.0;
  return lateral / max(z, 1e-20) * uPScale + uPPole;
}

// Camera-frame point (x right, y up, z forward) of view pixel px at ray distance t (the
// distance from the eye for perspective, from the camera plane for orthographic).
vec3 viewCameraPoint(vec2 px, float t)
{
  vec2 q = (px - uVPole) / uVScale;
  if (uVModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    return vec3(q, t);
  }
  return t * normalize(vec3(q, 1.0));
}

// ---- proxy-space helpers (normals, ambient occlusion, enhancement) ----

// World point of proxy pixel px at ray distance t.
vec3 proxyWorldPoint(vec2 px, float t)
{
  vec3 origin, dir;
  proxyRay(px, origin, dir);
  return origin + t * dir;
}

// The same point in the proxy camera frame (x right, y up, z forward: z is the camera depth).
vec3 proxyCameraPoint(vec2 px, float t)
{
  vec3 v = proxyWorldPoint(px, t) - uPPos;
  return vec3(dot(v, uPRight), dot(v, uPUp), dot(v, uPFwd));
}

// Proxy camera frame point to proxy pixel (pinhole or orthographic projection).
vec2 proxyCameraToPixel(vec3 c)
{
  if (uPModel == PROXY_CAMERA_ORTHOGRAPHIC)
  {
    return c.xy * uPScale + uPPole;
  }
  return c.xy / max(c.z, 1e-20) * uPScale + uPPole;
}

// Ray distance of layer `layer` at proxy pixel p of a Depth texture (RGBA: layers 0..3, -1 no
// hit); -1 outside the image.
float proxyDepthAt(sampler2D depth, ivec2 p, int layer)
{
  ivec2 size = textureSize(depth, 0);
  if (p.x < 0 || p.y < 0 || p.x >= size.x || p.y >= size.y)
  {
    return -1.0;
  }
  return texelFetch(depth, p, 0)[layer];
}

// Camera depth of the surface at proxy pixel p: layer `layer`, or with layer < 0 the front-most
// of the first numLayers. `hit` is false outside the image or where there is none.
float proxySurfaceZ(sampler2D depth, ivec2 p, int layer, int numLayers, out bool hit)
{
  float t = -1.0;
  if (layer >= 0)
  {
    t = proxyDepthAt(depth, p, layer);
  }
  else
  {
    for (int l = 0; l < 4; ++l)
    {
      float d = proxyDepthAt(depth, p, l);
      if (l < numLayers && d >= 0.0 && (t < 0.0 || d < t))
      {
        t = d;
      }
    }
  }
  hit = t >= 0.0;
  return hit ? proxyCameraPoint(vec2(p) + vec2(0.5), t).z : 0.0;
}

// The sample kernel of AO and enhancement: PROXY_RINGS rings of PROXY_DIRECTIONS directions,
// odd rings turned by half a step. The angle of direction k on ring r (1..PROXY_RINGS).
const int PROXY_RINGS = 3;
const int PROXY_DIRECTIONS = 8;
float proxyKernelAngle(int r, int k)
{
  return 6.2831853 * (float(k) + 0.5 * float(r & 1)) / float(PROXY_DIRECTIONS);
}

// A world radius in proxy pixels at camera depth z, clamped to 1..64 pixels.
float proxyKernelPixels(float radius, float z)
{
  float rpx = uPModel == PROXY_CAMERA_ORTHOGRAPHIC ? radius * uPScale : radius * uPScale / max(z, 1e-6);
  return clamp(rpx, 1.0, 64.0);
}

// The unsharp mask's G * D at proxy pixel p: the Gaussian-weighted (sigma rpx / 2) mean of
// proxySurfaceZ over the kernel within rpx pixels. False where no sample has a surface.
bool proxyBlurredZ(sampler2D depth, ivec2 p, int layer, int numLayers, float rpx, out float mean)
{
  float sigma = 0.5 * rpx;
  float sum = 0.0;
  float wsum = 0.0;
  for (int r = 1; r <= PROXY_RINGS; ++r)
  {
    float rr = rpx * float(r) / float(PROXY_RINGS);
    for (int k = 0; k < PROXY_DIRECTIONS; ++k)
    {
      float phi = proxyKernelAngle(r, k);
      bool h;
      float zs = proxySurfaceZ(depth, p + ivec2(floor(rr * vec2(cos(phi), sin(phi)) + 0.5)),
        layer, numLayers, h);
      if (!h)
      {
        continue;
      }
      float w = exp(-0.5 * rr * rr / (sigma * sigma));
      sum += w * zs;
      wsum += w;
    }
  }
  mean = wsum > 0.0 ? sum / wsum : 0.0;
  return wsum > 0.0;
}
