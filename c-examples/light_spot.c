/* light_spot.c - spotlight cutoff and exponent sweep, 320x240.
 *
 * Written for the softgl project.  Six 106x120 panels (glViewport each),
 * seen from straight above (glOrtho): a finely tessellated floor (48 x 48
 * quads, normal towards the viewer) and one sphere, lit by a white
 * spotlight 2 units above the floor, aimed slightly askew (so the pool is
 * an off-centre ellipse), no attenuation.  Per panel, GL_SPOT_CUTOFF /
 * GL_SPOT_EXPONENT:
 *
 *   top:      8 / 0      15 / 0      25 / 0
 *   bottom:  25 / 8      45 / 30     180 / 10
 *
 * Exponent 0 gives a flat disc with a hard (per-vertex, so one quad wide)
 * rim; larger exponents concentrate the light towards the spot direction
 * (cos^e).  Cutoff 180 turns the spotlight into a plain point light: the
 * exponent is then ignored.  The pools are not clipped by the panel edges
 * except with cutoff 45 and 180.  Floor matte, sphere shiny.
 *
 * Usage: light_spot OUTPUT.pam */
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

/* The floor z = 0, x and y in [-1.5, 1.5], as n x n quads facing +z. */
static void floor_grid(int n)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= n; i++) {
            float x = -1.5f + 3.0f * (float)i / (float)n;
            glVertex3f(x, -1.5f + 3.0f * (float)(j + 1) / (float)n, 0.0f);
            glVertex3f(x, -1.5f + 3.0f * (float)j / (float)n, 0.0f);
        }
        glEnd();
    }
}

static void panel(int col, int row, float cutoff, float exponent)
{
    static const GLfloat pos[4] = {-0.25f, 0.2f, 2.0f, 1.0f};
    static const GLfloat dir[3] = {0.12f, -0.2f, -1.0f};
    static const GLfloat floor_col[4] = {0.6f, 0.6f, 0.55f, 1.0f};
    static const GLfloat ball_col[4] = {0.9f, 0.4f, 0.2f, 1.0f};
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    static const GLfloat spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};

    glViewport(1 + 106 * col, 120 * (1 - row), 106, 120);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_col);
    glMaterialfv(GL_FRONT, GL_SPECULAR, black); /* matte floor */
    floor_grid(48);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ball_col);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glPushMatrix();
    glTranslatef(0.45f, -0.7f, 0.3f);
    sphere(0.3, 32, 24);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.3585, 1.3585, -3.0, 3.0); /* 106:120 aspect */

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.25f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    panel(0, 0, 8.0f, 0.0f);
    panel(1, 0, 15.0f, 0.0f);
    panel(2, 0, 25.0f, 0.0f);
    panel(0, 1, 25.0f, 8.0f);
    panel(1, 1, 45.0f, 30.0f);
    panel(2, 1, 180.0f, 10.0f);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_spot: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
