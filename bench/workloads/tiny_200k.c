/* tiny_200k: 200 000 tiny smooth-shaded, unlit triangles per frame (one
 * glBegin(GL_TRIANGLES)), about 1-2 px on a side at every window size,
 * scattered over the whole window; depth test off, no culling. Measures
 * per-vertex and per-triangle cost (transform, setup, binning) rather than
 * fill: many of these triangles cover one pixel centre or none.
 * Each frame shifts the scene by a few pixels with glTranslatef.
 */
/* Triangles per frame: 200 000, or the fourth argument (see bench.h). */
#define BENCH_COUNT_DEFAULT 200000
#include "bench.h"
#include <math.h>

static int ntri;

static float *pos; /* ntri * 3 * (x, y) */
static float *col; /* ntri * 3 * (r, g, b) */

static void setup(int w, int h)
{
    ntri = bench_count;
    pos = bench_alloc(sizeof(float) * (size_t)ntri * 6);
    col = bench_alloc(sizeof(float) * (size_t)ntri * 9);
    for (int t = 0; t < ntri; t++) {
        float cx = bench_frange(0.0f, (float)w), cy = bench_frange(0.0f, (float)h);
        float a0 = bench_frange(0.0f, 6.2831853f);
        for (int v = 0; v < 3; v++) {
            float r = bench_frange(0.6f, 1.2f);
            float a = a0 + 2.0943951f * (float)v + bench_frange(-0.3f, 0.3f);
            pos[t * 6 + v * 2 + 0] = cx + r * cosf(a);
            pos[t * 6 + v * 2 + 1] = cy + r * sinf(a);
            col[t * 9 + v * 3 + 0] = bench_frand();
            col[t * 9 + v * 3 + 1] = bench_frand();
            col[t * 9 + v * 3 + 2] = bench_frand();
        }
    }
    bench_pixel_projection(w, h);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
}

static void frame(int i, int w, int h)
{
    (void)w;
    (void)h;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef((float)(i % 7) - 3.0f, (float)(i % 5) - 2.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < ntri; t++) {
        const float *p = pos + t * 6, *c = col + t * 9;
        glColor3f(c[0], c[1], c[2]);
        glVertex2f(p[0], p[1]);
        glColor3f(c[3], c[4], c[5]);
        glVertex2f(p[2], p[3]);
        glColor3f(c[6], c[7], c[8]);
        glVertex2f(p[4], p[5]);
    }
    glEnd();
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
