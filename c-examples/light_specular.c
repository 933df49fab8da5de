/* light_specular.c - specular exponent sweep, 320x240.
 *
 * Written for the softgl project.  Two rows of five spheres (48 x 36) with
 * GL_SHININESS 0, 5, 20, 50 and 128 (left to right), lit by one directional
 * white light from the upper right front, infinite viewer (the default), so
 * the half vector is the same for every vertex.  Top row: white material
 * specular (1, 1, 1) on a dark blue diffuse; shininess 0 makes the specular
 * term 1 wherever n.l > 0, so the whole lit half of the first sphere
 * saturates and the terminator becomes a bright edge, while 128 leaves a
 * highlight only a few vertices wide.  Bottom row: material specular 0.5
 * grey, and the light's GL_SPECULAR is a warm (1, 0.8, 0.5) distinct from
 * its white diffuse, on a dark red diffuse.
 *
 * Usage: light_specular OUTPUT.pam */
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
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLfloat shin[5] = {0.0f, 5.0f, 20.0f, 50.0f, 128.0f};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -3.75, 3.75, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.08f, 0.08f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    static const GLfloat dir[4] = {0.6f, 0.7f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);

    /* Top row: white specular on dark blue. */
    static const GLfloat diff_a[4] = {0.1f, 0.15f, 0.45f, 1.0f};
    static const GLfloat spec_a[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff_a);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec_a);
    for (int k = 0; k < 5; k++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shin[k]);
        glPushMatrix();
        glTranslatef(-4.0f + 2.0f * (float)k, 1.6f, 0.0f);
        sphere(0.9, 48, 36);
        glPopMatrix();
    }

    /* Bottom row: grey material specular, warm light specular, dark red. */
    static const GLfloat lspec[4] = {1.0f, 0.8f, 0.5f, 1.0f};
    static const GLfloat diff_b[4] = {0.45f, 0.08f, 0.06f, 1.0f};
    static const GLfloat spec_b[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    glLightfv(GL_LIGHT0, GL_SPECULAR, lspec);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff_b);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec_b);
    for (int k = 0; k < 5; k++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shin[k]);
        glPushMatrix();
        glTranslatef(-4.0f + 2.0f * (float)k, -1.6f, 0.0f);
        glRotatef(30.0f * (float)k, 0.0f, 1.0f, 0.0f); /* different vertex sets under the highlight */
        sphere(0.9, 48, 36);
        glPopMatrix();
    }

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_specular: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
