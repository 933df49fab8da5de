/* stencil_ops.c - the stencil test and its operations, 320x240.
 *
 * Written for the softgl project.
 *   left:  masking - a star drawn into the stencil buffer only (colour
 *          mask off, GL_REPLACE), then stripes drawn with GL_EQUAL 1 inside
 *          it and a gradient with GL_NOTEQUAL 1 outside;
 *   middle: counting - seven overlapping discs with GL_INCR (one of them
 *          GL_DECR), then the count shown as colours, one full-panel quad
 *          per value with GL_EQUAL k;
 *   right: depth interplay - an occluder drawn with depth, then a larger
 *          quad behind it with stencil ops (KEEP, GL_INCR_WRAP on depth
 *          fail, GL_INVERT on depth pass), masks 0x0F/0x3C, then the
 *          stencil values visualised.
 *
 * Usage: stencil_ops OUTPUT.pam */
#include "common.h"
#include <math.h>

static void disc(float cx, float cy, float r)
{
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (int i = 0; i <= 40; i++) {
        double a = 2.0 * 3.14159265358979323846 * i / 40;
        glVertex2f(cx + r * (float)cos(a), cy + r * (float)sin(a));
    }
    glEnd();
}

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void show_values(float x0, float x1, int n, unsigned mask)
{
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int k = 0; k < n; k++) {
        glStencilFunc(GL_EQUAL, k, mask);
        glColor3f(0.15f + 0.12f * (float)k, 0.9f - 0.1f * (float)k, (k & 1) ? 0.9f : 0.2f);
        rect(x0, 0, x1, 240);
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);

    /* Left: masking. */
    glColorMask(0, 0, 0, 0);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(53.3f, 120.2f);
    for (int i = 0; i <= 10; i++) {
        double a = 3.14159265358979323846 * i / 5.0;
        float r = (i & 1) ? 18.0f : 48.0f;
        glVertex2f(53.3f + r * (float)sin(a), 120.2f + r * (float)cos(a));
    }
    glEnd();
    glColorMask(1, 1, 1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    for (int i = 0; i < 12; i++) {
        glColor3f((i & 1) ? 1.0f : 0.3f, 0.8f, 0.2f);
        rect(0, 20.0f * (float)i, 106, 20.0f * (float)i + 10.0f);
    }
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.6f);
    glVertex2f(0, 0);
    glVertex2f(106, 0);
    glColor3f(0.6f, 0.3f, 0.2f);
    glVertex2f(106, 240);
    glVertex2f(0, 240);
    glEnd();

    /* Middle: counting overlaps. */
    glColorMask(0, 0, 0, 0);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (int i = 0; i < 7; i++) {
        if (i == 5)
            glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
        disc(160.4f + 22.0f * (float)cos(i * 0.9), 120.3f + 30.0f * (float)sin(i * 1.3), 34.0f);
    }
    glColorMask(1, 1, 1, 1);
    show_values(107, 213, 8, 0xFF);

    /* Right: stencil ops with the depth test. */
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.9f, 0.9f, 0.9f);
    glBegin(GL_QUADS);
    glVertex3f(240.2f, 80.3f, 0.5f);
    glVertex3f(300.7f, 80.3f, 0.5f);
    glVertex3f(300.7f, 170.6f, 0.5f);
    glVertex3f(240.2f, 170.6f, 0.5f);
    glEnd();
    glStencilMask(0x0F);
    glStencilFunc(GL_ALWAYS, 0x35, 0x3C);
    glStencilOp(GL_KEEP, GL_INCR_WRAP, GL_INVERT);
    glColor3f(0.3f, 0.5f, 0.9f);
    glBegin(GL_QUADS);
    glVertex3f(222.1f, 50.4f, -0.2f);
    glVertex3f(310.3f, 50.4f, -0.2f);
    glVertex3f(310.3f, 200.2f, -0.2f);
    glVertex3f(222.1f, 200.2f, -0.2f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_EQUAL, 1, 0x0F);
    glColor3f(1.0f, 0.3f, 0.3f);
    rect(214, 0, 320, 60);
    glStencilFunc(GL_EQUAL, 0x0F, 0x0F);
    glColor3f(0.3f, 1.0f, 0.3f);
    rect(214, 0, 320, 240);
    glDisable(GL_STENCIL_TEST);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "stencil_ops: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
