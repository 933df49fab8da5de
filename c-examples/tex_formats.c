/* tex_formats.c - pixel unpacking for textures: formats, types, pixel store, 320x240.
 *
 * Written for the softgl project.  Fifteen NEAREST-magnified swatches,
 * blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over a grey checker so alpha
 * shows.  Row 1: a 7x5 GL_RGB image at GL_UNPACK_ALIGNMENT 1 (21-byte
 * rows); the same 7x5 at alignment 4 (rows padded to 24); a 5x4 window at
 * GL_UNPACK_SKIP_PIXELS 3 / SKIP_ROWS 2 of a 12x9 image
 * (GL_UNPACK_ROW_LENGTH 12); GL_BGRA bytes; GL_LUMINANCE_ALPHA bytes.
 * Row 2: GL_UNSIGNED_SHORT_5_6_5 (RGB), 4_4_4_4, 5_5_5_1 (RGBA),
 * 1_5_5_5_REV (BGRA), GL_UNSIGNED_BYTE_3_3_2 (RGB).  Row 3:
 * GL_UNSIGNED_INT_8_8_8_8 (RGBA), 8_8_8_8_REV (BGRA), 2_10_10_10_REV
 * (RGBA), GL_FLOAT RGB (values above 1 and below 0 clamp) and GL_SHORT
 * RGBA (negative values clamp to 0).  The 4x4 swatches all encode the same
 * picture (red along x, green along y, blue alternating, alpha 0.45 on the
 * top row and right column) at each format's precision; the internal
 * formats are sized 8-bit ones.
 *
 * glGetTexImage reads four of them back and the program compares the bytes
 * itself (no image of the read-back): the 7x5 RGB at GL_PACK_ALIGNMENT 1,
 * the 5_6_5 texture as 5_6_5 shorts (exact round trip), the 4_4_4_4 one as
 * RGBA bytes (each nibble times 17) and the ROW_LENGTH window as RGBA.  A
 * mismatch is printed to stderr and the exit status is 1.
 *
 * Usage: tex_formats OUTPUT.pam */
#include "common.h"
#include <string.h>

static GLuint tex[15];
static int ntex = 0, bad = 0;

static void nearest_tex(void)
{
    glBindTexture(GL_TEXTURE_2D, tex[ntex++]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* The 4x4 picture: component c of texel (x, y) in [0, 1]. */
static double pic(int x, int y, int c)
{
    switch (c) {
    case 0: return x / 3.0;
    case 1: return y / 3.0;
    case 2: return ((x + y) & 1) ? 0.9 : 0.2;
    default: return (x == 3 || y == 3) ? 0.45 : 1.0;
    }
}
static unsigned q(int x, int y, int c, int bits) { return (unsigned)(pic(x, y, c) * ((1 << bits) - 1) + 0.5); }

static void check(const char *what, const GLubyte *got, const GLubyte *want, int n)
{
    for (int i = 0; i < n; i++)
        if (got[i] != want[i]) {
            fprintf(stderr, "tex_formats: glGetTexImage %s: byte %d is %d, expected %d\n", what, i, got[i], want[i]);
            bad = 1;
            return;
        }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static GLubyte rgb75[7 * 5 * 3], pad75[24 * 5], big[12 * 9 * 3], bgra[64], la[32], b332[16];
    static GLushort s565[16], s4444[16], s5551[16], s1555[16];
    static GLuint i8888[16], i8888r[16], i1010[16];
    static GLfloat f[48];
    static GLshort sh[64];
    for (int i = 0; i < 7 * 5 * 3; i++)
        rgb75[i] = (GLubyte)(37 * i + 11);
    for (int y = 0; y < 5; y++)
        memcpy(pad75 + 24 * y, rgb75 + 21 * y, 21);
    for (int i = 0; i < 12 * 9 * 3; i++)
        big[i] = (GLubyte)((i % 3 == 0) ? 200 - i / 3 : (i % 3 == 1) ? 23 * (i / 3) : 90);
    static const float fr[4] = {0.05f, 0.37f, 0.63f, 0.93f}, fg[4] = {0.12f, 0.47f, 0.71f, 1.3f};
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++) {
            int i = 4 * y + x;
            unsigned r = q(x, y, 0, 8), g = q(x, y, 1, 8), b = q(x, y, 2, 8), a = q(x, y, 3, 8);
            bgra[4 * i] = (GLubyte)b, bgra[4 * i + 1] = (GLubyte)g, bgra[4 * i + 2] = (GLubyte)r;
            bgra[4 * i + 3] = (GLubyte)a;
            la[2 * i] = (GLubyte)(r / 2 + g / 2), la[2 * i + 1] = (GLubyte)a;
            s565[i] = (GLushort)(q(x, y, 0, 5) << 11 | q(x, y, 1, 6) << 5 | q(x, y, 2, 5));
            s4444[i] = (GLushort)(q(x, y, 0, 4) << 12 | q(x, y, 1, 4) << 8 | q(x, y, 2, 4) << 4 | q(x, y, 3, 4));
            s5551[i] = (GLushort)(q(x, y, 0, 5) << 11 | q(x, y, 1, 5) << 6 | q(x, y, 2, 5) << 1 | q(x, y, 3, 1));
            s1555[i] = (GLushort)(q(x, y, 3, 1) << 15 | q(x, y, 0, 5) << 10 | q(x, y, 1, 5) << 5 | q(x, y, 2, 5));
            b332[i] = (GLubyte)(q(x, y, 0, 3) << 5 | q(x, y, 1, 3) << 2 | q(x, y, 2, 2));
            i8888[i] = r << 24 | g << 16 | b << 8 | a;
            i8888r[i] = a << 24 | r << 16 | g << 8 | b;
            i1010[i] = q(x, y, 3, 2) << 30 | q(x, y, 2, 10) << 20 | q(x, y, 1, 10) << 10 | q(x, y, 0, 10);
            f[3 * i] = fr[x], f[3 * i + 1] = fg[y], f[3 * i + 2] = ((x + y) & 1) ? 0.88f : -0.2f;
            sh[4 * i] = (GLshort)(3000 + 9000 * x), sh[4 * i + 1] = (GLshort)(2500 + 9500 * y);
            sh[4 * i + 2] = (GLshort)(x == y ? -4000 : 20000), sh[4 * i + 3] = (GLshort)((x & 1) ? 17000 : 32767);
        }

    glGenTextures(15, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    nearest_tex();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 7, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb75);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    nearest_tex();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 7, 5, 0, GL_RGB, GL_UNSIGNED_BYTE, pad75);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 12);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    nearest_tex();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 5, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, big);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const struct { GLint ifmt; GLenum fmt, type; const void *data; } sw[12] = {
        {GL_RGBA8, GL_BGRA, GL_UNSIGNED_BYTE, bgra},
        {GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la},
        {GL_RGB8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s565},
        {GL_RGBA8, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, s4444},
        {GL_RGBA8, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, s5551},
        {GL_RGBA8, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, s1555},
        {GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, b332},
        {GL_RGBA8, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, i8888},
        {GL_RGBA8, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, i8888r},
        {GL_RGBA8, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, i1010},
        {GL_RGB8, GL_RGB, GL_FLOAT, f},
        {GL_RGBA8, GL_RGBA, GL_SHORT, sh},
    };
    for (int k = 0; k < 12; k++) {
        nearest_tex();
        glTexImage2D(GL_TEXTURE_2D, 0, sw[k].ifmt, 4, 4, 0, sw[k].fmt, sw[k].type, sw[k].data);
    }

    /* Read-backs. */
    GLubyte got[12 * 9 * 4], want[12 * 9 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, got);
    check("RGB 7x5", got, rgb75, 7 * 5 * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, got);
    check("5_6_5", got, (const GLubyte *)s565, 32);
    glBindTexture(GL_TEXTURE_2D, tex[6]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    for (int i = 0; i < 16; i++)
        for (int c = 0; c < 4; c++)
            want[4 * i + c] = (GLubyte)(17 * ((s4444[i] >> (12 - 4 * c)) & 15));
    check("4_4_4_4", got, want, 64);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 5; x++) {
            for (int c = 0; c < 3; c++)
                want[4 * (5 * y + x) + c] = big[3 * (12 * (y + 2) + x + 3) + c];
            want[4 * (5 * y + x) + 3] = 255;
        }
    check("ROW_LENGTH window", got, want, 5 * 4 * 4);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.6f, 0.6f, 0.6f);
    glBegin(GL_QUADS);
    for (int y = 0; y < 24; y++)
        for (int x = (y & 1); x < 32; x += 2) {
            glVertex2f(10.0f * (float)x, 10.0f * (float)y);
            glVertex2f(10.0f * (float)x + 10.0f, 10.0f * (float)y);
            glVertex2f(10.0f * (float)x + 10.0f, 10.0f * (float)y + 10.0f);
            glVertex2f(10.0f * (float)x, 10.0f * (float)y + 10.0f);
        }
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (int k = 0; k < 15; k++) {
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        float x0 = 64.0f * (float)(k % 5) + 4.37f, y0 = 240.0f - 80.0f * (float)(k / 5 + 1) + 8.21f;
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f(x0, y0);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2f(x0 + 56.0f, y0);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2f(x0 + 56.0f, y0 + 64.0f);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2f(x0, y0 + 64.0f);
        glEnd();
    }

    glDeleteTextures(15, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_formats: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return bad ? 1 : rc;
}
