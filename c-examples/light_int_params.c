/* light_int_params.c - integer light/material entry points, light position
 * transformed at call time, and glGetLight/glGetMaterial, 256x256.
 *
 * Written for the softgl project.  Colours are passed as integers through
 * glLightiv, glMaterialiv and glLightModeliv: a colour integer c maps
 * linearly to [-1, 1] (INT_MAX -> 1.0), so the program scales fractions by
 * INT_MAX; positions, directions, the spot cutoff and the shininess passed
 * as integers (glLightiv GL_POSITION / GL_SPOT_DIRECTION, glLighti,
 * glMateriali) are taken as plain numbers.  Spot exponent and attenuation
 * use glLightf.  glLightModeli sets the local viewer.
 *
 * Transforms: GL_LIGHT0 (directional, w = 0) is specified under a
 * modelview rotated -35 degrees about y, GL_LIGHT1 (a spotlight, w = 1)
 * under a rotation of 40 degrees about z; both GL_POSITION and
 * GL_SPOT_DIRECTION are transformed by the modelview current at the call,
 * and the drawing afterwards uses the identity, so the spot pool on the
 * floor lies rotated away from where the raw numbers point.  The scene is
 * drawn 3 units in front of the eye (the local viewer sits at the eye).
 *
 * The top three quarters: a floor seen from above (40 x 30 quads) with the
 * spot pool and a shiny sphere.  The bottom row: eight unlit swatches whose
 * colours come from queries: LIGHT0 diffuse by glGetLightfv and by
 * glGetLightiv (/ INT_MAX), LIGHT1 eye-space position and spot direction,
 * LIGHT1 cutoff / exponent / linear attenuation, material ambient by
 * glGetMaterialfv, shininess by glGetMaterialiv, LIGHT0 eye-space direction.
 *
 * Usage: light_int_params OUTPUT.pam */
#include "common.h"
#include <limits.h>
#include <math.h>

#define PI 3.14159265358979323846

/* A colour fraction f in [-1, 1] as a GL integer colour component. */
#define CI(f) ((GLint)((f) * (double)INT_MAX))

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

/* Unlit swatch k of 8 along the bottom, colour (r, g, b). */
static void swatch(int k, double r, double g, double b)
{
    float x = -1.0f + 0.25f * (float)k;
    glColor3f((float)r, (float)g, (float)b);
    glBegin(GL_QUADS);
    glVertex2f(x + 0.02f, -0.96f);
    glVertex2f(x + 0.23f, -0.96f);
    glVertex2f(x + 0.23f, -0.66f);
    glVertex2f(x + 0.02f, -0.66f);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 6.0);
    glMatrixMode(GL_MODELVIEW);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    static const GLint model_amb[4] = {CI(0.2), CI(0.2), CI(0.24), CI(1.0)};
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, model_amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);

    /* LIGHT0: warm directional, rotated about y at the call. */
    static const GLint diff0[4] = {CI(0.62), CI(0.33), CI(0.2), INT_MAX};
    static const GLint pos0[4] = {-2, 3, 4, 0};
    glLoadIdentity();
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    glLightiv(GL_LIGHT0, GL_DIFFUSE, diff0);
    glLightiv(GL_LIGHT0, GL_POSITION, pos0);

    /* LIGHT1: cool spotlight, rotated about z at the call. */
    static const GLint diff1[4] = {CI(0.2), CI(0.62), INT_MAX, INT_MAX};
    static const GLint spec1[4] = {INT_MAX, INT_MAX, INT_MAX, INT_MAX};
    static const GLint pos1[4] = {1, 0, 1, 1};
    static const GLint sdir1[3] = {-1, 0, -8};
    glLoadIdentity();
    glRotatef(40.0f, 0.0f, 0.0f, 1.0f);
    glLightiv(GL_LIGHT1, GL_DIFFUSE, diff1);
    glLightiv(GL_LIGHT1, GL_SPECULAR, spec1);
    glLightiv(GL_LIGHT1, GL_POSITION, pos1);
    glLightiv(GL_LIGHT1, GL_SPOT_DIRECTION, sdir1);
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 8);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 3.0f);
    glLighti(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.12f);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f); /* the scene, 3 units in front of the eye */

    static const GLint mat_ad[4] = {CI(0.8), CI(0.8), CI(0.8), INT_MAX};
    static const GLint mat_spec[4] = {CI(0.62), CI(0.62), CI(0.62), INT_MAX};
    static const GLint mat_emis[4] = {CI(-0.04), CI(-0.04), CI(0.0), INT_MAX};
    glMaterialiv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_ad);
    glMaterialiv(GL_FRONT, GL_SPECULAR, mat_spec);
    glMaterialiv(GL_FRONT, GL_EMISSION, mat_emis);
    glMateriali(GL_FRONT, GL_SHININESS, 30);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    /* Floor z = 0 (eye z = -3) over x in [-1, 1], y in [-0.55, 1]. */
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int j = 0; j < 30; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 40; i++) {
            float x = -1.0f + 2.0f * (float)i / 40.0f;
            glVertex3f(x, -0.55f + 1.55f * (float)(j + 1) / 30.0f, 0.0f);
            glVertex3f(x, -0.55f + 1.55f * (float)j / 30.0f, 0.0f);
        }
        glEnd();
    }
    glPushMatrix();
    glTranslatef(-0.45f, 0.45f, 0.35f);
    sphere(0.32, 40, 30);
    glPopMatrix();

    /* The swatches, from queries. */
    GLfloat f[4], g[4];
    GLint iv[4];
    glDisable(GL_LIGHTING);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    swatch(0, f[0], f[1], f[2]);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    swatch(1, iv[0] / (double)INT_MAX, iv[1] / (double)INT_MAX, iv[2] / (double)INT_MAX);
    glGetLightfv(GL_LIGHT1, GL_POSITION, f);
    swatch(2, 0.5 + 0.3 * f[0], 0.5 + 0.3 * f[1], 0.3 + 0.3 * f[2]);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, f);
    swatch(3, 0.5 + 0.6 * f[0], 0.5 + 0.6 * f[1], -0.1 * f[2]);
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, f);
    glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT, f + 1);
    glGetLightfv(GL_LIGHT1, GL_LINEAR_ATTENUATION, f + 2);
    swatch(4, f[0] / 10.0, f[1] / 4.0, f[2] * 6.0);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, g);
    swatch(5, g[0], g[1] * 0.4, g[2] * 0.9);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
    swatch(6, iv[0] / 40.0, 0.2, 0.8);
    glGetLightfv(GL_LIGHT0, GL_POSITION, f);
    swatch(7, 0.5 + 0.1 * f[0], 0.5 + 0.1 * f[1], 0.5 + 0.1 * f[2]);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_int_params: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
