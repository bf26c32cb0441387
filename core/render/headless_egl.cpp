// HeadlessContext over EGL on Mesa's surfaceless platform: a context with no surface at all,
// drawing into a framebuffer object (RGBA8 colour, 24-bit depth + 8-bit stencil) made here.
#include "render/gl_functions.h"
#include "render/headless_backends.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

namespace gs::render::detail {

namespace {

// eglTerminate ends every context of a display, and the surfaceless display is one per
// process: count its users so that one context's destruction does not kill another's.
std::mutex displayMutex;
std::map<EGLDisplay, int> displayUsers;

void releaseDisplay(EGLDisplay display) {
    std::lock_guard lock(displayMutex);
    if (--displayUsers[display] == 0) {
        displayUsers.erase(display);
        eglTerminate(display);
    }
}

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr)
        return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + n, name)) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    }
    return false;
}

std::string eglErrorText(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
    return std::string(what) + " failed (EGL error " + code + ")";
}

void* eglProc(const char* name) {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
}

class EglHeadless final : public HeadlessContext {
public:
    EglHeadless(int w, int h, EGLDisplay display) : HeadlessContext(Backend::EGL, w, h) {
        display_ = display;
    }
    ~EglHeadless() override {
        if (context_ != EGL_NO_CONTEXT) {
            if (gl_.DeleteRenderbuffers != nullptr && makeCurrent()) {
                gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
                if (fbo_ != 0)
                    gl_.DeleteFramebuffers(1, &fbo_);
                for (GLuint* rb : {&colour_, &depthStencil_}) {
                    if (*rb != 0)
                        gl_.DeleteRenderbuffers(1, rb);
                }
            }
            doneCurrent();
            eglDestroyContext(display_, context_);
        }
        releaseDisplay(display_);
    }

    bool createContext(Profile profile, std::string* error) {
        const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
        if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
            *error = "EGL_KHR_surfaceless_context missing";
            return false;
        }
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
            *error = eglErrorText("eglBindAPI(EGL_OPENGL_API)");
            return false;
        }
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
            const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            EGLint count = 0;
            if (eglChooseConfig(display_, want, &config, 1, &count) != EGL_TRUE || count < 1) {
                *error = eglErrorText("eglChooseConfig");
                return false;
            }
        }
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     profile == Profile::Core
                                         ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                         : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                     EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
        if (context_ == EGL_NO_CONTEXT) {
            *error = eglErrorText("eglCreateContext (OpenGL 3.3)");
            return false;
        }
        if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
            *error = eglErrorText("eglMakeCurrent (surfaceless)");
            return false;
        }
        return gl_.load(eglProc, error) && createFramebuffer(error);
    }

    bool makeCurrent() override {
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE ||
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE)
            return false;
        if (gl_.BindFramebuffer != nullptr)
            gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
        return true;
    }
    void doneCurrent() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    GetProcAddress getProcAddress() const override { return eglProc; }

private:
    bool createFramebuffer(std::string* error) {
        gl_.GenRenderbuffers(1, &colour_);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, colour_);
        gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width(), height());
        gl_.GenRenderbuffers(1, &depthStencil_);
        gl_.BindRenderbuffer(GL_RENDERBUFFER, depthStencil_);
        gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width(), height());
        gl_.BindRenderbuffer(GL_RENDERBUFFER, 0);
        gl_.GenFramebuffers(1, &fbo_);
        gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
        gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                    depthStencil_);
        const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            *error = "framebuffer incomplete (status " + std::to_string(status) + ")";
            return false;
        }
        const GLenum code = gl_.GetError();
        if (code != GL_NO_ERROR) {
            *error = std::string("creating the framebuffer: ") + glErrorName(code);
            return false;
        }
        return true;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GlFunctions gl_;
    GLuint fbo_ = 0, colour_ = 0, depthStencil_ = 0;
};

} // namespace

std::unique_ptr<HeadlessContext> createEglContext(int width_px, int height_px, Profile profile,
                                                  std::string* error) {
    if (!hasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                      "EGL_MESA_platform_surfaceless")) {
        *error = "EGL_MESA_platform_surfaceless not offered by this libEGL";
        return nullptr;
    }
    const auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay == nullptr) {
        *error = "eglGetPlatformDisplayEXT not found";
        return nullptr;
    }
    const EGLDisplay display =
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        *error = eglErrorText("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
        return nullptr;
    }
    {
        std::lock_guard lock(displayMutex);
        EGLint major = 0, minor = 0;
        if (displayUsers[display] == 0 && eglInitialize(display, &major, &minor) != EGL_TRUE) {
            displayUsers.erase(display);
            *error = eglErrorText("eglInitialize");
            return nullptr;
        }
        ++displayUsers[display];
    }
    auto headless = std::make_unique<EglHeadless>(width_px, height_px, display);
    if (!headless->createContext(profile, error))
        return nullptr;
    return headless;
}

} // namespace gs::render::detail
