/* smooth_triangles.c - overlapping Gouraud-shaded triangles, 256x256.
 *
 * Written for the softgl project.  What it exercises: per-vertex colour
 * interpolation (glShadeModel(GL_SMOOTH)), painter's-order overwriting
 * without a depth buffer, both windings, vertices at arbitrary sub-pixel
 * positions, a long thin sliver, and colours given through several glColor*
 * entry points (float, double, unsigned byte, vectors, with and without
 * alpha - the alpha channel is written to the buffer too).
 *
 * Usage: smooth_triangles OUTPUT.pam */
#include "common.h"

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);

    /* Object coordinates = window pixels: x right, y up, origin bottom left. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* 1: the classic RGB triangle, counter-clockwise, large. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(20.3f, 30.7f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(200.6f, 45.2f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(90.1f, 210.9f);
    glEnd();

    /* 2: clockwise, overlaps the first; colours via unsigned bytes incl. alpha. */
    glBegin(GL_TRIANGLES);
    glColor4ub(255, 255, 0, 200);
    glVertex2f(240.2f, 230.4f);
    glColor4ub(0, 255, 255, 128);
    glVertex2f(150.8f, 20.1f);
    glColor4ub(255, 0, 255, 64);
    glVertex2f(60.45f, 140.55f);
    glEnd();

    /* 3 and 4: two triangles in one glBegin, double-precision colours,
     * vectors for the vertices. */
    {
        static const GLfloat a[3] = {10.0f, 250.0f, 0.0f};
        static const GLfloat b[3] = {120.25f, 170.75f, 0.0f};
        static const GLfloat c[3] = {5.5f, 120.5f, 0.0f};
        static const GLdouble d[2] = {180.0, 250.0};
        static const GLdouble e[2] = {250.0, 150.0};
        static const GLdouble f[2] = {130.0, 120.0};
        glBegin(GL_TRIANGLES);
        glColor3d(0.9, 0.5, 0.1);
        glVertex3fv(a);
        glColor3d(0.1, 0.9, 0.5);
        glVertex3fv(b);
        glColor3d(0.5, 0.1, 0.9);
        glVertex3fv(c);

        glColor4d(1.0, 1.0, 1.0, 1.0);
        glVertex2dv(d);
        glColor4d(0.0, 0.0, 0.0, 0.5);
        glVertex2dv(e);
        glColor4d(0.3, 0.6, 0.9, 0.25);
        glVertex2dv(f);
        glEnd();
    }

    /* 5: a long thin sliver across the image (a few pixels wide at most). */
    {
        static const GLfloat red[3] = {1.0f, 0.2f, 0.2f};
        static const GLfloat blue[3] = {0.2f, 0.2f, 1.0f};
        glBegin(GL_TRIANGLES);
        glColor3fv(red);
        glVertex2f(3.2f, 8.9f);
        glColor3fv(blue);
        glVertex2f(252.7f, 100.3f);
        glColor3fv(red);
        glVertex2f(250.1f, 104.8f);
        glEnd();
    }

    /* 6: a small triangle drawn through a modelview transform (rotated and
     * scaled about its own centre), integer vertices. */
    glPushMatrix();
    glTranslatef(180.0f, 190.0f, 0.0f);
    glRotatef(23.0f, 0.0f, 0.0f, 1.0f);
    glScalef(1.7f, 1.2f, 1.0f);
    glBegin(GL_TRIANGLES);
    glColor3ub(255, 128, 0);
    glVertex2i(-20, -15);
    glColor3ub(0, 128, 255);
    glVertex2i(25, -10);
    glColor3ub(128, 255, 128);
    glVertex2i(0, 22);
    glEnd();
    glPopMatrix();

    return example_end(&ex);
}
