/* stencil_multipass: a three-pass frame of the kind shadow-volume and
 * decal programs draw. Pass 1: 40 overlapping discs (triangle fans of 48
 * triangles) write stencil with GL_INCR and no colour (colour mask off),
 * depth test on. Pass 2: a full-window quad drawn where the stencil count
 * is odd (glStencilFunc(GL_EQUAL, 1, 1)), blended over the cleared colour.
 * Pass 3: a full-window quad where the count is >= 2
 * (glStencilFunc(GL_LEQUAL, 2, 0xff)), depth test GL_LEQUAL, additive
 * blending (GL_ONE, GL_ONE). Stencil, depth and blending all at work.
 */
#include "bench.h"
#include <math.h>

#define DISCS 40
#define SEG 48

static float disc[DISCS][3];

static void setup(int w, int h)
{
    bench_pixel_projection(w, h);
    for (int k = 0; k < DISCS; k++) {
        disc[k][0] = bench_frange(0.1f, 0.9f) * (float)w;
        disc[k][1] = bench_frange(0.1f, 0.9f) * (float)h;
        disc[k][2] = bench_frange(0.08f, 0.22f) * (float)(w < h ? w : h);
    }
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glClearStencil(0);
}

static void quad(float w, float h, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(0.0f, 0.0f, z);
    glVertex3f(w, 0.0f, z);
    glVertex3f(w, h, z);
    glVertex3f(0.0f, h, z);
    glEnd();
}

static void frame(int i, int w, int h)
{
    const float pi = 3.14159265f;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* Pass 1: count overlaps in the stencil buffer. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LESS);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (int k = 0; k < DISCS; k++) {
        float cx = disc[k][0] + 4.0f * sinf(0.1f * (float)(i + k));
        float cy = disc[k][1], r = disc[k][2];
        glBegin(GL_TRIANGLE_FAN);
        glVertex3f(cx, cy, 0.0f);
        for (int s = 0; s <= SEG; s++) {
            float a = 2.0f * pi * (float)s / SEG;
            glVertex3f(cx + r * cosf(a), cy + r * sinf(a), 0.0f);
        }
        glEnd();
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    /* Pass 2: odd counts, alpha blended. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glStencilFunc(GL_EQUAL, 1, 1);
    glColor4f(0.9f, 0.5f, 0.2f, 0.6f);
    quad((float)w, (float)h, 0.5f);
    /* Pass 3: two or more, additive. */
    glDepthFunc(GL_LEQUAL);
    glBlendFunc(GL_ONE, GL_ONE);
    glStencilFunc(GL_LEQUAL, 2, 0xff);
    glColor4f(0.1f, 0.2f, 0.4f, 1.0f);
    quad((float)w, (float)h, 0.5f);
    glDisable(GL_BLEND);
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
