/* errorder.c - which error a call records when several apply, and the
 * argument checks found by differential fuzzing (harness/c-tests/
 * errfuzz.c) against Mesa.
 *
 * GL records only the first error of a call, and the spec names the
 * errors of most commands without ordering them; there softgl follows
 * Mesa (measured with this program on Mesa 22.3.6 llvmpipe, which passes
 * every check here except those marked SPEC_ONLY, where Mesa departs
 * from an explicit rule of the spec). Run with "mesa" to skip those.
 *
 * Prints "ok"/"FAIL" lines and "checks: N failed: M". */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static int on_mesa;
static GLubyte data[1 << 16];

static void queries(void)
{
    GLint v = 0;
    GLuint q;
    /* an id that is no query before a bad pname */
    glGetQueryObjectiv(5, 0, &v);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectiv(no query, bad pname)");
    glGenQueries(1, &q);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glGetQueryObjectuiv(q, 0, (GLuint *)&v);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectuiv(active query, bad pname)");
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectiv(q, 0, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetQueryObjectiv(ended query, bad pname)");
    glDeleteQueries(1, &q);
}

static void evaluators(void)
{
    GLfloat *p = (GLfloat *)data;
    /* the domain and the order before the target, the target before
     * the stride */
    glMap1f(0, 1, 1, 3, 2, p);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(bad target, u1 = u2)");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 0, p);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(a MAP2 target, order 0)");
    glMap1f(0, 0, 1, 1, 2, p);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap1f(bad target, stride 1)");
    glMap1d(0, 2, 2, 3, 2, (GLdouble *)data);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1d(bad target, u1 = u2)");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 1, 1, 6, 2, p);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(a MAP1 target, v1 = v2)");
    glMap2f(0, 0, 1, 3, 2, 0, 1, 6, 0, p);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(bad target, vorder 0)");
    glMap2f(0, 0, 1, 1, 2, 0, 1, 6, 2, p);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap2f(bad target, ustride 1)");
    glActiveTexture(GL_TEXTURE1);
    glMap1f(0, 0, 1, 3, 2, p);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap1f(bad target) on unit 1");
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 1, 2, p);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(stride 1) on unit 1");
    /* a map of the other dimension: the strides and the unit first */
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p);
    EXPECT_ERR(GL_INVALID_OPERATION, "glMap1f(a MAP2 target) on unit 1");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p);
    EXPECT_ERR(GL_INVALID_OPERATION, "glMap2f(a MAP1 target) on unit 1");
    glActiveTexture(GL_TEXTURE0);
    glMap2f(GL_MAP1_COLOR_4, 0.5f, 1.5f, 2, 1, 0, 1, 4, 8, p);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(a MAP1 target, ustride 2 < 4)");
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap1f(a MAP2 target)");
}

static void buffers(void)
{
    GLint v = 0;
    GLuint b;
    /* nothing bound: GL_INVALID_OPERATION before the other arguments */
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, 0);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBufferData(no buffer, size -1, bad usage)");
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, 0);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBufferData(no buffer, bad usage)");
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBufferSubData(no buffer, offset -1)");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, -4, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetBufferSubData(no buffer, size -4)");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, 0, &v);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetBufferParameteriv(no buffer, bad pname)");
    glBufferData(0, -1, NULL, 0);
    EXPECT_ERR(GL_INVALID_ENUM, "glBufferData(bad target, size -1)");
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, 0);
    EXPECT_ERR(GL_INVALID_VALUE, "glBufferData(size -1, bad usage)");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, 0, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetBufferParameteriv(bad pname)");
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &b);
}

static void pixel_maps(void)
{
    /* the size before the map */
    glPixelMapfv(0, 0, (GLfloat *)data);
    EXPECT_ERR(GL_INVALID_VALUE, "glPixelMapfv(bad map, size 0)");
    glPixelMapuiv(0, 1 << 20, (GLuint *)data);
    EXPECT_ERR(GL_INVALID_VALUE, "glPixelMapuiv(bad map, size 2^20)");
    glPixelMapusv(0, 3, (GLushort *)data);
    EXPECT_ERR(GL_INVALID_ENUM, "glPixelMapusv(bad map, size 3)");
    if (!on_mesa) { /* SPEC_ONLY: §3.6.3, Mesa skips I_TO_I */
        glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, (GLfloat *)data);
        EXPECT_ERR(GL_INVALID_VALUE, "glPixelMapfv(GL_PIXEL_MAP_I_TO_I, size 3)");
    }
}

static void pointers(void)
{
    /* the stride, then the type, then the size */
    glVertexPointer(5, GL_UNSIGNED_INT, 8, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glVertexPointer(size 5, GL_UNSIGNED_INT)");
    glTexCoordPointer(5, GL_UNSIGNED_BYTE, 0, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glTexCoordPointer(size 5, GL_UNSIGNED_BYTE)");
    glColorPointer(3, 0, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glColorPointer(bad type, stride -1)");
    glNormalPointer(0, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glNormalPointer(bad type, stride -1)");
    glFogCoordPointer(GL_INT, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glFogCoordPointer(GL_INT, stride -1)");
    glSecondaryColorPointer(3, GL_BITMAP, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glSecondaryColorPointer(GL_BITMAP, stride -1)");
    glInterleavedArrays(0, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glInterleavedArrays(bad format, stride -1)");
    glVertexPointer(1, GL_FLOAT, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glVertexPointer(size 1, stride -1)");
}

static void draws(void)
{
    GLint first[1] = {0};
    GLsizei count[1] = {3};
    /* the count before the mode, the mode before the index type */
    glDrawArrays(0x20, 0, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawArrays(bad mode, count -1)");
    glDrawElements(0x20, -1, GL_FLOAT, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawElements(bad mode, count -1, GL_FLOAT)");
    glDrawElements(0x20, 3, GL_FLOAT, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawElements(bad mode, GL_FLOAT)");
    glDrawRangeElements(0x20, 3, 2, -1, GL_FLOAT, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawRangeElements(bad mode, end < start, count -1)");
    glDrawRangeElements(0x20, 3, 2, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawRangeElements(bad mode, end < start)");
    glDrawRangeElements(GL_TRIANGLES, 3, 2, 3, GL_FLOAT, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawRangeElements(end < start, GL_FLOAT)");
    glMultiDrawArrays(0x20, first, count, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "glMultiDrawArrays(bad mode, primcount -1)");
}

static void lists(void)
{
    glNewList(1, GL_COMPILE);
    glNewList(0, 0);
    EXPECT_ERR(GL_INVALID_OPERATION, "glNewList(0, bad mode) inside glNewList");
    glEndList();
    glNewList(0, 0);
    EXPECT_ERR(GL_INVALID_VALUE, "glNewList(0, bad mode)");
    glNewList(1, 0);
    EXPECT_ERR(GL_INVALID_ENUM, "glNewList(1, bad mode)");
}

static void pixel_rects(void)
{
    /* the size, then the type's demands on the format, then the format */
    glDrawPixels(-1, 1, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawPixels(width -1, bad format)");
    glDrawPixels(1, -1, GL_RGBA, 0, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawPixels(height -1, bad type)");
    glDrawPixels(1, 1, GL_INTENSITY, GL_UNSIGNED_SHORT_5_5_5_1, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawPixels(GL_INTENSITY, 5_5_5_1)");
    glDrawPixels(1, 1, GL_RGBA8, GL_UNSIGNED_INT_8_8_8_8_REV, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawPixels(GL_RGBA8, 8_8_8_8_REV)");
    glDrawPixels(1, 1, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawPixels(bad format)");
    glDrawPixels(1, 1, GL_RGB, GL_BITMAP, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawPixels(GL_RGB, GL_BITMAP)");
    glReadPixels(0, 0, -1, 1, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glReadPixels(width -1, bad format)");
    glReadPixels(0, 0, 1, 1, 0, GL_UNSIGNED_SHORT_5_6_5, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glReadPixels(bad format, 5_6_5)");
}

static void tex_images(void)
{
    GLint v = -1;
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    /* level, border and sizes before the format and type */
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage2D(level -1, bad format)");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, 0, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage2D(border 2, bad type)");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage2D(width -1, bad format)");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage2D(proxy, width -1)");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 8, 0, 0, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glTexImage2D(width 2^20, bad format)");
    /* the format and type before the internal format */
    glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glTexImage2D(internal format 0, RGB 4_4_4_4)");
    glTexImage3D(GL_TEXTURE_3D, 1, GL_STENCIL_INDEX, 1, 1, 1, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE_2_3_3_REV, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glTexImage3D(internal format STENCIL_INDEX, RGBA 2_3_3_REV)");
    glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage2D(internal format 0)");
    /* the size a level may have: 2^(k - level) (§3.8.1) */
    glTexImage1D(GL_TEXTURE_1D, 14, GL_RGBA, 2, 0, GL_RGBA, GL_FLOAT, NULL);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage1D(level 14, width 2)");
    glTexImage1D(GL_TEXTURE_1D, 14, GL_RGBA, 1, 0, GL_RGBA, GL_FLOAT, NULL);
    EXPECT_ERR(GL_NO_ERROR, "glTexImage1D(level 14, width 1)");
    glTexImage1D(GL_TEXTURE_1D, 13, GL_RGBA, 3, 0, GL_RGBA, GL_FLOAT, NULL);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage1D(level 13, width 3)");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 13, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_NO_ERROR, "glTexImage2D(proxy, level 13, 4x4)");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 13, GL_TEXTURE_WIDTH, &v);
    CHECK(v == 0, "a proxy too large for its level is empty");
    /* a 3D texture has log2(2048) + 1 = 12 levels */
    glTexImage3D(GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage3D(level 12)");
    glTexImage3D(GL_TEXTURE_3D, 11, GL_RGBA, 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexImage3D(level 11, width 2)");
    glTexImage3D(GL_TEXTURE_3D, 11, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_NO_ERROR, "glTexImage3D(level 11, 1x1x1)");
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, &v);
    EXPECT_ERR(GL_INVALID_VALUE, "glGetTexLevelParameteriv(GL_TEXTURE_3D, level 12)");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 14, GL_TEXTURE_WIDTH, &v);
    EXPECT_ERR(GL_NO_ERROR, "glGetTexLevelParameteriv(GL_TEXTURE_2D, level 14)");
    glGetTexImage(GL_TEXTURE_2D, 20, GL_RGBA, 0, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glGetTexImage(level 20, bad type)");
    glGetTexImage(GL_TEXTURE_3D, 12, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glGetTexImage(GL_TEXTURE_3D, level 12)");

    /* sub-images: sizes, then the image, then the format */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 16, GL_BLUE, GL_BITMAP, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexSubImage2D(width -1, BLUE BITMAP)");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, 0, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glTexSubImage2D(no image, bad type)");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, 0, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glTexSubImage2D(beyond the edge, bad type)");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, data);
    EXPECT_ERR(GL_INVALID_OPERATION, "glTexSubImage2D(beyond the edge, depth data)");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexSubImage2D(beyond the edge)");
    glDeleteTextures(1, &t);
}

/* §3.8.1: the image is processed as glDrawPixels would process it, so
 * colour indices are allowed and become RGBA through the index maps. */
static void index_textures(void)
{
    GLuint t;
    GLubyte px[4 * 4 * 4];
    GLubyte idx[4] = {0, 1, 2, 3};
    GLfloat r[4] = {0.0f, 0.25f, 0.5f, 1.0f}, g[4] = {1, 0.5f, 0.25f, 0};
    GLfloat b[4] = {0.2f, 0.4f, 0.6f, 0.8f}, a[4] = {1, 1, 0.5f, 0};
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, a);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    EXPECT_ERR(GL_NO_ERROR, "glTexImage2D(GL_COLOR_INDEX) into GL_RGBA");
    memset(px, 0, sizeof px);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[1] == 255 && px[2] == 51 && px[3] == 255, "index 0 → map entry 0");
    CHECK(px[4] == 64 && px[5] == 128 && px[6] == 102 && px[7] == 255, "index 1 → map entry 1");
    CHECK(px[12] == 255 && px[13] == 0 && px[14] == 204 && px[15] == 0, "index 3 → map entry 3");
    /* GL_INDEX_OFFSET applies before the lookup */
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    EXPECT_ERR(GL_NO_ERROR, "glTexSubImage2D(GL_COLOR_INDEX)");
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 64 && px[1] == 128, "GL_INDEX_OFFSET 1: index 0 → map entry 1");
    /* bitmaps are index data too: bit 1 → entry 1 */
    data[0] = 0x80;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_COLOR_INDEX, GL_BITMAP, data);
    EXPECT_ERR(GL_NO_ERROR, "glTexImage2D(GL_COLOR_INDEX, GL_BITMAP)");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 64 && px[1] == 128, "bit 1 → map entry 1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 1, 1, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
    EXPECT_ERR(GL_INVALID_OPERATION, "glTexImage2D(GL_COLOR_INDEX) into a depth format");
    if (!on_mesa) { /* SPEC_ONLY: §3.8.1 / reference page (Mesa: INVALID_OPERATION) */
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx);
        EXPECT_ERR(GL_INVALID_ENUM, "glTexImage2D(GL_STENCIL_INDEX)");
        /* §6.1.4: glGetTexImage has no index formats */
        glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px);
        EXPECT_ERR(GL_INVALID_ENUM, "glGetTexImage(GL_COLOR_INDEX)");
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glDeleteTextures(1, &t);
}

int main(int argc, char **argv)
{
    static GLubyte fb[32 * 32 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    if (!c || !OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 32, 32)) {
        printf("FAIL no context\n");
        return 1;
    }
    queries();
    evaluators();
    buffers();
    pixel_maps();
    pointers();
    draws();
    lists();
    pixel_rects();
    tex_images();
    index_textures();
    EXPECT_ERR(GL_NO_ERROR, "no stray error at the end");
    OSMesaDestroyContext(c);
    return check_summary();
}
