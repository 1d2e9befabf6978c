//VTK::System::Dec
//=========================================================================
// Relighting (paper section 5): Blinn-Phong with ParaView's headlight (the light sits at the
// eye, so the half vector is the direction to the eye). Per layer, output 0 holds the diffuse
// term max(n.l, 0) and output 1 the specular term max(n.h, 0)^SpecularPower. The composite pass
// combines them with Ambient, Diffuse and Specular and the layer colours.
//=========================================================================
//PROXY::Common::Dec
//VTK::Output::Dec

in vec2 texCoord; // full-screen quad, 0..1 over the target

uniform sampler2D uDepth;
uniform sampler2D uNormals0;
uniform sampler2D uNormals1;
uniform sampler2D uNormals2;
uniform sampler2D uNormals3;
uniform int uNumLayers;
uniform float uSpecularPower;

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
  vec4 diffuse = vec4(0.0);
  vec4 specular = vec4(0.0);
  for (int l = 0; l < 4; ++l)
  {
    if (l >= uNumLayers)
    {
      break;
    }
    vec4 n = normalAt(p, l);
    if (n.w <= 0.0)
    {
      continue;
    }
    float t = texelFetch(uDepth, p, 0)[l];
    vec3 x = viewCameraPoint(vec2(p) + vec2(0.5), t);
    vec3 toLight = uVModel == 1 ? vec3(0.0, 0.0, -1.0) : -normalize(x);
    float nl = max(dot(n.xyz, toLight), 0.0);
    diffuse[l] = nl;
    specular[l] = nl > 0.0 ? pow(nl, uSpecularPower) : 0.0;
  }
  gl_FragData[0] = diffuse;
  gl_FragData[1] = specular;
}
