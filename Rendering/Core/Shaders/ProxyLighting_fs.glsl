//PROXY::System::Dec
//=========================================================================
// Relighting (paper section 5): Blinn-Phong with the view's lights, per view pixel. The normals
// were made once in proxy space (world frame, normals pass); view synthesis carried each view
// pixel's proxy pixel per layer (uIndex: j * width + i, -1 none), at the generating camera the
// pixel is its own. Lights (uLightDir: world direction to each light; uLightIntensity:
// intensity times the colour's mean): ParaView's light kit (key, fill, back and head lights) and
// the headlight, as the view uses them; with no light on, a headlight. Per layer, output 0 holds
// the diffuse term sum I max(n.l, 0) and output 1 the specular term sum I max(n.h, 0)^power;
// the composite pass combines them with Ambient, Diffuse, Specular and the layer colours.
//=========================================================================
//PROXY::Common::Dec
//PROXY::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth;  // ray distance of layers 0..3 at each pixel, -1 no hit
uniform sampler2D uIndex;  // proxy pixel index of layers 0..3 (synthesized views)
uniform sampler2D uNormals0;
uniform sampler2D uNormals1;
uniform sampler2D uNormals2;
uniform sampler2D uNormals3;
uniform float uSpecularPower;
#ifndef PROXY_SPECIALISED
uniform int uIdentity;
uniform int uNumLayers;
uniform int uNumLights;
#endif
uniform vec3 uLightDir[8];
uniform float uLightIntensity[8];

vec4 normalAt(ivec2 p, int layer)
{
  if (layer == 0) return texelFetch(uNormals0, p, 0);
  if (layer == 1) return texelFetch(uNormals1, p, 0);
  if (layer == 2) return texelFetch(uNormals2, p, 0);
  return texelFetch(uNormals3, p, 0);
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(textureSize(uDepth, 0)));
  vec4 d = texelFetch(uDepth, p, 0);
  vec4 index = uIdentity != 0 ? vec4(0.0) : texelFetch(uIndex, p, 0);
  float proxyW = float(textureSize(uNormals0, 0).x);
  vec3 origin, ray;
  viewRay(vec2(p) + vec2(0.5), origin, ray);
  vec3 toEye = -ray;
  vec4 diffuse = vec4(0.0);
  vec4 specular = vec4(0.0);
  for (int l = 0; l < 4; ++l)
  {
    if (l >= uNumLayers)
    {
      break;
    }
    if (d[l] < 0.0 || (uIdentity == 0 && index[l] < 0.0))
    {
      continue;
    }
    ivec2 src = p;
    if (uIdentity == 0)
    {
      // Float maths (integer division is scalar in llvmpipe): exact below 2^24.
      float j = floor((index[l] + 0.5) / proxyW);
      src = ivec2(int(index[l] - j * proxyW + 0.5), int(j));
    }
    vec4 n = normalAt(src, l);
    if (n.w <= 0.0)
    {
      continue;
    }
    vec3 nn = dot(n.xyz, toEye) < 0.0 ? -n.xyz : n.xyz;
    for (int i = 0; i < 8; ++i)
    {
      if (i >= uNumLights)
      {
        break;
      }
      float nl = dot(nn, uLightDir[i]);
      if (nl <= 0.0)
      {
        continue;
      }
      diffuse[l] += uLightIntensity[i] * nl;
      float nh = max(dot(nn, normalize(uLightDir[i] + toEye)), 0.0);
      specular[l] += uLightIntensity[i] * pow(nh, uSpecularPower);
    }
  }
  gl_FragData[0] = diffuse;
  gl_FragData[1] = specular;
}
