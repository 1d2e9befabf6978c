// The proxy camera models (proxyimages::CameraModelType, Contract/ProxyContract.h): valid C, C++ and GLSL.
#define PROXY_CAMERA_PERSPECTIVE 0
#define PROXY_CAMERA_ORTHOGRAPHIC 1
#define PROXY_CAMERA_VOLUME_DISTORTION 2
