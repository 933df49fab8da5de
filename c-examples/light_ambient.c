/* light_ambient.c - ambient lighting only, 256x256.
 *
 * Written for the softgl project.  Every light and material here has zero
 * diffuse and specular colour, so the only terms of the lighting equation
 * left are the ambient ones:
 *
 *     c = e + a_cm * a_cs + sum_i att_i * spot_i * a_cm * a_cli
 *
 * - GL_LIGHT_MODEL_AMBIENT (the scene ambient a_cs) is a dim blue-grey;
 * - GL_LIGHT0 is directional with a grey GL_AMBIENT (constant everywhere);
 * - GL_LIGHT1 is a point light (w = 1) in the top-left corner with a warm
 *   GL_AMBIENT and linear attenuation: its ambient contribution fades with
 *   the distance, which shows as a gradient on the finely tessellated
 *   backdrop;
 * - GL_LIGHT3 is a spotlight (cutoff 14) with a green ambient: the spot
 *   factor multiplies the ambient term too, so a green cone-shaped patch
 *   appears on the backdrop at the bottom right;
 * - GL_LIGHT2 has a bright white ambient but stays disabled: it must not
 *   contribute.
 * A 3x3 grid of spheres carries different material GL_AMBIENT colours
 * (one above 1.0, one black).  Ambient light ignores normals, so each sphere
 * is flat apart from the attenuation/spot variation.
 *
 * Usage: light_ambient OUTPUT.pam */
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

/* The backdrop: the square [-1,1]^2 at z = -0.5 as an n x n grid of quads. */
static void backdrop(int n)
{
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            float x0 = -1.0f + 2.0f * (float)i / (float)n, x1 = -1.0f + 2.0f * (float)(i + 1) / (float)n;
            float y0 = -1.0f + 2.0f * (float)j / (float)n, y1 = -1.0f + 2.0f * (float)(j + 1) / (float)n;
            glVertex3f(x0, y0, -0.5f);
            glVertex3f(x1, y0, -0.5f);
            glVertex3f(x1, y1, -0.5f);
            glVertex3f(x0, y1, -0.5f);
        }
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    static const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);

    static const GLfloat scene_amb[4] = {0.12f, 0.12f, 0.18f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_amb);

    /* LIGHT0: directional, ambient only (its default diffuse/specular are white). */
    static const GLfloat amb0[4] = {0.2f, 0.2f, 0.2f, 1.0f};
    static const GLfloat dir0[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, zero);
    glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
    glLightfv(GL_LIGHT0, GL_POSITION, dir0);
    glEnable(GL_LIGHT0);

    /* LIGHT1: attenuated point light, warm ambient. */
    static const GLfloat amb1[4] = {0.9f, 0.6f, 0.3f, 1.0f};
    static const GLfloat pos1[4] = {-0.9f, 0.9f, 0.3f, 1.0f};
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb1);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 1.7f);
    glEnable(GL_LIGHT1);

    /* LIGHT2: bright ambient, disabled. */
    static const GLfloat amb2[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glLightfv(GL_LIGHT2, GL_AMBIENT, amb2);

    /* LIGHT3: green-ambient spotlight aimed at the bottom-right corner. */
    static const GLfloat amb3[4] = {0.1f, 0.8f, 0.3f, 1.0f};
    static const GLfloat pos3[4] = {0.3f, -0.25f, 1.5f, 1.0f};
    static const GLfloat sdir3[3] = {0.3f, -0.6f, -2.0f};
    glLightfv(GL_LIGHT3, GL_AMBIENT, amb3);
    glLightfv(GL_LIGHT3, GL_POSITION, pos3);
    glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, sdir3);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 14.0f);
    glLightf(GL_LIGHT3, GL_SPOT_EXPONENT, 2.0f);
    glEnable(GL_LIGHT3);

    /* All materials: no diffuse, no specular. */
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);

    static const GLfloat white[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, white);
    backdrop(32);

    static const GLfloat amb[9][4] = {
        {1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.2f, 1.0f}, {0.3f, 0.3f, 1.0f, 1.0f},
        {0.8f, 0.2f, 1.0f, 1.0f}, {0.5f, 0.5f, 0.5f, 1.0f}, {2.0f, 0.6f, 0.6f, 1.0f},
        {0.0f, 0.0f, 0.0f, 1.0f}, {1.0f, 1.0f, 0.1f, 1.0f}, {1.0f, 1.0f, 1.0f, 1.0f},
    };
    for (int k = 0; k < 9; k++) {
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb[k]);
        glPushMatrix();
        glTranslatef(-0.62f + 0.62f * (float)(k % 3), 0.62f - 0.62f * (float)(k / 3), 0.0f);
        sphere(0.25, 24, 16);
        glPopMatrix();
    }

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_ambient: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
