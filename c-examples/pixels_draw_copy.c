/* pixels_draw_copy.c - pixel rectangles and bitmaps (GL 1.5 §3.6, §3.7,
 * §4.3): glDrawPixels of several formats and types at positive, negative
 * and fractional zoom, pixel transfer (scale/bias, colour-index maps),
 * glCopyPixels onto an overlapping rectangle, glBitmap glyphs advancing the
 * raster position, glWindowPos and glRasterPos, and depth / stencil
 * glDrawPixels steering later draws.  Written for the softgl project.
 *
 * Zoom factors are chosen so that no group boundary falls exactly on a pixel
 * centre (k * zoom is never an odd multiple of 0.5), where the spec leaves
 * the pixel to either group. */
#include "common.h"
#include <string.h>

#define W 256
#define H 192

static unsigned char rgba_img[16 * 12 * 4];
static unsigned short rgb565_img[12 * 10];
static float lum_img[10 * 8];
static GLuint bgra_img[8 * 8];
static unsigned char index_img[8 * 8];
static float depth_img[40 * 30];
static unsigned char stencil_img[48 * 32];

/* 8x8 glyphs, one byte per row, bottom row first. */
static const GLubyte glyphs[4][8] = {
    {0x00, 0x66, 0x66, 0x7e, 0x66, 0x66, 0x3c, 0x18}, /* A */
    {0x00, 0x7c, 0x66, 0x66, 0x7c, 0x66, 0x66, 0x7c}, /* B */
    {0x00, 0x3c, 0x66, 0x60, 0x60, 0x60, 0x66, 0x3c}, /* C */
    {0x00, 0x18, 0x18, 0x18, 0x18, 0x7e, 0x5a, 0x7e}, /* T-ish */
};

static void fill_images(void)
{
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            unsigned char *p = rgba_img + (y * 16 + x) * 4;
            p[0] = (unsigned char)(x * 16 + 8);
            p[1] = (unsigned char)(y * 20 + 10);
            p[2] = (unsigned char)((x ^ y) & 1 ? 230 : 40);
            p[3] = (unsigned char)(128 + x * 8);
        }
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 12; x++)
            rgb565_img[y * 12 + x] =
                (unsigned short)(((x * 31 / 11) << 11) | ((y * 63 / 9) << 5) | ((x + y) & 31));
    for (int i = 0; i < 10 * 8; i++)
        lum_img[i] = (float)((i * 37) % 80) / 79.0f;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            /* 8_8_8_8_REV with BGRA: A in the high byte, then R, G, B. */
            bgra_img[y * 8 + x] = 0xff000000u | ((unsigned)(x * 32) << 16) |
                                  ((unsigned)(255 - y * 32) << 8) | 0x80u;
    for (int i = 0; i < 64; i++)
        index_img[i] = (unsigned char)(i % 4);
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 40; x++)
            depth_img[y * 40 + x] = (x < 20) ? 0.2f : 0.8f;
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 48; x++)
            stencil_img[y * 48 + x] = (unsigned char)(((x / 8) + (y / 8)) & 1 ? 3 : 1);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    fill_images();

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.12f, 0.12f, 0.16f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* 1. RGBA/UNSIGNED_BYTE at zoom 1, then zoom 2.2 x 1.2, via glRasterPos. */
    glRasterPos2i(4, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba_img);
    glPixelZoom(2.2f, 1.2f);
    glRasterPos2i(24, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba_img);

    /* 2. Negative zoom: mirrored in x and y, drawn down-left from the raster pos. */
    glPixelZoom(-1.4f, -2.2f);
    glWindowPos2i(100, 40);
    glDrawPixels(12, 10, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgb565_img);

    /* 3. Fractional zoom, LUMINANCE/FLOAT with row length and skips. */
    glPixelZoom(0.6f, 0.8f);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 10);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glWindowPos2i(110, 4);
    glDrawPixels(8, 7, GL_LUMINANCE, GL_FLOAT, lum_img);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

    /* 4. BGRA/8_8_8_8_REV at zoom 3 x 2 through scale and bias, blended. */
    glPixelZoom(3.0f, 2.0f);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glWindowPos2i(130, 4);
    glDrawPixels(8, 8, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, bgra_img);
    glDisable(GL_BLEND);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);

    /* 5. COLOR_INDEX through the I_TO_RGBA maps. */
    {
        GLfloat r[4] = {1.0f, 0.0f, 0.2f, 0.9f};
        GLfloat g[4] = {0.1f, 0.8f, 0.2f, 0.9f};
        GLfloat b[4] = {0.1f, 0.1f, 1.0f, 0.2f};
        GLfloat a[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, g);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, b);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, a);
        glPixelZoom(4.0f, 4.0f);
        glWindowPos2i(160, 4);
        glDrawPixels(8, 8, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index_img);
    }
    glPixelZoom(1.0f, 1.0f);

    /* 6. glCopyPixels of the first image onto an overlapping rectangle,
     *    and once more at zoom 1.6 x -1.2 (flipped). */
    glWindowPos2i(9, 7);
    glCopyPixels(4, 4, 16, 12, GL_COLOR);
    glPixelZoom(1.6f, -1.2f);
    glWindowPos2i(200, 70);
    glCopyPixels(24, 4, 30, 14, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);

    /* 7. Bitmap text: the raster colour is the colour at glRasterPos time,
     *    each glyph advances the raster position; an empty bitmap moves it. */
    glColor3f(1.0f, 0.85f, 0.2f);
    glWindowPos2f(6.3f, 100.7f);
    glColor3f(0.0f, 0.0f, 1.0f); /* not the raster colour */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < 12; i++)
        glBitmap(8, 8, 0.0f, 0.0f, 9.0f, i % 3 == 2 ? 1.0f : 0.0f, glyphs[i % 4]);
    glBitmap(0, 0, 0.0f, 0.0f, 10.0f, -12.0f, NULL);
    glColor3f(0.3f, 1.0f, 0.6f);
    glRasterPos2f(20.4f, 80.2f);
    for (int i = 0; i < 6; i++)
        glBitmap(8, 8, 2.5f, 1.5f, 11.5f, 0.0f, glyphs[(i + 1) % 4]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* 8. Depth DrawPixels: a 40x30 depth block (0.2 | 0.8), zoom 2, then a
     *    quad at depth 0.5 (z = 0 in this ortho) with GL_LESS shows only
     *    over the 0.8 half. Colour writes off for the depth draw. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glPixelZoom(2.0f, 2.0f);
    glWindowPos2i(60, 110);
    glDrawPixels(40, 30, GL_DEPTH_COMPONENT, GL_FLOAT, depth_img);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LESS);
    glColor3f(0.9f, 0.3f, 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(50, 100, 0);
    glVertex3f(150, 100, 0);
    glVertex3f(150, 185, 0);
    glVertex3f(50, 185, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* 9. Stencil DrawPixels (a checker of 1 and 3, write mask 0xff), then a
     *    quad drawn where stencil == 3. */
    glPixelZoom(1.0f, 1.0f);
    glWindowPos2i(170, 120);
    glDrawPixels(48, 32, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil_img);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    glColor3f(0.2f, 0.7f, 1.0f);
    glRectf(160, 110, 230, 160);
    glDisable(GL_STENCIL_TEST);

    /* 10. A DrawPixels with fog: the fragments take the raster distance,
     *     0 after glWindowPos (fog factor 2/3 here). */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -1.0f);
    glFogf(GL_FOG_END, 2.0f);
    {
        GLfloat fc[4] = {0.0f, 0.4f, 0.0f, 1.0f};
        glFogfv(GL_FOG_COLOR, fc);
    }
    glWindowPos2i(190, 88);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba_img);
    glDisable(GL_FOG);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* 11. Texturing: a 2x2 texture modulates the DrawPixels fragments at
     *     the raster texture coordinates (textured glBitmap crashes Mesa
     *     22.3.6's OSMesa, so it is not shown). */
    {
        static const unsigned char tex[16] = {255, 64, 64, 255, 64, 255, 64, 255,
                                              64, 64, 255, 255, 255, 255, 64, 255};
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
        glTexCoord2f(0.75f, 0.25f);
        glWindowPos2i(212, 168);
        glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba_img);
        glDisable(GL_TEXTURE_2D);
    }

    /* An invalid raster position draws nothing. */
    glRasterPos3f(3.0f, 0.0f, 0.0f);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba_img);
    glBitmap(8, 8, 0, 0, 1, 1, glyphs[0]);

    return example_end(&ex);
}
