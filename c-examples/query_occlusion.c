/* query_occlusion.c - occlusion queries (GL_SAMPLES_PASSED), 256x256.
 *
 * Written for the softgl project.  A depth-tested scene of occluders, then
 * test objects each inside its own glBeginQuery/glEndQuery, with the
 * per-fragment tests that decide which fragments count (GL 1.5 §4.1.7):
 *
 *   q0  a quad entirely behind a wall                       -> 0
 *   q1  a quad half behind the wall                         -> about half
 *   q2  the same quad with colour writes masked off         -> same count
 *   q3  a quad in front of everything, blended              -> its area
 *   q4  a quad through a stencil mask (GL_EQUAL 1)          -> the mask's
 *   q5  a quad with an alpha gradient and GL_GREATER 0.5    -> one half
 *   q6  points and a line strip, partly hidden
 *   q7  a quad clipped by the scissor box
 *   q8  nothing drawn                                       -> 0
 *   q9  the name of q0 begun again around a visible quad: the last result
 *
 * The counts go to stdout, one line per query.  Along the bottom a row of
 * swatches, one per query, is green where the count is > 0 and red where
 * it is 0, with a white bar above it as long as count / 64 pixels, so the
 * image depends on the counts too.
 *
 * Usage: query_occlusion OUTPUT.pam */
/* glGenQueries and the other GL 1.5 entry points from the system gl.h. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define NQ 10

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* Pixel units, y up; z in [-1, 1] with smaller z nearer (depth 0..1). */
    glOrtho(0.0, 256.0, 0.0, 256.0, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);

    GLuint q[NQ];
    glGenQueries(NQ, q);

    /* Occluders: a wall on the left and a pillar on the right, z = 0. */
    glColor3f(0.45f, 0.45f, 0.5f);
    quad(8.0f, 120.0f, 100.0f, 248.0f, 0.0f);
    quad(200.0f, 60.0f, 224.0f, 248.0f, 0.0f);
    /* A stencil mask: two bars, stencil 1, no colour or depth written. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    quad(110.0f, 200.0f, 190.0f, 210.0f, 0.0f);
    quad(110.0f, 225.0f, 190.0f, 231.0f, 0.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);

    /* q0: behind the wall. */
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glColor3f(1.0f, 0.2f, 0.2f);
    quad(20.0f, 200.0f, 60.0f, 240.0f, 0.5f);
    glEndQuery(GL_SAMPLES_PASSED);

    /* q1: half behind it. */
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glColor3f(0.2f, 0.8f, 1.0f);
    quad(70.0f, 130.0f, 130.0f, 170.0f, 0.5f);
    glEndQuery(GL_SAMPLES_PASSED);

    /* q2: the same, colour masked: depth test only (the depth written by
     * q1 is equal, so GL_LEQUAL passes the same fragments again). */
    glDepthFunc(GL_LEQUAL);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    quad(70.0f, 130.0f, 130.0f, 170.0f, 0.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LESS);

    /* q3: in front of everything, blended. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBeginQuery(GL_SAMPLES_PASSED, q[3]);
    glColor4f(1.0f, 0.9f, 0.2f, 0.5f);
    quad(80.0f, 90.0f, 215.0f, 115.0f, -0.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    glDisable(GL_BLEND);

    /* q4: through the stencil mask. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBeginQuery(GL_SAMPLES_PASSED, q[4]);
    glColor3f(0.3f, 1.0f, 0.4f);
    quad(120.0f, 190.0f, 180.0f, 240.0f, 0.2f);
    glEndQuery(GL_SAMPLES_PASSED);
    glDisable(GL_STENCIL_TEST);

    /* q5: alpha test on a left-to-right alpha ramp. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glBeginQuery(GL_SAMPLES_PASSED, q[5]);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.4f, 1.0f, 0.0f);
    glVertex3f(110.0f, 130.0f, 0.2f);
    glColor4f(1.0f, 0.4f, 1.0f, 1.0f);
    glVertex3f(190.0f, 130.0f, 0.2f);
    glVertex3f(190.0f, 180.0f, 0.2f);
    glColor4f(1.0f, 0.4f, 1.0f, 0.0f);
    glVertex3f(110.0f, 180.0f, 0.2f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    glDisable(GL_ALPHA_TEST);

    /* q6: points and a line strip, partly behind the pillar. */
    glBeginQuery(GL_SAMPLES_PASSED, q[6]);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 8; i++)
        glVertex3f(150.5f + 12.0f * i, 75.5f, 0.5f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex3f(140.0f, 64.0f, 0.5f);
    glVertex3f(240.0f, 84.0f, 0.5f);
    glVertex3f(250.0f, 60.0f, 0.5f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);

    /* q7: scissored. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 60, 40, 20);
    glBeginQuery(GL_SAMPLES_PASSED, q[7]);
    glColor3f(0.9f, 0.5f, 0.1f);
    quad(10.0f, 50.0f, 120.0f, 85.0f, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    glDisable(GL_SCISSOR_TEST);

    /* q8: an empty query. */
    glBeginQuery(GL_SAMPLES_PASSED, q[8]);
    glEndQuery(GL_SAMPLES_PASSED);

    /* q9: q0's result is read, then q0 is begun again around a visible
     * 10x10 quad: reading it now gives the new count. */
    GLuint first = 99;
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &first);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glColor3f(0.6f, 0.6f, 1.0f);
    quad(70.0f, 60.0f, 80.0f, 70.0f, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);

    GLuint count[NQ];
    count[0] = first;
    for (int i = 1; i < NQ - 1; i++)
        glGetQueryObjectuiv(q[i], GL_QUERY_RESULT, &count[i]);
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &count[NQ - 1]);
    GLint avail = 0, bits = 0;
    glGetQueryObjectiv(q[3], GL_QUERY_RESULT_AVAILABLE, &avail);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    for (int i = 0; i < NQ; i++)
        printf("q%d %u\n", i, count[i]);
    printf("available after the result %d, counter bits >= 32: %d\n", avail, bits >= 32);

    /* The swatches and bars, drawn without depth test over everything. */
    glDisable(GL_DEPTH_TEST);
    for (int i = 0; i < NQ; i++) {
        float x = 6.0f + 25.0f * i;
        if (count[i] > 0)
            glColor3f(0.1f, 0.85f, 0.2f);
        else
            glColor3f(0.9f, 0.1f, 0.1f);
        glRectf(x, 4.0f, x + 20.0f, 20.0f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glRectf(x + 8.0f, 22.0f, x + 12.0f, 22.0f + (float)count[i] / 64.0f);
    }
    glDeleteQueries(NQ, q);
    return example_end(&ex);
}
