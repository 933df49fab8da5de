/* polygon.c - the errors and queries of polygon rasterization and user
 * clip planes (GL 1.5 §3.5, §2.12; refpages glPolygonMode, glEdgeFlag,
 * glPolygonStipple, glGetPolygonStipple, glClipPlane, glGetClipPlane),
 * through the C ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl and (where installed) against Mesa's libOSMesa, so every expected
 * value is checked on the reference too. The one check where softgl follows
 * the specification and Mesa does not (glEdgeFlag(2): GL 1.5 §2.3 makes any
 * non-zero GLboolean true; Mesa stores 2.0 and reads it back as false) is
 * skipped on Mesa (argv[1] == "mesa"). */
#include "check.h"
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int on_mesa;

#define NEAR(a, b) (fabs((double)(a) - (double)(b)) < 1e-6)

static void errors(void)
{
    GLint iv[4] = {0};
    GLdouble eq[4] = {1, 2, 3, 4}, got[4];
    GLubyte pat[128], back[128];

    /* glPolygonMode */
    glPolygonMode(GL_FRONT_AND_BACK + 1, GL_LINE);
    EXPECT_ERR(GL_INVALID_ENUM, "glPolygonMode(bad face)");
    glPolygonMode(GL_FRONT, GL_FILL + 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glPolygonMode(bad mode)");
    glPolygonMode(GL_LEFT, GL_LINE);
    EXPECT_ERR(GL_INVALID_ENUM, "glPolygonMode(GL_LEFT)");
    glGetIntegerv(GL_POLYGON_MODE, iv);
    CHECK(iv[0] == GL_FILL && iv[1] == GL_FILL, "a failed glPolygonMode changes nothing");
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_LINE);
    EXPECT_ERR(GL_NO_ERROR, "glPolygonMode(FRONT/BACK)");
    glGetIntegerv(GL_POLYGON_MODE, iv);
    CHECK(iv[0] == GL_POINT && iv[1] == GL_LINE, "GL_POLYGON_MODE is front, back");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glGetIntegerv(GL_POLYGON_MODE, iv);
    CHECK(iv[0] == GL_FILL && iv[1] == GL_FILL, "glPolygonMode(FRONT_AND_BACK) sets both");
    glBegin(GL_TRIANGLES);
    glPolygonMode(GL_FRONT, GL_LINE);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPolygonMode inside glBegin/glEnd");
    glGetIntegerv(GL_POLYGON_MODE, iv);
    CHECK(iv[0] == GL_FILL, "glPolygonMode inside glBegin/glEnd changes nothing");

    /* glEdgeFlag: legal inside glBegin/glEnd. */
    GLboolean b = GL_TRUE;
    glGetBooleanv(GL_EDGE_FLAG, &b);
    CHECK(b == GL_TRUE, "GL_EDGE_FLAG starts true");
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_FALSE);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "glEdgeFlag inside glBegin/glEnd");
    glGetBooleanv(GL_EDGE_FLAG, &b);
    CHECK(b == GL_FALSE, "glEdgeFlag(GL_FALSE)");
    {
        GLboolean t = GL_TRUE;
        glEdgeFlagv(&t);
    }
    glGetBooleanv(GL_EDGE_FLAG, &b);
    CHECK(b == GL_TRUE, "glEdgeFlagv(GL_TRUE)");
    if (!on_mesa) {
        glEdgeFlag(2);
        glGetBooleanv(GL_EDGE_FLAG, &b);
        CHECK(b == GL_TRUE, "glEdgeFlag(2) is true");
    }
    EXPECT_ERR(GL_NO_ERROR, "glEdgeFlag makes no error");

    /* glPolygonStipple / glGetPolygonStipple */
    for (int i = 0; i < 128; i++)
        pat[i] = (GLubyte)(i * 37 + 11);
    glBegin(GL_TRIANGLES);
    glPolygonStipple(pat);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPolygonStipple inside glBegin/glEnd");
    glGetPolygonStipple(back);
    CHECK(back[0] == 0xff && back[127] == 0xff, "the initial pattern is all ones, unchanged");
    glBegin(GL_TRIANGLES);
    glGetPolygonStipple(back);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetPolygonStipple inside glBegin/glEnd");
    glPolygonStipple(pat);
    memset(back, 0, sizeof back);
    glGetPolygonStipple(back);
    CHECK(memcmp(pat, back, 128) == 0, "glGetPolygonStipple returns the pattern");
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glGetPolygonStipple(back);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    {
        int same = 1;
        for (int i = 0; i < 128; i++) {
            GLubyte r = 0;
            for (int k = 0; k < 8; k++)
                if (pat[i] & (0x80 >> k))
                    r |= (GLubyte)(1 << k);
            same &= back[i] == r;
        }
        CHECK(same, "GL_PACK_LSB_FIRST reverses the bits of each byte");
    }
    {
        /* Packed with a row length of 48 and 1 skipped row: 6-byte rows. */
        GLubyte wide[6 * 33];
        memset(wide, 0xEE, sizeof wide);
        glPixelStorei(GL_PACK_ROW_LENGTH, 48);
        glPixelStorei(GL_PACK_ALIGNMENT, 2);
        glPixelStorei(GL_PACK_SKIP_ROWS, 1);
        glGetPolygonStipple(wide);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        int ok = wide[0] == 0xEE;
        for (int y = 0; y < 32; y++)
            ok &= memcmp(wide + 6 * (y + 1), pat + 4 * y, 4) == 0;
        CHECK(ok, "glGetPolygonStipple honours ROW_LENGTH and SKIP_ROWS");
        EXPECT_ERR(GL_NO_ERROR, "packing makes no error");
    }
    glPolygonStipple(NULL);
    EXPECT_ERR(GL_NO_ERROR, "glPolygonStipple(NULL) is no error");

    /* glClipPlane / glGetClipPlane */
    glGetIntegerv(GL_MAX_CLIP_PLANES, iv);
    CHECK(iv[0] == 8, "GL_MAX_CLIP_PLANES is 8");
    glClipPlane(GL_CLIP_PLANE0 + 8, eq);
    EXPECT_ERR(GL_INVALID_ENUM, "glClipPlane(GL_CLIP_PLANE8)");
    glClipPlane(GL_CLIP_PLANE0 - 1, eq);
    EXPECT_ERR(GL_INVALID_ENUM, "glClipPlane(GL_CLIP_PLANE0 - 1)");
    glGetClipPlane(GL_CLIP_PLANE0 + 8, got);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetClipPlane(GL_CLIP_PLANE8)");
    glBegin(GL_POINTS);
    glClipPlane(GL_CLIP_PLANE1, eq);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glClipPlane inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glGetClipPlane(GL_CLIP_PLANE1, got);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetClipPlane inside glBegin/glEnd");
    glGetClipPlane(GL_CLIP_PLANE1, got);
    CHECK(got[0] == 0 && got[1] == 0 && got[2] == 0 && got[3] == 0,
          "initial plane 0 0 0 0, unchanged by the failed calls");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glClipPlane(GL_CLIP_PLANE0 + 7, eq);
    glLoadIdentity();
    glGetClipPlane(GL_CLIP_PLANE0 + 7, got);
    /* (1 2 3 4) · T(0,0,-5)^-1 = (1, 2, 3, 4 + 15). */
    CHECK(NEAR(got[0], 1) && NEAR(got[1], 2) && NEAR(got[2], 3) && NEAR(got[3], 19),
          "the plane is stored times the inverse modelview");
    EXPECT_ERR(GL_NO_ERROR, "glClipPlane/glGetClipPlane make no error");

    /* Enables */
    CHECK(!glIsEnabled(GL_CLIP_PLANE0 + 7), "GL_CLIP_PLANE7 starts disabled");
    glEnable(GL_CLIP_PLANE0 + 7);
    CHECK(glIsEnabled(GL_CLIP_PLANE0 + 7), "glEnable(GL_CLIP_PLANE7)");
    glEnable(GL_CLIP_PLANE0 + 8);
    EXPECT_ERR(GL_INVALID_ENUM, "glEnable(GL_CLIP_PLANE8)");
    glDisable(GL_CLIP_PLANE0 + 7);
    glGetBooleanv(GL_CLIP_PLANE0 + 7, &b);
    CHECK(b == GL_FALSE, "glGetBooleanv(GL_CLIP_PLANE7)");
    glEnable(GL_POLYGON_STIPPLE);
    glEnable(GL_POLYGON_SMOOTH);
    CHECK(glIsEnabled(GL_POLYGON_STIPPLE) && glIsEnabled(GL_POLYGON_SMOOTH),
          "GL_POLYGON_STIPPLE and GL_POLYGON_SMOOTH enable");
    glDisable(GL_POLYGON_STIPPLE);
    glDisable(GL_POLYGON_SMOOTH);
    CHECK(!glIsEnabled(GL_POLYGON_STIPPLE) && !glIsEnabled(GL_POLYGON_SMOOTH),
          "GL_POLYGON_STIPPLE and GL_POLYGON_SMOOTH disable");
    EXPECT_ERR(GL_NO_ERROR, "enables make no error");
}

/* Pixels: edge flags in LINE mode, a user plane and the stipple. */
static void pixels(unsigned char *buf)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_QUADS);
    glVertex2f(10.5f, 10.5f); glVertex2f(50.5f, 10.5f); glVertex2f(50.5f, 50.5f); glVertex2f(10.5f, 50.5f);
    glEnd();
    glFinish();
    CHECK(buf[(10 * 64 + 30) * 4] == 255, "LINE quad: bottom edge drawn");
    CHECK(buf[(30 * 64 + 30) * 4] == 0 && buf[(30 * 64 + 31) * 4] == 0,
          "LINE quad: no diagonal");
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_FALSE);
    glVertex2f(10.5f, 10.5f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(50.5f, 10.5f); glVertex2f(50.5f, 50.5f);
    glEnd();
    glFinish();
    CHECK(buf[(10 * 64 + 30) * 4] == 0, "edge flag false hides the edge from its vertex");
    CHECK(buf[(30 * 64 + 50) * 4] == 255, "the other edges are drawn");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    GLdouble right[4] = {-1, 0, 0, 32};
    glClear(GL_COLOR_BUFFER_BIT);
    glClipPlane(GL_CLIP_PLANE3, right);
    glEnable(GL_CLIP_PLANE3);
    glRectf(0, 0, 64, 64);
    glDisable(GL_CLIP_PLANE3);
    glFinish();
    CHECK(buf[(5 * 64 + 31) * 4] == 255 && buf[(5 * 64 + 32) * 4] == 0,
          "user plane x <= 32 clips the rectangle at x = 32");

    GLubyte pat[128];
    memset(pat, 0, sizeof pat);
    pat[0] = 0x80; /* only (0, 0) of each 32x32 cell */
    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonStipple(pat);
    glEnable(GL_POLYGON_STIPPLE);
    glRectf(0, 0, 64, 64);
    glDisable(GL_POLYGON_STIPPLE);
    glFinish();
    int n = 0;
    for (int i = 0; i < 64 * 64; i++)
        n += buf[i * 4] != 0;
    CHECK(n == 4 && buf[0] && buf[(32 * 64 + 32) * 4], "stipple keeps (x mod 32, y mod 32) = (0, 0)");
    EXPECT_ERR(GL_NO_ERROR, "drawing makes no error");
}

int main(int argc, char **argv)
{
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    unsigned char *buf = calloc(64 * 64, 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("FAIL creating a context\n");
        return 2;
    }
    errors();
    pixels(buf);
    OSMesaDestroyContext(c);
    free(buf);
    return check_summary();
}
