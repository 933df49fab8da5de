/* accum_blur.c - the accumulation buffer (GL 1.5 §4.2.4): motion blur
 * (8 frames of a moving object, GL_LOAD then GL_ACCUM 1/8), depth of field
 * (jittered frustum eye positions), GL_MULT and GL_ADD on the buffer,
 * GL_RETURN with values above 1, a scissored glClear of the accumulation
 * buffer, and a colour-masked return.  Written for the softgl project.
 *
 * The context has a 16-bit accumulation buffer (OSMesaCreateContextExt's
 * accumBits), which common.h's example_begin does not ask for. */
#include "common.h"
#include <math.h>

#define W 256
#define H 192

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A small scene of three depth-sorted quads in perspective; the eye is
 * moved by (dx, dy) on the focal plane z = -4 (depth-of-field jitter). */
static void dof_frame(float dx, float dy)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const float n = 1.0f, focus = 4.0f;
    glFrustum(-0.5 - dx * n / focus, 0.5 - dx * n / focus, -0.4 - dy * n / focus,
              0.4 - dy * n / focus, n, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(-dx, -dy, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    const float z[3] = {-2.5f, -4.0f, -7.0f};
    const float c[3][3] = {{1.0f, 0.3f, 0.2f}, {0.2f, 1.0f, 0.3f}, {0.3f, 0.4f, 1.0f}};
    for (int i = 0; i < 3; i++) {
        glColor3fv(c[i]);
        float s = 0.35f * (-z[i]) / 4.0f;
        float cx = (i - 1) * 0.45f * (-z[i]) / 4.0f;
        glBegin(GL_QUADS);
        glVertex3f(cx - s, -s, z[i]);
        glVertex3f(cx + s, -s, z[i]);
        glVertex3f(cx + s, s, z[i]);
        glVertex3f(cx - s, s, z[i]);
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    Example ex;
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT.pam\n", argv[0]);
        return 2;
    }
    ex.out_path = argv[1];
    ex.width = W;
    ex.height = H;
    ex.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    ex.pixels = calloc(W * H, 4);
    if (!ex.ctx || !ex.pixels || !OSMesaMakeCurrent(ex.ctx, ex.pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "context setup failed\n");
        return 1;
    }
    GLint bits = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    if (bits < 16) {
        fprintf(stderr, "no 16-bit accumulation buffer (%d)\n", bits);
        return 1;
    }

    /* 1. Motion blur, left half: 8 frames of a bar sweeping right. */
    glViewport(0, 0, W, H);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 96, 128, 96);
    ortho();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    for (int f = 0; f < 8; f++) {
        glClear(GL_COLOR_BUFFER_BIT);
        float x = 16.0f + f * 9.3f;
        glColor3f(1.0f, 0.8f, 0.2f);
        quad(x, 110.0f, x + 14.0f, 180.0f);
        glColor3f(0.2f, 0.9f, 1.0f);
        quad(20.0f, 130.0f + f * 3.7f, 110.0f, 138.0f + f * 3.7f);
        glAccum(f == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);

    /* 2. Depth of field, right top: 6 jittered eye positions. */
    glViewport(128, 96, 128, 96);
    glScissor(128, 96, 128, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    for (int f = 0; f < 6; f++) {
        float a = 6.2831853f * f / 6.0f;
        dof_frame(0.12f * cosf(a), 0.12f * sinf(a));
        glAccum(f == 0 ? GL_LOAD : GL_ACCUM, 1.0f / 6.0f);
    }
    glAccum(GL_RETURN, 1.0f);

    /* 3. Bottom left: LOAD at 0.25, MULT 1.5, ADD 0.05, RETURN 2.5 (> 1). */
    glViewport(0, 0, W, H);
    ortho();
    glScissor(0, 0, 128, 96);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(8, 8);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(120, 8);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(64, 90);
    glEnd();
    glAccum(GL_LOAD, 0.25f);
    glAccum(GL_MULT, 1.5f);
    glAccum(GL_ADD, 0.05f);
    glAccum(GL_RETURN, 2.5f);

    /* 4. Bottom right: a clear of the accumulation buffer to a colour with
     *    a negative channel inside a smaller scissor box, GL_ACCUM of a
     *    gradient on top, then a return with red masked off. */
    glScissor(128, 0, 128, 96);
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearAccum(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(150, 20, 80, 56);
    glClearAccum(0.5f, -0.2f, 0.1f, 1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glScissor(128, 0, 128, 96);
    glBegin(GL_QUADS);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(128, 0);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(256, 0);
    glColor3f(0.2f, 1.0f, 1.0f);
    glVertex2f(256, 96);
    glColor3f(0.0f, 0.3f, 0.6f);
    glVertex2f(128, 96);
    glEnd();
    glAccum(GL_ACCUM, 0.5f);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.25f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);

    return example_end(&ex);
}
