// SVG → PNG with librsvg (parsing, text through Pango) drawing on a cairo image surface,
// encoded by libpng at a fast compression level (cairo's own encoder spends more time
// compressing than librsvg spends drawing).
#include <cairo.h>
#include <librsvg/rsvg.h>
#include <png.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "osmag/render/picture.hpp"

namespace osmag::render {
namespace {

struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
    void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct HandleDeleter {
    void operator()(RsvgHandle* h) const { g_object_unref(h); }
};

void append_to_string(png_structp png, png_bytep data, png_size_t length) {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void flush_nothing(png_structp) {}
// libpng reports errors by longjmp: the message is kept, and the frame it jumps to has
// only plain data (no destructors to skip).
void png_failed(png_structp png, png_const_charp message) {
    auto* text = static_cast<char*>(png_get_error_ptr(png));
    std::snprintf(text, 256, "%s", message ? message : "unknown error");
    png_longjmp(png, 1);
}
void png_warned(png_structp, png_const_charp) {}

bool write_rows(png_structp png, png_infop info, const unsigned char* data, int width, int height, int stride,
                png_bytep row) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // Flat colours and text: the Sub filter at zlib's fastest level is small and quick.
    png_set_compression_level(png, Z_BEST_SPEED);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y) {
        // RGB24: native-endian 0x00RRGGBB words.
        const auto* pixels = reinterpret_cast<const std::uint32_t*>(data + std::size_t(y) * std::size_t(stride));
        for (int x = 0; x < width; ++x) {
            const std::uint32_t p = pixels[x];
            row[std::size_t(x) * 3] = png_byte(p >> 16);
            row[std::size_t(x) * 3 + 1] = png_byte(p >> 8);
            row[std::size_t(x) * 3 + 2] = png_byte(p);
        }
        png_write_row(png, row);
    }
    png_write_end(png, info);
    return true;
}

/// An RGB24 cairo surface as an 8-bit RGB PNG.
std::string encode_png(cairo_surface_t* surface) {
    const int width = cairo_image_surface_get_width(surface), height = cairo_image_surface_get_height(surface);
    std::string out;
    std::vector<png_byte> row(std::size_t(width) * 3);
    char message[256] = "unknown error";
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, message, png_failed, png_warned);
    if (!png) throw RenderError("libpng cannot start");
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw RenderError("libpng cannot start");
    }
    png_set_write_fn(png, &out, append_to_string, flush_nothing);
    const bool written = write_rows(png, info, cairo_image_surface_get_data(surface), width, height,
                                    cairo_image_surface_get_stride(surface), row.data());
    png_destroy_write_struct(&png, &info);
    if (!written) throw RenderError(std::string("libpng cannot encode the PNG: ") + message);
    return out;
}

std::string take_message(GError* error, const char* fallback) {
    std::string message = error && error->message ? error->message : fallback;
    if (error) g_error_free(error);
    return message;
}

}  // namespace

std::string svg_to_png(const std::string& svg, int width, int height) {
    if (width <= 0 || height <= 0) throw RenderError("PNG size must be positive");
    // 4 bytes a pixel in memory: refuse what would take gigabytes rather than exhaust memory.
    if (double(width) * double(height) > max_png_pixels)
        throw RenderError("a " + std::to_string(width) + "x" + std::to_string(height) +
                          " PNG is too big (at most 100 million pixels); use a smaller --width or SVG");
    GError* error = nullptr;
    std::unique_ptr<RsvgHandle, HandleDeleter> handle(
        rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), gsize(svg.size()), &error));
    if (!handle) throw RenderError("librsvg cannot read the SVG: " + take_message(error, "unknown error"));

    std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
        throw RenderError("cairo cannot make a " + std::to_string(width) + "x" + std::to_string(height) + " image");
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    // An opaque white page (RGB24: no alpha channel, a smaller and faster PNG).
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    const RsvgRectangle viewport{0, 0, double(width), double(height)};
    if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error))
        throw RenderError("librsvg cannot draw the SVG: " + take_message(error, "unknown error"));
    cairo_surface_flush(surface.get());

    return encode_png(surface.get());
}

}  // namespace osmag::render
