/* fuzz.c - softgl's C ABI under abuse: no context, bad enums, NULL
 * pointers, negative and absurd sizes, OSMesa misuse, a destroyed current
 * context, and a deterministic pseudo-random sequence of a few thousand
 * calls with random arguments.
 *
 * Usage: fuzz SECTION   (nocontext | osmesa | errors | nullread | destroy)
 *        fuzz fuzz [SEED] (the random sequence; SEED is a number)
 *
 * Prints one "ok ..." / "FAIL ..." line per check and "checks: N failed: M";
 * exits 0 only when every check passed. Error expectations are those of each
 * call's reference page (shared/spec/refpages) and GL 1.5 §2.5; entry points
 * softgl does not implement record GL_INVALID_OPERATION (README). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define W 64
#define H 48

static unsigned char *new_buffer(void)
{
    unsigned char *b = calloc((size_t)W * H, 4);
    if (!b) {
        printf("FAIL out of memory\n");
        exit(2);
    }
    return b;
}

/* A current RGBA context on a fresh W x H buffer (exits on failure). */
static OSMesaContext make_ctx(GLint depth, GLint stencil, unsigned char **buf)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, NULL);
    *buf = new_buffer();
    if (!c || !OSMesaMakeCurrent(c, *buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL creating a context\n");
        exit(2);
    }
    return c;
}

/* ------------------------------------------------------------ no context */

static void section_nocontext(void)
{
    GLint iv[16];
    unsigned char px[64];
    GLint v = -7;
    int i, untouched = 1;

    CHECK(OSMesaGetCurrentContext() == NULL, "no context is current at start");
    CHECK(glGetError() == GL_NO_ERROR, "glGetError without a context");
    for (i = 0; i < 16; i++)
        iv[i] = 12345;
    memset(px, 0xA5, sizeof px);

    /* Every kind of call, none of which may crash or do anything. */
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex3f(0, 0, 0);
    glVertex3fv(NULL);
    glEnd();
    glEnd();
    glEnable(GL_DEPTH_TEST);
    glEnable(0xFFFF);
    glDisable(GL_LIGHTING);
    glClearColor(1, 1, 1, 1);
    glClear(0xFFFFFFFF);
    glViewport(-1, -1, -1, -1);
    glScissor(0, 0, -5, -5);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glPopMatrix();
    glPopMatrix();
    glFrustum(0, 0, 0, 0, 0, 0);
    glOrtho(1, 1, 1, 1, 1, 1);
    glLoadMatrixf(NULL);
    glMultMatrixd(NULL);
    glRectf(0, 0, 1, 1);
    glRectiv(NULL, NULL);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    glReadPixels(0, 0, 1 << 30, 1 << 30, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (i = 0; i < (int)sizeof px; i++)
        untouched &= px[i] == 0xA5;
    CHECK(untouched, "glReadPixels without a context writes nothing");
    glGetIntegerv(GL_VIEWPORT, iv);
    glGetIntegerv(GL_VIEWPORT, NULL);
    glGetFloatv(GL_CURRENT_COLOR, NULL);
    for (i = 0, untouched = 1; i < 16; i++)
        untouched &= iv[i] == 12345;
    CHECK(untouched, "glGetIntegerv without a context writes nothing");
    CHECK(glGetString(GL_VERSION) == NULL, "glGetString without a context is NULL");
    CHECK(glIsEnabled(GL_DITHER) == GL_FALSE, "glIsEnabled without a context is FALSE");
    /* Entry points, implemented or not. */
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 1.0f);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    CHECK(glGenLists(3) == 0, "glGenLists without a context is 0");
    glFlush();
    glFinish();
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 5);
    OSMesaPixelStore(0x9999, 1);
    OSMesaGetIntegerv(OSMESA_WIDTH, NULL);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
    CHECK(v >= 4096, "OSMESA_MAX_WIDTH is available without a context");
    {
        GLint w = 1, h = 1, f = 1;
        void *p = &w;
        CHECK(OSMesaGetColorBuffer(NULL, &w, &h, &f, &p) == GL_FALSE,
              "OSMesaGetColorBuffer(NULL) fails");
        CHECK(OSMesaGetDepthBuffer(NULL, &w, &h, &f, &p) == GL_FALSE,
              "OSMesaGetDepthBuffer(NULL) fails");
        CHECK(OSMesaGetDepthBuffer(NULL, NULL, NULL, NULL, NULL) == GL_FALSE,
              "OSMesaGetDepthBuffer(NULL, NULLs) fails");
    }
    OSMesaDestroyContext(NULL);
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) == GL_TRUE,
          "OSMesaMakeCurrent(NULL) releases (nothing) successfully");
    CHECK(OSMesaGetProcAddress(NULL) == NULL, "OSMesaGetProcAddress(NULL)");
    CHECK(OSMesaGetProcAddress("glNoSuchFunction") == NULL,
          "OSMesaGetProcAddress of an unknown name");
    CHECK(OSMesaGetProcAddress("malloc") == NULL,
          "OSMesaGetProcAddress answers only gl and OSMesa names");
    CHECK(OSMesaGetProcAddress("glBegin") == (OSMESAproc)glBegin,
          "OSMesaGetProcAddress(glBegin)");
    CHECK(OSMesaGetProcAddress("glLineStipple") == (OSMESAproc)glLineStipple,
          "OSMesaGetProcAddress(glLineStipple)");
    CHECK(glGetError() == GL_NO_ERROR, "still no error without a context");
    CHECK(OSMesaGetCurrentContext() == NULL, "still no context");
}

/* ------------------------------------------------------------ OSMesa API */

static void section_osmesa(void)
{
    static const int bad_attribs[][5] = {
        {OSMESA_FORMAT, 0x9999, 0},
        {0x7777, 1, 0},
        {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0},
        {OSMESA_PROFILE, 0x1234, 0},
        {OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0},
    };
    unsigned i;
    OSMesaContext c, c2, c0;
    unsigned char *buf = new_buffer(), *buf2 = new_buffer(), *buf0 = new_buffer();
    GLint v, vp[4], w, h, f;
    void *p;
    GLboolean ok;

    CHECK(OSMesaCreateContextExt(0x9999, 24, 8, 0, NULL) == NULL,
          "OSMesaCreateContextExt with a bad format is NULL");
    CHECK(OSMesaCreateContextExt(0, 24, 8, 0, NULL) == NULL,
          "OSMesaCreateContextExt with format 0 is NULL");
    CHECK(OSMesaCreateContext(GL_FLOAT, NULL) == NULL,
          "OSMesaCreateContext with a type as format is NULL");
    for (i = 0; i < sizeof bad_attribs / sizeof bad_attribs[0]; i++) {
        char what[80];
        snprintf(what, sizeof what, "OSMesaCreateContextAttribs bad list %u is NULL", i);
        CHECK(OSMesaCreateContextAttribs(bad_attribs[i], NULL) == NULL, what);
    }
    c = OSMesaCreateContextAttribs(NULL, NULL);
    CHECK(c != NULL, "OSMesaCreateContextAttribs(NULL) gives a default context");
    OSMesaDestroyContext(c);
    /* Absurd buffer sizes: either refused or a working context. */
    {
        static const GLint sizes[][3] = {{-1, 8, 0}, {24, -1, 0}, {24, 8, -1},
                                         {1000000, 8, 0}, {INT_MAX, INT_MAX, INT_MAX}};
        for (i = 0; i < 5; i++) {
            OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, sizes[i][0], sizes[i][1],
                                                     sizes[i][2], NULL);
            char what[96];
            snprintf(what, sizeof what, "OSMesaCreateContextExt(RGBA, %d, %d, %d) refused or usable",
                     sizes[i][0], sizes[i][1], sizes[i][2]);
            if (a) {
                unsigned char px[4] = {0};
                ok = OSMesaMakeCurrent(a, buf, GL_UNSIGNED_BYTE, W, H);
                glClearColor(0, 1, 0, 1);
                glClear(GL_COLOR_BUFFER_BIT);
                glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
                CHECK(ok && px[1] == 255 && glGetError() == GL_NO_ERROR, what);
                OSMesaDestroyContext(a);
            } else {
                CHECK(1, what);
            }
        }
    }

    c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(c != NULL, "OSMesaCreateContextExt(RGBA, 24, 8, 0)");
    if (!c)
        return;
    CHECK(!OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, W, H), "MakeCurrent with a NULL buffer fails");
    CHECK(OSMesaGetCurrentContext() == NULL, "the failed MakeCurrent bound nothing");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_INT, W, H), "MakeCurrent with type GL_INT fails");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT_5_6_5, W, H),
          "MakeCurrent of an RGBA context with type 5_6_5 fails");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 0, H), "MakeCurrent with width 0 fails");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, -1, H), "MakeCurrent with width -1 fails");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, -5), "MakeCurrent with height -5 fails");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 1 << 30, 1 << 30),
          "MakeCurrent with 2^30 x 2^30 fails");
    CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, INT_MAX, 1),
          "MakeCurrent with width INT_MAX fails");
    CHECK(OSMesaGetCurrentContext() == NULL, "still nothing bound");

    CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), "MakeCurrent 64x48");
    CHECK(OSMesaGetCurrentContext() == c, "it is current");
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[0] == 0 && vp[1] == 0 && vp[2] == W && vp[3] == H,
          "the first MakeCurrent sets the viewport to the buffer");
    EXPECT_ERR(GL_NO_ERROR, "a fresh context has no error");
    CHECK(!OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, W, H), "MakeCurrent with NULL fails again");
    CHECK(OSMesaGetCurrentContext() == c, "a failed MakeCurrent leaves the current context");

    v = 0;
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    CHECK(v == W, "OSMESA_WIDTH");
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    CHECK(v == H, "OSMESA_HEIGHT");
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    CHECK(v == OSMESA_RGBA, "OSMESA_FORMAT");
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    CHECK(v == GL_UNSIGNED_BYTE, "OSMESA_TYPE");
    v = -7;
    OSMesaGetIntegerv(0x9999, &v);
    CHECK(v == -7, "OSMesaGetIntegerv with a bad pname writes nothing");
    EXPECT_ERR(GL_INVALID_ENUM, "OSMesaGetIntegerv with a bad pname");
    OSMesaGetIntegerv(OSMESA_WIDTH, NULL);
    EXPECT_ERR(GL_NO_ERROR, "OSMesaGetIntegerv(..., NULL) is ignored");
    OSMesaPixelStore(0x9999, 0);
    EXPECT_ERR(GL_INVALID_ENUM, "OSMesaPixelStore with a bad pname");
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "OSMesaPixelStore(OSMESA_ROW_LENGTH, -1)");
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    CHECK(v == 0, "the refused row length was not stored");

    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(buf[0] == 255 && buf[1] == 0 && buf[2] == 0 && buf[3] == 255 &&
              buf[(W * H - 1) * 4] == 255,
          "glFinish puts the cleared image in the caller's buffer");
    p = NULL;
    ok = OSMesaGetColorBuffer(c, &w, &h, &f, &p);
    CHECK(ok && w == W && h == H && f == OSMESA_RGBA && p == buf, "OSMesaGetColorBuffer");
    ok = OSMesaGetDepthBuffer(c, &w, &h, &f, &p);
    CHECK(ok && w == W && h == H && f == 4 && p != NULL, "OSMesaGetDepthBuffer");

    /* A second context, current in turn; the buffers stay separate. */
    c2 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c2 != NULL, "OSMesaCreateContextExt(RGBA, 0, 0, 0)");
    if (!c2)
        return;
    CHECK(OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, W, H), "MakeCurrent of the second context");
    EXPECT_ERR(GL_NO_ERROR, "the second context's flag is its own");
    glGetIntegerv(GL_DEPTH_BITS, &v);
    CHECK(v == 0, "no depth buffer requested: GL_DEPTH_BITS 0");
    ok = OSMesaGetDepthBuffer(c2, &w, &h, &f, &p);
    CHECK(!ok && p == NULL, "OSMesaGetDepthBuffer without a depth buffer fails");
    {
        unsigned char px[64];
        memset(px, 0xA5, sizeof px);
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, px);
        EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(DEPTH_COMPONENT) without a depth buffer");
        glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
        EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(STENCIL_INDEX) without a stencil buffer");
        CHECK(px[0] == 0xA5 && px[4] == 0xA5, "the refused reads wrote nothing");
    }
    glViewport(0, 0, -1, 1); /* leaves GL_INVALID_VALUE pending in c2 */
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), "back to the first context");
    EXPECT_ERR(GL_NO_ERROR, "errors belong to their context");
    CHECK(buf[0] == 255 && buf[2] == 0, "the first buffer kept its image");
    CHECK(buf2[0] == 0 && buf2[2] == 255, "the second buffer has its own image");
    CHECK(OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, W, H), "to the second again");
    EXPECT_ERR(GL_INVALID_VALUE, "its pending error was kept");

    /* Destroying a context that is not current leaves the current one. */
    c0 = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, NULL);
    CHECK(c0 != NULL && OSMesaMakeCurrent(c0, buf0, GL_UNSIGNED_BYTE, W, H), "a BGRA context");
    CHECK(OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, W, H), "c2 current");
    OSMesaDestroyContext(c0);
    CHECK(OSMesaGetCurrentContext() == c2, "destroying another context keeps the current one");
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_ERR(GL_NO_ERROR, "and it still works");
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(c2);
    CHECK(OSMesaGetCurrentContext() == NULL, "destroying the current context unbinds it");
    free(buf);
    free(buf2);
    free(buf0);
}

/* ------------------------------------------------------------ exact errors */

static void expect_missing(void)
{
    GLuint names[4] = {0};
    /* Implemented: the context has no accumulation buffer. */
    glAccum(GL_ACCUM, 1.0f);
    EXPECT_ERR(GL_INVALID_OPERATION, "glAccum without an accumulation buffer");
    /* Formerly unimplemented, now real checks (arrays.c has the rest). */
    glDrawArrays(GL_TRIANGLES, 0, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawArrays(count -1)");
    glBindBuffer(GL_TEXTURE_2D, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glBindBuffer(GL_TEXTURE_2D)");
    glGenQueries(4, names);
    EXPECT_ERR(GL_NO_ERROR, "glGenQueries");
    CHECK(names[0] != 0 && names[3] != 0, "glGenQueries wrote four names");
    glGenQueries(-1, NULL);
    EXPECT_ERR(GL_INVALID_VALUE, "glGenQueries(-1, NULL)");
    glDeleteQueries(4, names);
    glPixelZoom(2.0f, 2.0f);
    EXPECT_ERR(GL_NO_ERROR, "glPixelZoom");
    glPixelZoom(1.0f, 1.0f);
    {
        GLuint l = glGenLists(2);
        CHECK(l != 0 && glIsList(l) && glIsList(l + 1), "glGenLists makes empty lists");
        glDeleteLists(l, 2);
        CHECK(!glIsList(l) && !glIsList(l + 1), "glDeleteLists frees them");
        glGenLists(-1);
        EXPECT_ERR(GL_INVALID_VALUE, "glGenLists(-1)");
    }
    /* Implemented now (harness/c-tests/select.c has the rest): selection
       mode before glSelectBuffer is an error, and glRenderMode returns 0. */
    CHECK(glRenderMode(GL_SELECT) == 0, "glRenderMode(GL_SELECT) before glSelectBuffer returns 0");
    EXPECT_ERR(GL_INVALID_OPERATION, "glRenderMode(GL_SELECT) before glSelectBuffer");
    (void)names;
}

static void section_errors(void)
{
    unsigned char *buf;
    OSMesaContext c = make_ctx(24, 8, &buf);
    GLint iv[20] = {0};
    GLfloat fv[20] = {0};
    GLdouble dv[20] = {0};
    GLboolean bv[20] = {0};
    unsigned char px[256] = {0};
    int i;
    const char *s;

    s = (const char *)glGetString(GL_VERSION);
    CHECK(s && strncmp(s, "1.5", 3) == 0, "GL_VERSION starts with 1.5");

    /* glBegin/glEnd (refpage glBegin). */
    glBegin(0xFFFF);
    EXPECT_ERR(GL_INVALID_ENUM, "glBegin(bad mode)");
    glBegin(GL_POLYGON + 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glBegin(GL_POLYGON + 1)");
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glEnd without glBegin");
    glBegin(GL_POINTS);
    glBegin(GL_LINES);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glBegin inside glBegin");
    glBegin(GL_POINTS);
    glBegin(0xFFFF);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "a bad glBegin inside glBegin is INVALID_OPERATION first");

    /* glGetError: the first error sticks; inside begin/end it returns 0
     * and generates GL_INVALID_OPERATION (refpage glGetError). */
    glViewport(0, 0, -1, 1);
    glEnable(0xFFFF);
    glPopMatrix();
    EXPECT_ERR(GL_INVALID_VALUE, "the first of three errors is kept");
    glBegin(GL_LINES);
    CHECK(glGetError() == GL_NO_ERROR, "glGetError inside glBegin returns 0");
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetError inside glBegin generated INVALID_OPERATION");

    /* Between glBegin and glEnd the INVALID_OPERATION comes before any
     * argument error. */
#define INSIDE(call, what)                \
    do {                                  \
        glBegin(GL_TRIANGLES);            \
        call;                             \
        glEnd();                          \
        EXPECT_ERR(GL_INVALID_OPERATION, what); \
    } while (0)
    INSIDE(glEnable(0xFFFF), "glEnable(bad) inside begin/end");
    INSIDE(glDisable(GL_DEPTH_TEST), "glDisable inside begin/end");
    INSIDE(glIsEnabled(0xFFFF), "glIsEnabled(bad) inside begin/end");
    INSIDE(glHint(0, 0), "glHint(bad, bad) inside begin/end");
    INSIDE(glDepthFunc(0), "glDepthFunc(bad) inside begin/end");
    INSIDE(glDepthMask(GL_FALSE), "glDepthMask inside begin/end");
    INSIDE(glColorMask(0, 0, 0, 0), "glColorMask inside begin/end");
    INSIDE(glDepthRange(0, 1), "glDepthRange inside begin/end");
    INSIDE(glMatrixMode(0), "glMatrixMode(bad) inside begin/end");
    INSIDE(glLoadIdentity(), "glLoadIdentity inside begin/end");
    INSIDE(glPushMatrix(), "glPushMatrix inside begin/end");
    INSIDE(glPopMatrix(), "glPopMatrix inside begin/end");
    INSIDE(glTranslatef(1, 2, 3), "glTranslatef inside begin/end");
    INSIDE(glRotated(1, 2, 3, 4), "glRotated inside begin/end");
    INSIDE(glScalef(1, 2, 3), "glScalef inside begin/end");
    INSIDE(glFrustum(0, 0, 0, 0, 0, 0), "glFrustum(bad) inside begin/end");
    INSIDE(glOrtho(0, 0, 0, 0, 0, 0), "glOrtho(bad) inside begin/end");
    INSIDE(glLoadMatrixf(fv), "glLoadMatrixf inside begin/end");
    INSIDE(glMultTransposeMatrixd(dv), "glMultTransposeMatrixd inside begin/end");
    INSIDE(glViewport(0, 0, -1, -1), "glViewport(bad) inside begin/end");
    INSIDE(glScissor(0, 0, -1, -1), "glScissor(bad) inside begin/end");
    INSIDE(glCullFace(0), "glCullFace(bad) inside begin/end");
    INSIDE(glFrontFace(0), "glFrontFace(bad) inside begin/end");
    INSIDE(glShadeModel(0), "glShadeModel(bad) inside begin/end");
    INSIDE(glBlendFunc(0, 0), "glBlendFunc(bad) inside begin/end");
    INSIDE(glClear(0xFFFFFFFF), "glClear(bad) inside begin/end");
    INSIDE(glClearColor(0, 0, 0, 0), "glClearColor inside begin/end");
    INSIDE(glClearDepth(0), "glClearDepth inside begin/end");
    INSIDE(glClearStencil(0), "glClearStencil inside begin/end");
    INSIDE(glClearIndex(0), "glClearIndex inside begin/end");
    INSIDE(glRectf(0, 0, 1, 1), "glRectf inside begin/end");
    INSIDE(glFlush(), "glFlush inside begin/end");
    INSIDE(glFinish(), "glFinish inside begin/end");
    INSIDE(glPixelStorei(0x1234, -1), "glPixelStorei(bad) inside begin/end");
    INSIDE(glReadPixels(0, 0, -1, 1, 0x1234, 0x1234, px), "glReadPixels(bad) inside begin/end");
    INSIDE(glGetString(0), "glGetString(bad) inside begin/end");
    INSIDE(glGetIntegerv(0xFFFF, iv), "glGetIntegerv(bad) inside begin/end");
    INSIDE(glGetDoublev(GL_VIEWPORT, dv), "glGetDoublev inside begin/end");
    iv[0] = -9;
    glBegin(GL_POINTS);
    glGetIntegerv(GL_VIEWPORT, iv);
    CHECK(glGetString(GL_VENDOR) == NULL, "glGetString inside begin/end returns NULL");
    glEnd();
    CHECK(iv[0] == -9, "glGetIntegerv inside begin/end writes nothing");
    EXPECT_ERR(GL_INVALID_OPERATION, "glGet inside begin/end");
    /* The allowed ones are fine. */
    glBegin(GL_TRIANGLES);
    glColor4ub(1, 2, 3, 4);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "glColor/glNormal/glTexCoord/glVertex inside begin/end");

    /* Bad enums (GL_INVALID_ENUM), one call each. */
#define ENUM_ERR(call, what)                  \
    do {                                      \
        call;                                 \
        EXPECT_ERR(GL_INVALID_ENUM, what);    \
    } while (0)
    ENUM_ERR(glEnable(0xFFFF), "glEnable(0xFFFF)");
    ENUM_ERR(glDisable(0), "glDisable(0)");
    ENUM_ERR(glEnable(GL_LIGHT7 + 1), "glEnable(GL_LIGHT7 + 1)");
    CHECK(glIsEnabled(0x1234) == GL_FALSE, "glIsEnabled(bad) is FALSE");
    EXPECT_ERR(GL_INVALID_ENUM, "glIsEnabled(bad)");
    ENUM_ERR(glHint(GL_FOG_HINT, 0), "glHint(GL_FOG_HINT, bad)");
    ENUM_ERR(glHint(0, GL_NICEST), "glHint(bad, GL_NICEST)");
    ENUM_ERR(glDepthFunc(GL_NEVER - 1), "glDepthFunc(GL_NEVER - 1)");
    ENUM_ERR(glDepthFunc(GL_ALWAYS + 1), "glDepthFunc(GL_ALWAYS + 1)");
    ENUM_ERR(glMatrixMode(GL_COLOR), "glMatrixMode(GL_COLOR) (no imaging subset)");
    ENUM_ERR(glCullFace(GL_LEFT), "glCullFace(GL_LEFT)");
    ENUM_ERR(glFrontFace(0), "glFrontFace(0)");
    ENUM_ERR(glShadeModel(GL_SMOOTH + 1), "glShadeModel(GL_SMOOTH + 1)");
    ENUM_ERR(glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE), "glBlendFunc(dst SRC_ALPHA_SATURATE)");
    ENUM_ERR(glBlendFunc(0x9999, GL_ONE), "glBlendFunc(bad src)");
    ENUM_ERR(glBlendFunc(GL_ONE, 2), "glBlendFunc(bad dst)");
    CHECK(glGetString(GL_EXTENSIONS + 1) == NULL, "glGetString(bad) is NULL");
    EXPECT_ERR(GL_INVALID_ENUM, "glGetString(bad)");
    for (i = 0; i < 20; i++) {
        iv[i] = -9;
        fv[i] = -9;
        dv[i] = -9;
        bv[i] = 9;
    }
    ENUM_ERR(glGetIntegerv(0xFFFF, iv), "glGetIntegerv(bad)");
    ENUM_ERR(glGetFloatv(0, fv), "glGetFloatv(bad)");
    ENUM_ERR(glGetDoublev(GL_RGBA, dv), "glGetDoublev(bad)");
    ENUM_ERR(glGetBooleanv(0xDEADBEEF, bv), "glGetBooleanv(bad)");
    CHECK(iv[0] == -9 && fv[0] == -9 && dv[0] == -9 && bv[0] == 9, "bad glGet* wrote nothing");
    ENUM_ERR(glPixelStorei(0x1234, 1), "glPixelStorei(bad)");
    ENUM_ERR(glPixelStoref(GL_MAP_COLOR, 1), "glPixelStoref(GL_MAP_COLOR) (a glPixelTransfer name)");
    memset(px, 0xA5, sizeof px);
    ENUM_ERR(glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, px), "glReadPixels(bad format)");
    ENUM_ERR(glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, px), "glReadPixels(bad type)");
    ENUM_ERR(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_DOUBLE, px), "glReadPixels(type GL_DOUBLE)");
    ENUM_ERR(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, px), "glReadPixels(RGBA, GL_BITMAP)");
    /* GL_COLOR_SUM, the last capability that was unimplemented, now works. */
    glEnable(GL_COLOR_SUM);
    EXPECT_ERR(GL_NO_ERROR, "glEnable(GL_COLOR_SUM)");
    CHECK(glIsEnabled(GL_COLOR_SUM) == GL_TRUE, "glIsEnabled(GL_COLOR_SUM) is TRUE");
    glDisable(GL_COLOR_SUM);
    glGetBooleanv(GL_TEXTURE_2D, bv);
    CHECK(bv[0] == GL_FALSE, "glGetBooleanv(GL_TEXTURE_2D) is FALSE");
    EXPECT_ERR(GL_NO_ERROR, "querying unimplemented capabilities is no error");
    glEnable(GL_CLIP_PLANE0 + 8);
    EXPECT_ERR(GL_INVALID_ENUM, "glEnable(GL_CLIP_PLANE0 + 8) (GL_MAX_CLIP_PLANES is 8)");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FRONT);
    EXPECT_ERR(GL_INVALID_ENUM, "glPolygonMode(bad mode)");
    glPolygonMode(GL_FRONT_FACE, GL_LINE);
    EXPECT_ERR(GL_INVALID_ENUM, "glPolygonMode(bad face)");
    {
        GLdouble eq[4];
        glGetClipPlane(GL_LIGHT0, eq);
        EXPECT_ERR(GL_INVALID_ENUM, "glGetClipPlane(bad plane)");
    }

    /* Bad values (GL_INVALID_VALUE). */
#define VALUE_ERR(call, what)                  \
    do {                                       \
        call;                                  \
        EXPECT_ERR(GL_INVALID_VALUE, what);    \
    } while (0)
    VALUE_ERR(glClear(0x1), "glClear(0x1)");
    VALUE_ERR(glClear(GL_COLOR_BUFFER_BIT | 0x80000000u), "glClear(COLOR | 0x80000000)");
    VALUE_ERR(glLineWidth(-1.0f), "glLineWidth(-1)");
    VALUE_ERR(glLineWidth(0.0f), "glLineWidth(0)");
    VALUE_ERR(glPointParameterf(GL_POINT_SIZE_MIN, -1.0f), "glPointParameterf(GL_POINT_SIZE_MIN, -1)");
    VALUE_ERR(glViewport(0, 0, -1, 4), "glViewport(width -1)");
    VALUE_ERR(glViewport(0, 0, 4, INT_MIN), "glViewport(height INT_MIN)");
    VALUE_ERR(glScissor(0, 0, 2, -2), "glScissor(height -2)");
    VALUE_ERR(glFrustum(-1, 1, -1, 1, 0, 1), "glFrustum(near 0)");
    VALUE_ERR(glFrustum(-1, 1, -1, 1, 1, -1), "glFrustum(far -1)");
    VALUE_ERR(glFrustum(1, 1, -1, 1, 1, 2), "glFrustum(left = right)");
    VALUE_ERR(glFrustum(-1, 1, 1, 1, 1, 2), "glFrustum(bottom = top)");
    VALUE_ERR(glFrustum(-1, 1, -1, 1, 2, 2), "glFrustum(near = far)");
    VALUE_ERR(glOrtho(1, 1, -1, 1, -1, 1), "glOrtho(left = right)");
    VALUE_ERR(glOrtho(-1, 1, 3, 3, -1, 1), "glOrtho(bottom = top)");
    VALUE_ERR(glOrtho(-1, 1, -1, 1, 5, 5), "glOrtho(near = far)");
    VALUE_ERR(glPixelStoref(GL_PACK_ALIGNMENT, 3.0f), "glPixelStoref(GL_PACK_ALIGNMENT, 3)");
    VALUE_ERR(glPixelStorei(GL_UNPACK_ALIGNMENT, 0), "glPixelStorei(GL_UNPACK_ALIGNMENT, 0)");
    VALUE_ERR(glPixelStorei(GL_PACK_ROW_LENGTH, -1), "glPixelStorei(GL_PACK_ROW_LENGTH, -1)");
    VALUE_ERR(glPixelStorei(GL_PACK_SKIP_ROWS, INT_MIN), "glPixelStorei(GL_PACK_SKIP_ROWS, INT_MIN)");
    VALUE_ERR(glPixelStorei(GL_UNPACK_SKIP_PIXELS, -3), "glPixelStorei(GL_UNPACK_SKIP_PIXELS, -3)");
    VALUE_ERR(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px), "glReadPixels(width -1)");
    VALUE_ERR(glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, NULL), "glReadPixels(height -1, NULL)");
    glGetIntegerv(GL_PACK_ALIGNMENT, iv);
    CHECK(iv[0] == 4, "the refused alignments were not stored");
    glGetIntegerv(GL_VIEWPORT, iv);
    CHECK(iv[0] == 0 && iv[1] == 0 && iv[2] == W && iv[3] == H, "the refused viewports were not stored");
    glViewport(-1, -1, 10, 10);
    EXPECT_ERR(GL_NO_ERROR, "glViewport(-1, -1, 10, 10) is legal");
    glGetIntegerv(GL_VIEWPORT, iv);
    CHECK(iv[0] == -1 && iv[1] == -1 && iv[2] == 10 && iv[3] == 10, "negative viewport origin stored");
    glViewport(0, 0, INT_MAX, INT_MAX);
    glGetIntegerv(GL_VIEWPORT, iv);
    CHECK(iv[2] == 16384 && iv[3] == 16384, "huge viewport clamped to GL_MAX_VIEWPORT_DIMS");
    glViewport(0, 0, W, H);
    EXPECT_ERR(GL_NO_ERROR, "no error from the legal viewports");

    /* glReadPixels: INVALID_OPERATION cases (with a real buffer). */
#define OP_ERR(call, what)                        \
    do {                                          \
        call;                                     \
        EXPECT_ERR(GL_INVALID_OPERATION, what);   \
    } while (0)
    OP_ERR(glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px), "glReadPixels(COLOR_INDEX) in RGBA");
    OP_ERR(glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px), "glReadPixels(RGBA, 5_6_5)");
    OP_ERR(glReadPixels(0, 0, 2, 2, GL_BGR, GL_UNSIGNED_BYTE_3_3_2, px), "glReadPixels(BGR, 3_3_2)");
    OP_ERR(glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, px), "glReadPixels(RGB, 8_8_8_8)");
    OP_ERR(glReadPixels(0, 0, 2, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT_4_4_4_4, px), "glReadPixels(LUMINANCE, 4_4_4_4)");
    {
        int all = 1;
        for (i = 0; i < (int)sizeof px; i++)
            all &= px[i] == 0xA5;
        CHECK(all, "no refused glReadPixels wrote to the buffer");
    }
    /* NULL pointers and absurd sizes with valid arguments: no crash, and no
     * error (nothing is written). */
    glGetIntegerv(GL_VIEWPORT, NULL);
    glGetFloatv(GL_MODELVIEW_MATRIX, NULL);
    glGetBooleanv(GL_COLOR_WRITEMASK, NULL);
    glGetDoublev(GL_DEPTH_RANGE, NULL);
    glLoadMatrixf(NULL);
    glMultMatrixd(NULL);
    glLoadTransposeMatrixf(NULL);
    glRectfv(NULL, NULL);
    glBegin(GL_TRIANGLES);
    glVertex3fv(NULL);
    glColor4ubv(NULL);
    glNormal3dv(NULL);
    glTexCoord4iv(NULL);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "NULL array arguments are ignored");
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_NO_ERROR, "glReadPixels(valid, NULL)");
    glReadPixels(0, 0, 1 << 30, 1 << 30, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_NO_ERROR, "glReadPixels(2^30 x 2^30, NULL)");
    glReadPixels(-(1 << 30), -(1 << 30), 1 << 30, 1 << 30, GL_RGBA, GL_FLOAT, NULL);
    EXPECT_ERR(GL_NO_ERROR, "glReadPixels(2^30 x 2^30 FLOAT at -2^30, NULL)");
    glReadPixels(INT_MAX, INT_MAX, INT_MAX, INT_MAX, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    CHECK(valid_error_code(glGetError()), "glReadPixels(INT_MAX everywhere, NULL) survives");
    glPixelStorei(GL_PACK_ROW_LENGTH, INT_MAX);
    glPixelStorei(GL_PACK_SKIP_ROWS, INT_MAX);
    glPixelStorei(GL_PACK_SKIP_PIXELS, INT_MAX);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    EXPECT_ERR(GL_NO_ERROR, "huge pack parameters are legal");
    glReadPixels(0, 0, INT_MAX, INT_MAX, GL_RGBA, GL_FLOAT, NULL);
    CHECK(valid_error_code(glGetError()), "glReadPixels with huge pack parameters and NULL survives");
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    /* Matrix stacks: 32 / 32 / 10 deep. */
    {
        static const struct { GLenum mode, depth; int max; const char *name; } st[] = {
            {GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, 32, "modelview"},
            {GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, 32, "projection"},
            {GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, 10, "texture"},
        };
        char what[96];
        int k, pushes_ok, pops_ok;
        for (k = 0; k < 3; k++) {
            glMatrixMode(st[k].mode);
            pushes_ok = 1;
            for (i = 1; i < st[k].max; i++) {
                glPushMatrix();
                pushes_ok &= glGetError() == GL_NO_ERROR;
            }
            snprintf(what, sizeof what, "%d pushes on the %s stack", st[k].max - 1, st[k].name);
            CHECK(pushes_ok, what);
            glGetIntegerv(st[k].depth, iv);
            snprintf(what, sizeof what, "%s stack depth %d", st[k].name, st[k].max);
            CHECK(iv[0] == st[k].max, what);
            glPushMatrix();
            snprintf(what, sizeof what, "one more push on the %s stack", st[k].name);
            EXPECT_ERR(GL_STACK_OVERFLOW, what);
            glGetIntegerv(st[k].depth, iv);
            CHECK(iv[0] == st[k].max, "the overflowing push changed nothing");
            pops_ok = 1;
            for (i = 1; i < st[k].max; i++) {
                glPopMatrix();
                pops_ok &= glGetError() == GL_NO_ERROR;
            }
            CHECK(pops_ok, "popping back to one matrix");
            glPopMatrix();
            snprintf(what, sizeof what, "popping the last %s matrix", st[k].name);
            EXPECT_ERR(GL_STACK_UNDERFLOW, what);
        }
        glMatrixMode(GL_MODELVIEW);
    }

    expect_missing();

    /* glGetError leaves nothing behind, and the context still draws. */
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0);
    glRecti(10, 10, 20, 20);
    memset(px, 0, sizeof px);
    glReadPixels(9, 15, 3, 1, GL_RGB, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[3] == 255 && px[4] == 255 && px[5] == 0 && px[6] == 255,
          "after all that, glRect still draws where it should");
    EXPECT_ERR(GL_NO_ERROR, "the final drawing had no error");
    OSMesaDestroyContext(c);
    free(buf);
}

/* glReadPixels with a NULL destination must still report argument errors. */
static void section_nullread(void)
{
    unsigned char *buf, *buf2;
    OSMesaContext c = make_ctx(24, 8, &buf), c2;
    glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(COLOR_INDEX, NULL) in RGBA");
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_BITMAP, NULL);
    EXPECT_ERR(GL_INVALID_ENUM, "glReadPixels(RGBA, BITMAP, NULL)");
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, NULL);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(RGBA, 5_6_5, NULL)");
    glReadPixels(0, 0, 2, 2, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, NULL);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(RGB, 8_8_8_8, NULL)");
    c2 = make_ctx(0, 0, &buf2);
    glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(DEPTH_COMPONENT, NULL) without depth");
    glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(STENCIL_INDEX, NULL) without stencil");
    OSMesaDestroyContext(c2);
    OSMesaDestroyContext(c);
    free(buf);
    free(buf2);
}

/* ------------------------------------------------------------ destroyed current context */

static void section_destroy(void)
{
    unsigned char *buf, *buf2;
    OSMesaContext c = make_ctx(24, 8, &buf), c2;
    GLint iv[4] = {7, 7, 7, 7};
    unsigned char px[16];
    int i, same = 1;

    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, -1, -1); /* pending error, dies with the context */
    OSMesaDestroyContext(c);
    CHECK(OSMesaGetCurrentContext() == NULL, "destroying the current context unbinds it");
    CHECK(buf[1] == 255, "the destroyed context published its last image");
    /* Everything is now a no-op. */
    CHECK(glGetError() == GL_NO_ERROR, "glGetError after destroying the current context");
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    glFinish();
    glGetIntegerv(GL_VIEWPORT, iv);
    CHECK(iv[0] == 7 && iv[3] == 7, "glGetIntegerv after destroy writes nothing");
    memset(px, 0xA5, sizeof px);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (i = 0; i < 16; i++)
        same &= px[i] == 0xA5;
    CHECK(same, "glReadPixels after destroy writes nothing");
    CHECK(buf[0] == 0 && buf[1] == 255, "the old buffer is not touched after destroy");
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    CHECK(glGetError() == GL_NO_ERROR, "still no error and no crash");

    /* A new context works normally, with a fresh error flag. */
    c2 = make_ctx(16, 0, &buf2);
    EXPECT_ERR(GL_NO_ERROR, "the new context has no pending error");
    glGetIntegerv(GL_VIEWPORT, iv);
    CHECK(iv[2] == W && iv[3] == H, "the new context has its viewport");
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(buf2[2] == 255 && buf[1] == 255, "the new context draws into its own buffer");
    /* Destroying twice in a row through the unbound path. */
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0), "release the new context");
    OSMesaDestroyContext(c2);
    CHECK(glGetError() == GL_NO_ERROR, "nothing current after all");
    free(buf);
    free(buf2);
}

/* ------------------------------------------------------------ random sequence */

static uint64_t rng = 0x853c49e6748fea9bULL;

static uint32_t rnd(void)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (uint32_t)(rng >> 33);
}

static int rnd_int(int lo, int hi) /* inclusive */
{
    return lo + (int)(rnd() % (uint32_t)(hi - lo + 1));
}

static const GLenum enum_pool[] = {
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_POLYGON + 1,
    GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_BLEND, GL_DITHER, GL_LIGHTING,
    GL_TEXTURE_2D, GL_FOG, GL_STENCIL_TEST, GL_ALPHA_TEST,
    GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR,
    GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS,
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
    GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA,
    GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_CW, GL_CCW, GL_FLAT, GL_SMOOTH,
    GL_PERSPECTIVE_CORRECTION_HINT, GL_FOG_HINT, GL_LINE_SMOOTH_HINT, GL_DONT_CARE,
    GL_FASTEST, GL_NICEST,
    GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED,
    GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX,
    GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
    GL_BITMAP, GL_DOUBLE, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_INT_2_10_10_10_REV,
    GL_VIEWPORT, GL_MODELVIEW_MATRIX, GL_CURRENT_COLOR, GL_DEPTH_RANGE, GL_COLOR_CLEAR_VALUE,
    GL_MODELVIEW_STACK_DEPTH, GL_SCISSOR_BOX, GL_COLOR_WRITEMASK, GL_MAX_VIEWPORT_DIMS,
    GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS,
    0, 0xFFFF, 0xFFFFFFFFu, 0x8000, 0x1234,
};
#define N_POOL (sizeof enum_pool / sizeof enum_pool[0])

static GLenum rnd_enum(void)
{
    return rnd() % 4 == 0 ? rnd() : enum_pool[rnd() % N_POOL];
}

static float rnd_float(void)
{
    switch (rnd() % 12) {
    case 0: return NAN;
    case 1: return INFINITY;
    case 2: return -INFINITY;
    case 3: return 1e30f;
    case 4: return -1e30f;
    case 5: return 0.0f;
    case 6: return (float)rnd_int(-70, 70);
    default: return (float)rnd_int(-3000, 3000) / 1000.0f;
    }
}

static int rnd_size(void)
{
    switch (rnd() % 8) {
    case 0: return -rnd_int(1, 5);
    case 1: return rnd() % 2 ? INT_MAX : INT_MIN;
    case 2: return rnd_int(0, 100000);
    default: return rnd_int(0, 80);
    }
}

static int in_set(GLenum e, const GLenum *set, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (set[i] == e)
            return 1;
    return 0;
}

static const GLenum impl_caps[] = {GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_BLEND, GL_DITHER};
static const GLenum blend_factors[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
    GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA,
    GL_ONE_MINUS_CONSTANT_ALPHA};
static const GLenum hint_targets[] = {
    GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
    GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT, GL_TEXTURE_COMPRESSION_HINT};
static const GLenum hint_modes[] = {GL_DONT_CARE, GL_FASTEST, GL_NICEST};
static const GLenum store_names[] = {
    GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,
    GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT,
    GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES};
/* Values that are no capability (GL_INVALID_ENUM for glEnable). */
static const GLenum not_caps[] = {0, 0xFFFF, 0xFFFFFFFFu, 0x8000, 0x1234, GL_RGBA, GL_TRIANGLES,
                                  GL_MODELVIEW, GL_VIEWPORT, GL_NEVER, GL_ONE, GL_CW};

#define UNKNOWN 0xFFFFFFFFu

static int mode_index(GLenum m)
{
    return m == GL_MODELVIEW ? 0 : m == GL_PROJECTION ? 1 : 2;
}

static void section_fuzz(void)
{
    unsigned char *buf;
    OSMesaContext c = make_ctx(24, 8, &buf);
    static unsigned char pixels[1 << 16];
    GLint iv[64];
    GLfloat fv[64];
    GLdouble dv[64];
    GLboolean bv[64];
    const int stack_max[3] = {32, 32, 10};
    int depth[3] = {1, 1, 1};
    GLenum mode = GL_MODELVIEW;
    int in_begin = 0, calls = 0, exact = 0, mismatches = 0, bad_codes = 0, overruns = 0;
    int begins = 0, step, i;

    for (step = 0; step < 6000; step++) {
        GLenum want = UNKNOWN, e1 = rnd_enum(), e2 = rnd_enum();
        int op = rnd_int(0, 27), was_in_begin = in_begin;
        char what[160];
        what[0] = 0;
        calls++;
        switch (op) {
        case 0:
        case 1:
            if (op == 0)
                glEnable(e1);
            else
                glDisable(e1);
            if (in_set(e1, impl_caps, 5))
                want = GL_NO_ERROR;
            else if (in_set(e1, not_caps, 12))
                want = GL_INVALID_ENUM;
            else if (e1 == GL_LIGHTING || e1 == GL_TEXTURE_2D || e1 == GL_FOG ||
                     e1 == GL_ALPHA_TEST || e1 == GL_STENCIL_TEST)
                want = GL_NO_ERROR;
            snprintf(what, sizeof what, "gl%sable(0x%x)", op ? "Dis" : "En", e1);
            break;
        case 2: {
            int x = rnd_size(), y = rnd_size(), w = rnd_size(), h = rnd_size();
            if (rnd() % 2)
                glViewport(x, y, w, h);
            else
                glScissor(x, y, w, h);
            want = (w < 0 || h < 0) ? GL_INVALID_VALUE : GL_NO_ERROR;
            snprintf(what, sizeof what, "glViewport/glScissor(%d, %d, %d, %d)", x, y, w, h);
            break;
        }
        case 3:
            glMatrixMode(e1);
            if (e1 == GL_MODELVIEW || e1 == GL_PROJECTION || e1 == GL_TEXTURE) {
                want = GL_NO_ERROR;
                if (!in_begin)
                    mode = e1;
            } else {
                want = GL_INVALID_ENUM;
            }
            snprintf(what, sizeof what, "glMatrixMode(0x%x)", e1);
            break;
        case 4: {
            int k = mode_index(mode);
            glPushMatrix();
            if (depth[k] < stack_max[k]) {
                want = GL_NO_ERROR;
                if (!in_begin)
                    depth[k]++;
            } else {
                want = GL_STACK_OVERFLOW;
            }
            snprintf(what, sizeof what, "glPushMatrix at depth %d", depth[k]);
            break;
        }
        case 5: {
            int k = mode_index(mode);
            glPopMatrix();
            if (depth[k] > 1) {
                want = GL_NO_ERROR;
                if (!in_begin)
                    depth[k]--;
            } else {
                want = GL_STACK_UNDERFLOW;
            }
            snprintf(what, sizeof what, "glPopMatrix at depth %d", depth[k]);
            break;
        }
        case 6:
            switch (rnd() % 5) {
            case 0: glLoadIdentity(); break;
            case 1: glTranslatef(rnd_float(), rnd_float(), rnd_float()); break;
            case 2: glRotatef(rnd_float() * 90.0f, rnd_float(), rnd_float(), rnd_float()); break;
            case 3: glScalef(rnd_float(), rnd_float(), rnd_float()); break;
            default:
                for (i = 0; i < 16; i++)
                    fv[i] = rnd_float();
                if (rnd() % 2)
                    glLoadMatrixf(fv);
                else
                    glMultTransposeMatrixf(fv);
            }
            want = GL_NO_ERROR;
            snprintf(what, sizeof what, "matrix op");
            break;
        case 7:
        case 8: {
            double a[6];
            int nan = 0;
            for (i = 0; i < 6; i++) {
                a[i] = rnd() % 3 ? (double)rnd_int(-3, 3) : (double)rnd_float();
                nan |= isnan(a[i]);
            }
            if (op == 7) {
                glFrustum(a[0], a[1], a[2], a[3], a[4], a[5]);
                if (!nan)
                    want = (a[4] <= 0 || a[5] <= 0 || a[0] == a[1] || a[2] == a[3] || a[4] == a[5])
                               ? GL_INVALID_VALUE : GL_NO_ERROR;
            } else {
                glOrtho(a[0], a[1], a[2], a[3], a[4], a[5]);
                if (!nan)
                    want = (a[0] == a[1] || a[2] == a[3] || a[4] == a[5]) ? GL_INVALID_VALUE
                                                                          : GL_NO_ERROR;
            }
            snprintf(what, sizeof what, "gl%s(%g, %g, %g, %g, %g, %g)", op == 7 ? "Frustum" : "Ortho",
                     a[0], a[1], a[2], a[3], a[4], a[5]);
            break;
        }
        case 9:
            glDepthFunc(e1);
            want = (e1 >= GL_NEVER && e1 <= GL_ALWAYS) ? GL_NO_ERROR : GL_INVALID_ENUM;
            snprintf(what, sizeof what, "glDepthFunc(0x%x)", e1);
            break;
        case 10: {
            glBlendFunc(e1, e2);
            if (!in_set(e1, blend_factors, 15) || !in_set(e2, blend_factors, 15) ||
                e2 == GL_SRC_ALPHA_SATURATE)
                want = GL_INVALID_ENUM;
            else
                want = GL_NO_ERROR;
            snprintf(what, sizeof what, "glBlendFunc(0x%x, 0x%x)", e1, e2);
            break;
        }
        case 11: {
            GLbitfield m = rnd() % 3 ? (rnd() & (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT |
                                                 GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
                                     : rnd();
            glClear(m);
            want = (m & ~(GLbitfield)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT |
                                      GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
                       ? GL_INVALID_VALUE : GL_NO_ERROR;
            snprintf(what, sizeof what, "glClear(0x%x)", m);
            break;
        }
        case 12:
            glClearColor(rnd_float(), rnd_float(), rnd_float(), rnd_float());
            glClearDepth(rnd_float());
            glClearStencil(rnd_size());
            glDepthRange(rnd_float(), rnd_float());
            glDepthMask((GLboolean)rnd());
            glColorMask((GLboolean)rnd(), (GLboolean)rnd(), (GLboolean)rnd(), rnd() % 4 != 0);
            want = GL_NO_ERROR;
            snprintf(what, sizeof what, "glClear*/glDepthRange/masks");
            break;
        case 13:
            glHint(e1, e2);
            want = (in_set(e1, hint_targets, 7) && in_set(e2, hint_modes, 3)) ? GL_NO_ERROR
                                                                               : GL_INVALID_ENUM;
            snprintf(what, sizeof what, "glHint(0x%x, 0x%x)", e1, e2);
            break;
        case 14:
            switch (rnd() % 3) {
            case 0:
                glCullFace(e1);
                want = (e1 == GL_FRONT || e1 == GL_BACK || e1 == GL_FRONT_AND_BACK) ? GL_NO_ERROR
                                                                                    : GL_INVALID_ENUM;
                break;
            case 1:
                glFrontFace(e1);
                want = (e1 == GL_CW || e1 == GL_CCW) ? GL_NO_ERROR : GL_INVALID_ENUM;
                break;
            default:
                glShadeModel(e1);
                want = (e1 == GL_FLAT || e1 == GL_SMOOTH) ? GL_NO_ERROR : GL_INVALID_ENUM;
            }
            snprintf(what, sizeof what, "glCullFace/FrontFace/ShadeModel(0x%x)", e1);
            break;
        case 15: {
            GLenum p = rnd() % 4 ? store_names[rnd() % 16] : rnd_enum();
            int v = rnd_int(-3, 10);
            if (rnd() % 2)
                glPixelStorei(p, v);
            else
                glPixelStoref(p, (float)v);
            if (!in_set(p, store_names, 16))
                want = GL_INVALID_ENUM;
            else if (p == GL_PACK_ALIGNMENT || p == GL_UNPACK_ALIGNMENT)
                want = (v == 1 || v == 2 || v == 4 || v == 8) ? GL_NO_ERROR : GL_INVALID_VALUE;
            else if (p == GL_PACK_SWAP_BYTES || p == GL_PACK_LSB_FIRST ||
                     p == GL_UNPACK_SWAP_BYTES || p == GL_UNPACK_LSB_FIRST)
                want = GL_NO_ERROR;
            else
                want = v < 0 ? GL_INVALID_VALUE : GL_NO_ERROR;
            snprintf(what, sizeof what, "glPixelStore(0x%x, %d)", p, v);
            break;
        }
        case 16: {
            /* Sizes small enough for `pixels` with pack values up to 10. */
            int x = rnd_int(-10, 70), y = rnd_int(-10, 60), w = rnd_int(-2, 9), h = rnd_int(-2, 9);
            if (rnd() % 10 == 0)
                glReadPixels(x, y, rnd_size(), rnd_size(), e1, e2, NULL);
            else
                glReadPixels(x, y, w, h, e1, e2, pixels);
            break;
        }
        case 17: {
            GLenum p = rnd_enum();
            for (i = 0; i < 64; i++) {
                iv[i] = 0x5A5A5A5A;
                fv[i] = 1234.5f;
                dv[i] = 1234.5;
                bv[i] = 0x5A;
            }
            glGetIntegerv(p, iv);
            glGetFloatv(p, fv);
            glGetDoublev(p, dv);
            glGetBooleanv(p, bv);
            for (i = 16; i < 64; i++)
                overruns += iv[i] != 0x5A5A5A5A || fv[i] != 1234.5f || dv[i] != 1234.5 ||
                            bv[i] != 0x5A;
            for (i = 0; i < 16; i++)
                overruns += bv[i] != 0x5A && bv[i] != GL_TRUE && bv[i] != GL_FALSE;
            break;
        }
        case 18: {
            GLboolean r = glIsEnabled(e1);
            overruns += r != GL_TRUE && r != GL_FALSE;
            if (in_set(e1, impl_caps, 5))
                want = GL_NO_ERROR;
            else if (in_set(e1, not_caps, 12))
                want = GL_INVALID_ENUM;
            snprintf(what, sizeof what, "glIsEnabled(0x%x)", e1);
            break;
        }
        case 19: {
            const GLubyte *s = glGetString(e1);
            int valid = e1 == GL_VENDOR || e1 == GL_RENDERER || e1 == GL_VERSION ||
                        e1 == GL_EXTENSIONS;
            if (!in_begin)
                overruns += (s != NULL) != valid;
            want = valid ? GL_NO_ERROR : GL_INVALID_ENUM;
            snprintf(what, sizeof what, "glGetString(0x%x)", e1);
            break;
        }
        case 20:
        case 21: {
            /* A primitive with wild vertices; sometimes an illegal call inside. */
            GLenum m = rnd() % 5 ? (GLenum)rnd_int(GL_POINTS, GL_POLYGON) : e1;
            int n = rnd_int(0, 12), k;
            glBegin(m);
            if (!in_begin && m <= GL_POLYGON) {
                in_begin = 1;
                begins++;
            }
            for (k = 0; k < n; k++) {
                switch (rnd() % 4) {
                case 0: glColor4f(rnd_float(), rnd_float(), rnd_float(), rnd_float()); break;
                case 1: glNormal3f(rnd_float(), rnd_float(), rnd_float()); break;
                case 2: glTexCoord2f(rnd_float(), rnd_float()); break;
                default: break;
                }
                if (rnd() % 4)
                    glVertex3f((float)rnd_int(-40, 40) / 10.0f, (float)rnd_int(-40, 40) / 10.0f,
                               (float)rnd_int(-20, 20) / 10.0f);
                else
                    glVertex4f(rnd_float(), rnd_float(), rnd_float(), rnd_float());
            }
            if (rnd() % 8 == 0)
                glViewport(0, 0, 1, 1); /* illegal inside: INVALID_OPERATION */
            if (rnd() % 6 != 0) {
                glEnd();
                in_begin = 0;
            }
            break;
        }
        case 22:
            glEnd();
            want = in_begin ? GL_NO_ERROR : GL_INVALID_OPERATION;
            in_begin = 0;
            snprintf(what, sizeof what, "glEnd");
            break;
        case 23:
            glRectf(rnd_float(), rnd_float(), rnd_float(), rnd_float());
            want = GL_NO_ERROR;
            snprintf(what, sizeof what, "glRectf");
            break;
        case 24:
            want = GL_INVALID_OPERATION;
            snprintf(what, sizeof what, "an unimplemented entry point");
            switch (rnd() % 4) {
            case 0:
                glLineStipple((GLint)e1, (GLushort)e2); /* any factor: clamped */
                want = GL_NO_ERROR;
                snprintf(what, sizeof what, "glLineStipple");
                break;
            case 1:
                glBindBuffer(GL_ARRAY_BUFFER, e2); /* any name: bound, made a buffer */
                glBindBuffer(GL_ARRAY_BUFFER, 0);
                want = GL_NO_ERROR;
                snprintf(what, sizeof what, "glBindBuffer(GL_ARRAY_BUFFER, %u)", e2);
                break;
            case 2: {
                float w = rnd_float();
                glLineWidth(w);
                want = w > 0.0f ? GL_NO_ERROR : GL_INVALID_VALUE; /* NaN too */
                snprintf(what, sizeof what, "glLineWidth(%g)", (double)w);
                break;
            }
            default: {
                /* No array is enabled: nothing is drawn, only errors. */
                int first = rnd_size(), count = rnd_size();
                glDrawArrays(e1, first, count);
                /* A negative count before a bad mode (Mesa's order, see
                 * errorder.c), a negative first after it. */
                want = count < 0                ? GL_INVALID_VALUE
                       : !(e1 <= GL_POLYGON)   ? GL_INVALID_ENUM
                       : first < 0             ? GL_INVALID_VALUE
                                                : GL_NO_ERROR;
                snprintf(what, sizeof what, "glDrawArrays(0x%x, %d, %d)", e1, first, count);
            }
            }
            break;
        case 25:
            if (rnd() % 2)
                glFlush();
            else
                glFinish();
            want = GL_NO_ERROR;
            snprintf(what, sizeof what, "glFlush/glFinish");
            break;
        case 26:
            glColor4ub((GLubyte)rnd(), (GLubyte)rnd(), (GLubyte)rnd(), (GLubyte)rnd());
            glVertex2f(rnd_float(), rnd_float()); /* outside begin: ignored */
            want = GL_NO_ERROR;
            snprintf(what, sizeof what, "glColor/glVertex outside begin/end");
            break;
        default:
            glClearIndex(rnd_float());
            want = GL_NO_ERROR;
            snprintf(what, sizeof what, "glClearIndex");
        }
        if (in_begin)
            continue; /* glGetError would itself be an error here */
        if (was_in_begin)
            want = UNKNOWN; /* errors of the calls inside are pending too */
        {
            GLenum got = glGetError();
            if (!valid_error_code(got)) {
                bad_codes++;
                printf("FAIL step %d: glGetError returned 0x%x\n", step, got);
            }
            if (want != UNKNOWN && what[0]) {
                exact++;
                if (got != want) {
                    mismatches++;
                    if (mismatches <= 25)
                        printf("FAIL step %d: %s gave %s, want %s\n", step, what, err_name(got),
                               err_name(want));
                }
            }
            /* Drain anything else (there should be nothing). */
            if (glGetError() != GL_NO_ERROR) {
                mismatches++;
                printf("FAIL step %d: a second error was pending after %s\n", step, what);
            }
        }
    }
    if (in_begin) {
        glEnd();
        glGetError();
    }
    printf("fuzz: %d calls, %d primitives, %d exact checks\n", calls, begins, exact);
    CHECK(bad_codes == 0, "glGetError only ever returned GL error codes");
    CHECK(mismatches == 0, "every predictable call gave exactly the expected error");
    CHECK(overruns == 0, "no glGet wrote past its values or returned a non-boolean");
    CHECK(exact > 3000, "the sequence made enough exact checks");
    {
        GLint d[3];
        glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &d[0]);
        glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &d[1]);
        glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &d[2]);
        CHECK(d[0] == depth[0] && d[1] == depth[1] && d[2] == depth[2],
              "the stack depths match the model");
    }
    /* The context is still healthy: reset what the sequence changed and draw. */
    {
        unsigned char px[12] = {0};
        static const GLenum caps[] = {GL_DEPTH_TEST, GL_CULL_FACE,  GL_SCISSOR_TEST,
                                      GL_BLEND,      GL_LIGHTING,   GL_TEXTURE_2D,
                                      GL_FOG,        GL_ALPHA_TEST, GL_STENCIL_TEST};
        for (i = 0; i < 9; i++)
            glDisable(caps[i]);
        glColorMask(1, 1, 1, 1);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glPixelStorei(GL_PACK_SKIP_ROWS, 0);
        glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_PACK_SWAP_BYTES, 0);
        glShadeModel(GL_SMOOTH);
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor4f(0, 1, 1, 1);
        glRectf(4, 4, 8, 8);
        glReadPixels(3, 5, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 0 && px[3] == 0 && px[4] == 0 && px[5] == 255 && px[6] == 255 &&
                  px[7] == 255,
              "the context draws correctly after the random sequence");
        EXPECT_ERR(GL_NO_ERROR, "and without error");
    }
    OSMesaDestroyContext(c);
    free(buf);
}

int main(int argc, char **argv)
{
    const char *s = argc > 1 ? argv[1] : "";
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (!strcmp(s, "nocontext"))
        section_nocontext();
    else if (!strcmp(s, "osmesa"))
        section_osmesa();
    else if (!strcmp(s, "errors"))
        section_errors();
    else if (!strcmp(s, "nullread"))
        section_nullread();
    else if (!strcmp(s, "destroy"))
        section_destroy();
    else if (!strcmp(s, "fuzz")) {
        if (argc > 2)
            rng = strtoull(argv[2], NULL, 0) * 0x9E3779B97F4A7C15ULL + 1;
        section_fuzz();
    }
    else {
        fprintf(stderr, "usage: %s nocontext|osmesa|errors|nullread|destroy|fuzz\n", argv[0]);
        return 2;
    }
    return check_summary();
}
