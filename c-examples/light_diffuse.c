/* light_diffuse.c - Lambert shading under one directional light, 256x256.
 *
 * Written for the softgl project.  A finely tessellated sphere (64 x 48)
 * lit by GL_LIGHT0 alone, a directional light (w = 0) from the upper left
 * front.  GL_POSITION is given as the non-unit vector (-2, 2, 3, 0): the
 * lighting uses its direction only.  The material has a diffuse colour and
 * the default ambient (0.2) and no specular, so the shading is
 * max(n.l, 0) * diffuse plus the small ambient floor on the dark side (the
 * terminator is a smooth gradient, not a hard edge).  A smaller sphere in
 * the lower right has a different diffuse colour and a light with a
 * coloured GL_DIFFUSE, drawn with the same light re-specified: diffuse is
 * the per-channel product light * material.
 *
 * Usage: light_diffuse OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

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

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.11f, 0.11f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);

    /* Identity modelview: the direction is used as given (in eye space). */
    static const GLfloat dir[4] = {-2.0f, 2.0f, 3.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);

    static const GLfloat diff[4] = {0.85f, 0.6f, 0.3f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glPushMatrix();
    glTranslatef(-0.15f, 0.15f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f); /* tilt the poles: normals are not symmetric to the light */
    sphere(0.72, 64, 48);
    glPopMatrix();

    /* Small sphere: light diffuse (0.6, 0.9, 1.0) times material (0.9, 0.9, 0.5). */
    static const GLfloat ldiff[4] = {0.6f, 0.9f, 1.0f, 1.0f};
    static const GLfloat diff2[4] = {0.9f, 0.9f, 0.5f, 1.0f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ldiff);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff2);
    glPushMatrix();
    glTranslatef(0.68f, -0.68f, 0.5f);
    sphere(0.26, 40, 30);
    glPopMatrix();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_diffuse: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
