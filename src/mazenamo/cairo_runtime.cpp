// The cairo functions Flax draws with, loaded when the first picture is drawn rather than when
// the program starts.
//
// Why: libcairo brings 17 more shared libraries (pixman, freetype, fontconfig, png, the X client
// libraries, ...), and the dynamic loader mapping and relocating them cost every `flax` process
// about 7 ms of CPU at start-up (`perf stat -r 40` on an empty program linked with and without
// -lcairo: 3.7-4.0 ms against 10.7-12.4 ms), although only the drawing commands use them: a
// `flax plan` of a 10x10 maze takes 100-150 ms in all. So the rooms that draw (mazenamo, scene)
// compile against cairo's headers but do not link it; this file defines each cairo function they
// call as a forwarder to the real one, which it looks up with dlopen()/dlsym() on first use.
//
// The forwarders have hidden visibility: they satisfy the calls inside the program (or the Python
// module) and are never exported, so the loaded libcairo, whose own calls bind inside itself,
// never sees them. A program that links libcairo itself (the tests that read PNGs back) is fine
// too: whichever definition a call binds to ends in the same library.
//
// Adding a cairo call to the renderers: add its forwarder below (the compiler checks the
// signature against cairo.h; the link fails when one is missing).
#pragma GCC visibility push(hidden)
#include <cairo-svg.h>
#include <cairo.h>
#pragma GCC visibility pop

#include <dlfcn.h>

#include <string>

#include "flax/errors.hpp"

namespace {

// The functions, with their parameter lists and the arguments that forward them.
#define FLAX_CAIRO_FUNCTIONS(X)                                                                   \
  X(void, cairo_arc, (cairo_t * cr, double xc, double yc, double r, double a1, double a2),       \
    (cr, xc, yc, r, a1, a2))                                                                     \
  X(void, cairo_clip, (cairo_t * cr), (cr))                                                      \
  X(void, cairo_close_path, (cairo_t * cr), (cr))                                                \
  X(cairo_t*, cairo_create, (cairo_surface_t * target), (target))                                \
  X(void, cairo_destroy, (cairo_t * cr), (cr))                                                   \
  X(void, cairo_fill, (cairo_t * cr), (cr))                                                      \
  X(void, cairo_fill_preserve, (cairo_t * cr), (cr))                                             \
  X(cairo_surface_t*, cairo_image_surface_create, (cairo_format_t format, int width, int height), \
    (format, width, height))                                                                     \
  X(void, cairo_line_to, (cairo_t * cr, double x, double y), (cr, x, y))                         \
  X(void, cairo_move_to, (cairo_t * cr, double x, double y), (cr, x, y))                         \
  X(void, cairo_paint, (cairo_t * cr), (cr))                                                     \
  X(void, cairo_rectangle, (cairo_t * cr, double x, double y, double w, double h),               \
    (cr, x, y, w, h))                                                                            \
  X(void, cairo_restore, (cairo_t * cr), (cr))                                                   \
  X(void, cairo_rotate, (cairo_t * cr, double angle), (cr, angle))                               \
  X(void, cairo_save, (cairo_t * cr), (cr))                                                      \
  X(void, cairo_select_font_face,                                                                \
    (cairo_t * cr, const char* family, cairo_font_slant_t slant, cairo_font_weight_t weight),    \
    (cr, family, slant, weight))                                                                 \
  X(void, cairo_set_dash, (cairo_t * cr, const double* dashes, int count, double offset),        \
    (cr, dashes, count, offset))                                                                 \
  X(void, cairo_set_font_size, (cairo_t * cr, double size), (cr, size))                          \
  X(void, cairo_set_line_cap, (cairo_t * cr, cairo_line_cap_t cap), (cr, cap))                   \
  X(void, cairo_set_line_join, (cairo_t * cr, cairo_line_join_t join), (cr, join))               \
  X(void, cairo_set_line_width, (cairo_t * cr, double width), (cr, width))                       \
  X(void, cairo_set_source_rgb, (cairo_t * cr, double r, double g, double b), (cr, r, g, b))     \
  X(void, cairo_set_source_rgba, (cairo_t * cr, double r, double g, double b, double a),         \
    (cr, r, g, b, a))                                                                            \
  X(void, cairo_show_text, (cairo_t * cr, const char* utf8), (cr, utf8))                         \
  X(void, cairo_stroke, (cairo_t * cr), (cr))                                                    \
  X(void, cairo_surface_destroy, (cairo_surface_t * surface), (surface))                         \
  X(void, cairo_surface_finish, (cairo_surface_t * surface), (surface))                          \
  X(void, cairo_surface_flush, (cairo_surface_t * surface), (surface))                           \
  X(cairo_status_t, cairo_surface_status, (cairo_surface_t * surface), (surface))                \
  X(cairo_status_t, cairo_surface_write_to_png, (cairo_surface_t * surface, const char* file),   \
    (surface, file))                                                                             \
  X(cairo_status_t, cairo_surface_write_to_png_stream,                                           \
    (cairo_surface_t * surface, cairo_write_func_t write, void* closure),                        \
    (surface, write, closure))                                                                   \
  X(cairo_surface_t*, cairo_svg_surface_create, (const char* file, double width, double height), \
    (file, width, height))                                                                       \
  X(void, cairo_text_extents, (cairo_t * cr, const char* utf8, cairo_text_extents_t* extents),   \
    (cr, utf8, extents))                                                                         \
  X(void, cairo_translate, (cairo_t * cr, double tx, double ty), (cr, tx, ty))

struct Cairo {
#define FLAX_CAIRO_POINTER(ret, name, params, args) ret(*name) params = nullptr;
  FLAX_CAIRO_FUNCTIONS(FLAX_CAIRO_POINTER)
#undef FLAX_CAIRO_POINTER
};

// The library's soname, the one its Debian package (libcairo2) installs.
constexpr const char* kLibrary = "libcairo.so.2";

Cairo load() {
  void* library = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw flax::FlaxError(flax::ExitCode::kBadInput,
                          std::string("drawing needs the cairo library, which did not load (") +
                              (why ? why : kLibrary) + "); on Debian: apt install libcairo2");
  }
  Cairo table;
#define FLAX_CAIRO_LOOKUP(ret, name, params, args)                                              \
  table.name = reinterpret_cast<ret(*) params>(dlsym(library, #name));                           \
  if (table.name == nullptr) {                                                                   \
    throw flax::FlaxError(flax::ExitCode::kBadInput,                                             \
                          std::string(kLibrary) + " has no " #name " (cairo older than 1.16?)"); \
  }
  FLAX_CAIRO_FUNCTIONS(FLAX_CAIRO_LOOKUP)
#undef FLAX_CAIRO_LOOKUP
  return table;  // the library stays loaded for the rest of the process
}

// Loaded once, on the first call of any of them; a failed load is tried again on the next call
// (and reported again).
const Cairo& cairo() {
  static const Cairo table = load();
  return table;
}

}  // namespace

#pragma GCC visibility push(hidden)
extern "C" {
#define FLAX_CAIRO_FORWARD(ret, name, params, args) \
  ret name params { return cairo().name args; }
FLAX_CAIRO_FUNCTIONS(FLAX_CAIRO_FORWARD)
#undef FLAX_CAIRO_FORWARD
}
#pragma GCC visibility pop
