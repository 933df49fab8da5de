/* mesh_strips: a 3D torus of 256 x 200 quads drawn as 256 GL_TRIANGLE_STRIPs
 * (102 400 triangles), smooth per-vertex colours, unlit, perspective
 * (glFrustum), rotating a few degrees each frame (glRotatef), depth test on
 * (GL_LESS), back faces culled (GL_CULL_FACE, about half the triangles).
 * The torus fills most of the window at every size. Exercises the full
 * vertex path (modelview + projection, culling, clipping of the near parts
 * is not needed: the torus stays inside the frustum) plus depth-tested fill.
 */
#include "bench.h"
#include <math.h>

#define RINGS 256 /* strips around the big circle */
#define SIDES 200 /* quads per strip, around the tube */
#define NV ((SIDES + 1) * 2)

static float *pos; /* RINGS * NV * (x, y, z) */
static float *col; /* RINGS * NV * (r, g, b) */

static void torus_point(int ring, int side, float *p, float *c)
{
    const float R = 1.0f, r = 0.42f, two_pi = 6.2831853f;
    float u = two_pi * (float)(ring % RINGS) / (float)RINGS;
    float v = two_pi * (float)(side % SIDES) / (float)SIDES;
    p[0] = (R + r * cosf(v)) * cosf(u);
    p[1] = (R + r * cosf(v)) * sinf(u);
    p[2] = r * sinf(v);
    c[0] = 0.5f + 0.5f * cosf(u * 3.0f);
    c[1] = 0.5f + 0.5f * sinf(v * 2.0f);
    c[2] = 0.5f + 0.5f * cosf(u + v);
}

static void setup(int w, int h)
{
    pos = bench_alloc(sizeof(float) * RINGS * NV * 3);
    col = bench_alloc(sizeof(float) * RINGS * NV * 3);
    for (int ring = 0; ring < RINGS; ring++) {
        for (int s = 0; s <= SIDES; s++) {
            int k = ring * NV + s * 2;
            torus_point(ring + 1, s, pos + 3 * k, col + 3 * k);
            torus_point(ring, s, pos + 3 * (k + 1), col + 3 * (k + 1));
        }
    }
    double aspect = (double)w / (double)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
}

static void frame(int i, int w, int h)
{
    (void)w;
    (void)h;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(3.0f * (float)i, 1.0f, 0.6f, 0.2f);
    glScalef(1.0f, 1.0f, 1.0f);
    for (int ring = 0; ring < RINGS; ring++) {
        const float *p = pos + 3 * ring * NV, *c = col + 3 * ring * NV;
        glBegin(GL_TRIANGLE_STRIP);
        for (int k = 0; k < NV; k++) {
            glColor3f(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
            glVertex3f(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
        }
        glEnd();
    }
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
