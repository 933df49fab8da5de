/* polygon_mode_offset.c - glPolygonMode, edge flags and polygon offset, 320x240.
 *
 * Written for the softgl project.  Top row: a lit sphere drawn filled with
 * GL_POLYGON_OFFSET_FILL and its wireframe (GL_LINE) on top (hidden-line
 * look); a lit torus drawn filled, then as lines pulled forward with
 * GL_POLYGON_OFFSET_LINE; a sphere in GL_POINT mode over a filled core
 * with GL_POLYGON_OFFSET_POINT.  Bottom row: an open cylinder with
 * GL_FRONT = FILL and GL_BACK = LINE (culling off), and the reverse;
 * quads split into triangles whose inner edges carry glEdgeFlag(GL_FALSE),
 * a GL_POLYGON with one hidden edge, GL_QUADS / GL_QUAD_STRIP /
 * GL_TRIANGLE_FAN outlines, a flat-shaded outline, and a polygon crossing
 * the window edge (the clipper adds no edge along the border).
 *
 * Usage: polygon_mode_offset OUTPUT.pam */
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
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

static void torus(float R, float r, int n, int m)
{
    for (int i = 0; i < n; i++) {
        glBegin(GL_QUADS);
        for (int j = 0; j < m; j++) {
            int ii[4] = {i, i + 1, i + 1, i}, jj[4] = {j, j, j + 1, j + 1};
            for (int k = 0; k < 4; k++) {
                double u = 2 * PI * ii[k] / n, v = 2 * PI * jj[k] / m;
                float nx = (float)(cos(v) * cos(u)), ny = (float)(cos(v) * sin(u)), nz = (float)sin(v);
                glNormal3f(nx, ny, nz);
                glVertex3f((float)((R + r * cos(v)) * cos(u)), (float)((R + r * cos(v)) * sin(u)),
                           (float)(r * sin(v)));
            }
        }
        glEnd();
    }
}

static void cylinder(float r, float h, int sides)
{
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= sides; i++) {
        double a = 2 * PI * i / sides;
        glNormal3f((float)cos(a), 0.0f, (float)sin(a));
        glVertex3f(r * (float)cos(a), -h, r * (float)sin(a));
        glVertex3f(r * (float)cos(a), h, r * (float)sin(a));
    }
    glEnd();
}

static void light_on(void)
{
    static const float pos[4] = {0.4f, 0.7f, 1.0f, 0.0f};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
}

static void material(float r, float g, float b)
{
    float d[4] = {r, g, b, 1.0f};
    static const float s[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
}

static void view(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5 * h / w, 0.5 * h / w, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
}

static void edge_flag_panel(void)
{
    /* 2D panel in the bottom right: orthographic, unlit. */
    glViewport(160, 0, 160, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);

    /* A quad as two triangles: the shared diagonal hidden by edge flags. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.3f);
    glEdgeFlag(GL_TRUE);  glVertex2f(8.3f, 8.3f);
    glEdgeFlag(GL_TRUE);  glVertex2f(44.6f, 10.2f);
    glEdgeFlag(GL_FALSE); glVertex2f(42.1f, 44.7f);
    glColor3f(0.3f, 1.0f, 0.3f);
    glEdgeFlag(GL_TRUE);  glVertex2f(42.1f, 44.7f);
    glEdgeFlag(GL_TRUE);  glVertex2f(10.4f, 40.2f);
    glEdgeFlag(GL_FALSE); glVertex2f(8.3f, 8.3f);
    glEdgeFlag(GL_TRUE);
    glEnd();

    /* A hexagon (GL_POLYGON) with one hidden edge, smooth colours. */
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; i++) {
        double a = 2 * PI * i / 6 + 0.2;
        glColor3f(0.5f + 0.5f * (float)cos(a), 0.5f + 0.5f * (float)sin(a), 0.8f);
        GLboolean f = i == 2 ? GL_FALSE : GL_TRUE;
        glEdgeFlagv(&f);
        glVertex2f(80.0f + 22.0f * (float)cos(a), 27.0f + 20.0f * (float)sin(a));
    }
    glEnd();
    glEdgeFlag(GL_TRUE);

    /* Quads and a quad strip: no diagonals; a fan: every spoke. */
    glColor3f(1.0f, 1.0f, 0.2f);
    glBegin(GL_QUADS);
    glVertex2f(112.5f, 6.5f); glVertex2f(150.2f, 9.1f); glVertex2f(148.3f, 28.8f); glVertex2f(114.1f, 25.6f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 5; i++) {
        glColor3f(0.2f, 0.6f + 0.1f * (float)i, 1.0f);
        glVertex2f(10.3f + 14.0f * (float)i, 55.4f);
        glVertex2f(12.2f + 14.0f * (float)i, 75.3f + 2.0f * (float)i);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(110.3f, 60.4f);
    for (int i = 0; i <= 5; i++) {
        double a = PI * i / 5;
        glColor3f(1.0f, 0.5f + 0.1f * (float)i, 0.2f);
        glVertex2f(110.3f + 30.0f * (float)cos(a), 60.4f + 25.0f * (float)sin(a));
    }
    glEnd();

    /* Flat-shaded outline of a triangle strip: each triangle's last vertex colour. */
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 6; i++) {
        glColor3f(i & 1 ? 1.0f : 0.3f, i & 2 ? 1.0f : 0.3f, i & 4 ? 1.0f : 0.3f);
        glVertex2f(8.3f + 12.0f * (float)i, i & 1 ? 112.4f : 92.6f);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);

    /* A polygon crossing the right window edge and the top: clipped, its
     * new edges along the border are not drawn. */
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_POLYGON);
    glVertex2f(130.0f, 95.0f);
    glVertex2f(175.0f, 100.0f);
    glVertex2f(170.0f, 130.0f);
    glVertex2f(140.0f, 125.0f);
    glEnd();

    /* POINT mode of a quad: its four corners only. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(95.5f, 92.5f); glVertex2f(115.5f, 92.5f); glVertex2f(115.5f, 110.5f); glVertex2f(95.5f, 110.5f);
    glEnd();
    glPointSize(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    light_on();

    /* 1: hidden-line sphere: fill pushed back, lines on top. */
    view(0, 120, 107, 120);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    material(0.3f, 0.5f, 0.9f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    sphere(1.0f, 16, 10);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    material(1.0f, 1.0f, 0.6f);
    sphere(1.0f, 16, 10);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* 2: torus, lines pulled forward with GL_POLYGON_OFFSET_LINE. */
    view(107, 120, 106, 120);
    glRotatef(60.0f, 1.0f, 0.2f, 0.0f);
    material(0.8f, 0.3f, 0.3f);
    torus(0.9f, 0.35f, 20, 10);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -2.0f);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_LINE);
    material(0.2f, 1.0f, 0.4f);
    glEnable(GL_CULL_FACE);
    torus(0.9f, 0.35f, 20, 10);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* 3: points on a sphere over a dark filled core. */
    view(213, 120, 107, 120);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    material(0.25f, 0.25f, 0.3f);
    sphere(1.0f, 14, 9);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(0.0f, -4.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(2.0f);
    material(1.0f, 0.8f, 0.2f);
    sphere(1.0f, 14, 9);
    glPointSize(1.0f);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* 4: open cylinders, FRONT filled / BACK lines and the reverse. */
    view(0, 0, 80, 120);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    material(0.9f, 0.6f, 0.2f);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    cylinder(0.9f, 1.1f, 18);
    view(80, 0, 80, 120);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    material(0.4f, 0.8f, 0.9f);
    cylinder(0.9f, 1.1f, 18);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* 5: edge flags and outlines of every polygon primitive. */
    edge_flag_panel();

    GLint m[2];
    glGetIntegerv(GL_POLYGON_MODE, m);
    if (m[0] != GL_FILL || m[1] != GL_FILL || glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "polygon mode state wrong\n");
        return 1;
    }
    return example_end(&ex);
}
