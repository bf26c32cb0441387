// HeadlessContext over OSMesa: Mesa renders into a client-memory RGBA buffer (bottom row
// first, as glReadPixels expects).
#include "render/headless_backends.h"

#include <GL/osmesa.h>

namespace gs::render::detail {

namespace {

class OsMesaHeadless final : public HeadlessContext {
public:
    OsMesaHeadless(int w, int h, OSMesaContext context)
        : HeadlessContext(Backend::OSMesa, w, h), context_(context),
          buffer_(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4) {}
    ~OsMesaHeadless() override {
        if (OSMesaGetCurrentContext() == context_)
            doneCurrent();
        OSMesaDestroyContext(context_);
    }

    bool makeCurrent() override {
        return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width(), height()) ==
               GL_TRUE;
    }
    void doneCurrent() override { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
    GetProcAddress getProcAddress() const override {
        return [](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
    }

private:
    OSMesaContext context_;
    std::vector<unsigned char> buffer_;
};

} // namespace

std::unique_ptr<HeadlessContext> createOsMesaContext(int width_px, int height_px, Profile profile,
                                                     std::string* error) {
    int maxWidth = 0, maxHeight = 0;
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              profile == Profile::Core ? OSMESA_CORE_PROFILE
                                                       : OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context == nullptr) {
        *error = "OSMesaCreateContextAttribs failed (no GL 3.3 context)";
        return nullptr;
    }
    auto headless = std::make_unique<OsMesaHeadless>(width_px, height_px, context);
    if (!headless->makeCurrent()) {
        *error = "OSMesaMakeCurrent failed";
        return nullptr;
    }
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxWidth);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxHeight);
    if (width_px > maxWidth || height_px > maxHeight) {
        *error = "size exceeds OSMESA_MAX_WIDTH/HEIGHT " + std::to_string(maxWidth) + "x" +
                 std::to_string(maxHeight);
        return nullptr;
    }
    return headless;
}

} // namespace gs::render::detail
