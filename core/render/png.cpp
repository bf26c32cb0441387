#include "render/png.h"

#include "common/atomic_file.h"

#include <png.h>

#include <algorithm>
#include <cstdlib>
#include <exception>

namespace gs::render {

bool writePng(const std::string& path, const Image& image, std::string* error) {
    const std::size_t row = static_cast<std::size_t>(image.width) * 4;
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != row * image.height) {
        *error = path + ": cannot write PNG: image size and pixel data disagree";
        return false;
    }
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    if (!png_image_write_get_memory_size(png, size, 0, image.rgba.data(),
                                         static_cast<png_int_32>(row), nullptr)) {
        *error = path + ": PNG encoding failed: " + png.message;
        return false;
    }
    std::string bytes(size, '\0');
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(),
                                   static_cast<png_int_32>(row), nullptr)) {
        *error = path + ": PNG encoding failed: " + png.message;
        return false;
    }
    bytes.resize(size);
    try {
        writeFileAtomically(path, bytes);
    } catch (const std::exception& e) {
        *error = e.what();
        return false;
    }
    return true;
}

bool readPng(const std::string& path, Image* image, std::string* error) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str())) {
        *error = path + ": cannot read PNG: " + png.message;
        return false;
    }
    png.format = PNG_FORMAT_RGBA;
    Image out;
    out.width = static_cast<int>(png.width);
    out.height = static_cast<int>(png.height);
    out.rgba.resize(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, out.rgba.data(), 0, nullptr)) {
        *error = path + ": cannot decode PNG: " + png.message;
        png_image_free(&png);
        return false;
    }
    *image = std::move(out);
    return true;
}

ImageDiff compareImages(const Image& actual, const Image& expected, int channelTolerance,
                        Image* diffImage) {
    ImageDiff d;
    const std::size_t n = static_cast<std::size_t>(expected.width) * expected.height;
    if (actual.width != expected.width || actual.height != expected.height ||
        actual.rgba.size() != n * 4 || expected.rgba.size() != n * 4) {
        d.sizeMismatch = true;
        d.fractionOver = 1.0;
        return d;
    }
    if (diffImage) {
        diffImage->width = expected.width;
        diffImage->height = expected.height;
        diffImage->rgba.assign(n * 4, 255);
    }
    long long sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < 4; ++c) {
            const int diff = std::abs(int(actual.rgba[i * 4 + c]) - int(expected.rgba[i * 4 + c]));
            worst = std::max(worst, diff);
            sum += diff;
        }
        d.maxChannelDiff = std::max(d.maxChannelDiff, worst);
        const bool over = worst > channelTolerance;
        d.pixelsOver += over ? 1 : 0;
        if (diffImage) {
            std::uint8_t* p = &diffImage->rgba[i * 4];
            const std::uint8_t* e = &expected.rgba[i * 4];
            const auto grey = static_cast<std::uint8_t>(160 + (e[0] + e[1] + e[2]) / 12);
            p[0] = over ? 255 : grey;
            p[1] = over ? 0 : grey;
            p[2] = over ? 0 : grey;
        }
    }
    d.pixelCount = static_cast<long long>(n);
    d.meanChannelDiff = n ? static_cast<double>(sum) / (n * 4.0) : 0.0;
    d.fractionOver = n ? static_cast<double>(d.pixelsOver) / n : 0.0;
    return d;
}

} // namespace gs::render
