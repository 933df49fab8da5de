/* light_flat_gouraud.c - lit low-poly spheres, GL_FLAT vs GL_SMOOTH, 320x240.
 *
 * Written for the softgl project.  Two 160x240 panels, left
 * glShadeModel(GL_FLAT), right GL_SMOOTH, each with the same low-poly
 * sphere (8 slices x 6 stacks) twice: upright at the top, and turned so its
 * bottom cap faces the viewer below.  Lighting is per vertex (smooth sphere
 * normals, a warm light from the upper left and a cool one from the
 * right, white highlight), so in GL_FLAT each primitive takes the lit
 * colour of its provoking vertex, which differs per part:
 *
 *   top cap      GL_TRIANGLE_FAN  pole first; flat colour = vertex i+2 from 0
 *   middle bands GL_QUAD_STRIP    flat colour = the quad's last vertex (2i+3 from 0)
 *   bottom cap   GL_TRIANGLES     last vertex = a ring vertex for even
 *                                 triangles, the pole for odd ones, so the
 *                                 cap alternates between two patterns
 *
 * Usage: light_flat_gouraud OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846
#define SLICES 8
#define STACKS 6

/* Unit-sphere vertex at polar angle t (0 = +y pole), azimuth p, radius r. */
static void sv(double r, double t, double p)
{
    double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
    glNormal3f((float)n[0], (float)n[1], (float)n[2]);
    glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
}

/* Low-poly sphere, counter-clockwise seen from outside. */
static void lowpoly_sphere(double r)
{
    const double dt = PI / STACKS, dp = 2.0 * PI / SLICES;

    glBegin(GL_TRIANGLE_FAN); /* top cap */
    sv(r, 0.0, 0.0);
    for (int i = 0; i <= SLICES; i++)
        sv(r, dt, dp * i);
    glEnd();

    for (int j = 1; j < STACKS - 1; j++) { /* bands */
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= SLICES; i++) {
            sv(r, dt * j, dp * i);
            sv(r, dt * (j + 1), dp * i);
        }
        glEnd();
    }

    glBegin(GL_TRIANGLES); /* bottom cap */
    for (int i = 0; i < SLICES; i++) {
        double t = dt * (STACKS - 1);
        if (i % 2 == 0) {
            sv(r, t, dp * i);
            sv(r, PI, 0.0);
            sv(r, t, dp * (i + 1));
        } else {
            sv(r, t, dp * (i + 1));
            sv(r, t, dp * i);
            sv(r, PI, 0.0);
        }
    }
    glEnd();
}

static void draw_panel(void)
{
    glPushMatrix();
    glTranslatef(0.0f, 0.55f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(10.0f, 0.0f, 1.0f, 0.0f);
    lowpoly_sphere(0.85);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, -1.0f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f); /* bottom cap towards the viewer */
    glRotatef(7.0f, 0.0f, 1.0f, 0.0f);
    lowpoly_sphere(0.5);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.5, 1.5, -2.0, 2.0); /* 160:240 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.08f, 0.08f, 0.11f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_LIGHTING);

    static const GLfloat warm[4] = {0.9f, 0.55f, 0.2f, 1.0f};
    static const GLfloat cool[4] = {0.2f, 0.45f, 0.85f, 1.0f};
    static const GLfloat p0[4] = {-0.7f, 0.6f, 0.6f, 0.0f};
    static const GLfloat p1[4] = {1.0f, -0.25f, 0.5f, 0.0f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glLightfv(GL_LIGHT1, GL_SPECULAR, cool);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    static const GLfloat mat[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const GLfloat spec[4] = {0.7f, 0.7f, 0.7f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);

    glViewport(0, 0, 160, 240);
    glShadeModel(GL_FLAT);
    draw_panel();

    glViewport(160, 0, 160, 240);
    glShadeModel(GL_SMOOTH);
    draw_panel();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_flat_gouraud: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
