/* gear.h - a flat-shaded, lit spur gear in GL 1.x immediate mode.
 *
 * Written for the softgl project (shared by c-examples/dlist_gears.c and
 * the gears bench workloads).  The gear lies in the z = 0 plane, centred on
 * the origin: a hub hole of radius `inner`, `teeth` teeth whose roots are at
 * `outer - depth/2` and tips at `outer + depth/2`, `width` thick in z.  Each
 * tooth period of 2*pi/teeth is cut in four equal angular steps: the rising
 * flank, the tip, the falling flank and the root.  Every face is a GL_QUADS
 * quad with one normal (the caller chooses GL_FLAT or GL_SMOOTH).
 */
#ifndef SOFTGL_GEAR_H
#define SOFTGL_GEAR_H

#include <GL/gl.h>
#include <math.h>

static void gear_vertex(double r, double a, double z)
{
    glVertex3f((GLfloat)(r * cos(a)), (GLfloat)(r * sin(a)), (GLfloat)z);
}

/* One side (z = +width/2 facing +z, or z = -width/2 facing -z). */
static void gear_side(double r0, double r1, double r2, int teeth, double z, double nz)
{
    const double step = 2.0 * 3.14159265358979323846 / teeth / 4.0;
    glNormal3f(0.0f, 0.0f, (GLfloat)nz);
    glBegin(GL_QUADS);
    for (int k = 0; k < teeth; k++) {
        double a = 4.0 * step * k;
        /* The ring from the hub to the tooth roots, then the tooth; the
         * winding is counter-clockwise seen from the side's normal. */
        double ring[4][2] = {{r0, a}, {r1, a}, {r1, a + 4.0 * step}, {r0, a + 4.0 * step}};
        double tooth[4][2] = {{r1, a}, {r2, a + step}, {r2, a + 2.0 * step}, {r1, a + 3.0 * step}};
        for (int i = 0; i < 4; i++) {
            int j = nz > 0.0 ? i : 3 - i;
            gear_vertex(ring[j][0], ring[j][1], z);
        }
        for (int i = 0; i < 4; i++) {
            int j = nz > 0.0 ? i : 3 - i;
            gear_vertex(tooth[j][0], tooth[j][1], z);
        }
    }
    glEnd();
}

static void gear(double inner, double outer, double width, int teeth, double depth)
{
    const double step = 2.0 * 3.14159265358979323846 / teeth / 4.0;
    const double r0 = inner, r1 = outer - depth / 2.0, r2 = outer + depth / 2.0;
    const double zf = width / 2.0, zb = -width / 2.0;

    gear_side(r0, r1, r2, teeth, zf, 1.0);
    gear_side(r0, r1, r2, teeth, zb, -1.0);

    /* The outer surface: one quad per tooth segment, its normal the
     * outward perpendicular of the segment. */
    glBegin(GL_QUADS);
    for (int k = 0; k < teeth; k++) {
        double a = 4.0 * step * k;
        double pr[5][2] = {{r1, a}, {r2, a + step}, {r2, a + 2.0 * step}, {r1, a + 3.0 * step}, {r1, a + 4.0 * step}};
        for (int s = 0; s < 4; s++) {
            double x0 = pr[s][0] * cos(pr[s][1]), y0 = pr[s][0] * sin(pr[s][1]);
            double x1 = pr[s + 1][0] * cos(pr[s + 1][1]), y1 = pr[s + 1][0] * sin(pr[s + 1][1]);
            double nx = y1 - y0, ny = -(x1 - x0), len = sqrt(nx * nx + ny * ny);
            glNormal3f((GLfloat)(nx / len), (GLfloat)(ny / len), 0.0f);
            gear_vertex(pr[s][0], pr[s][1], zb);
            gear_vertex(pr[s + 1][0], pr[s + 1][1], zb);
            gear_vertex(pr[s + 1][0], pr[s + 1][1], zf);
            gear_vertex(pr[s][0], pr[s][1], zf);
        }
    }
    glEnd();

    /* The hub hole, facing the axis. */
    glBegin(GL_QUADS);
    for (int k = 0; k < 4 * teeth; k++) {
        double a0 = step * k, a1 = step * (k + 1), am = 0.5 * (a0 + a1);
        glNormal3f((GLfloat)-cos(am), (GLfloat)-sin(am), 0.0f);
        gear_vertex(r0, a0, zf);
        gear_vertex(r0, a1, zf);
        gear_vertex(r0, a1, zb);
        gear_vertex(r0, a0, zb);
    }
    glEnd();
}

#endif
