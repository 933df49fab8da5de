/* clip_planes.c - user clip planes (glClipPlane), 320x240.
 *
 * Written for the softgl project.  Top left: a lit sphere cut by one plane
 * given under a rotated modelview (the plane turns with the modelview of
 * its glClipPlane call, not with later ones).  Top middle: a sphere cut by
 * three planes at once (GL_CLIP_PLANE0, 2 and 5), given under different
 * modelviews, and drawn under a third.  Top right: a torus sliced into a
 * ring by two facing planes, with two-sided lighting showing the inside.
 * Bottom: a fan of lines and a grid of points clipped by a tilted plane,
 * GL_CLIP_PLANE0 + 7 (Mesa's GL_MAX_CLIP_PLANES is 8); a wireframe
 * (GL_LINE) polygon cut by a user plane, which draws the new edge along the
 * plane (unlike the view volume's); a smooth-shaded strip cut by a plane
 * with the colours interpolated at the cut; and a plane that is disabled
 * again.  glGetClipPlane's eye-space equations are checked.
 *
 * Usage: clip_planes OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks - PI / 2, t1 = PI * (i + 1) / stacks - PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            float x0 = (float)(cos(t0) * cos(p)), y0 = (float)sin(t0), z0 = (float)(cos(t0) * sin(p));
            float x1 = (float)(cos(t1) * cos(p)), y1 = (float)sin(t1), z1 = (float)(cos(t1) * sin(p));
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
        }
        glEnd();
    }
}

static void torus(float R, float r, int n, int m)
{
    for (int i = 0; i < n; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= m; j++) {
            for (int k = 0; k <= 1; k++) {
                double u = 2 * PI * (i + k) / n, v = 2 * PI * j / m;
                glNormal3f((float)(cos(v) * cos(u)), (float)(cos(v) * sin(u)), (float)sin(v));
                glVertex3f((float)((R + r * cos(v)) * cos(u)), (float)((R + r * cos(v)) * sin(u)),
                           (float)(r * sin(v)));
            }
        }
        glEnd();
    }
}

static void material(float r, float g, float b)
{
    float d[4] = {r, g, b, 1.0f};
    static const float s[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    static const float back[4] = {0.9f, 0.2f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 25.0f);
}

static void view(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5 * h / w, 0.5 * h / w, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
}

static int near(const double *a, double x, double y, double z, double w)
{
    return fabs(a[0] - x) < 1e-5 && fabs(a[1] - y) < 1e-5 && fabs(a[2] - z) < 1e-5 &&
           fabs(a[3] - w) < 1e-5;
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    int bad = 0;
    glClearColor(0.06f, 0.07f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    {
        static const float pos[4] = {0.5f, 0.8f, 1.0f, 0.0f};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
    }
    GLint maxp = 0;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &maxp);
    if (maxp < 8)
        bad = 1;

    /* 1: one plane under a rotated modelview. */
    view(0, 120, 107, 120);
    glPushMatrix();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    static const double p0[4] = {1.0, 0.0, 0.0, 0.2};
    glClipPlane(GL_CLIP_PLANE0, p0);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glRotatef(70.0f, 0.0f, 1.0f, 0.0f); /* does not move the plane */
    material(0.3f, 0.6f, 1.0f);
    sphere(1.0f, 24, 16);
    glDisable(GL_CLIP_PLANE0);
    {
        double e[4];
        glGetClipPlane(GL_CLIP_PLANE0, e);
        /* x' = Rz(30)^-1 applied: plane (cos30, sin30, 0, 0.2 + 3*0) in eye
         * space shifted by the translation: w term = 0.2 (x has no z part). */
        if (!near(e, cos(PI / 6), sin(PI / 6), 0.0, 0.2))
            bad = 1;
    }

    /* 2: three planes, three modelviews. */
    view(107, 120, 106, 120);
    static const double p1[4] = {0.0, 1.0, 0.0, 0.6};
    static const double p2[4] = {-1.0, 0.0, 0.0, 0.7};
    static const double p3[4] = {0.0, 0.0, -1.0, 0.5};
    glClipPlane(GL_CLIP_PLANE0, p1);
    glPushMatrix();
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glClipPlane(GL_CLIP_PLANE2, p2);
    glPopMatrix();
    glPushMatrix();
    glRotatef(-50.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, 0.4f);
    glClipPlane(GL_CLIP_PLANE5, p3);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE2);
    glEnable(GL_CLIP_PLANE5);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    material(1.0f, 0.7f, 0.2f);
    sphere(1.0f, 24, 16);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE2);
    glDisable(GL_CLIP_PLANE5);

    /* 3: a torus between two facing planes. */
    view(213, 120, 107, 120);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    static const double a[4] = {0.0, 0.0, 1.0, 0.12};
    static const double b[4] = {0.0, 0.0, -1.0, 0.12};
    glClipPlane(GL_CLIP_PLANE3, a);
    glClipPlane(GL_CLIP_PLANE4, b);
    glEnable(GL_CLIP_PLANE3);
    glEnable(GL_CLIP_PLANE4);
    material(0.3f, 0.9f, 0.4f);
    torus(0.85f, 0.35f, 28, 14);
    glDisable(GL_CLIP_PLANE3);
    glDisable(GL_CLIP_PLANE4);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* 4: lines, points, a wireframe and a smooth strip in 2D. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, 320, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const double tilt[4] = {-1.0, 0.6, 0.0, 70.0}; /* keeps x < 70 + 0.6 y */
    glClipPlane(GL_CLIP_PLANE0 + 7, tilt);
    glEnable(GL_CLIP_PLANE0 + 7);
    glBegin(GL_LINES);
    for (int i = 0; i < 12; i++) {
        double t = PI * i / 12;
        glColor3f(1.0f, 0.4f + 0.05f * (float)i, 0.2f);
        glVertex2f(40.3f, 60.6f);
        glColor3f(0.2f, 0.6f, 1.0f);
        glVertex2f(40.3f + 70.0f * (float)cos(t - PI / 2), 60.6f + 55.0f * (float)sin(t - PI / 2));
    }
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 8; x++) {
            glColor3f(0.9f, 0.9f, 0.3f + 0.1f * (float)y);
            glVertex2f(70.5f + 8.0f * (float)x, 10.5f + 18.0f * (float)y);
        }
    glEnd();
    glPointSize(1.0f);
    glDisable(GL_CLIP_PLANE0 + 7);

    /* A wireframe hexagon cut by a vertical plane at x = 175. */
    static const double cut[4] = {-1.0, 0.0, 0.0, 175.0};
    glClipPlane(GL_CLIP_PLANE1, cut);
    glEnable(GL_CLIP_PLANE1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; i++) {
        double t = 2 * PI * i / 6 + 0.3;
        glColor3f(0.5f + 0.5f * (float)cos(t), 1.0f, 0.5f + 0.5f * (float)sin(t));
        glVertex2f(165.3f + 40.0f * (float)cos(t), 60.6f + 40.0f * (float)sin(t));
    }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CLIP_PLANE1);

    /* A smooth strip cut by an oblique plane given under a scale. */
    glPushMatrix();
    glScalef(2.0f, 1.0f, 1.0f);
    static const double obl[4] = {1.0, -1.0, 0.0, -70.0};
    glClipPlane(GL_CLIP_PLANE0 + 6, obl);
    glPopMatrix();
    glEnable(GL_CLIP_PLANE0 + 6);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) {
        glColor3f(i % 2 ? 1.0f : 0.1f, 0.3f + 0.08f * (float)i, i % 2 ? 0.2f : 0.9f);
        glVertex2f(225.3f + 12.0f * (float)i, i % 2 ? 110.4f : 10.6f);
    }
    glEnd();
    glDisable(GL_CLIP_PLANE0 + 6);
    /* Disabled again: the same strip's outline is whole. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(224.5f, 5.5f); glVertex2f(315.5f, 5.5f); glVertex2f(315.5f, 115.5f); glVertex2f(224.5f, 115.5f);
    glEnd();

    {
        double e[4];
        glGetClipPlane(GL_CLIP_PLANE0 + 6, e);
        /* Under scale(2,1,1): eye plane = (0.5, -1, 0, -70). */
        if (!near(e, 0.5, -1.0, 0.0, -70.0))
            bad = 1;
    }
    if (glGetError() != GL_NO_ERROR)
        bad = 1;
    if (bad) {
        fprintf(stderr, "clip plane state wrong\n");
        return 1;
    }
    return example_end(&ex);
}
