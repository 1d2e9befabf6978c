/**
 * An OpenGL 3.3+ core-profile context without a window or an X server, through EGL, with GL
 * loaded by libepoxy. Displays are tried in this order: each EGL device
 * (EGL_EXT_platform_device: NVIDIA's EGL on a GPU node, Mesa's software device), Mesa's
 * surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA), then the default display. The context
 * is made current with EGL_NO_SURFACE: the caller renders into its own framebuffer object.
 */
#ifndef ProxyImages_EglContext_h
#define ProxyImages_EglContext_h

#include <string>
#include <vector>

namespace proxyimages
{
namespace headless
{
class EglContext
{
public:
  EglContext() = default;
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Creates the context and makes it current. device < 0: the first display of the order
  /// above that gives a 3.3 core context; device >= 0: only that EGL device. False with `error`
  /// (one line) when none does.
  /// Which kinds of EGL display Create() tries (--egl-platform).
  enum class Kind
  {
    Any,         ///< devices, then surfaceless Mesa, then the default display
    Device,      ///< EGL devices only
    Surfaceless, ///< EGL_PLATFORM_SURFACELESS_MESA only
    Default      ///< eglGetDisplay(EGL_DEFAULT_DISPLAY) only
  };
  bool Create(int device, Kind only, std::string& error);
  bool Create(int device, std::string& error) { return this->Create(device, Kind::Any, error); }
  /// Releases the context (also done by the destructor).
  void Destroy();

  /// One line per EGL device: index, what it is (DRM node, vendor extensions) and, when a
  /// context can be made on it, the GL renderer and version. False with `error` when EGL
  /// cannot enumerate devices.
  static bool ListDevices(std::vector<std::string>& lines, std::string& error);

  /// Where the context came from ("EGL device 0", "surfaceless Mesa", "default display") and
  /// the GL strings, for --version and --bench.
  const std::string& Platform() const { return this->PlatformName; }
  std::string Renderer() const;
  std::string Version() const;

private:
  void* Display = nullptr;
  void* Context = nullptr;
  bool OwnsDisplay = false;
  std::string PlatformName;
};
} // namespace headless
} // namespace proxyimages

#endif
