/* light_material_begin_end.c - glMaterial between glBegin and glEnd, 256x256.
 *
 * Written for the softgl project.  The top part is a curved panel (a
 * section of a horizontal cylinder, so the normal turns from down to up
 * across it and one light makes a horizontal highlight band), drawn as 10
 * GL_QUAD_STRIPs of 24 columns.  Before every vertex,
 * glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, ...) sets a new diffuse
 * colour (a hue that turns along x, brighter on the upper vertex of each
 * pair) and glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, ...) a new
 * exponent, from 2 at the left to 120 at the right: the highlight band
 * narrows from left to right and the colours vary per vertex.  The material
 * set inside glBegin/glEnd is current state afterwards: the sphere below is
 * drawn after glEnd with no glMaterial call of its own, so it takes the
 * last diffuse (yellow) and exponent (120) of the panel.  A small sphere at
 * the right is drawn after a GL_BACK-only glMaterial, which must not change
 * the front colour.
 *
 * Usage: light_material_begin_end OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846
#define COLS 24
#define ROWS 10

/* Sphere of radius r at the origin, poles on y, as GL_QUAD_STRIPs
 * (counter-clockwise seen from outside), unit normals. */
static void sphere(double r, int slices, int stacks)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int k = 0; k < 2; k++) {
                double t = PI * (j + k) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

/* Material for panel vertex (column i, row j). */
static void vertex_material(int i, int j)
{
    double h = 2.0 * PI * i / COLS, b = 0.55 + 0.45 * j / ROWS;
    GLfloat d[4] = {(float)(b * (0.5 + 0.5 * cos(h))), (float)(b * (0.5 + 0.5 * cos(h - 2.1))),
                    (float)(b * (0.5 + 0.5 * cos(h + 2.1))), 1.0f};
    if (i == COLS && j == ROWS - 1) { /* the very last vertex: yellow */
        d[0] = 0.9f;
        d[1] = 0.75f;
        d[2] = 0.1f;
    }
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, (GLfloat)(2.0 + 118.0 * i / COLS));
}

/* Panel vertex: x in [-0.9, 0.9], angle a from the view axis about x. */
static void panel_vertex(int i, int j)
{
    double a = (-50.0 + 100.0 * j / ROWS) * PI / 180.0;
    vertex_material(i, j);
    glNormal3f(0.0f, (float)sin(a), (float)cos(a));
    glVertex3f((float)(-0.9 + 1.8 * i / COLS), (float)(0.3 + 0.6 * sin(a)), (float)(0.6 * cos(a)));
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.11f, 0.11f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat dir[4] = {0.15f, 0.3f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);

    for (int j = 0; j < ROWS; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= COLS; i++) {
            panel_vertex(i, j + 1);
            panel_vertex(i, j);
        }
        glEnd();
    }
    glPushMatrix();
    glTranslatef(-0.2f, -0.55f, 0.0f);
    sphere(0.4, 40, 30);
    glPopMatrix();

    static const GLfloat back_red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_red);
    glPushMatrix();
    glTranslatef(0.65f, -0.65f, 0.0f);
    sphere(0.22, 32, 24);
    glPopMatrix();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_material_begin_end: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
