//VTK::System::Dec
//=========================================================================
// Layer-based view synthesis, vertex stage (paper section 4.3). One draw per depth layer: the
// layer is a mesh with one vertex per proxy pixel and two triangles per 2x2 block of pixels,
// drawn through an index buffer (no vertex attributes: the vertex is gl_VertexID, the pixel
// index), so each proxy pixel is transformed once, not six times. Each vertex is a proxy pixel
// q with depth t: undistort it (eq. 3), find its camera depth, unproject it at the pinhole
// position (eq. 4) and project it into the view camera.
// Silhouettes: a triangle with a missing hit or a depth jump wider than the silhouette threshold
// must not be drawn. A vertex does not see its triangle, so it hands its depth on in the
// component (i + j) mod 3 of vDepths (and 1 in the same component of vWeights): the three
// vertices of every grid triangle have distinct (i + j) mod 3, so the fragment stage recovers
// the three depths exactly as vDepths / vWeights and discards the triangle's fragments there.
// A vertex without a hit gets a negative clip distance, which clips away every triangle it is
// part of before rasterization (background costs nothing).
//=========================================================================
//PROXY::Common::Dec

uniform sampler2D uDepth;      // RGBA32F: Depth of layers 0..3, -1 where no hit
uniform sampler2D uDistortion; // RGBA32F: Distortion of layers 0..3 (volume distortion camera)
uniform int uLayer;            // 0..3: that layer; 4: the front-most hit of all layers
#ifndef PROXY_SPECIALISED      // constants of the variant (camera models too, PROXY_CAMERAS)
uniform int uHasDistortion;
uniform int uNumLayers;
#endif
uniform float uNear;
uniform float uFar;
uniform float uFallbackDepth;  // where a vertex without a hit is put (it is clipped anyway)
uniform vec2 uViewSize;

out vec3 vWorld;
out vec2 vSource;
noperspective out vec3 vDepths;
noperspective out vec3 vWeights;

float layerDepth(ivec2 p, out float dist)
{
  vec4 d = texelFetch(uDepth, p, 0);
  vec4 s = texelFetch(uDistortion, p, 0);
  if (uLayer < 4)
  {
    dist = s[uLayer];
    return d[uLayer];
  }
  float best = -1.0;
  dist = 0.0;
  for (int l = 0; l < 4; ++l)
  {
    if (l < uNumLayers && d[l] >= 0.0 && (best < 0.0 || d[l] < best))
    {
      best = d[l];
      dist = s[l];
    }
  }
  return best;
}

void main()
{
  ivec2 size = textureSize(uDepth, 0);
  ivec2 me = ivec2(gl_VertexID % size.x, gl_VertexID / size.x);
  float d;
  float t = layerDepth(me, d);
  bool hit = t >= 0.0;
  int slot = (me.x + me.y) % 3;
  vDepths = vec3(0.0);
  vWeights = vec3(0.0);
  vDepths[slot] = t;
  vWeights[slot] = 1.0;
  gl_ClipDistance[0] = hit ? 1.0 : -1.0e6;
  vec2 q = vec2(me) + vec2(0.5);
  vec3 origin, dir;
  proxyRay(q, origin, dir);
  float z = proxyCameraDepth(origin, dir, hit ? t : uFallbackDepth);
  vec2 p = (hit && uHasDistortion != 0) ? proxyUndistort(q, d) : q; // eq. 3
  vec3 x = proxyUnproject(p, z);                                     // eq. 4
  vWorld = x;
  vSource = q;
  float vz;
  vec2 pix = viewProject(x, vz);
  vec2 ndc = 2.0 * pix / uViewSize - 1.0;
  if (uVModel == 1)
  {
    gl_Position = vec4(ndc, 2.0 * (vz - uNear) / (uFar - uNear) - 1.0, 1.0);
  }
  else
  {
    float zc = ((uFar + uNear) * vz - 2.0 * uFar * uNear) / (uFar - uNear);
    gl_Position = vec4(ndc * vz, zc, vz);
  }
}
