/* common.h - the few lines every softgl C example shares.
 *
 * Written for the softgl project.  Each example is a plain OSMesa program:
 *
 *     Example ex = example_begin(argc, argv, 256, 256);   // context + buffer
 *     ... glBegin/glEnd drawing ...
 *     return example_end(&ex);                            // glFinish + PAM file
 *
 * The image written is the OSMesa color buffer itself (the memory handed to
 * OSMesaMakeCurrent).  OSMesa's default is OSMESA_Y_UP: row 0 of that memory
 * is the bottom row of the GL window, so the PAM writer walks the rows from
 * the last to the first to put the top row first, as image files expect.
 *
 * Output format: binary PAM (netpbm "P7"), TUPLTYPE RGB_ALPHA, 8 bits per
 * channel - trivially written from C, read by the Rust comparison harness. */
#ifndef SOFTGL_EXAMPLE_COMMON_H
#define SOFTGL_EXAMPLE_COMMON_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
    OSMesaContext ctx;
    unsigned char *pixels; /* width*height RGBA8, row 0 = bottom (Y_UP) */
    int width, height;
    const char *out_path;
} Example;

/* Checks the command line (argv[1] = output .pam), creates an RGBA context
 * with a 24-bit depth and an 8-bit stencil buffer, binds a zeroed w x h
 * GL_UNSIGNED_BYTE buffer and sets the viewport to the whole buffer
 * (OSMesa does this on the first MakeCurrent anyway).  Exits on failure. */
static inline Example example_begin(int argc, char **argv, int w, int h)
{
    Example ex;
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT.pam\n", argc > 0 ? argv[0] : "example");
        exit(2);
    }
    ex.out_path = argv[1];
    ex.width = w;
    ex.height = h;
    ex.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ex.ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        exit(1);
    }
    ex.pixels = calloc((size_t)w * (size_t)h, 4);
    if (!ex.pixels) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    if (!OSMesaMakeCurrent(ex.ctx, ex.pixels, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        exit(1);
    }
    glViewport(0, 0, w, h);
    return ex;
}

/* Writes w x h RGBA8 pixels whose row 0 is the bottom row as a PAM file
 * (top row first).  Returns 0 on success, 1 on an I/O error. */
static inline int write_pam(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (int row = h - 1; row >= 0; row--)
        fwrite(rgba + (size_t)row * (size_t)w * 4, 4, (size_t)w, f);
    int bad = ferror(f);
    bad |= fclose(f) != 0;
    if (bad) {
        perror(path);
        return 1;
    }
    return 0;
}

/* glFinish, write the color buffer to argv[1], tear everything down.
 * Returns the process exit status (0 = ok). */
static inline int example_end(Example *ex)
{
    glFinish();
    int rc = write_pam(ex->out_path, ex->pixels, ex->width, ex->height);
    OSMesaDestroyContext(ex->ctx);
    free(ex->pixels);
    return rc;
}

#endif
