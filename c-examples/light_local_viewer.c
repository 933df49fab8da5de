/* light_local_viewer.c - GL_LIGHT_MODEL_LOCAL_VIEWER off vs on, 320x240.
 *
 * Written for the softgl project.  Two 160x240 panels with the same wide
 * perspective scene: two shiny spheres and a shiny floor (40 x 40 quads)
 * under one directional light from far behind the scene, slightly above,
 * and a second, dimmer one from the front left.
 * Left: GL_LIGHT_MODEL_LOCAL_VIEWER false (the default; the eye vector is
 * (0, 0, 1) everywhere, so with a directional light the half vector is
 * constant and the flat floor gets one uniform sheen, and the highlight
 * on an off-axis sphere sits where it would for a centred one).  Right:
 * local viewer true (the eye vector points from the vertex to the eye at
 * the origin): the floor shows a glare streak where it mirrors the light
 * towards the eye and the sphere highlights move.
 *
 * Usage: light_local_viewer OUTPUT.pam */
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

/* Floor y = -1.2, x in [-4, 4], z in [-16, -1], n x n quads facing up. */
static void floor_grid(int n)
{
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= n; i++) {
            float x = -4.0f + 8.0f * (float)i / (float)n;
            glVertex3f(x, -1.2f, -16.0f + 15.0f * (float)j / (float)n);
            glVertex3f(x, -1.2f, -16.0f + 15.0f * (float)(j + 1) / (float)n);
        }
        glEnd();
    }
}

static void draw_scene(void)
{
    static const GLfloat floor_col[4] = {0.25f, 0.3f, 0.4f, 1.0f};
    static const GLfloat a_col[4] = {0.7f, 0.2f, 0.15f, 1.0f};
    static const GLfloat b_col[4] = {0.2f, 0.55f, 0.25f, 1.0f};

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_col);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    floor_grid(40);

    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, a_col);
    glPushMatrix();
    glTranslatef(-0.75f, 0.9f, -4.0f);
    sphere(0.6, 48, 36);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, b_col);
    glPushMatrix();
    glTranslatef(0.8f, -0.45f, -3.4f);
    sphere(0.6, 48, 36);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.75, 0.75, 1.0, 30.0); /* 2:3, wide angle */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    /* Directional light from behind the scene, a little above the floor. */
    static const GLfloat dir[4] = {0.15f, 0.35f, -1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    /* A second, dimmer directional light from the front left for the spheres. */
    static const GLfloat dir1[4] = {-0.6f, 0.5f, 0.7f, 0.0f};
    static const GLfloat diff1[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glLightfv(GL_LIGHT1, GL_POSITION, dir1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diff1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, diff1); /* LIGHT1's default specular is black */
    glEnable(GL_LIGHT1);
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);

    glViewport(0, 0, 160, 240);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    draw_scene();

    glViewport(160, 0, 160, 240);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    draw_scene();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_local_viewer: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
