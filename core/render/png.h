#pragma once
// PNG files of RGBA8 images (libpng) and a tolerant image comparison for golden tests.
#include <cstdint>
#include <string>
#include <vector>

namespace gs::render {

/// RGBA8, rows top-down, width * height * 4 bytes.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

/// Writes an 8-bit RGBA PNG (atomically: temporary file, then rename). False with *error set
/// naming the path on failure.
bool writePng(const std::string& path, const Image& image, std::string* error);
/// Reads any PNG, converted to RGBA8. False with *error set naming the path on failure.
bool readPng(const std::string& path, Image* image, std::string* error);

struct ImageDiff {
    bool sizeMismatch = false;
    int maxChannelDiff = 0;       ///< largest |a - b| over all pixels and channels
    double meanChannelDiff = 0.0; ///< mean |a - b| over all channels
    long long pixelsOver = 0;     ///< pixels with some channel differing by > tolerance
    long long pixelCount = 0;
    double fractionOver = 0.0; ///< pixelsOver / pixelCount (1 on size mismatch)

    bool within(double maxFractionOver) const {
        return !sizeMismatch && fractionOver <= maxFractionOver;
    }
};

/// Compares per channel with the given tolerance. If diffImage is given it receives, for
/// equal sizes, the expected image faded to grey with pixels over tolerance in red.
ImageDiff compareImages(const Image& actual, const Image& expected, int channelTolerance,
                        Image* diffImage = nullptr);

} // namespace gs::render
