#include "render/headless_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <mutex>

namespace bm::render {

namespace {

// eglTerminate invalidates every context on the display, so it waits for the last one.
std::mutex gDisplayMutex;
int gLiveContexts = 0;

std::string eglErrorName(EGLint e) {
  switch (e) {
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
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(e);
  }
}

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "?";
}

}  // namespace

HeadlessContextResult createHeadlessContext() {
  HeadlessContextResult r;
  auto fail = [&](const std::string& what) {
    r.error = "headless OpenGL (EGL surfaceless) is unavailable: " + what +
              " (needs Mesa EGL: apt-get install libegl1 libgl1-mesa-dri)";
    return std::move(r);
  };

  std::lock_guard<std::mutex> lock(gDisplayMutex);
  EGLDisplay dpy = EGL_NO_DISPLAY;
  std::string platform;
  // Client extensions are queried on EGL_NO_DISPLAY; epoxy returns false if libEGL is missing.
  if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base") &&
      epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    platform = "EGL_PLATFORM_SURFACELESS_MESA";
  }
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
    // Mesa's default display picks its platform from EGL_PLATFORM; without a display server
    // only "surfaceless" works, so set it unless the user chose one.
    setenv("EGL_PLATFORM", "surfaceless", 0);
    dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    platform = "default display";
    if (dpy == EGL_NO_DISPLAY) return fail("no EGL display (eglGetDisplay failed)");
    if (!eglInitialize(dpy, &major, &minor))
      return fail("eglInitialize failed: " + eglErrorName(eglGetError()));
  }
  auto failTerminate = [&](const std::string& what) {
    if (gLiveContexts == 0) eglTerminate(dpy);
    return fail(what);
  };
  if (!epoxy_has_egl_extension(dpy, "EGL_KHR_surfaceless_context"))
    return failTerminate("the EGL display lacks EGL_KHR_surfaceless_context");
  if (!eglBindAPI(EGL_OPENGL_API))
    return failTerminate("eglBindAPI(EGL_OPENGL_API) failed: " + eglErrorName(eglGetError()));

  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, configAttribs, &config, 1, &count) || count < 1) {
    if (!epoxy_has_egl_extension(dpy, "EGL_KHR_no_config_context"))
      return failTerminate("no EGL config renders desktop OpenGL");
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                   EGL_CONTEXT_MINOR_VERSION, 3,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, contextAttribs);
  if (ctx == EGL_NO_CONTEXT)
    return failTerminate("no OpenGL 3.3 core context: " + eglErrorName(eglGetError()));
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    EGLint e = eglGetError();
    eglDestroyContext(dpy, ctx);
    return failTerminate("eglMakeCurrent without a surface failed: " + eglErrorName(e));
  }
  if (epoxy_gl_version() < 33) {
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(dpy, ctx);
    return failTerminate("the context is OpenGL " + glString(GL_VERSION) + ", 3.3 is needed");
  }

  r.context.reset(new HeadlessContext());
  r.context->display_ = dpy;
  r.context->context_ = ctx;
  r.context->platform_ = platform;
  r.context->description_ = glString(GL_RENDERER) + " / " + glString(GL_VERSION);
  ++gLiveContexts;
  return r;
}

bool HeadlessContext::makeCurrent() {
  return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

HeadlessContext::~HeadlessContext() {
  std::lock_guard<std::mutex> lock(gDisplayMutex);
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  if (--gLiveContexts == 0) eglTerminate(display_);
}

}  // namespace bm::render
