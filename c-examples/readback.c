/* readback.c - the image as glReadPixels returns it, 160x120.
 *
 * Written for the softgl project.  Unlike the other examples, the file
 * written is NOT the OSMesa buffer but what glReadPixels hands back:
 *   1. the whole window read as GL_RGBA / GL_UNSIGNED_BYTE;
 *   2. into that copy, a 61x43 block read from window position (13, 17)
 *      is pasted at (95, 70)  - checks the x/y offsets of the read;
 *   3. a 37x29 block from (30, 60) read as GL_RGB with the default
 *      GL_PACK_ALIGNMENT of 4 (rows of 111 bytes padded to 112) is pasted,
 *      opaque, at (4, 4)        - checks the format and the row padding.
 * The drawing itself is a few smooth shapes so that every block has
 * structure in both directions.
 *
 * Usage: readback OUTPUT.pam */
#include "common.h"
#include <string.h>

#define W 160
#define H 120

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    static unsigned char img[W * H * 4];         /* row 0 = bottom */
    static unsigned char blk[61 * 43 * 4];
    static unsigned char rgb[((37 * 3 + 3) & ~3) * 29];
    const int rgb_stride = (37 * 3 + 3) & ~3;

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_QUADS); /* a gradient over the whole window */
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex2i(0, 0);
    glColor4f(0.0f, 1.0f, 0.0f, 0.8f);
    glVertex2i(W, 0);
    glColor4f(0.0f, 0.0f, 1.0f, 0.6f);
    glVertex2i(W, H);
    glColor4f(1.0f, 1.0f, 0.0f, 0.4f);
    glVertex2i(0, H);
    glEnd();
    glBegin(GL_TRIANGLES); /* and two triangles on top */
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(10.5f, 20.25f);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(70.0f, 30.0f);
    glColor3f(0.5f, 0.0f, 1.0f);
    glVertex2f(40.0f, 100.0f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(100.0f, 10.0f);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(150.0f, 60.0f);
    glColor3f(0.2f, 0.2f, 0.2f);
    glVertex2f(90.0f, 115.0f);
    glEnd();
    glFinish();

    /* 1: the whole window (4 bytes a pixel: rows are always aligned). */
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);

    /* 2: an RGBA block, pasted elsewhere. */
    glReadPixels(13, 17, 61, 43, GL_RGBA, GL_UNSIGNED_BYTE, blk);
    for (int y = 0; y < 43; y++)
        memcpy(img + ((size_t)(70 + y) * W + 95) * 4, blk + (size_t)y * 61 * 4, 61 * 4);

    /* 3: an RGB block with padded rows, pasted with alpha 255. */
    glReadPixels(30, 60, 37, 29, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    for (int y = 0; y < 29; y++)
        for (int x = 0; x < 37; x++) {
            unsigned char *d = img + ((size_t)(4 + y) * W + 4 + x) * 4;
            const unsigned char *s = rgb + (size_t)y * rgb_stride + x * 3;
            d[0] = s[0];
            d[1] = s[1];
            d[2] = s[2];
            d[3] = 255;
        }

    int rc = write_pam(ex.out_path, img, W, H);
    OSMesaDestroyContext(ex.ctx);
    free(ex.pixels);
    return rc;
}
