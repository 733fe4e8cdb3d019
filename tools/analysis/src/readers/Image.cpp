#include "denseBed/analysis/readers/Image.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <cerrno>

#include <jpeglib.h>
#include <png.h>

#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis::readers {

Image::Image(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) : width(w), height(h) {
    rgb.resize(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
        rgb[i] = r;
        rgb[i + 1] = g;
        rgb[i + 2] = b;
    }
}

namespace {

Image readPng(const std::string& path) {
    png_image img;
    std::memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path.c_str()))
        throwInputError(path, 0, std::string("not a readable PNG image (libpng: ") + img.message + ")");
    img.format = PNG_FORMAT_RGB;
    Image out;
    out.width = static_cast<int>(img.width);
    out.height = static_cast<int>(img.height);
    out.rgb.resize(PNG_IMAGE_SIZE(img));
    if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
        std::string msg = img.message;
        png_image_free(&img);
        throwInputError(path, 0, "corrupt or truncated PNG image (libpng: " + msg + ")");
    }
    return out;
}

struct JpegError {
    jpeg_error_mgr mgr;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void jpegErrorExit(j_common_ptr cinfo) {
    auto* e = reinterpret_cast<JpegError*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, e->message);
    std::longjmp(e->jump, 1);
}

void jpegMessage(j_common_ptr cinfo, int level) {
    // Warnings (level -1: corrupt data, premature end of file) are errors here; traces are ignored.
    if (level < 0) {
        auto* e = reinterpret_cast<JpegError*>(cinfo->err);
        if (cinfo->err->num_warnings++ == 0) (*cinfo->err->format_message)(cinfo, e->message);
    }
}

Image readJpeg(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throwInputError(path, 0, "cannot open the image (" + std::string(std::strerror(errno)) + ")");
    Image out;
    jpeg_decompress_struct cinfo;
    JpegError err;
    cinfo.err = jpeg_std_error(&err.mgr);
    err.mgr.error_exit = jpegErrorExit;
    err.mgr.emit_message = jpegMessage;
    err.message[0] = '\0';
    if (setjmp(err.jump)) {
        jpeg_destroy_decompress(&cinfo);
        std::fclose(f);
        throwInputError(path, 0, std::string("corrupt or truncated JPEG image (libjpeg: ") + err.message + ")");
    }
    jpeg_create_decompress(&cinfo);
    jpeg_stdio_src(&cinfo, f);
    jpeg_read_header(&cinfo, TRUE);
    cinfo.out_color_space = JCS_RGB;
    jpeg_start_decompress(&cinfo);
    out.width = static_cast<int>(cinfo.output_width);
    out.height = static_cast<int>(cinfo.output_height);
    out.rgb.resize(3 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = out.rgb.data() + 3 * static_cast<std::size_t>(cinfo.output_scanline) * out.width;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    const bool warned = err.mgr.num_warnings > 0;
    jpeg_destroy_decompress(&cinfo);
    std::fclose(f);
    if (warned) throwInputError(path, 0, std::string("corrupt or truncated JPEG image (libjpeg: ") + err.message + ")");
    return out;
}

}  // namespace

Image readImage(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throwInputError(path, 0, "cannot open the image (" + std::string(std::strerror(errno)) + ")");
    unsigned char sig[8] = {};
    std::size_t n = std::fread(sig, 1, 8, f);
    std::fclose(f);
    if (n >= 8 && !png_sig_cmp(sig, 0, 8)) return readPng(path);
    if (n >= 3 && sig[0] == 0xFF && sig[1] == 0xD8 && sig[2] == 0xFF) return readJpeg(path);
    throwInputError(path, 0, "not a PNG or JPEG image (unknown file signature)");
}

void writePng(const std::string& path, const Image& image) {
    png_image img;
    std::memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = static_cast<png_uint_32>(image.width);
    img.height = static_cast<png_uint_32>(image.height);
    img.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&img, path.c_str(), 0, image.rgb.data(), 0, nullptr))
        throwInputError(path, 0, std::string("cannot write the PNG image (libpng: ") + img.message + ")");
}

void writeJpeg(const std::string& path, const Image& image, int quality) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throwInputError(path, 0, "cannot write the image (" + std::string(std::strerror(errno)) + ")");
    jpeg_compress_struct cinfo;
    JpegError err;
    cinfo.err = jpeg_std_error(&err.mgr);
    err.mgr.error_exit = jpegErrorExit;
    if (setjmp(err.jump)) {
        jpeg_destroy_compress(&cinfo);
        std::fclose(f);
        throwInputError(path, 0, std::string("cannot write the JPEG image (libjpeg: ") + err.message + ")");
    }
    jpeg_create_compress(&cinfo);
    jpeg_stdio_dest(&cinfo, f);
    cinfo.image_width = static_cast<JDIMENSION>(image.width);
    cinfo.image_height = static_cast<JDIMENSION>(image.height);
    cinfo.input_components = 3;
    cinfo.in_color_space = JCS_RGB;
    jpeg_set_defaults(&cinfo);
    jpeg_set_quality(&cinfo, quality, TRUE);
    for (int c = 0; c < cinfo.num_components; ++c) {  // no chroma subsampling: colour classes survive
        cinfo.comp_info[c].h_samp_factor = 1;
        cinfo.comp_info[c].v_samp_factor = 1;
    }
    jpeg_start_compress(&cinfo, TRUE);
    while (cinfo.next_scanline < cinfo.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(image.rgb.data() + 3 * static_cast<std::size_t>(cinfo.next_scanline) * image.width);
        jpeg_write_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_compress(&cinfo);
    jpeg_destroy_compress(&cinfo);
    std::fclose(f);
}

}  // namespace denseBed::analysis::readers
