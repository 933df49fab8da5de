/* overdraw_10x: 10 full-window quads per frame (one glBegin(GL_QUADS)),
 * depth test on (GL_LESS, depth cleared to 1.0), smooth colours (a different
 * colour at each corner of each layer), no culling.
 *
 * Layers are drawn BACK TO FRONT, so every layer passes the depth test and
 * writes colour and depth: 10x overdraw of full shading and depth writes.
 * (overdraw_10x_ftb.c builds the same scene front to back, where 9 of the 10
 * layers fail the depth test.)
 */
#include "bench.h"

#ifndef FRONT_TO_BACK
#define FRONT_TO_BACK 0
#endif
#define LAYERS 10

static void setup(int w, int h)
{
    bench_pixel_projection(w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
}

static void frame(int i, int w, int h)
{
    float fw = (float)w, fh = (float)h;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int k = 0; k < LAYERS; k++) {
        /* depth index d: 0 = farthest ... LAYERS-1 = nearest (glOrtho z = +1 is near) */
        int d = FRONT_TO_BACK ? LAYERS - 1 - k : k;
        float z = -0.9f + 1.8f * (float)d / (float)(LAYERS - 1);
        float t = (float)((d * 3 + i) % 16) / 15.0f;
        glColor3f(t, 0.2f, 1.0f - t);
        glVertex3f(0.0f, 0.0f, z);
        glColor3f(1.0f - t, t, 0.3f);
        glVertex3f(fw, 0.0f, z);
        glColor3f(0.3f, 1.0f - t, t);
        glVertex3f(fw, fh, z);
        glColor3f(t, t, t);
        glVertex3f(0.0f, fh, z);
    }
    glEnd();
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
