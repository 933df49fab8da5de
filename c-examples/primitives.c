/* primitives.c - all ten glBegin modes in a 4x4 grid of 80x80 cells, 320x320.
 *
 * Written for the softgl project.  What it exercises: GL_POINTS, GL_LINES,
 * GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
 * GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP and GL_POLYGON, plus glRect*, each
 * with smooth and (in another cell) flat shading, so that the provoking
 * vertex of every mode is visible: flat shading takes the colour of the
 * LAST vertex of each line/triangle/quad, but of the FIRST vertex of a
 * GL_POLYGON.  Points and lines are 1 pixel wide.  Every cell has its own
 * glPushMatrix/glTranslatef; inside a cell, coordinates are pixels from the
 * cell's bottom-left corner.
 *
 * Grid (row 0 at the top):
 *   row 0: POINTS          LINES (smooth)      LINE_STRIP (flat)   LINE_LOOP (smooth)
 *   row 1: TRIANGLES(flat) TRIANGLE_STRIP(sm)  TRIANGLE_FAN (flat) QUADS (smooth)
 *   row 2: QUAD_STRIP(flat) POLYGON (smooth)   POLYGON (flat)      glRect*
 *   row 3: LINES (flat, all octants) POINTS (sub-pixel) TRIANGLE_STRIP (flat) QUAD_STRIP (smooth)
 *
 * Usage: primitives OUTPUT.pam */
#include "common.h"
#include <math.h>

#define CELL 80

/* A fixed palette so every vertex gets a distinct, recognisable colour. */
static void pal(int i)
{
    static const GLubyte p[8][3] = {
        {255, 64, 64}, {64, 255, 64}, {64, 64, 255}, {255, 255, 64},
        {64, 255, 255}, {255, 64, 255}, {255, 160, 32}, {200, 200, 200},
    };
    glColor3ubv(p[i & 7]);
}

/* Moves the origin to the bottom-left corner of cell (col, row), row 0 top. */
static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef((GLfloat)(col * CELL), (GLfloat)((3 - row) * CELL), 0.0f);
}

/* A deterministic convex n-gon around (cx, cy), radius r, first angle a0. */
static void ngon_vertex(int i, int n, float cx, float cy, float r, float a0)
{
    float a = a0 + 6.2831853f * (float)i / (float)n;
    glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 320);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 320.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(1.0f);

    /* --- row 0 --- */
    /* POINTS at pixel centres in a lattice, one colour each. */
    cell(0, 0);
    glBegin(GL_POINTS);
    for (int j = 0; j < 12; j++)
        for (int i = 0; i < 12; i++) {
            pal(i + j);
            glVertex2f(6.5f + 6.0f * (float)i, 6.5f + 6.0f * (float)j);
        }
    glEnd();

    /* LINES, smooth: a sheaf of separate segments with two colours each. */
    cell(1, 0);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    for (int i = 0; i < 10; i++) {
        pal(i);
        glVertex2f(4.3f + 7.1f * (float)i, 5.2f);
        pal(i + 3);
        glVertex2f(75.0f - 3.3f * (float)i, 74.6f);
    }
    glEnd();

    /* LINE_STRIP, flat: a zig-zag, each segment in its second vertex's colour. */
    cell(2, 0);
    glShadeModel(GL_FLAT);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 12; i++) {
        pal(i);
        glVertex2f(5.0f + 6.3f * (float)i, (i & 1) ? 70.2f : 9.7f + 2.0f * (float)i);
    }
    glEnd();

    /* LINE_LOOP, smooth: a heptagon outline plus a small inner star loop. */
    cell(3, 0);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 7; i++) {
        pal(i);
        ngon_vertex(i, 7, 40.0f, 40.0f, 34.0f, 0.3f);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 5; i++) {
        pal(i + 4);
        ngon_vertex((2 * i) % 5, 5, 40.2f, 39.7f, 18.0f, 1.1f);
    }
    glEnd();

    /* --- row 1 --- */
    /* TRIANGLES, flat: four triangles, each in its third vertex's colour. */
    cell(0, 1);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 4; t++) {
        float x = 4.0f + 38.0f * (float)(t & 1), y = 4.0f + 38.0f * (float)(t >> 1);
        pal(t);
        glVertex2f(x, y);
        pal(t + 1);
        glVertex2f(x + 33.5f, y + 5.25f);
        pal(t + 2);
        glVertex2f(x + 10.75f, y + 34.0f);
    }
    glEnd();

    /* TRIANGLE_STRIP, smooth: a wavy ribbon. */
    cell(1, 1);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 10; i++) {
        float x = 4.0f + 8.0f * (float)i;
        float w = 8.0f * sinf(0.7f * (float)i);
        pal(i);
        glVertex2f(x, 20.0f + w);
        pal(i + 4);
        glVertex2f(x + 3.0f, 60.0f + w);
    }
    glEnd();

    /* TRIANGLE_FAN, flat: a circle of 12 wedges; each wedge takes the
     * colour of its last (outer) vertex. */
    cell(2, 1);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(40.0f, 40.0f);
    for (int i = 0; i <= 12; i++) {
        pal(i);
        ngon_vertex(i % 12, 12, 40.0f, 40.0f, 36.0f, 0.1f);
    }
    glEnd();

    /* QUADS, smooth: three separate quads, one of them a rotated square. */
    cell(3, 1);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    pal(0); glVertex2f(4.0f, 4.0f);
    pal(1); glVertex2f(36.0f, 4.0f);
    pal(2); glVertex2f(36.0f, 36.0f);
    pal(3); glVertex2f(4.0f, 36.0f);

    pal(4); glVertex2f(44.5f, 6.5f);
    pal(5); glVertex2f(76.5f, 10.5f);
    pal(6); glVertex2f(70.5f, 34.5f);
    pal(7); glVertex2f(46.5f, 30.5f);

    pal(2); glVertex2f(40.0f, 42.0f);
    pal(3); glVertex2f(74.0f, 58.0f);
    pal(4); glVertex2f(40.0f, 76.0f);
    pal(5); glVertex2f(6.0f, 58.0f);
    glEnd();

    /* --- row 2 --- */
    /* QUAD_STRIP, flat: a bent band of 5 quads, each in the colour of its
     * 4th vertex (vertex 2i+2, 1-based, of quad i). */
    cell(0, 2);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 6; i++) {
        float a = 0.3f * (float)i;
        pal(i);
        glVertex2f(10.0f + 60.0f * sinf(a), 10.0f + 60.0f * (1.0f - cosf(a)));
        pal(i + 5);
        glVertex2f(10.0f + 38.0f * sinf(a), 24.0f + 38.0f * (1.0f - cosf(a)));
    }
    glEnd();

    /* POLYGON, smooth: a convex octagon with a colour per corner. */
    cell(1, 2);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 8; i++) {
        pal(i);
        ngon_vertex(i, 8, 40.3f, 39.6f, 35.0f, 0.2f);
    }
    glEnd();

    /* POLYGON, flat: a pentagon; GL takes the colour of its FIRST vertex. */
    cell(2, 2);
    glShadeModel(GL_FLAT);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 5; i++) {
        pal(i + 1);
        ngon_vertex(i, 5, 40.0f, 38.0f, 34.0f, 1.5707963f);
    }
    glEnd();

    /* glRect in all its flavours (each is a GL_POLYGON). */
    cell(3, 2);
    glColor3f(0.8f, 0.3f, 0.1f);
    glRecti(4, 4, 36, 36);
    glColor3f(0.1f, 0.8f, 0.3f);
    glRectf(44.25f, 4.75f, 76.5f, 36.25f);
    glColor3f(0.3f, 0.1f, 0.8f);
    glRectd(76.0, 76.0, 44.0, 44.0); /* corners swapped: still filled */
    glColor3f(0.8f, 0.8f, 0.2f);
    glRects(4, 44, 36, 76);
    {
        static const GLfloat v1[2] = {12.5f, 52.5f}, v2[2] = {28.5f, 68.5f};
        glColor3f(0.1f, 0.1f, 0.1f);
        glRectfv(v1, v2);
    }

    /* --- row 3 --- */
    /* LINES, flat: a star of 16 segments from the centre, all octants. */
    cell(0, 3);
    glShadeModel(GL_FLAT);
    glBegin(GL_LINES);
    for (int i = 0; i < 16; i++) {
        float a = 0.05f + 6.2831853f * (float)i / 16.0f;
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(40.0f, 40.0f);
        pal(i);
        glVertex2f(40.0f + 36.0f * cosf(a), 40.0f + 36.0f * sinf(a));
    }
    glEnd();

    /* POINTS at sub-pixel positions (quarter offsets) and via glVertex2i /
     * glVertex3d / glVertex4f (w = 2: the point lands at x/w, y/w). */
    cell(1, 3);
    glBegin(GL_POINTS);
    for (int j = 0; j < 9; j++)
        for (int i = 0; i < 9; i++) {
            pal(i * 3 + j);
            glVertex2f(5.25f + 8.0f * (float)i + 0.125f * (float)j, 5.75f + 8.0f * (float)j);
        }
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2i(78, 78);
    glVertex3d(2.5, 78.5, 0.0);
    glVertex4f(156.0f, 3.0f, 0.0f, 2.0f);
    glEnd();

    /* TRIANGLE_STRIP, flat: a zig-zag strip, each triangle in the colour of
     * its last vertex. */
    cell(2, 3);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 9; i++) {
        pal(i);
        glVertex2f(4.0f + 9.0f * (float)i, (i & 1) ? 70.0f : 10.0f);
    }
    glEnd();

    /* QUAD_STRIP, smooth: a fan-shaped band. */
    cell(3, 3);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 7; i++) {
        float a = 0.26f * (float)i;
        pal(i);
        glVertex2f(40.0f + 12.0f * cosf(a), 4.0f + 12.0f * sinf(a));
        pal(i + 2);
        glVertex2f(40.0f + 36.0f * cosf(a) - 30.0f * (float)i / 6.0f, 4.0f + 70.0f * sinf(a) / 1.6f);
    }
    glEnd();

    return example_end(&ex);
}
