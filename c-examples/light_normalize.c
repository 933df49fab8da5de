/* light_normalize.c - GL_NORMALIZE and GL_RESCALE_NORMAL, 320x240.
 *
 * Written for the softgl project.  Twelve 80x80 cells (glViewport each),
 * each one sphere (32 x 24) of the same apparent size under one white
 * directional light, diffuse plus a grey highlight.  Normals are
 * transformed by the inverse transpose of the modelview, so a scale
 * changes their length, and the lighting uses them as they come out:
 *
 *   row 1: glScalef(2, 2, 2)       - normals of length 1/2: too dark
 *   row 2: glScalef(0.5, 0.5, 0.5) - normals of length 2: too bright
 *          columns: neither | GL_NORMALIZE | GL_RESCALE_NORMAL | both
 *   row 3: glScalef(1.7, 0.6, 1) (an ellipsoid): neither | GL_NORMALIZE;
 *          unit scale, glNormal of length 3: neither | GL_NORMALIZE
 *
 * NORMALIZE and RESCALE_NORMAL both restore unit normals for a uniform
 * scale (columns 2-4 of rows 1-2 look the same); for the non-uniform scale
 * only NORMALIZE does.
 *
 * Usage: light_normalize OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

/* Sphere of radius r at the origin, poles on y, as GL_QUAD_STRIPs
 * (counter-clockwise seen from outside); normals of length nl. */
static void sphere(double r, int slices, int stacks, double nl)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int k = 0; k < 2; k++) {
                double t = PI * (j + k) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                glNormal3f((float)(nl * n[0]), (float)(nl * n[1]), (float)(nl * n[2]));
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

/* One cell: column col, row 0 on top; mode bit 1 = GL_NORMALIZE, bit 2 =
 * GL_RESCALE_NORMAL; the sphere is scaled by (sx, sy, sz) with radius r. */
static void cell(int col, int row, int mode, float sx, float sy, float sz, double r, double nl)
{
    glViewport(80 * col, 80 * (2 - row), 80, 80);
    if (mode & 1)
        glEnable(GL_NORMALIZE);
    else
        glDisable(GL_NORMALIZE);
    if (mode & 2)
        glEnable(GL_RESCALE_NORMAL);
    else
        glDisable(GL_RESCALE_NORMAL);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glScalef(sx, sy, sz);
    sphere(r, 32, 24, nl);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    static const GLfloat diff[4] = {0.3f, 0.55f, 0.8f, 1.0f};
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    for (int m = 0; m < 4; m++) {
        cell(m, 0, m, 2.0f, 2.0f, 2.0f, 0.4, 1.0);
        cell(m, 1, m, 0.5f, 0.5f, 0.5f, 1.6, 1.0);
    }
    cell(0, 2, 0, 1.7f, 0.6f, 1.0f, 0.5, 1.0);
    cell(1, 2, 1, 1.7f, 0.6f, 1.0f, 0.5, 1.0);
    cell(2, 2, 0, 1.0f, 1.0f, 1.0f, 0.8, 3.0);
    cell(3, 2, 1, 1.0f, 1.0f, 1.0f, 0.8, 3.0);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_normalize: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
