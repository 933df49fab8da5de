/* array_vbo.c - vertex arrays sourced from buffer objects, 360x240.
 *
 * Written for the softgl project.  The lit, textured, coloured torus of
 * array_paths.c, its data in buffer objects (GL 1.5 §2.9), six viewports:
 *
 *   top:    glDrawElements, vertices and GL_UNSIGNED_SHORT indices both in
 *           buffers (GL_STATIC_DRAW);
 *           glDrawArrays from a buffer created with NULL data and filled
 *           through glMapBuffer(GL_WRITE_ONLY);
 *           glDrawRangeElements after glBufferSubData rewrote the colours
 *           of every other ring (GL_DYNAMIC_DRAW), indices at an offset;
 *   bottom: positions, normals and texcoords from the buffer but colours
 *           from client memory (the colour array bound with buffer 0),
 *           glMultiDrawElements with offsets into the element buffer;
 *           glMultiDrawArrays from the mapped-then-unmapped buffer;
 *           glMapBuffer(GL_READ_WRITE) scaling the positions in place
 *           (a smaller, fatter torus), glGetBufferSubData read back.
 *
 * The program also checks buffer state with glGetBufferParameteriv and
 * the array bindings with glGetIntegerv, and exits non-zero on a mismatch.
 *
 * Usage: array_vbo OUTPUT.pam */
#include "common.h"
#include <math.h>
#include <stddef.h>
#include <string.h>

#define PI 3.14159265358979323846
#define SL 24
#define ST 12
#define NV ((SL + 1) * (ST + 1))
#define SV (2 * (ST + 1)) /* vertices per strip */

typedef struct {
    GLfloat pos[3];
    GLfloat normal[3];
    GLubyte color[4];
    GLfloat tex[2];
} Vert;

static Vert grid[NV];
static Vert strips[SL][SV];
static GLushort tri_idx[SL * ST * 6];
static GLushort strip_idx[SL][SV];
static GLubyte other_colors[NV][4];

static void build(void)
{
    for (int i = 0; i <= SL; i++) {
        double u = 2.0 * PI * i / SL;
        for (int j = 0; j <= ST; j++) {
            double v = 2.0 * PI * j / ST;
            Vert *p = &grid[i * (ST + 1) + j];
            double R = 0.62, r = 0.28;
            double n[3] = {cos(v) * cos(u), cos(v) * sin(u), sin(v)};
            p->pos[0] = (GLfloat)((R + r * cos(v)) * cos(u));
            p->pos[1] = (GLfloat)((R + r * cos(v)) * sin(u));
            p->pos[2] = (GLfloat)(r * sin(v));
            for (int k = 0; k < 3; k++)
                p->normal[k] = (GLfloat)n[k];
            p->color[0] = (GLubyte)(128 + 127 * cos(u));
            p->color[1] = (GLubyte)(128 + 127 * sin(u + 1.0));
            p->color[2] = (GLubyte)(200 - 150 * (j % 2));
            p->color[3] = 255;
            p->tex[0] = (GLfloat)(4.0 * i / SL);
            p->tex[1] = (GLfloat)(2.0 * j / ST);
            GLubyte *o = other_colors[i * (ST + 1) + j];
            o[0] = (GLubyte)(255 - 200 * (i % 2));
            o[1] = (GLubyte)(90 + 160 * (j % 3 == 0));
            o[2] = 60;
            o[3] = 255;
        }
    }
    int t = 0;
    for (int i = 0; i < SL; i++) {
        for (int j = 0; j <= ST; j++)
            for (int k = 0; k < 2; k++) {
                int g = (i + 1 - k) * (ST + 1) + j;
                strips[i][2 * j + k] = grid[g];
                strip_idx[i][2 * j + k] = (GLushort)g;
            }
        for (int j = 0; j < ST; j++) {
            GLushort a = (GLushort)(i * (ST + 1) + j), b = (GLushort)(a + ST + 1);
            GLushort q[6] = {a, b, (GLushort)(b + 1), a, (GLushort)(b + 1), (GLushort)(a + 1)};
            memcpy(&tri_idx[t], q, sizeof q);
            t += 6;
        }
    }
}

#define OFF(field) ((const GLvoid *)offsetof(Vert, field))

/* Array pointers as offsets into the buffer bound to GL_ARRAY_BUFFER. */
static void buffer_pointers(void)
{
    glVertexPointer(3, GL_FLOAT, sizeof(Vert), OFF(pos));
    glNormalPointer(GL_FLOAT, sizeof(Vert), OFF(normal));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vert), OFF(color));
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vert), OFF(tex));
}

static void panel(int k)
{
    glViewport(120 * (k % 3), 120 * (1 - k / 3), 120, 120);
    glLoadIdentity();
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f + 7.0f * (float)k, 0.0f, 0.0f, 1.0f);
}

static int failures;
static void expect(const char *what, GLint got, GLint want)
{
    if (got != want) {
        fprintf(stderr, "array_vbo: %s = %d, expected %d\n", what, got, want);
        failures++;
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 360, 240);
    build();

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.05, 1.05, -1.05, 1.05, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);

    glClearColor(0.1f, 0.08f, 0.06f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);

    static GLubyte checker[8][8][3];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            GLubyte c = ((x ^ y) & 1) ? 255 : 150;
            checker[y][x][0] = checker[y][x][1] = checker[y][x][2] = c;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);

    GLuint buf[4];
    glGenBuffers(4, buf);
    GLuint grid_buf = buf[0], strip_buf = buf[1], elem_buf = buf[2], dyn_buf = buf[3];

    /* Grid vertices and element indices: triangles, then the strips. */
    glBindBuffer(GL_ARRAY_BUFFER, grid_buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof grid, grid, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elem_buf);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof tri_idx + sizeof strip_idx, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof tri_idx, tri_idx);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, sizeof tri_idx, sizeof strip_idx, strip_idx);
    GLint v;
    glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    expect("element GL_BUFFER_SIZE", v, (GLint)(sizeof tri_idx + sizeof strip_idx));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
    expect("GL_BUFFER_USAGE", v, GL_STATIC_DRAW);

    /* 1. glDrawElements, all from buffers. */
    panel(0);
    buffer_pointers();
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    expect("GL_VERTEX_ARRAY_BUFFER_BINDING", v, (GLint)grid_buf);
    glDrawElements(GL_TRIANGLES, SL * ST * 6, GL_UNSIGNED_SHORT, (const GLvoid *)0);

    /* 2. glDrawArrays from a buffer filled through glMapBuffer. */
    panel(1);
    glBindBuffer(GL_ARRAY_BUFFER, strip_buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof strips, NULL, GL_STREAM_DRAW);
    void *p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (!p) {
        fprintf(stderr, "array_vbo: glMapBuffer failed\n");
        return 1;
    }
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    expect("GL_BUFFER_MAPPED", v, GL_TRUE);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    expect("GL_BUFFER_ACCESS", v, GL_WRITE_ONLY);
    memcpy(p, strips, sizeof strips);
    expect("glUnmapBuffer", glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
    buffer_pointers();
    for (int i = 0; i < SL; i++)
        glDrawArrays(GL_TRIANGLE_STRIP, i * SV, SV);

    /* 3. glBufferSubData over the colours of every other ring, then
     * glDrawRangeElements with indices at an offset in the element buffer. */
    panel(2);
    glBindBuffer(GL_ARRAY_BUFFER, dyn_buf);
    glBufferData(GL_ARRAY_BUFFER, sizeof grid, grid, GL_DYNAMIC_DRAW);
    for (int i = 0; i <= SL; i += 2)
        for (int j = 0; j <= ST; j++) {
            int g = i * (ST + 1) + j;
            glBufferSubData(GL_ARRAY_BUFFER, (GLintptr)(g * sizeof(Vert) + offsetof(Vert, color)), 4,
                            other_colors[g]);
        }
    buffer_pointers();
    for (int i = 0; i < SL; i++)
        glDrawRangeElements(GL_TRIANGLE_STRIP, (GLuint)(i * (ST + 1)), (GLuint)((i + 2) * (ST + 1) - 1), SV,
                            GL_UNSIGNED_SHORT,
                            (const GLvoid *)(sizeof tri_idx + (size_t)i * SV * sizeof(GLushort)));

    /* 4. Colours from client memory, the rest from the grid buffer;
     * glMultiDrawElements with offsets into the element buffer. */
    panel(3);
    glBindBuffer(GL_ARRAY_BUFFER, grid_buf);
    buffer_pointers();
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, other_colors);
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &v);
    expect("GL_COLOR_ARRAY_BUFFER_BINDING", v, 0);
    glGetIntegerv(GL_NORMAL_ARRAY_BUFFER_BINDING, &v);
    expect("GL_NORMAL_ARRAY_BUFFER_BINDING", v, (GLint)grid_buf);
    const GLvoid *offs[SL];
    GLsizei counts[SL];
    for (int i = 0; i < SL; i++) {
        offs[i] = (const GLvoid *)(sizeof tri_idx + (size_t)i * SV * sizeof(GLushort));
        counts[i] = SV;
    }
    glMultiDrawElements(GL_TRIANGLE_STRIP, counts, GL_UNSIGNED_SHORT, offs, SL);

    /* 5. glMultiDrawArrays from the strip buffer. */
    panel(4);
    glBindBuffer(GL_ARRAY_BUFFER, strip_buf);
    buffer_pointers();
    GLint firsts[SL];
    for (int i = 0; i < SL; i++)
        firsts[i] = i * SV;
    glMultiDrawArrays(GL_TRIANGLE_STRIP, firsts, counts, SL);

    /* 6. Positions rewritten in place through a READ_WRITE mapping. */
    panel(5);
    glBindBuffer(GL_ARRAY_BUFFER, dyn_buf);
    Vert *m = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    if (!m) {
        fprintf(stderr, "array_vbo: glMapBuffer(READ_WRITE) failed\n");
        return 1;
    }
    for (int k = 0; k < NV; k++) {
        m[k].pos[0] *= 0.8f;
        m[k].pos[1] *= 0.8f;
        m[k].pos[2] *= 1.6f;
    }
    glUnmapBuffer(GL_ARRAY_BUFFER);
    Vert back;
    glGetBufferSubData(GL_ARRAY_BUFFER, 5 * sizeof(Vert), sizeof back, &back);
    expect("read-back x (x1000)", (GLint)lroundf(back.pos[0] * 1000.0f), (GLint)lroundf(grid[5].pos[0] * 0.8f * 1000.0f));
    buffer_pointers();
    glDrawElements(GL_TRIANGLES, SL * ST * 6, GL_UNSIGNED_SHORT, (const GLvoid *)0);

    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(4, buf);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
    expect("binding after glDeleteBuffers", v, 0);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "array_vbo: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc || failures;
}
