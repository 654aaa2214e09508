// The editor window's X11 id, so the desktop's file dialog opens over it (the portal's
// "x11:ID" parent, zenity's and kdialog's --attach).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

// GLFW's own declaration (glfw3native.h with GLFW_EXPOSE_NATIVE_X11) needs the Xlib and XRandR
// development headers for its Window type, an unsigned long (X11/X.h's XID); declared here
// instead, as the same C function.
extern "C" unsigned long glfwGetX11Window(GLFWwindow* window);

namespace bm::app {

unsigned long x11WindowOf(GLFWwindow* window) { return glfwGetX11Window(window); }

}  // namespace bm::app
