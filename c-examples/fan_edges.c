/* fan_edges.c - shared edges must be drawn exactly once, 256x256.
 *
 * Written for the softgl project.  What it exercises: the fill rule.  Every
 * triangle is drawn with additive blending (glBlendFunc(GL_ONE, GL_ONE)) in
 * a dim constant colour on black, so a pixel that no triangle covers stays
 * black (a gap) and a pixel covered by two triangles comes out twice as
 * bright (a double hit).  A correct rasterizer gives one flat colour per
 * shape.  The shapes:
 *   - a GL_TRIANGLE_FAN of 96 thin wedges around a centre that is not on
 *     the pixel grid (all wedges meet at that one point);
 *   - the same kind of fan built from 72 separate GL_TRIANGLES, whose
 *     centre IS a pixel corner, with vertices that are integers;
 *   - a 16x12 grid of GL_TRIANGLE_STRIP rows whose interior vertices are
 *     jittered (deterministically) so edges run at many slopes; rows share
 *     their edges with the row above.
 *
 * Usage: fan_edges OUTPUT.pam */
#include "common.h"
#include <math.h>

/* A tiny deterministic generator in [-1, 1) (no rand(): same on every libc). */
static unsigned int seed = 12345u;
static float jitter(void)
{
    seed = seed * 1664525u + 1013904223u;
    return (float)(seed >> 8) / 8388608.0f - 1.0f;
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);

    /* 1: GL_TRIANGLE_FAN, 96 wedges, centre off-grid, upper left. */
    {
        const int n = 96;
        const float cx = 64.37f, cy = 190.81f, r = 58.0f;
        glColor4ub(60, 40, 20, 32);
        glBegin(GL_TRIANGLE_FAN);
        glVertex2f(cx, cy);
        for (int i = 0; i <= n; i++) {
            float a = 6.2831853f * (float)(i % n) / (float)n;
            glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
        }
        glEnd();
    }

    /* 2: 72 separate triangles around (192, 190), outer vertices rounded to
     * whole pixels (pixel corners), shared edges given twice. */
    {
        const int n = 72;
        glColor4ub(20, 60, 40, 32);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < n; i++) {
            float a0 = 6.2831853f * (float)i / (float)n;
            float a1 = 6.2831853f * (float)((i + 1) % n) / (float)n;
            glVertex2i(192, 190);
            glVertex2i(192 + (int)lrintf(58.0f * cosf(a0)), 190 + (int)lrintf(58.0f * sinf(a0)));
            glVertex2i(192 + (int)lrintf(58.0f * cosf(a1)), 190 + (int)lrintf(58.0f * sinf(a1)));
        }
        glEnd();
    }

    /* 3: a jittered grid of triangle strips filling the lower half. */
    {
        enum { NX = 16, NY = 12 };
        static float gx[NY + 1][NX + 1], gy[NY + 1][NX + 1];
        const float x0 = 8.3f, y0 = 6.6f, dx = 15.0f, dy = 9.7f;
        for (int j = 0; j <= NY; j++)
            for (int i = 0; i <= NX; i++) {
                int border = (i == 0 || j == 0 || i == NX || j == NY);
                gx[j][i] = x0 + dx * (float)i + (border ? 0.0f : 5.0f * jitter());
                gy[j][i] = y0 + dy * (float)j + (border ? 0.0f : 3.5f * jitter());
            }
        glColor4ub(20, 40, 60, 32);
        for (int j = 0; j < NY; j++) {
            glBegin(GL_TRIANGLE_STRIP);
            for (int i = 0; i <= NX; i++) {
                glVertex2f(gx[j + 1][i], gy[j + 1][i]);
                glVertex2f(gx[j][i], gy[j][i]);
            }
            glEnd();
        }
    }

    return example_end(&ex);
}
