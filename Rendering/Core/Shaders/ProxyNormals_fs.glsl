//PROXY::System::Dec
//=========================================================================
// Normals from depth (paper section 5), in proxy space: one draw per layer over the proxy
// image, once per proxy set (they do not depend on the view). Each proxy pixel's hit is the
// world point on its own ray (proxyRay, so volume distortion proxies are exact too); the
// tangents come from differences with the neighbours, at each axis the side with the smaller
// depth change (one-sided differences), so normals do not explode across silhouettes (as
// pycinema's ShaderPhong does). View synthesis carries the proxy pixel of every view pixel
// (its source index), and the lighting pass looks the normal up there.
// Output: the world-frame normal (facing the proxy camera) in xyz, 1 in w where the layer has
// a hit, else 0.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth; // RGBA32F: proxy Depth of layers 0..3, -1 no hit
uniform int uLayer;

float depthAt(ivec2 p)
{
  return proxyDepthAt(uDepth, p, uLayer);
}

// One-sided tangent along `axis`: the neighbour with the smaller |depth change| that has a hit.
bool tangent(ivec2 p, ivec2 axis, float t, vec3 x, out vec3 tan)
{
  float tp = depthAt(p + axis);
  float tm = depthAt(p - axis);
  bool hp = tp >= 0.0;
  bool hm = tm >= 0.0;
  if (!hp && !hm)
  {
    return false;
  }
  vec2 c = vec2(p) + vec2(0.5);
  if (hp && (!hm || abs(tp - t) <= abs(tm - t)))
  {
    tan = proxyWorldPoint(c + vec2(axis), tp) - x;
  }
  else
  {
    tan = x - proxyWorldPoint(c - vec2(axis), tm);
  }
  return true;
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  float t = depthAt(p);
  if (t < 0.0)
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec3 origin, dir;
  proxyRay(vec2(p) + vec2(0.5), origin, dir);
  vec3 x = origin + t * dir;
  vec3 tx, ty;
  bool okx = tangent(p, ivec2(1, 0), t, x, tx);
  bool oky = tangent(p, ivec2(0, 1), t, x, ty);
  vec3 n = okx && oky ? cross(ty, tx) : -dir; // an isolated pixel: face the camera
  float len = length(n);
  n = len > 0.0 ? n / len : -dir;
  if (dot(n, dir) > 0.0)
  {
    n = -n;
  }
  gl_FragData[0] = vec4(n, 1.0);
}
