/* light_two_side.c - GL_LIGHT_MODEL_TWO_SIDE on vs off, 320x240.
 *
 * Written for the softgl project.  Two 160x240 panels, each with the same
 * open cylinder (no caps, 48 sides, normals pointing outwards, faces
 * counter-clockwise seen from outside) tilted towards the viewer in
 * perspective, so that the outside and, through the top opening, the inside
 * of the far wall are both visible, plus a twisted ribbon that shows its
 * back at one end.  No culling; depth test on.  Materials: GL_FRONT orange
 * with a white highlight, GL_BACK blue-violet with a different shininess.
 * Left: GL_LIGHT_MODEL_TWO_SIDE true - back-facing polygons use the GL_BACK
 * material and the negated normal, so the inside is lit blue.  Right: two
 * side false - back faces use the front material with the outward normal,
 * which faces away from the light there, so the inside is dark orange
 * (ambient only, plus diffuse where the outward normal happens to face the
 * light).
 *
 * Usage: light_two_side OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

/* Open cylinder around y, radius r, y in [-h, h], sides quads in one
 * GL_QUAD_STRIP (counter-clockwise seen from outside), outward normals. */
static void cylinder(double r, double h, int sides)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= sides; i++) {
        double a = 2.0 * PI * i / sides;
        glNormal3f((float)sin(a), 0.0f, (float)cos(a));
        glVertex3f((float)(r * sin(a)), (float)h, (float)(r * cos(a)));
        glVertex3f((float)(r * sin(a)), (float)-h, (float)(r * cos(a)));
    }
    glEnd();
}

/* A ribbon along x whose normal turns from +z to -z (a half twist), as a
 * GL_TRIANGLE_STRIP; the right end shows its back to the viewer. */
static void ribbon(int n)
{
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= n; i++) {
        double s = (double)i / n, a = PI * 0.92 * s;
        float x = (float)(-1.0 + 2.0 * s);
        glNormal3f(0.0f, (float)-sin(a), (float)cos(a));
        glVertex3f(x, (float)(0.25 * cos(a)), (float)(0.25 * sin(a)));
        glVertex3f(x, (float)(-0.25 * cos(a)), (float)(-0.25 * sin(a)));
    }
    glEnd();
}

static void draw_scene(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.5f, -6.0f);
    glPushMatrix();
    glRotatef(38.0f, 1.0f, 0.0f, 0.0f); /* top rim towards the viewer */
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
    cylinder(0.75, 0.9, 48);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, -2.2f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    ribbon(40);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.25, 0.25, -0.375, 0.375, 1.0, 20.0);

    glClearColor(0.06f, 0.06f, 0.06f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLfloat dir[4] = {-0.5f, 0.3f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);

    static const GLfloat front_diff[4] = {0.9f, 0.5f, 0.15f, 1.0f};
    static const GLfloat front_spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const GLfloat back_diff[4] = {0.35f, 0.3f, 0.95f, 1.0f};
    static const GLfloat back_amb[4] = {0.3f, 0.2f, 0.6f, 1.0f};
    static const GLfloat back_spec[4] = {0.4f, 0.8f, 0.4f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front_diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, front_spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_diff);
    glMaterialfv(GL_BACK, GL_AMBIENT, back_amb);
    glMaterialfv(GL_BACK, GL_SPECULAR, back_spec);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0f);

    glViewport(0, 0, 160, 240);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    draw_scene();

    glViewport(160, 0, 160, 240);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    draw_scene();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "light_two_side: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
