/* light_emission.c - material emission, alone and with other terms, 256x256.
 *
 * Written for the softgl project.  Four spheres (40 x 30), one white
 * directional light from the upper left:
 *
 *   top left:     GL_EMISSION (0.8, 0.45, 0.12) alone - ambient, diffuse and
 *                 specular black: a flat orange disc, the light changes
 *                 nothing;
 *   top right:    emission (0.25, 0, 0.35) plus a green diffuse: the dark
 *                 side keeps the purple glow, the lit side adds to it;
 *   bottom left:  emission (0, 0.2, 0.4) plus diffuse and specular with
 *                 GL_LIGHT0 disabled (lighting still on): only emission +
 *                 scene ambient * material ambient remain, a flat disc;
 *   bottom right: emission (1.2, 0.1, 0.1) - above 1 in red - plus diffuse
 *                 and a white highlight: red saturates everywhere, the other
 *                 channels still shade.
 *
 * A backdrop quad behind them has its emission reset to the default
 * (0, 0, 0, 1) and a grey diffuse.
 *
 * Usage: light_emission OUTPUT.pam */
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

static void set_material(const GLfloat *emission, const GLfloat *amb, const GLfloat *diff, const GLfloat *spec)
{
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
}

static void ball(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    sphere(0.4, 40, 30);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat dir[4] = {-0.6f, 0.6f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    /* Backdrop: plain grey diffuse, no emission. */
    static const GLfloat grey[4] = {0.3f, 0.3f, 0.32f, 1.0f};
    set_material(black, grey, grey, black);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-1.0f, -1.0f, -1.0f);
    glVertex3f(1.0f, -1.0f, -1.0f);
    glVertex3f(1.0f, 1.0f, -1.0f);
    glVertex3f(-1.0f, 1.0f, -1.0f);
    glEnd();

    static const GLfloat em_a[4] = {0.8f, 0.45f, 0.12f, 1.0f};
    set_material(em_a, black, black, black);
    ball(-0.5f, 0.5f);

    static const GLfloat em_b[4] = {0.25f, 0.0f, 0.35f, 1.0f};
    static const GLfloat diff_b[4] = {0.2f, 0.7f, 0.3f, 1.0f};
    set_material(em_b, black, diff_b, black);
    ball(0.5f, 0.5f);

    static const GLfloat em_c[4] = {0.0f, 0.2f, 0.4f, 1.0f};
    static const GLfloat amb_c[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const GLfloat diff_c[4] = {0.9f, 0.9f, 0.2f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    set_material(em_c, amb_c, diff_c, white);
    glDisable(GL_LIGHT0);
    ball(-0.5f, -0.5f);
    glEnable(GL_LIGHT0);

    static const GLfloat em_d[4] = {1.2f, 0.1f, 0.1f, 1.0f};
    static const GLfloat diff_d[4] = {0.2f, 0.3f, 0.6f, 1.0f};
    set_material(em_d, black, diff_d, white);
    ball(0.5f, -0.5f);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_emission: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
