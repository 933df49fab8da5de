/* probe.h - shared helpers of the pixel-transfer probes (run on Mesa's
 * OSMesa/llvmpipe; see README.md in this directory). */
#ifndef PIXEL_PROBE_H
#define PIXEL_PROBE_H
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char probe_fb[64 * 64 * 4];

/* A 64x64 RGBA8 context with 24-bit depth and 8-bit stencil. */
static void probe_init(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, probe_fb, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "no OSMesa context\n");
        exit(1);
    }
    printf("# %s | %s\n", (const char *)glGetString(GL_RENDERER),
           (const char *)glGetString(GL_VERSION));
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DITHER);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

static const char *probe_err(void)
{
    switch (glGetError()) {
    case GL_NO_ERROR: return "NO_ERROR";
    case GL_INVALID_ENUM: return "INVALID_ENUM";
    case GL_INVALID_VALUE: return "INVALID_VALUE";
    case GL_INVALID_OPERATION: return "INVALID_OPERATION";
    default: return "other error";
    }
}

/* rne(clamp(f,0,1)*255), softgl's unorm8. */
static unsigned unorm8(float f)
{
    if (!(f > 0.0f)) return 0;
    if (f > 1.0f) f = 1.0f;
    return (unsigned)rintf(f * 255.0f);
}

static unsigned unorm16(float f)
{
    if (!(f > 0.0f)) return 0;
    if (f > 1.0f) f = 1.0f;
    return (unsigned)rintf(f * 65535.0f);
}

/* Uploads w*h texels to a fresh 2D texture; prints any error. */
static int tex(GLenum ifmt, int w, int h, GLenum fmt, GLenum type, const void *d)
{
    static GLuint t;
    if (!t) glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, ifmt, w, h, 0, fmt, type, d);
    const char *e = probe_err();
    if (strcmp(e, "NO_ERROR")) {
        printf("  glTexImage2D(ifmt 0x%x, fmt 0x%x, type 0x%x): %s\n", ifmt, fmt, type, e);
        return 0;
    }
    return 1;
}

static void get(GLenum fmt, GLenum type, void *out)
{
    glGetTexImage(GL_TEXTURE_2D, 0, fmt, type, out);
    const char *e = probe_err();
    if (strcmp(e, "NO_ERROR"))
        printf("  glGetTexImage(fmt 0x%x, type 0x%x): %s\n", fmt, type, e);
}

static uint32_t probe_rng = 12345;
static uint32_t rnd(void)
{
    probe_rng ^= probe_rng << 13;
    probe_rng ^= probe_rng >> 17;
    probe_rng ^= probe_rng << 5;
    return probe_rng;
}
#endif
