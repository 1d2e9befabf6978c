//PROXY::System::Dec
//=========================================================================
// Layer-based view synthesis, vertex stage (paper section 4.3). One draw per depth layer: the
// layer is a mesh with one vertex per proxy pixel and up to two triangles per 2x2 block of
// pixels, drawn through an index buffer (the vertex index gl_VertexID is the pixel index
// j * width + i). The mapper builds the mesh on the CPU once per proxy set (vtkProxyImageMapper,
// LayerMesh): aWorld is the world point of the proxy pixel q with depth t, undistorted (eq. 3)
// and unprojected at its pinhole position (eq. 4), and the index buffer holds only the
// triangles whose three pixels hit and whose depth range is within the silhouette threshold
// (silhouettes are left open; background costs nothing). Per frame the vertex stage only
// projects the point into the view camera.
//=========================================================================
//PROXY::Common::Dec

in vec3 aWorld;
uniform float uNear;
uniform float uFar;
uniform vec2 uViewSize;
uniform vec2 uProxySize;

out vec3 vWorld;
out vec2 vSource;

void main()
{
  vSource = proxyPixelOfIndex(float(gl_VertexID), uProxySize.x);
  vWorld = aWorld;
  gl_Position = viewClipPosition(aWorld, uViewSize, uNear, uFar);
}
