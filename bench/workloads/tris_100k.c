/* tris_100k: 100 000 smooth-shaded, unlit, independent triangles per frame
 * (one glBegin(GL_TRIANGLES)), depth test off, no culling.
 *
 * The scene is fixed (deterministic random positions) and defined at a
 * reference size of 640x480, where each triangle is about 9-26 px on a side;
 * at other sizes it is scaled with the window (at 1920x1080 triangles are
 * ~3x wider, ~2.25x taller). Each frame shifts the whole scene by a few
 * pixels with glTranslatef so that consecutive frames differ.
 */
#include "bench.h"
#include <math.h>

#define NTRI 100000

static float *pos; /* NTRI * 3 * (x, y) */
static float *col; /* NTRI * 3 * (r, g, b) */

static void setup(int w, int h)
{
    float sx = (float)w / 640.0f, sy = (float)h / 480.0f;
    pos = bench_alloc(sizeof(float) * NTRI * 6);
    col = bench_alloc(sizeof(float) * NTRI * 9);
    for (int t = 0; t < NTRI; t++) {
        float cx = bench_frange(0.0f, 640.0f), cy = bench_frange(0.0f, 480.0f);
        float a0 = bench_frange(0.0f, 6.2831853f);
        for (int v = 0; v < 3; v++) {
            float r = bench_frange(5.0f, 15.0f);
            float a = a0 + 2.0943951f * (float)v + bench_frange(-0.4f, 0.4f);
            pos[t * 6 + v * 2 + 0] = (cx + r * cosf(a)) * sx;
            pos[t * 6 + v * 2 + 1] = (cy + r * sinf(a)) * sy;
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
    for (int t = 0; t < NTRI; t++) {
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
