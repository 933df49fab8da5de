/* fill_blend: 10 full-window quads per frame, back to front, depth test
 * (GL_LESS) and GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA blending, a
 * translucent smooth colour per corner (alpha 0.35 .. 0.65): every layer
 * passes the depth test, reads and blends the colour buffer and writes
 * depth. The fill-rate workload of issue 7 ("fill") and issue 5's 10x
 * overdraw of blended quads.
 */
#include "bench.h"

#define LAYERS 10

static void setup(int w, int h)
{
    bench_pixel_projection(w, h);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_SMOOTH);
}

static void frame(int i, int w, int h)
{
    float fw = (float)w, fh = (float)h;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int d = 0; d < LAYERS; d++) {
        float z = -0.9f + 1.8f * (float)d / (float)(LAYERS - 1);
        float t = (float)((d * 3 + i) % 16) / 15.0f;
        glColor4f(t, 0.2f, 1.0f - t, 0.35f);
        glVertex3f(0.0f, 0.0f, z);
        glColor4f(1.0f - t, t, 0.3f, 0.5f);
        glVertex3f(fw, 0.0f, z);
        glColor4f(0.3f, 1.0f - t, t, 0.65f);
        glVertex3f(fw, fh, z);
        glColor4f(t, t, t, 0.5f);
        glVertex3f(0.0f, fh, z);
    }
    glEnd();
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
