/* pixels.c - errors and queries of the raster position, pixel rectangles,
 * bitmaps, colour buffer selection and the accumulation buffer (GL 1.5
 * §2.13, §3.6-3.7, §4.2, §4.3), through the C ABI. Run on softgl and on
 * Mesa (argv[1] == "mesa"): the same expectations hold on both. Written
 * for the softgl project. */
#include "check.h"
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>

static int near(float a, float b) { return fabsf(a - b) < 1e-4f; }

static void read1(int x, int y, unsigned char *p)
{
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
}

static void raster_pos(void)
{
    GLfloat f[4];
    GLint v;
    GLboolean b;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    CHECK(f[0] == 0 && f[1] == 0 && f[2] == 0 && f[3] == 1, "initial raster position");
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b);
    CHECK(b == GL_TRUE, "initial raster position valid");

    /* identity matrices, 64x64 viewport: (0.5, -0.5, 0) -> (48, 16, 0.5) */
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glTexCoord4f(1, 2, 3, 4);
    glRasterPos3f(0.5f, -0.5f, 0.0f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    CHECK(near(f[0], 48) && near(f[1], 16) && near(f[2], 0.5f) && near(f[3], 1),
          "glRasterPos3f window coordinates");
    glGetFloatv(GL_CURRENT_RASTER_COLOR, f);
    CHECK(near(f[0], 0.25f) && near(f[1], 0.5f) && near(f[2], 0.75f), "raster colour");
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, f);
    CHECK(f[0] == 1 && f[1] == 2 && f[2] == 3 && f[3] == 4, "raster texture coordinates");
    {
        GLint iv[2] = {0, 0};
        GLshort sv[3] = {0, 0, 0};
        GLdouble dv[4] = {0, 0, 0, 2};
        glRasterPos2iv(iv);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
        CHECK(near(f[0], 32) && near(f[1], 32), "glRasterPos2iv");
        glRasterPos3sv(sv);
        glRasterPos4dv(dv);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
        CHECK(near(f[0], 32) && near(f[3], 2), "glRasterPos4dv keeps w");
    }
    /* Outside the view volume: invalid, the rest unchanged. */
    glRasterPos2f(2.0f, 0.0f);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &v);
    CHECK(v == 0, "raster position outside the view volume is invalid");
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    CHECK(near(f[0], 32) && near(f[3], 2), "invalid raster position keeps the old one");

    /* glWindowPos: valid again, z through the depth range, clamped colour. */
    glDepthRange(0.2, 0.6);
    glColor4f(2.0f, -1.0f, 0.5f, 1.0f);
    glWindowPos3f(-5.5f, 100.25f, 0.5f);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &v);
    CHECK(v == 1, "glWindowPos makes the raster position valid");
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    CHECK(near(f[0], -5.5f) && near(f[1], 100.25f) && near(f[2], 0.4f) && f[3] == 1,
          "glWindowPos3f coordinates and depth range");
    glGetFloatv(GL_CURRENT_RASTER_COLOR, f);
    CHECK(f[0] == 1 && f[1] == 0 && near(f[2], 0.5f), "glWindowPos clamps the colour");
    glWindowPos3d(1, 1, 2.0);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    CHECK(near(f[2], 0.6f), "glWindowPos clamps z to [0,1]");
    glDepthRange(0, 1);
    {
        GLint iv[2] = {3, 4};
        glWindowPos2iv(iv);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
        CHECK(f[0] == 3 && f[1] == 4 && f[2] == 0, "glWindowPos2iv");
        glGetFloatv(GL_CURRENT_RASTER_DISTANCE, f);
        CHECK(f[0] == 0, "glWindowPos distance 0 (fog from depth)");
    }
    /* The raster distance is the eye distance. */
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.3f, 0.4f, 0.0f);
    glRasterPos2f(0, 0);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, f);
    CHECK(near(f[0], 0.5f), "raster distance is the Euclidean eye distance");
    glLoadIdentity();

    glBegin(GL_POINTS);
    glRasterPos2f(0, 0);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glRasterPos inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glWindowPos2f(0, 0);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glWindowPos inside glBegin/glEnd");
}

static void draw_pixels(void)
{
    unsigned char px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 9};
    unsigned char p[4];
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawPixels negative width");
    glDrawPixels(1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawPixels bad format");
    glDrawPixels(1, 1, GL_RGBA, GL_TEXTURE_2D, px);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawPixels bad type");
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, px);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawPixels GL_BITMAP with GL_RGBA");
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px);
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawPixels packed type / format mismatch");
    glBegin(GL_POINTS);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawPixels inside glBegin/glEnd");
    glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_NO_ERROR, "glDrawPixels 0x0");

    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(10, 10);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_NO_ERROR, "glDrawPixels RGBA");
    read1(11, 11, p);
    CHECK(p[0] == 9 && p[3] == 9, "glDrawPixels puts the last group top right");
    read1(10, 10, p);
    CHECK(p[0] == 255 && p[1] == 0, "glDrawPixels puts the first group bottom left");

    /* Zoom */
    GLfloat z[2];
    glPixelZoom(2.0f, -3.0f);
    glGetFloatv(GL_ZOOM_X, &z[0]);
    glGetFloatv(GL_ZOOM_Y, &z[1]);
    CHECK(z[0] == 2 && z[1] == -3, "GL_ZOOM_X / GL_ZOOM_Y");
    glBegin(GL_POINTS);
    glPixelZoom(1, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPixelZoom inside glBegin/glEnd");
    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(20, 20);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    read1(21, 19, p);
    CHECK(p[0] == 255, "zoom 2 x -3 covers (21, 19)");
    read1(21, 17, p);
    CHECK(p[0] == 255, "zoom 2 x -3 covers (21, 17)");
    read1(22, 19, p);
    CHECK(p[0] == 0, "zoom 2 x -3 does not cover (22, 19)");
    read1(21, 20, p);
    CHECK(p[0] == 0, "zoom 2 x -3 does not cover (21, 20)");
    glPixelZoom(1, 1);

    /* Invalid raster position: nothing drawn, no error. */
    glRasterPos2f(5, 5);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_NO_ERROR, "glDrawPixels at an invalid raster position");

    /* Depth and stencil DrawPixels */
    {
        GLfloat d = 0.25f;
        GLuint got = 0;
        unsigned char s = 0x5a, sg = 0;
        glWindowPos2i(3, 3);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
        glDisable(GL_DEPTH_TEST);
        glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &got);
        CHECK(got >> 8 == (GLuint)(0.25 * 16777215 + 0.5), "depth glDrawPixels writes depth");
        glStencilMask(0x0f);
        glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
        glStencilMask(0xff);
        glReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &sg);
        CHECK(sg == 0x0a, "stencil glDrawPixels honours the stencil write mask");
        EXPECT_ERR(GL_NO_ERROR, "depth and stencil glDrawPixels");
    }
}

static void copy_bitmap(void)
{
    unsigned char p[4];
    const GLubyte bits[2] = {0x80, 0x40};
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    EXPECT_ERR(GL_INVALID_VALUE, "glCopyPixels negative width");
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    EXPECT_ERR(GL_INVALID_ENUM, "glCopyPixels bad type");
    glBegin(GL_POINTS);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glCopyPixels inside glBegin/glEnd");

    glClear(GL_COLOR_BUFFER_BIT);
    glWindowPos2i(0, 0);
    {
        unsigned char px[8] = {10, 20, 30, 40, 50, 60, 70, 80};
        glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    }
    glWindowPos2i(1, 0);
    glCopyPixels(0, 0, 2, 1, GL_COLOR);
    read1(1, 0, p);
    CHECK(p[0] == 10, "overlapping glCopyPixels reads the source first (1)");
    read1(2, 0, p);
    CHECK(p[0] == 50, "overlapping glCopyPixels reads the source first (2)");

    glBitmap(-1, 1, 0, 0, 0, 0, bits);
    EXPECT_ERR(GL_INVALID_VALUE, "glBitmap negative width");
    glBegin(GL_POINTS);
    glBitmap(0, 0, 0, 0, 1, 1, NULL);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glBitmap inside glBegin/glEnd");
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glWindowPos2f(30.7f, 30.2f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(2, 2, 0.0f, 0.0f, 4.5f, -1.0f, bits);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    {
        GLfloat f[4];
        glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
        CHECK(near(f[0], 35.2f) && near(f[1], 29.2f), "glBitmap advances the raster position");
    }
    read1(30, 30, p);
    CHECK(p[1] == 255, "glBitmap sets bit (0,0) at floor(raster pos)");
    read1(31, 31, p);
    CHECK(p[1] == 255, "glBitmap sets bit (1,1)");
    read1(31, 30, p);
    CHECK(p[1] == 0, "glBitmap leaves clear bits");
    /* Invalid raster position: no draw and no advance. */
    glRasterPos2f(9, 9);
    glBitmap(0, 0, 0, 0, 5, 5, NULL);
    {
        GLfloat f[4];
        glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
        CHECK(near(f[0], 35.2f), "glBitmap at an invalid raster position does not advance");
    }
    EXPECT_ERR(GL_NO_ERROR, "glBitmap");
}

static void buffers(void)
{
    GLint v;
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    CHECK(v == GL_FRONT, "GL_DRAW_BUFFER is GL_FRONT");
    glGetIntegerv(GL_READ_BUFFER, &v);
    CHECK(v == GL_FRONT, "GL_READ_BUFFER is GL_FRONT");
    glDrawBuffer(GL_BACK);
    EXPECT_ERR(GL_NO_ERROR, "glDrawBuffer(GL_BACK) on the single buffer");
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    CHECK(v == GL_BACK, "GL_DRAW_BUFFER reports GL_BACK");
    glDrawBuffer(GL_FRONT_RIGHT);
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawBuffer(GL_FRONT_RIGHT)");
    glDrawBuffer(GL_AUX0);
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawBuffer(GL_AUX0)");
    glDrawBuffer(GL_TEXTURE_2D);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawBuffer bad enum");
    glReadBuffer(GL_RIGHT);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadBuffer(GL_RIGHT)");
    glReadBuffer(GL_TEXTURE_2D);
    EXPECT_ERR(GL_INVALID_ENUM, "glReadBuffer bad enum");
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawBuffer inside glBegin/glEnd");

    /* GL_NONE: colour is not written. */
    unsigned char p[4];
    glClearColor(0, 0, 0, 0);
    glDrawBuffer(GL_FRONT);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glRectf(-1, -1, 1, 1);
    glDrawBuffer(GL_FRONT);
    glClearColor(0, 0, 0, 0);
    read1(5, 5, p);
    CHECK(p[0] == 0 && p[3] == 0, "glDrawBuffer(GL_NONE) writes no colour");
    glReadBuffer(GL_NONE);
    read1(5, 5, p);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels with glReadBuffer(GL_NONE)");
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    EXPECT_ERR(GL_INVALID_OPERATION, "glCopyPixels with glReadBuffer(GL_NONE)");
    glReadBuffer(GL_FRONT);
}

static void accum(void)
{
    GLint v;
    GLfloat f[4];
    unsigned char p[4];
    glGetIntegerv(GL_ACCUM_RED_BITS, &v);
    CHECK(v == 16, "GL_ACCUM_RED_BITS is 16");
    glAccum(0x1234, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM, "glAccum bad op");
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glAccum inside glBegin/glEnd");
    glClearAccum(2.0f, -3.0f, 0.5f, 0.25f);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, f);
    CHECK(f[0] == 1 && f[1] == -1 && f[2] == 0.5f && f[3] == 0.25f,
          "GL_ACCUM_CLEAR_VALUE clamped to [-1, 1]");
    glBegin(GL_POINTS);
    glClearAccum(0, 0, 0, 0);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glClearAccum inside glBegin/glEnd");

    glClearAccum(0.5f, 0.0f, 0.25f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    read1(0, 0, p);
    CHECK(p[0] == 127 && p[1] == 0 && p[2] == 64 && p[3] == 255, "clear then GL_RETURN");
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 0.7f);
    glAccum(GL_ACCUM, 0.6f);
    glAccum(GL_RETURN, 1.0f);
    read1(0, 0, p);
    CHECK(p[0] == 0, "GL_ACCUM past 1 wraps in 16 bits, as Mesa");
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 0.25f);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_ADD, 0.25f);
    glAccum(GL_RETURN, 2.0f);
    read1(0, 0, p);
    CHECK(p[0] == 191 || p[0] == 192, "LOAD MULT ADD RETURN 2");
    EXPECT_ERR(GL_NO_ERROR, "accumulation");
    glClearColor(0, 0, 0, 0);
}

int main(int argc, char **argv)
{
    static unsigned char buf[64 * 64 * 4];
    (void)argc;
    (void)argv;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("FAIL context\n");
        return 1;
    }
    raster_pos();
    draw_pixels();
    copy_bitmap();
    buffers();
    accum();

    /* Without an accumulation buffer. */
    static unsigned char buf2[16 * 16 * 4];
    OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, 16, 16);
    GLint v;
    glGetIntegerv(GL_ACCUM_RED_BITS, &v);
    CHECK(v == 0, "no accumulation buffer: GL_ACCUM_RED_BITS 0");
    glAccum(GL_LOAD, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION, "glAccum without an accumulation buffer");
    glAccum(0x1234, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM, "glAccum bad op without an accumulation buffer");
    glClear(GL_ACCUM_BUFFER_BIT);
    EXPECT_ERR(GL_NO_ERROR, "glClear(GL_ACCUM_BUFFER_BIT) without the buffer");
    {
        float d = 0.5f;
        unsigned char s = 1;
        glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
        EXPECT_ERR(GL_INVALID_OPERATION, "depth glDrawPixels without a depth buffer");
        glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
        EXPECT_ERR(GL_INVALID_OPERATION, "stencil glDrawPixels without a stencil buffer");
        glCopyPixels(0, 0, 1, 1, GL_DEPTH);
        EXPECT_ERR(GL_INVALID_OPERATION, "glCopyPixels(GL_DEPTH) without a depth buffer");
        glCopyPixels(0, 0, 1, 1, GL_STENCIL);
        EXPECT_ERR(GL_INVALID_OPERATION, "glCopyPixels(GL_STENCIL) without a stencil buffer");
    }
    OSMesaDestroyContext(c2);
    OSMesaDestroyContext(c);
    return check_summary();
}
