/* tiny_200k_arrays: the tiny_200k scene (200 000 tiny smooth-shaded,
 * unlit triangles scattered over the window, depth test off, no culling)
 * drawn as one glDrawArrays(GL_TRIANGLES) per frame from client vertex
 * arrays: (x, y) float positions and (r, g, b) float colours. Compares
 * the vertex array path with tiny_200k's immediate mode; each frame
 * shifts the scene by a few pixels with glTranslatef.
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
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

static void frame(int i, int w, int h)
{
    (void)w;
    (void)h;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef((float)(i % 7) - 3.0f, (float)(i % 5) - 2.0f, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, ntri * 3);
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
