#pragma once
// 8-bit RGB images: PNG read/write through libpng (simplified API), JPEG read/write through libjpeg
// (Debian's libjpeg62-turbo). Corrupt or truncated files (libjpeg warnings included) throw
// AnalysisError naming the file and the library's message.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace denseBed::analysis::readers {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel, row 0 at the top
    Image() = default;
    Image(int w, int h, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0);
    std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
    const std::uint8_t* pixel(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
};

// PNG or JPEG, by the file's signature.
Image readImage(const std::string& path);
void writePng(const std::string& path, const Image& image);
void writeJpeg(const std::string& path, const Image& image, int quality = 95);

}  // namespace denseBed::analysis::readers
