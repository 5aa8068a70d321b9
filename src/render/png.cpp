// SVG → PNG with librsvg (parsing, text through Pango) drawing on a cairo image surface.
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <memory>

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

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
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

    std::string png;
    if (cairo_surface_write_to_png_stream(surface.get(), append_to_string, &png) != CAIRO_STATUS_SUCCESS)
        throw RenderError("cairo cannot encode the PNG");
    return png;
}

}  // namespace osmag::render
