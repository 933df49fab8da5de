/* pixel_edges.c - edges exactly through pixel centres and on pixel corners, 128x128.
 *
 * Written for the softgl project.  What it exercises: the exact placement of
 * polygon edges, where the fill-rule tie cases decide.  Pixel centres are at
 * (x + 0.5, y + 0.5); a centre lying exactly on an edge belongs to the
 * polygon only for left and bottom edges (GL's y-up window), never for right
 * and top edges.  Everything is drawn additively (GL_ONE, GL_ONE) in dim
 * colours on black, so a missed pixel stays black and a pixel hit twice is
 * brighter; the comparison also demands the identical set of covered pixels.
 *
 * Groups (coordinates are window pixels, glOrtho(0, 128, 0, 128)):
 *   A  rectangles on whole-pixel corners, and on half-pixel positions (edges
 *      through a row/column of centres), pairs of abutting rectangles;
 *   B  squares cut along a diagonal that runs through pixel centres, both
 *      diagonals, both windings;
 *   C  a fan whose outer vertices are pixel centres at small integer offsets,
 *      so its shared edges pass through many centres at many slopes;
 *   D  thin slivers and tiny (sub-pixel) triangles placed at 1/512-pixel
 *      offsets - half a step of a 1/256 sub-pixel grid, i.e. exact ties
 *      for a rasterizer that snaps vertices to 1/256 px.
 *
 * Usage: pixel_edges OUTPUT.pam */
#include "common.h"

#define T512 (1.0f / 512.0f)

static void tri2f(float x0, float y0, float x1, float y1, float x2, float y2)
{
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glVertex2f(x2, y2);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 128, 128);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);

    /* A: rectangles (bottom-left quarter). */
    glColor4ub(70, 30, 30, 40);
    glRecti(2, 2, 14, 14);                 /* 12x12 pixels exactly         */
    glRectf(16.5f, 2.5f, 28.5f, 14.5f);    /* edges through centres: 12x12 */
    glRectf(2.5f, 18.0f, 9.5f, 30.0f);     /* abutting pair, shared x=9.5  */
    glRectf(9.5f, 18.0f, 16.5f, 30.0f);
    glRectf(18.0f, 18.5f, 30.0f, 24.5f);   /* abutting pair, shared y=24.5 */
    glRectf(18.0f, 24.5f, 30.0f, 30.5f);
    glRectf(33.5f, 2.5f, 34.0f, 30.0f);    /* half a pixel wide: 1 column  */
    glRectf(40.0f, 12.5f, 40.5f, 30.0f);   /* centres on its right edge: 0 */
    glRectf(35.6f, 2.0f, 36.4f, 30.0f);    /* misses every centre: nothing */
    glRectf(38.0f, 5.5f, 60.0f, 6.5f);     /* one pixel high, on centres   */
    glRectf(38.0f, 9.5f, 60.0f, 9.5f);     /* zero height: nothing         */

    /* B: diagonal splits (bottom right quarter); each square is two
     * GL_TRIANGLES sharing the diagonal, which passes through centres. */
    glColor4ub(30, 70, 30, 40);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 4; k++) {
        float x = 66.5f + 15.0f * (float)k, y = 2.5f, s = 12.0f;
        if (k & 1) { /* diagonal from bottom-right to top-left */
            tri2f(x, y, x + s, y, x, y + s);
            tri2f(x + s, y, x + s, y + s, x, y + s);
        } else {     /* diagonal from bottom-left to top-right */
            tri2f(x, y, x + s, y, x + s, y + s);
            tri2f(x, y, x + s, y + s, x, y + s);
        }
        if (k >= 2) { /* same squares again one row up, clockwise winding */
            float yy = y + 15.0f;
            tri2f(x, yy, x + s, yy + s, x + s, yy);
            tri2f(x, yy, x, yy + s, x + s, yy + s);
        }
    }
    /* a steeper shared edge (slope 3) through centres */
    tri2f(66.5f, 17.5f, 70.5f, 29.5f, 66.5f, 29.5f);
    tri2f(66.5f, 17.5f, 74.5f, 17.5f, 70.5f, 29.5f);
    glEnd();

    /* C: a fan with its centre and all outer vertices on pixel centres. */
    glColor4ub(30, 30, 70, 40);
    {
        static const int off[][2] = {
            {20, 0}, {20, 7}, {18, 12}, {13, 17}, {7, 20}, {0, 20}, {-5, 19},
            {-12, 16}, {-19, 9}, {-20, 0}, {-17, -11}, {-10, -18}, {-3, -20},
            {4, -19}, {11, -17}, {16, -10}, {19, -4},
        };
        const int n = (int)(sizeof off / sizeof off[0]);
        const float cx = 31.5f, cy = 95.5f;
        glBegin(GL_TRIANGLE_FAN);
        glVertex2f(cx, cy);
        for (int i = 0; i <= n; i++)
            glVertex2f(cx + (float)off[i % n][0], cy + (float)off[i % n][1]);
        glEnd();
    }

    /* D: 1/512-pixel tie positions (upper right quarter). */
    glColor4ub(60, 60, 20, 40);
    glBegin(GL_TRIANGLES);
    /* squares whose corners are half a sub-pixel step off the centres,
     * split along their diagonal */
    for (int k = 0; k < 6; k++) {
        float d = (float)(k - 3) * T512, x = 66.5f + 10.0f * (float)k + d, y = 66.5f - d;
        tri2f(x, y, x + 8.0f, y, x + 8.0f, y + 8.0f);
        tri2f(x, y, x + 8.0f, y + 8.0f, x, y + 8.0f);
    }
    /* slivers: long triangles two to three pixels wide with vertices at
     * odd multiples of 1/512 */
    for (int k = 0; k < 5; k++) {
        float x = 66.0f + 12.0f * (float)k + (float)(2 * k + 1) * T512;
        float y = 80.0f + (float)(2 * k + 3) * T512;
        tri2f(x, y, x + 2.5f + T512, y + 0.25f, x + 0.75f, y + 40.0f - 3.0f * T512);
    }
    /* tiny triangles around single pixel centres whose bottom edge lies
     * 1/512 px below (first three) or above (last three) the centre; in
     * exact arithmetic they cover or miss it, after snapping to a 1/256 px
     * grid both are ties that the rounding and the fill rule decide */
    for (int k = 0; k < 6; k++) {
        float cx = 68.5f + 8.0f * (float)k, cy = 124.5f;
        float e = k < 3 ? T512 : -T512;
        tri2f(cx - 0.3f, cy - e, cx + 0.3f, cy - e, cx, cy + 0.4f);
    }
    glEnd();

    return example_end(&ex);
}
