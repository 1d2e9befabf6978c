//PROXY::System::Dec
//=========================================================================
// Volumetric view synthesis (paper 4.3.1), the back face of the shell (see
// ProxySynthesisVolume_vs.glsl), vertex stage: the front-most layer mesh pushed back by
// uThickness along the proxy rays, drawn with that mesh's index buffer. The mapper draws it only
// when a view ray can move towards the proxy camera, the only way to meet it first (large
// rotations). aWorld.xyz is the pushed-back world point, aWorld.w the proxy pixel index
// j * width + i. Per frame the vertex stage only projects.
//=========================================================================
//PROXY::Common::Dec

in vec4 aWorld;
uniform float uNear;
uniform float uFar;
uniform vec2 uViewSize;
uniform vec2 uProxySize;

out vec3 vWorld;
out vec2 vSource;

void main()
{
  vSource = proxyPixelOfIndex(aWorld.w, uProxySize.x);
  vWorld = aWorld.xyz;
  gl_Position = viewClipPosition(aWorld.xyz, uViewSize, uNear, uFar);
}
