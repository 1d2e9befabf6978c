//VTK::System::Dec
//=========================================================================
// Layer-based view synthesis, vertex stage (paper section 4.3). One draw per depth layer: the
// layer is a mesh of two triangles per 2x2 block of proxy pixels, made from gl_VertexID alone
// (no vertex buffers). Each vertex is a proxy pixel q with depth t: undistort it (eq. 3), find
// its camera depth, unproject it at the pinhole position (eq. 4) and project it into the view
// camera. A triangle with a missing hit or a depth jump wider than the silhouette threshold is
// dropped, so surfaces do not stretch across depth discontinuities.
//=========================================================================
//PROXY::Common::Dec

uniform sampler2D uDepth;      // RGBA32F: Depth of layers 0..3, -1 where no hit
uniform sampler2D uDistortion; // RGBA32F: Distortion of layers 0..3 (volume distortion camera)
uniform int uHasDistortion;
uniform int uLayer;            // 0..3: that layer; 4: the front-most hit of all layers
uniform int uNumLayers;
uniform float uSilhouette;     // largest depth slope (depth change per pixel footprint) kept
uniform float uNear;
uniform float uFar;
uniform vec2 uViewSize;

out vec3 vWorld;
out vec2 vSource;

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
  int tri = gl_VertexID / 3;
  int corner = gl_VertexID - 3 * tri;
  int cell = tri / 2;
  int upper = tri - 2 * cell;
  ivec2 c = ivec2(cell % (size.x - 1), cell / (size.x - 1));
  ivec2 p0 = c;
  ivec2 p1 = upper == 0 ? c + ivec2(1, 0) : c + ivec2(1, 1);
  ivec2 p2 = upper == 0 ? c + ivec2(1, 1) : c + ivec2(0, 1);
  float s0, s1, s2;
  float t0 = layerDepth(p0, s0);
  float t1 = layerDepth(p1, s1);
  float t2 = layerDepth(p2, s2);
  float tmin = min(t0, min(t1, t2));
  float tmax = max(t0, max(t1, t2));
  // Footprint of one pixel at depth tmin (world units).
  float footprint = uPModel == 1 ? 1.0 / uPScale : max(tmin, 1e-6) / uPScale;
  if (tmin < 0.0 || tmax - tmin > uSilhouette * footprint)
  {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // the whole triangle lies outside the clip volume
    vWorld = vec3(0.0);
    vSource = vec2(0.0);
    return;
  }
  ivec2 me = corner == 0 ? p0 : (corner == 1 ? p1 : p2);
  float t = corner == 0 ? t0 : (corner == 1 ? t1 : t2);
  float d = corner == 0 ? s0 : (corner == 1 ? s1 : s2);
  vec2 q = vec2(me) + vec2(0.5);
  vec3 origin, dir;
  proxyRay(q, origin, dir);
  float z = proxyCameraDepth(origin, dir, t);
  vec2 p = uHasDistortion != 0 ? proxyUndistort(q, d) : q; // eq. 3
  vec3 x = proxyUnproject(p, z);                            // eq. 4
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
