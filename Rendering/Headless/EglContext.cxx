#include "EglContext.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstring>
#include <sstream>

namespace proxyimages
{
namespace headless
{
namespace
{
bool HasExtension(const char* list, const char* name)
{
  if (!list || !name)
  {
    return false;
  }
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
  {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
    {
      return true;
    }
  }
  return false;
}

std::string ClientExtensions()
{
  // EGL_EXT_client_extensions: EGL_NO_DISPLAY lists the client extensions (NULL without it).
  const char* s = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!s)
  {
    eglGetError(); // clear EGL_BAD_DISPLAY
  }
  return s ? s : "";
}

std::string ErrorName(EGLint e)
{
  switch (e)
  {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default:
    {
      char b[32];
      std::snprintf(b, sizeof b, "EGL error 0x%x", static_cast<unsigned>(e));
      return b;
    }
  }
}

std::vector<EGLDeviceEXT> Devices(std::string& error)
{
  std::vector<EGLDeviceEXT> devices;
  const std::string ext = ClientExtensions();
  if (!HasExtension(ext.c_str(), "EGL_EXT_device_enumeration") &&
    !HasExtension(ext.c_str(), "EGL_EXT_device_base"))
  {
    error = "EGL cannot enumerate devices (no EGL_EXT_device_enumeration)";
    return devices;
  }
  if (!HasExtension(ext.c_str(), "EGL_EXT_platform_device"))
  {
    error = "EGL has no EGL_EXT_platform_device";
    return devices;
  }
  EGLint n = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &n) || n <= 0)
  {
    error = "EGL reports no device";
    return devices;
  }
  devices.resize(static_cast<size_t>(n));
  if (!eglQueryDevicesEXT(n, devices.data(), &n))
  {
    error = "eglQueryDevicesEXT failed: " + ErrorName(eglGetError());
    devices.clear();
    return devices;
  }
  devices.resize(static_cast<size_t>(n));
  return devices;
}

std::string DeviceDescription(EGLDeviceEXT dev)
{
  std::string d;
  const char* ext = eglQueryDeviceStringEXT(dev, EGL_EXTENSIONS);
  if (HasExtension(ext, "EGL_EXT_device_drm"))
  {
    if (const char* file = eglQueryDeviceStringEXT(dev, EGL_DRM_DEVICE_FILE_EXT))
    {
      d += file;
    }
  }
  if (HasExtension(ext, "EGL_MESA_device_software"))
  {
    d += d.empty() ? "software (Mesa)" : " software (Mesa)";
  }
  if (HasExtension(ext, "EGL_NV_device_cuda"))
  {
    EGLAttrib cuda = -1;
    if (eglQueryDeviceAttribEXT(dev, EGL_CUDA_DEVICE_NV, &cuda))
    {
      d += (d.empty() ? "" : " ") + std::string("CUDA device ") + std::to_string(cuda);
    }
  }
  return d.empty() ? "(no description)" : d;
}

// Initializes `dpy`, makes a 3.3+ core context current on it without a surface. On failure
// everything made here is released and `why` says what failed.
bool TryDisplay(EGLDisplay dpy, EGLContext& ctx, std::string& why)
{
  ctx = EGL_NO_CONTEXT;
  if (dpy == EGL_NO_DISPLAY)
  {
    why = "no display: " + ErrorName(eglGetError());
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor))
  {
    why = "eglInitialize failed: " + ErrorName(eglGetError());
    return false;
  }
  auto fail = [&](const std::string& what) {
    why = what;
    if (ctx != EGL_NO_CONTEXT)
    {
      eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(dpy, ctx);
      ctx = EGL_NO_CONTEXT;
    }
    eglTerminate(dpy);
    return false;
  };
  const char* ext = eglQueryString(dpy, EGL_EXTENSIONS);
  const bool egl15 = major > 1 || (major == 1 && minor >= 5);
  if (!egl15 && !HasExtension(ext, "EGL_KHR_create_context"))
  {
    return fail("EGL " + std::to_string(major) + "." + std::to_string(minor) +
      " without EGL_KHR_create_context cannot ask for a core profile");
  }
  if (!egl15 && !HasExtension(ext, "EGL_KHR_surfaceless_context"))
  {
    return fail("EGL without EGL_KHR_surfaceless_context");
  }
  if (!eglBindAPI(EGL_OPENGL_API))
  {
    return fail("eglBindAPI(EGL_OPENGL_API) failed: desktop OpenGL is not supported here");
  }
  EGLConfig config = nullptr;
  EGLint count = 0;
  const EGLint pbuffer[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE };
  const EGLint any[] = { EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_NONE };
  if (!eglChooseConfig(dpy, pbuffer, &config, 1, &count) || count < 1)
  {
    count = 0;
    if (!eglChooseConfig(dpy, any, &config, 1, &count) || count < 1)
    {
      if (!HasExtension(ext, "EGL_KHR_no_config_context"))
      {
        return fail("no EGL config renders desktop OpenGL");
      }
      config = EGL_NO_CONFIG_KHR;
    }
  }
  const EGLint attribs[] = { EGL_CONTEXT_MAJOR_VERSION_KHR, 3, EGL_CONTEXT_MINOR_VERSION_KHR, 3,
    EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR, EGL_NONE };
  ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT)
  {
    return fail("no OpenGL 3.3 core context: " + ErrorName(eglGetError()));
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
  {
    return fail("eglMakeCurrent without a surface failed: " + ErrorName(eglGetError()));
  }
  if (epoxy_gl_version() < 33 || epoxy_is_desktop_gl() == 0)
  {
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return fail(std::string("the context is OpenGL ") + (v ? v : "?") + ", not 3.3 core");
  }
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  if (!(mask & GL_CONTEXT_CORE_PROFILE_BIT))
  {
    return fail("the context is not a core profile");
  }
  return true;
}

EGLDisplay DeviceDisplay(EGLDeviceEXT dev)
{
  return eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, dev, nullptr);
}
} // namespace

EglContext::~EglContext()
{
  this->Destroy();
}

void EglContext::Destroy()
{
  if (this->Display)
  {
    EGLDisplay dpy = static_cast<EGLDisplay>(this->Display);
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (this->Context)
    {
      eglDestroyContext(dpy, static_cast<EGLContext>(this->Context));
    }
    eglTerminate(dpy);
    eglReleaseThread();
  }
  this->Display = nullptr;
  this->Context = nullptr;
  this->PlatformName.clear();
}

bool EglContext::Create(int device, Kind only, std::string& error)
{
  this->Destroy();
  std::vector<std::string> tried;
  EGLContext ctx = EGL_NO_CONTEXT;
  auto success = [&](EGLDisplay dpy, const std::string& name) {
    this->Display = dpy;
    this->Context = ctx;
    this->PlatformName = name;
    return true;
  };

  std::string why, deviceError;
  std::vector<EGLDeviceEXT> devices;
  if (only == Kind::Any || only == Kind::Device || device >= 0)
  {
    devices = Devices(deviceError);
  }
  if (device >= 0)
  {
    if (devices.empty())
    {
      error = "no EGL device " + std::to_string(device) + ": " + deviceError;
      return false;
    }
    if (device >= static_cast<int>(devices.size()))
    {
      error = "no EGL device " + std::to_string(device) + " (there are " +
        std::to_string(devices.size()) + "; see --device list)";
      return false;
    }
    const EGLDisplay dpy = DeviceDisplay(devices[device]);
    if (TryDisplay(dpy, ctx, why))
    {
      return success(dpy, "EGL device " + std::to_string(device) + " (" +
          DeviceDescription(devices[device]) + ")");
    }
    error = "EGL device " + std::to_string(device) + ": " + why;
    return false;
  }

  for (size_t i = 0; i < devices.size(); ++i)
  {
    const EGLDisplay dpy = DeviceDisplay(devices[i]);
    if (only != Kind::Any && only != Kind::Device)
    {
      break;
    }
    if (TryDisplay(dpy, ctx, why))
    {
      return success(
        dpy, "EGL device " + std::to_string(i) + " (" + DeviceDescription(devices[i]) + ")");
    }
    tried.push_back("device " + std::to_string(i) + ": " + why);
  }
  if (devices.empty() && (only == Kind::Any || only == Kind::Device))
  {
    tried.push_back("devices: " + deviceError);
  }

  const std::string ext = ClientExtensions();
  if (only != Kind::Any && only != Kind::Surfaceless)
  {
    // skipped
  }
  else if (HasExtension(ext.c_str(), "EGL_MESA_platform_surfaceless") &&
    HasExtension(ext.c_str(), "EGL_EXT_platform_base"))
  {
    const EGLDisplay dpy =
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (TryDisplay(dpy, ctx, why))
    {
      return success(dpy, "surfaceless Mesa");
    }
    tried.push_back("surfaceless Mesa: " + why);
  }
  else
  {
    tried.push_back("surfaceless Mesa: not offered");
  }

  if (only == Kind::Any || only == Kind::Default)
  {
    const EGLDisplay dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (TryDisplay(dpy, ctx, why))
    {
      return success(dpy, "default display");
    }
    tried.push_back("default display: " + why);
  }

  error = "no EGL display gives an OpenGL 3.3 core context (";
  for (size_t i = 0; i < tried.size(); ++i)
  {
    error += (i ? "; " : "") + tried[i];
  }
  error += ")";
  return false;
}

bool EglContext::ListDevices(std::vector<std::string>& lines, std::string& error)
{
  lines.clear();
  const std::vector<EGLDeviceEXT> devices = Devices(error);
  if (devices.empty())
  {
    return false;
  }
  for (size_t i = 0; i < devices.size(); ++i)
  {
    std::ostringstream line;
    line << i << ": " << DeviceDescription(devices[i]);
    const EGLDisplay dpy = DeviceDisplay(devices[i]);
    EGLContext ctx = EGL_NO_CONTEXT;
    std::string why;
    if (TryDisplay(dpy, ctx, why))
    {
      const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
      line << ": " << (r ? r : "?") << ", OpenGL " << (v ? v : "?");
      eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(dpy, ctx);
      eglTerminate(dpy);
    }
    else
    {
      line << ": unusable (" << why << ")";
    }
    lines.push_back(line.str());
  }
  return true;
}

std::string EglContext::Renderer() const
{
  const char* r = this->Context ? reinterpret_cast<const char*>(glGetString(GL_RENDERER)) : nullptr;
  return r ? r : "";
}

std::string EglContext::Version() const
{
  const char* v = this->Context ? reinterpret_cast<const char*>(glGetString(GL_VERSION)) : nullptr;
  return v ? v : "";
}
} // namespace headless
} // namespace proxyimages
