/* osmesa_buffers.c - OSMesa colour buffers other than RGBA8: buffers
 * without alpha (OSMESA_RGB, OSMESA_RGB_565) and buffers of 16-bit and
 * float channels (OSMesaMakeCurrent with GL_UNSIGNED_SHORT, GL_FLOAT).
 *
 * Measured on Mesa 22.3.6 (llvmpipe), which passes every check here except
 * those marked MESA_DIFFERS (run with "mesa" to skip them):
 * - its 16-bit and float buffers are rendered at that precision, where
 *   softgl renders 8 bits and widens them (v·257, v/255), so only values
 *   exact in 8 bits are checked on both;
 * - its BGRA and ARGB buffers of 16-bit or float channels hold RGBA order;
 *   softgl keeps the order the format names (as OSMesa's header says);
 * - making a buffer current again does not load its contents (classic
 *   OSMesa drew into the caller's buffer; softgl loads it);
 * - it quantizes OSMESA_RGB_565 buffers to 5/6/5 bits; softgl keeps 8.
 *
 * Prints "ok"/"FAIL" lines and "checks: N failed: M". */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <string.h>

#include "check.h"

static int on_mesa;

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(3, -1);
    glVertex2f(-1, 3);
    glEnd();
}

/* OSMESA_RGB and OSMESA_RGB_565 have no alpha: GL_ALPHA_BITS 0, alpha
 * reads 1 and the blend factor DST_ALPHA is 1 (GL 1.5 §4.1.8, §4.3.2). */
static void no_alpha(GLenum format, GLenum type, const char *name)
{
    static GLubyte buf[8 * 8 * 4];
    char what[160];
    GLint bits = -1;
    GLubyte p[4];
    OSMesaContext c = OSMesaCreateContextExt(format, 24, 8, 0, NULL);
    snprintf(what, sizeof what, "%s context made current", name);
    CHECK(c && OSMesaMakeCurrent(c, buf, type, 4, 2), what);
    if (!c)
        return;
    glGetIntegerv(GL_ALPHA_BITS, &bits);
    snprintf(what, sizeof what, "%s: GL_ALPHA_BITS is 0", name);
    CHECK(bits == 0, what);
    glClearColor(1.0f, 0.0f, 0.0f, 0.45f);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    snprintf(what, sizeof what, "%s: a cleared alpha reads 1", name);
    CHECK(p[3] == 255, what);
    /* DST_ALPHA = 1: the source replaces the (red) destination */
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    glColor4f(0.0f, 1.0f, 0.0f, 0.25f);
    tri();
    glDisable(GL_BLEND);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    snprintf(what, sizeof what, "%s: DST_ALPHA blends as 1 (%d %d %d %d)", name, p[0], p[1], p[2], p[3]);
    CHECK(p[0] == 0 && p[1] == 255 && p[2] == 0 && p[3] == 255, what);
    glReadPixels(1, 1, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, p);
    snprintf(what, sizeof what, "%s: GL_ALPHA reads 1", name);
    CHECK(p[0] == 255, what);
    EXPECT_ERR(GL_NO_ERROR, "no error");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

/* 16-bit and float channels: the image lands in the caller's buffer. */
static void wide(GLenum format, GLenum type, int comps, const char *name, int order_differs)
{
    static union {
        float f[8 * 8 * 4];
        unsigned short u[8 * 8 * 8];
    } mem;
    void *buf = &mem;
    char what[160];
    GLint v = 0;
    OSMesaContext c = OSMesaCreateContextExt(format, 24, 8, 0, NULL);
    memset(&mem, 0, sizeof mem);
    snprintf(what, sizeof what, "%s made current", name);
    CHECK(c && OSMesaMakeCurrent(c, buf, type, 4, 2), what);
    if (!c)
        return;
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    snprintf(what, sizeof what, "%s: OSMESA_TYPE", name);
    CHECK(v == (GLint)type, what);
    /* values exact in 8 bits: 1, 0.2 (51/255), 0, and alpha 0.6 (153) */
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 0.2f, 0.0f, 0.6f);
    tri();
    glFinish();
    if (order_differs && on_mesa)
        return;
    /* the first pixel in the format's channel order */
    double want[4], got[4];
    double r = 1.0, g = 0.2, b = 0.0, a = comps == 4 ? 0.6 : -1;
    switch (format) {
    case OSMESA_BGRA: want[0] = b, want[1] = g, want[2] = r, want[3] = a; break;
    case OSMESA_ARGB: want[0] = a, want[1] = r, want[2] = g, want[3] = b; break;
    default: want[0] = r, want[1] = g, want[2] = b, want[3] = a; break;
    }
    for (int k = 0; k < comps; k++)
        got[k] = type == GL_FLOAT ? mem.f[k] : mem.u[k] / 65535.0;
    int ok = 1;
    for (int k = 0; k < comps; k++)
        ok &= got[k] > want[k] - 1e-6 && got[k] < want[k] + 1e-6;
    snprintf(what, sizeof what, "%s: first pixel %.6f %.6f %.6f %.6f", name, got[0], got[1], got[2],
             comps == 4 ? got[3] : 0.0);
    CHECK(ok, what);
    /* and the buffer is read back in when it is made current again, as
     * classic OSMesa rendered into it (MESA_DIFFERS: gallium's keeps its
     * own copy) */
    if (on_mesa || (format != GL_RGBA && format != GL_RGB)) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
        return;
    }
    if (type == GL_FLOAT)
        mem.f[0] = 0.0f;
    else
        mem.u[0] = 0;
    OSMesaMakeCurrent(c, buf, type, 4, 2);
    GLubyte p[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    snprintf(what, sizeof what, "%s: the caller's buffer is read back in (%d %d %d %d)", name, p[0], p[1],
             p[2], p[3]);
    CHECK(p[0] == 0 && p[1] == 51 && p[3] == (comps == 4 ? 153 : 255), what);
    EXPECT_ERR(GL_NO_ERROR, "no error");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

int main(int argc, char **argv)
{
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    no_alpha(GL_RGB, GL_UNSIGNED_BYTE, "OSMESA_RGB");
    if (!on_mesa) /* MESA_DIFFERS: 5/6/5 quantization changes the values */
        no_alpha(OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, "OSMESA_RGB_565");
    wide(GL_RGBA, GL_UNSIGNED_SHORT, 4, "RGBA/GL_UNSIGNED_SHORT", 0);
    wide(GL_RGBA, GL_FLOAT, 4, "RGBA/GL_FLOAT", 0);
    wide(GL_RGB, GL_FLOAT, 3, "RGB/GL_FLOAT", 0);
    wide(OSMESA_BGRA, GL_FLOAT, 4, "BGRA/GL_FLOAT", 1);   /* MESA_DIFFERS */
    wide(OSMESA_ARGB, GL_UNSIGNED_SHORT, 4, "ARGB/GL_UNSIGNED_SHORT", 1); /* MESA_DIFFERS */
    return check_summary();
}
