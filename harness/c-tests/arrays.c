/* arrays.c - the errors and queries of the vertex array, buffer object and
 * secondary colour calls (GL 1.5 §2.7-2.9; refpages glVertexPointer,
 * glDrawElements, glBufferData, glMapBuffer, ...), through the C ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl, and (where installed) against Mesa's libOSMesa. Checks where
 * softgl follows the specification and Mesa does not are skipped on Mesa
 * (argv[1] == "mesa"): GL_INVALID_VALUE for a negative glDrawArrays first
 * and glArrayElement index (recommended by §2.8), GL_INVALID_OPERATION
 * for drawing from a mapped buffer (§2.9.1), secondary colour arrays of
 * size 3 only (table 2.4), READ_ONLY mappings whose writes are discarded,
 * and mapping an empty store. */
#include "check.h"
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

static int on_mesa;
static const GLfloat tri[9] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};

static void pointers(void)
{
    GLint v = -1;
    void *p = (void *)1;
    /* Initial state (table 6.6-6.8). */
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
    CHECK(v == 4, "initial GL_VERTEX_ARRAY_SIZE 4");
    glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
    CHECK(v == GL_FLOAT, "initial GL_VERTEX_ARRAY_TYPE FLOAT");
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &v);
    CHECK(v == 3, "initial GL_SECONDARY_COLOR_ARRAY_SIZE 3");
    glVertexPointer(1, GL_FLOAT, 0, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glVertexPointer(size 1)");
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glVertexPointer(GL_UNSIGNED_BYTE)");
    glVertexPointer(3, GL_FLOAT, -1, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glVertexPointer(stride -1)");
    glNormalPointer(GL_UNSIGNED_BYTE, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glNormalPointer(GL_UNSIGNED_BYTE)");
    glNormalPointer(GL_FLOAT, -4, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glNormalPointer(stride -4)");
    glColorPointer(2, GL_FLOAT, 0, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glColorPointer(size 2)");
    glColorPointer(4, 0x1234, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glColorPointer(bad type)");
    glSecondaryColorPointer(3, GL_FLOAT, -1, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glSecondaryColorPointer(stride -1)");
    glSecondaryColorPointer(3, GL_BITMAP, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glSecondaryColorPointer(GL_BITMAP)");
    if (!on_mesa) {
        glSecondaryColorPointer(4, GL_FLOAT, 0, tri);
        EXPECT_ERR(GL_INVALID_VALUE, "glSecondaryColorPointer(size 4)");
    }
    glIndexPointer(GL_BYTE, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glIndexPointer(GL_BYTE)");
    glIndexPointer(GL_INT, -1, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glIndexPointer(stride -1)");
    glFogCoordPointer(GL_INT, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glFogCoordPointer(GL_INT)");
    glFogCoordPointer(GL_FLOAT, -1, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glFogCoordPointer(stride -1)");
    glTexCoordPointer(5, GL_FLOAT, 0, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glTexCoordPointer(size 5)");
    glTexCoordPointer(2, GL_BYTE, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glTexCoordPointer(GL_BYTE)");
    glEdgeFlagPointer(-1, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glEdgeFlagPointer(stride -1)");
    glInterleavedArrays(0x1234, 0, tri);
    EXPECT_ERR(GL_INVALID_ENUM, "glInterleavedArrays(bad format)");
    glInterleavedArrays(GL_V3F, -1, tri);
    EXPECT_ERR(GL_INVALID_VALUE, "glInterleavedArrays(stride -1)");
    glEnableClientState(GL_LIGHTING);
    EXPECT_ERR(GL_INVALID_ENUM, "glEnableClientState(GL_LIGHTING)");
    glDisableClientState(0x1234);
    EXPECT_ERR(GL_INVALID_ENUM, "glDisableClientState(bad)");
    glGetPointerv(0x1234, &p);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetPointerv(bad)");
    glBegin(GL_POINTS);
    glVertexPointer(3, GL_FLOAT, 0, tri);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glVertexPointer inside begin/end");
    glBegin(GL_POINTS);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glEnableClientState inside begin/end");
    CHECK(!glIsEnabled(GL_VERTEX_ARRAY), "and it did nothing");
    glBegin(GL_POINTS);
    glInterleavedArrays(GL_V3F, 0, tri);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glInterleavedArrays inside begin/end");
    glBegin(GL_POINTS);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetPointerv inside begin/end");
    glBegin(GL_POINTS);
    glClientActiveTexture(GL_TEXTURE1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glClientActiveTexture inside begin/end");
    glBegin(GL_POINTS);
    glArrayElement(0);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "glArrayElement inside begin/end is legal");

    glGetIntegerv(GL_MAX_ELEMENTS_VERTICES, &v);
    CHECK(v == 3000, "GL_MAX_ELEMENTS_VERTICES");
    glGetIntegerv(GL_MAX_ELEMENTS_INDICES, &v);
    CHECK(v == 3000, "GL_MAX_ELEMENTS_INDICES");
    CHECK(!glIsEnabled(GL_VERTEX_ARRAY), "vertex array initially disabled");

    /* Set state and read it back. */
    glColorPointer(3, GL_UNSIGNED_SHORT, 10, tri);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
    CHECK(v == 3, "GL_COLOR_ARRAY_SIZE");
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &v);
    CHECK(v == GL_UNSIGNED_SHORT, "GL_COLOR_ARRAY_TYPE");
    glGetIntegerv(GL_COLOR_ARRAY_STRIDE, &v);
    CHECK(v == 10, "GL_COLOR_ARRAY_STRIDE");
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    CHECK(p == (void *)tri, "GL_COLOR_ARRAY_POINTER");
    glEnableClientState(GL_COLOR_ARRAY);
    CHECK(glIsEnabled(GL_COLOR_ARRAY), "glIsEnabled(GL_COLOR_ARRAY)");
    glDisableClientState(GL_COLOR_ARRAY);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY), "colour array disabled again");

    /* Texture coordinate arrays are per client active unit. */
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(3, GL_SHORT, 0, tri + 3);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    CHECK(!glIsEnabled(GL_TEXTURE_COORD_ARRAY), "unit 0's texcoord array is not unit 1's");
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &v);
    CHECK(v == 4, "unit 0's texcoord size is still 4");
    glClientActiveTexture(GL_TEXTURE1);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &v);
    CHECK(v == 3, "unit 1's texcoord size 3");
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    CHECK(p == (void *)(tri + 3), "unit 1's texcoord pointer");
    CHECK(glIsEnabled(GL_TEXTURE_COORD_ARRAY), "unit 1's texcoord array enabled");
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);

    /* glInterleavedArrays: enables, pointers and strides of table 2.5. */
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glInterleavedArrays(GL_T2F_C4UB_V3F, 0, tri);
    CHECK(!glIsEnabled(GL_EDGE_FLAG_ARRAY), "glInterleavedArrays disables the edge flag array");
    CHECK(glIsEnabled(GL_TEXTURE_COORD_ARRAY) && glIsEnabled(GL_COLOR_ARRAY) &&
              glIsEnabled(GL_VERTEX_ARRAY) && !glIsEnabled(GL_NORMAL_ARRAY),
          "T2F_C4UB_V3F enables");
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
    CHECK(v == 24, "T2F_C4UB_V3F stride 24");
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (void *)((const char *)tri + 12), "T2F_C4UB_V3F vertex offset 12");
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    CHECK(p == (void *)((const char *)tri + 8), "T2F_C4UB_V3F colour offset 8");
    glGetIntegerv(GL_COLOR_ARRAY_TYPE, &v);
    CHECK(v == GL_UNSIGNED_BYTE, "T2F_C4UB_V3F colour type");
    glInterleavedArrays(GL_C4F_N3F_V3F, 64, tri);
    glGetIntegerv(GL_NORMAL_ARRAY_STRIDE, &v);
    CHECK(v == 64 && glIsEnabled(GL_NORMAL_ARRAY) && !glIsEnabled(GL_TEXTURE_COORD_ARRAY),
          "C4F_N3F_V3F with stride 64");
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    CHECK(p == (void *)((const char *)tri + 16), "C4F_N3F_V3F normal offset 16");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    EXPECT_ERR(GL_NO_ERROR, "pointers: no stray error");
}

static void draws(void)
{
    static const GLushort idx[3] = {0, 1, 2};
    static const GLfloat col[12] = {0.25f, 0.5f, 0.75f, 1, 0, 0, 0, 1, 1, 1, 1, 1};
    GLfloat c[4];
    const GLint firsts[2] = {0, 0};
    const GLsizei counts[2] = {3, -1};
    const GLvoid *lists[2] = {idx, idx};
    glDrawArrays(0x20, 0, 3);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawArrays(bad mode)");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawArrays(count -1)");
    if (!on_mesa) {
        glDrawArrays(GL_TRIANGLES, -1, 3);
        EXPECT_ERR(GL_INVALID_VALUE, "glDrawArrays(first -1)");
        glArrayElement(-1);
        EXPECT_ERR(GL_INVALID_VALUE, "glArrayElement(-1)");
    }
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawElements(GL_FLOAT)");
    glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_SHORT, idx);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawElements(count -1)");
    glDrawElements(0x20, 3, GL_UNSIGNED_SHORT, idx);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawElements(bad mode)");
    glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_SHORT, idx);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawRangeElements(end < start)");
    glDrawRangeElements(GL_TRIANGLES, 0, 2, -1, GL_UNSIGNED_SHORT, idx);
    EXPECT_ERR(GL_INVALID_VALUE, "glDrawRangeElements(count -1)");
    glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_BYTE, idx);
    EXPECT_ERR(GL_INVALID_ENUM, "glDrawRangeElements(GL_BYTE)");
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "glMultiDrawArrays(primcount -1)");
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMultiDrawArrays(a count -1)");
    glMultiDrawArrays(0x20, firsts, counts, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glMultiDrawArrays(bad mode)");
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, lists, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "glMultiDrawElements(primcount -1)");
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, lists, 2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMultiDrawElements(a count -1)");
    glMultiDrawElements(GL_TRIANGLES, counts, GL_DOUBLE, lists, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glMultiDrawElements(GL_DOUBLE)");
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawArrays inside begin/end");
    glBegin(GL_TRIANGLES);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawElements inside begin/end");
    glBegin(GL_TRIANGLES);
    glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_SHORT, idx);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDrawRangeElements inside begin/end");
    glBegin(GL_TRIANGLES);
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glMultiDrawArrays inside begin/end");
    glBegin(GL_TRIANGLES);
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, lists, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glMultiDrawElements inside begin/end");

    /* Draw a red-cornered triangle: current colour is unchanged after the
     * draw (Mesa), and glArrayElement makes the element current. */
    glVertexPointer(3, GL_FLOAT, 0, tri);
    glColorPointer(4, GL_FLOAT, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 0.0f && c[1] == 1.0f, "glDrawArrays leaves the current colour");
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx);
    EXPECT_ERR(GL_NO_ERROR, "glDrawElements draws");
    glBegin(GL_TRIANGLES);
    glArrayElement(1);
    glArrayElement(2);
    glArrayElement(0);
    glEnd();
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 0.25f && c[1] == 0.5f && c[2] == 0.75f, "glArrayElement sets the current colour");
    glArrayElement(1);
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f, "glArrayElement outside begin/end sets it too");
    EXPECT_ERR(GL_NO_ERROR, "glArrayElement: no error");
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

static void buffers(void)
{
    GLuint b[3] = {0, 0, 0};
    GLint v = -1;
    void *p;
    GLubyte bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8}, back[8];
    glGenBuffers(-1, b);
    EXPECT_ERR(GL_INVALID_VALUE, "glGenBuffers(-1)");
    glGenBuffers(3, b);
    CHECK(b[0] && b[1] && b[2] && b[0] != b[1] && b[1] != b[2], "three buffer names");
    CHECK(!glIsBuffer(b[0]), "a generated name is no buffer before binding");
    CHECK(!glIsBuffer(0), "0 is no buffer");
    glBindBuffer(GL_TEXTURE_2D, b[0]);
    EXPECT_ERR(GL_INVALID_ENUM, "glBindBuffer(bad target)");
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glBindBuffer inside begin/end");
    glBufferData(GL_ARRAY_BUFFER, 8, bytes, GL_STATIC_DRAW);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBufferData with buffer 0 bound");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetBufferParameteriv with buffer 0 bound");
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    EXPECT_ERR(GL_INVALID_OPERATION, "glMapBuffer with buffer 0 bound");
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    CHECK(glIsBuffer(b[0]), "bound: a buffer");
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
    CHECK(v == (GLint)b[0], "GL_ARRAY_BUFFER_BINDING");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    CHECK(v == 0, "initial GL_BUFFER_SIZE 0");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
    CHECK(v == GL_STATIC_DRAW, "initial GL_BUFFER_USAGE");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    CHECK(v == GL_READ_WRITE, "initial GL_BUFFER_ACCESS");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, 0x1234, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetBufferParameteriv(bad pname)");
    glGetBufferParameteriv(0x1234, GL_BUFFER_SIZE, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetBufferParameteriv(bad target)");
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW);
    EXPECT_ERR(GL_INVALID_VALUE, "glBufferData(size -1)");
    glBufferData(GL_ARRAY_BUFFER, 8, bytes, 0x1234);
    EXPECT_ERR(GL_INVALID_ENUM, "glBufferData(bad usage)");
    glBufferData(0x1234, 8, bytes, GL_STATIC_DRAW);
    EXPECT_ERR(GL_INVALID_ENUM, "glBufferData(bad target)");
    {
        static const GLenum usages[9] = {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY,
                                         GL_STATIC_DRAW, GL_STATIC_READ, GL_STATIC_COPY,
                                         GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY};
        int all = 1;
        for (int i = 0; i < 9; i++) {
            glBufferData(GL_ARRAY_BUFFER, 8, bytes, usages[i]);
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
            all &= v == (GLint)usages[i];
        }
        CHECK(all, "all nine usages");
    }
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    CHECK(v == 8, "GL_BUFFER_SIZE 8");
    glBufferSubData(GL_ARRAY_BUFFER, 6, 4, bytes);
    EXPECT_ERR(GL_INVALID_VALUE, "glBufferSubData past the end");
    glBufferSubData(GL_ARRAY_BUFFER, -1, 4, bytes);
    EXPECT_ERR(GL_INVALID_VALUE, "glBufferSubData(offset -1)");
    glBufferSubData(GL_ARRAY_BUFFER, 0, -1, bytes);
    EXPECT_ERR(GL_INVALID_VALUE, "glBufferSubData(size -1)");
    glBufferSubData(GL_ARRAY_BUFFER, 2, 2, bytes + 6);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, back);
    CHECK(back[1] == 2 && back[2] == 7 && back[3] == 8 && back[4] == 5, "glBufferSubData + glGetBufferSubData");
    glGetBufferSubData(GL_ARRAY_BUFFER, 6, 4, back);
    EXPECT_ERR(GL_INVALID_VALUE, "glGetBufferSubData past the end");
    glGetBufferSubData(GL_ARRAY_BUFFER, -1, 4, back);
    EXPECT_ERR(GL_INVALID_VALUE, "glGetBufferSubData(offset -1)");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    CHECK(p == NULL, "unmapped: GL_BUFFER_MAP_POINTER is NULL");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &p);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetBufferPointerv(bad pname)");
    glMapBuffer(GL_ARRAY_BUFFER, 0x1234);
    EXPECT_ERR(GL_INVALID_ENUM, "glMapBuffer(bad access)");
    CHECK(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_FALSE, "glUnmapBuffer of an unmapped buffer is FALSE");
    EXPECT_ERR(GL_INVALID_OPERATION, "glUnmapBuffer of an unmapped buffer");

    /* Mapping. */
    GLubyte *m = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    CHECK(m != NULL && m[0] == 1 && m[2] == 7, "glMapBuffer(READ_WRITE) shows the data");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    CHECK(v == GL_TRUE, "GL_BUFFER_MAPPED");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    CHECK(v == GL_READ_WRITE, "GL_BUFFER_ACCESS READ_WRITE");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    CHECK(p == m, "GL_BUFFER_MAP_POINTER");
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) == NULL, "mapping twice is NULL");
    EXPECT_ERR(GL_INVALID_OPERATION, "mapping twice");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 1, bytes);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBufferSubData while mapped");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, back);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetBufferSubData while mapped");
    if (!on_mesa) {
        glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_POINTS, 0, 1);
        EXPECT_ERR(GL_INVALID_OPERATION, "glDrawArrays from a mapped buffer");
        glDisableClientState(GL_VERTEX_ARRAY);
    }
    m[0] = 42;
    CHECK(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE, "glUnmapBuffer is TRUE");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, back);
    CHECK(back[0] == 42, "a write through a READ_WRITE mapping lands");
    if (!on_mesa) {
        m = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
        m[0] = 99;
        glUnmapBuffer(GL_ARRAY_BUFFER);
        glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, back);
        CHECK(back[0] == 42, "a write through a READ_ONLY mapping is discarded");
    }
    glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STREAM_DRAW);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    CHECK(v == GL_FALSE, "glBufferData unmaps");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    CHECK(v == GL_READ_WRITE, "glBufferData resets the access");
    glBegin(GL_POINTS);
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glMapBuffer inside begin/end");

    /* Arrays record the binding at glXPointer time; deleting unbinds. */
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glNormalPointer(GL_FLOAT, 0, tri);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    CHECK(v == (GLint)b[0], "GL_VERTEX_ARRAY_BUFFER_BINDING");
    glGetIntegerv(GL_NORMAL_ARRAY_BUFFER_BINDING, &v);
    CHECK(v == 0, "GL_NORMAL_ARRAY_BUFFER_BINDING 0");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[0]);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
    CHECK(v == (GLint)b[0], "GL_ELEMENT_ARRAY_BUFFER_BINDING");
    glDeleteBuffers(-1, b);
    EXPECT_ERR(GL_INVALID_VALUE, "glDeleteBuffers(-1)");
    glBegin(GL_POINTS);
    glDeleteBuffers(1, b);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDeleteBuffers inside begin/end");
    glDeleteBuffers(1, b);
    CHECK(!glIsBuffer(b[0]), "deleted");
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    CHECK(v == 0, "deleting resets the vertex array's binding");
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v);
    CHECK(v == 0, "deleting resets the element array binding");
    glBegin(GL_POINTS);
    glGenBuffers(1, b);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGenBuffers inside begin/end");
    glBegin(GL_POINTS);
    glIsBuffer(b[1]);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glIsBuffer inside begin/end");
    EXPECT_ERR(GL_NO_ERROR, "buffers: no stray error");
}

static void secondary(void)
{
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    CHECK(c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 1, "initial secondary colour (0, 0, 0, 1)");
    glSecondaryColor3ub(255, 0, 51);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    CHECK(c[0] == 1.0f && c[1] == 0.0f && c[2] == 0.2f && c[3] == 1.0f, "glSecondaryColor3ub");
    glSecondaryColor3b(-128, 127, 0);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    CHECK(c[0] == -1.0f && c[1] == 1.0f, "glSecondaryColor3b maps to [-1, 1]");
    glBegin(GL_POINTS);
    glSecondaryColor3f(0.5f, 0.25f, 0.125f);
    glEnd();
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, c);
    CHECK(c[0] == 0.5f && c[1] == 0.25f && c[2] == 0.125f, "glSecondaryColor3f inside begin/end");
    CHECK(!glIsEnabled(GL_COLOR_SUM), "GL_COLOR_SUM initially off");
    glEnable(GL_COLOR_SUM);
    CHECK(glIsEnabled(GL_COLOR_SUM), "GL_COLOR_SUM enabled");
    glDisable(GL_COLOR_SUM);
    EXPECT_ERR(GL_NO_ERROR, "secondary: no stray error");
}

static void sharing(OSMesaContext first, unsigned char *buf)
{
    GLuint b = 0;
    GLint v = -1;
    unsigned char *buf2 = calloc(16 * 16, 4);
    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, first);
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, 12, tri, GL_STATIC_DRAW);
    CHECK(second && OSMesaMakeCurrent(second, buf2, GL_UNSIGNED_BYTE, 16, 16), "second context");
    CHECK(glIsBuffer(b), "a buffer of the share list is a buffer here");
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    CHECK(v == 12, "with its data");
    OSMesaMakeCurrent(first, buf, GL_UNSIGNED_BYTE, 64, 64);
    OSMesaDestroyContext(second);
    free(buf2);
}

int main(int argc, char **argv)
{
    unsigned char *buf = calloc(64 * 64, 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    if (!c || !buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("FAIL creating a context\n");
        return 2;
    }
    pointers();
    draws();
    buffers();
    secondary();
    sharing(c, buf);
    OSMesaDestroyContext(c);
    free(buf);
    return check_summary();
}
