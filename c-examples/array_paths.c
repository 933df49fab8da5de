/* array_paths.c - one model through every vertex array draw path, 360x240.
 *
 * Written for the softgl project.  A lit, textured, per-vertex coloured
 * torus (24 x 12, colour material tracking AMBIENT_AND_DIFFUSE, a checker
 * texture under GL_MODULATE) is drawn six times, in a 3 x 2 grid of
 * 120 x 120 viewports:
 *
 *   top:    glArrayElement inside glBegin/glEnd (one strip per ring),
 *           glDrawArrays (one strip per ring, from strip-ordered arrays),
 *           glDrawElements (GL_TRIANGLES, GL_UNSIGNED_SHORT indices)
 *   bottom: glDrawRangeElements (strips, GL_UNSIGNED_INT indices),
 *           glMultiDrawArrays (all strips at once),
 *           glMultiDrawElements (all strips, GL_UNSIGNED_BYTE indices into
 *           a quarter of the torus at a time, rebased with glVertexPointer
 *           offsets, with GL_DOUBLE positions and GL_SHORT texcoords).
 *
 * The arrays use several layouts: interleaved structs with a stride,
 * tightly packed arrays, unsigned-byte colours, float and double
 * positions.  All six tori should look alike (each viewport also turns
 * the torus a little, so that a wrong vertex shows).
 *
 * Usage: array_paths OUTPUT.pam */
#include "common.h"
#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define SL 24 /* around the ring */
#define ST 12 /* around the tube */
#define NV ((SL + 1) * (ST + 1))

typedef struct {
    GLfloat pos[3];
    GLfloat normal[3];
    GLubyte color[4];
    GLfloat tex[2];
} Vert;

static Vert grid[NV];                       /* (i, j) at i * (ST + 1) + j */
static Vert strips[SL][2 * (ST + 1)];        /* strip-ordered copy */
static GLdouble grid_pos_d[NV][3];
static GLshort grid_tex_s[NV][2];
static GLushort tri_idx[SL * ST * 6];
static GLuint strip_idx[SL][2 * (ST + 1)];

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
            for (int k = 0; k < 3; k++)
                grid_pos_d[i * (ST + 1) + j][k] = p->pos[k];
            grid_tex_s[i * (ST + 1) + j][0] = (GLshort)(4 * i / 6); /* coarse */
            grid_tex_s[i * (ST + 1) + j][1] = (GLshort)(j / 3);
        }
    }
    int t = 0;
    for (int i = 0; i < SL; i++) {
        for (int j = 0; j <= ST; j++) {
            for (int k = 0; k < 2; k++) {
                int g = (i + 1 - k) * (ST + 1) + j;
                strips[i][2 * j + k] = grid[g];
                strip_idx[i][2 * j + k] = (GLuint)g;
            }
        }
        for (int j = 0; j < ST; j++) {
            GLushort a = (GLushort)(i * (ST + 1) + j), b = (GLushort)(a + ST + 1);
            GLushort q[6] = {a, b, (GLushort)(b + 1), a, (GLushort)(b + 1), (GLushort)(a + 1)};
            memcpy(&tri_idx[t], q, sizeof q);
            t += 6;
        }
    }
}

static void interleaved_pointers(const Vert *base)
{
    glVertexPointer(3, GL_FLOAT, sizeof(Vert), base->pos);
    glNormalPointer(GL_FLOAT, sizeof(Vert), base->normal);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vert), base->color);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vert), base->tex);
}

static void panel(int k)
{
    glViewport(120 * (k % 3), 120 * (1 - k / 3), 120, 120);
    glLoadIdentity();
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f + 7.0f * (float)k, 0.0f, 0.0f, 1.0f);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 360, 240);
    build();

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.05, 1.05, -1.05, 1.05, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);

    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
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
            checker[y][x][0] = c;
            checker[y][x][1] = c;
            checker[y][x][2] = c;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);

    /* 1. glArrayElement. */
    panel(0);
    interleaved_pointers(grid);
    for (int i = 0; i < SL; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j < 2 * (ST + 1); j++)
            glArrayElement((GLint)strip_idx[i][j]);
        glEnd();
    }

    /* 2. glDrawArrays over the strip-ordered copy. */
    panel(1);
    interleaved_pointers(&strips[0][0]);
    for (int i = 0; i < SL; i++)
        glDrawArrays(GL_TRIANGLE_STRIP, i * 2 * (ST + 1), 2 * (ST + 1));

    /* 3. glDrawElements, triangles. */
    panel(2);
    interleaved_pointers(grid);
    glDrawElements(GL_TRIANGLES, SL * ST * 6, GL_UNSIGNED_SHORT, tri_idx);

    /* 4. glDrawRangeElements, strips. */
    panel(3);
    for (int i = 0; i < SL; i++)
        glDrawRangeElements(GL_TRIANGLE_STRIP, (GLuint)(i * (ST + 1)), (GLuint)((i + 2) * (ST + 1) - 1),
                            2 * (ST + 1), GL_UNSIGNED_INT, strip_idx[i]);

    /* 5. glMultiDrawArrays. */
    panel(4);
    interleaved_pointers(&strips[0][0]);
    GLint firsts[SL];
    GLsizei counts[SL];
    for (int i = 0; i < SL; i++) {
        firsts[i] = i * 2 * (ST + 1);
        counts[i] = 2 * (ST + 1);
    }
    glMultiDrawArrays(GL_TRIANGLE_STRIP, firsts, counts, SL);

    /* 6. glMultiDrawElements with ubyte indices, a quarter of the rings at a
     * time: the pointers start at the quarter's first vertex. Positions as
     * doubles, coarse texture coordinates as shorts. */
    panel(5);
    static GLubyte local[SL / 4][2 * (ST + 1)];
    const GLvoid *lists[SL / 4];
    GLsizei lcounts[SL / 4];
    for (int q = 0; q < 4; q++) {
        int g0 = q * (SL / 4) * (ST + 1);
        glVertexPointer(3, GL_DOUBLE, 0, grid_pos_d[g0]);
        glNormalPointer(GL_FLOAT, sizeof(Vert), grid[g0].normal);
        glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vert), grid[g0].color);
        glTexCoordPointer(2, GL_SHORT, 0, grid_tex_s[g0]);
        for (int s = 0; s < SL / 4; s++) {
            for (int j = 0; j < 2 * (ST + 1); j++)
                local[s][j] = (GLubyte)(strip_idx[q * (SL / 4) + s][j] - (GLuint)g0);
            lists[s] = local[s];
            lcounts[s] = 2 * (ST + 1);
        }
        glMultiDrawElements(GL_TRIANGLE_STRIP, lcounts, GL_UNSIGNED_BYTE, lists, SL / 4);
    }

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "array_paths: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
