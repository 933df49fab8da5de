/*
 * softgl: off-screen rendering into client memory, with the API of Mesa's
 * OSMesa interface (GL/osmesa.h), so programs written for libOSMesa build
 * and run unchanged on softgl. Written for softgl; hand-maintained (not
 * generated). Values and types match Mesa's osmesa.h exactly, because
 * programs linked against libOSMesa.so.8 pass them straight through.
 *
 * Usage: create a context with OSMesaCreateContext*(), bind it and a
 * client-allocated colour buffer with OSMesaMakeCurrent(), then use GL
 * as usual; the image is in that buffer after glFinish().
 */

/* Same guard as Mesa's header: including both never declares twice. */
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The OSMesa interface revision this header matches (Mesa's numbering,
 * which programs test to detect OSMesaCreateContextAttribs and friends). */
#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Pixel formats for OSMesaCreateContext*() and OSMESA_FORMAT. */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4
#define OSMESA_RGB_565 0x5

/* OSMesaPixelStore() parameters. */
#define OSMESA_ROW_LENGTH 0x10
#define OSMESA_Y_UP 0x11

/* OSMesaGetIntegerv() parameters. */
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

/* OSMesaCreateContextAttribs() attribute names and values. */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* An opaque context handle (the struct tag is Mesa's, so the pointer types
 * are compatible). */
typedef struct osmesa_context *OSMesaContext;

/* A context drawing into buffers of the given format (OSMESA_RGBA, ...),
 * with the implementation's default depth, stencil and accum sizes. sharelist
 * shares display lists and textures with another context, or is NULL.
 * Returns NULL on failure. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContext(GLenum format, OSMesaContext sharelist);

/* Like OSMesaCreateContext with explicit depth, stencil and accum sizes. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                       GLint accumBits, OSMesaContext sharelist);

/* attribList: (OSMESA_* name, value) pairs ended by 0. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);

GLAPI void GLAPIENTRY
OSMesaDestroyContext(OSMesaContext ctx);

/* Binds ctx to this thread and to buffer (width x height pixels of the
 * context's format, components of the given type, e.g. GL_UNSIGNED_BYTE).
 * Returns GL_TRUE on success. */
GLAPI GLboolean GLAPIENTRY
OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                  GLsizei width, GLsizei height);

GLAPI OSMesaContext GLAPIENTRY
OSMesaGetCurrentContext(void);

/* Sets OSMESA_ROW_LENGTH or OSMESA_Y_UP of the current context. */
GLAPI void GLAPIENTRY
OSMesaPixelStore(GLint pname, GLint value);

GLAPI void GLAPIENTRY
OSMesaGetIntegerv(GLint pname, GLint *value);

/* The depth buffer of c; returns GL_FALSE (outputs zeroed) if it has none. */
GLAPI GLboolean GLAPIENTRY
OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                     GLint *bytesPerValue, void **buffer);

/* The colour buffer bound to c by OSMesaMakeCurrent. */
GLAPI GLboolean GLAPIENTRY
OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                     GLint *format, void **buffer);

/* A generic function pointer, cast to the right type before calling. The
 * empty parameter list is Mesa's spelling, kept for type compatibility. */
typedef void (*OSMESAproc)();

/* The address of a gl* or OSMesa* function by name, or NULL. */
GLAPI OSMESAproc GLAPIENTRY
OSMesaGetProcAddress(const char *funcName);

/* Whether fragment colours are clamped to [0, 1]. */
GLAPI void GLAPIENTRY
OSMesaColorClamp(GLboolean enable);

/* Enables a named post-processing filter (a Mesa gallium feature). */
GLAPI void GLAPIENTRY
OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                  unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
