/* random_states.c - 64 cells, each drawn under its own random raster and
 * per-fragment state, for what no hand-written scene thinks to combine.
 *
 * An 8 x 8 grid of 48 x 48 viewports (384 x 384). A fixed linear
 * congruential generator decides, per cell: ortho or perspective, a tilt;
 * flat or smooth shading; blending (any source and destination factor of
 * GL 1.5 Table 4.1/4.2, the five equations, a blend colour); the depth
 * function and mask; the alpha test; a logic op; a colour mask; fog (all
 * three modes, a colour); the stencil test with random functions and
 * operations; polygon mode POINT or LINE; face culling; line width 1-4,
 * line stipple, point size 1-6, smooth points and lines (under perspective
 * too); and the primitive
 * (all ten modes; quads and polygons are kept convex, whose decomposition
 * GL leaves to the implementation otherwise) of 12 random vertices with
 * random colours. Every cell first lays down a random background quad, so
 * blending and the depth test have something to work on. Wide points and
 * lines may reach past their cell: the viewport does not scissor (GL 1.5
 * §2.11).
 *
 * Written for the softgl project. */
#include "common.h"
#include <math.h>

#define W 384
#define H 384
#define CELLS 8
#define N(a) (int)(sizeof(a) / sizeof((a)[0]))

static unsigned seed = 20261217u;

static unsigned rnd(void)
{
    seed = seed * 1103515245u + 12345u;
    return (seed >> 16) & 0x7fff;
}

static float frnd(void) { return (float)rnd() / 32767.0f; }

static GLenum pick(const GLenum *a, int n) { return a[rnd() % (unsigned)n]; }

static const GLenum src_factors[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
    GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};
/* The destination factors: the source ones but GL_SRC_ALPHA_SATURATE. */
static const GLenum dst_factors[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
    GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
    GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};
static const GLenum equations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT,
                                   GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
static const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                               GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const GLenum logic_ops[] = {
    GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP,
    GL_XOR, GL_OR, GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE,
    GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET};
static const GLenum stencil_ops[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                                     GL_DECR, GL_INVERT};
static const GLenum fog_modes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
static const GLenum prims[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP,
                               GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                               GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

/* 12 vertices of the cell's primitive with random colours; for quads and
 * polygons they go round a circle (convex), else anywhere in [-1.1, 1.1]. */
static void draw_prim(GLenum mode)
{
    const int nv = 12;
    int convex = mode == GL_QUADS || mode == GL_POLYGON;
    glBegin(mode);
    for (int v = 0; v < nv; v++) {
        float x, y;
        if (convex) {
            /* Quads: each quad a quarter-turn sector of its own circle. */
            int k = mode == GL_QUADS ? v % 4 : v;
            int n = mode == GL_QUADS ? 4 : nv;
            float a = 6.2831853f * ((float)k + 0.8f * frnd()) / (float)n;
            float r = 0.4f + 0.7f * frnd();
            float cx = mode == GL_QUADS ? 0.3f * (float)(v / 4) - 0.3f : 0.0f;
            x = cx + r * cosf(a);
            y = r * sinf(a);
        } else {
            x = frnd() * 2.2f - 1.1f;
            y = frnd() * 2.2f - 1.1f;
        }
        glColor4f(frnd(), frnd(), frnd(), frnd());
        glVertex3f(x, y, frnd() * 1.6f - 0.8f);
    }
    glEnd();
}

static void cell_state(void)
{
    glShadeModel(rnd() & 1 ? GL_FLAT : GL_SMOOTH);
    if (rnd() % 3) {
        glEnable(GL_BLEND);
        GLenum s = pick(src_factors, N(src_factors));
        GLenum d = pick(dst_factors, N(dst_factors));
        glBlendFunc(s, d);
        glBlendEquation(pick(equations, N(equations)));
        glBlendColor(frnd(), frnd(), frnd(), frnd());
    }
    if (rnd() % 2) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(pick(funcs, N(funcs)));
        glDepthMask(rnd() & 1);
    }
    if (rnd() % 4 == 0) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(pick(funcs, N(funcs)), frnd());
    }
    if (rnd() % 6 == 0) {
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(pick(logic_ops, N(logic_ops)));
    }
    if (rnd() % 6 == 0)
        glColorMask(rnd() & 1, rnd() & 1, rnd() & 1, rnd() & 1);
    if (rnd() % 4 == 0) {
        GLfloat c[4] = {frnd(), frnd(), frnd(), frnd()};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, pick(fog_modes, N(fog_modes)));
        glFogf(GL_FOG_DENSITY, frnd());
        glFogf(GL_FOG_START, 1.5f);
        glFogf(GL_FOG_END, 3.5f);
        glFogfv(GL_FOG_COLOR, c);
    }
    if (rnd() % 5 == 0) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(pick(funcs, N(funcs)), (GLint)(rnd() % 4), 0xff);
        glStencilOp(pick(stencil_ops, N(stencil_ops)), pick(stencil_ops, N(stencil_ops)),
                    pick(stencil_ops, N(stencil_ops)));
    }
    if (rnd() % 5 == 0)
        glPolygonMode(GL_FRONT_AND_BACK, rnd() & 1 ? GL_LINE : GL_POINT);
    if (rnd() % 5 == 0) {
        glEnable(GL_CULL_FACE);
        glCullFace(rnd() & 1 ? GL_FRONT : GL_BACK);
    }
    glLineWidth((float)(1 + rnd() % 4));
    glPointSize((float)(1 + rnd() % 6));
    if (rnd() % 5 == 0) {
        glEnable(GL_LINE_STIPPLE);
        glLineStipple((GLint)(1 + rnd() % 3), (GLushort)(rnd() | 1));
    }
    if (rnd() % 6 == 0)
        glEnable(GL_POINT_SMOOTH);
    if (rnd() % 6 == 0)
        glEnable(GL_LINE_SMOOTH);
}

static void reset_state(void)
{
    static const GLenum caps[] = {GL_BLEND, GL_DEPTH_TEST, GL_ALPHA_TEST,
                                  GL_COLOR_LOGIC_OP, GL_FOG, GL_STENCIL_TEST,
                                  GL_CULL_FACE, GL_LINE_STIPPLE, GL_POINT_SMOOTH,
                                  GL_LINE_SMOOTH};
    for (int i = 0; i < N(caps); i++)
        glDisable(caps[i]);
    glDepthMask(GL_TRUE);
    glColorMask(1, 1, 1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glBlendEquation(GL_FUNC_ADD);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    glClearColor(0.2f, 0.3f, 0.4f, 0.5f);
    glClearStencil(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    const int cw = W / CELLS, ch = H / CELLS;
    for (int cy = 0; cy < CELLS; cy++)
        for (int cx = 0; cx < CELLS; cx++) {
            glViewport(cx * cw, cy * ch, cw, ch);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            if (rnd() & 1)
                glFrustum(-1, 1, -1, 1, 1, 5);
            else
                glOrtho(-1, 1, -1, 1, 1, 5);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glTranslatef(0, 0, -2.5f);
            glRotatef(frnd() * 60 - 30, frnd(), frnd(), frnd());
            /* The background: covers the cell (clipped to it). */
            glColor4f(frnd(), frnd(), frnd(), frnd());
            glBegin(GL_QUADS);
            glVertex2f(-2, -2);
            glVertex2f(2, -2);
            glVertex2f(2, 2);
            glVertex2f(-2, 2);
            glEnd();
            cell_state();
            draw_prim(pick(prims, N(prims)));
            reset_state();
        }
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "random_states: unexpected GL error\n");
        return 1;
    }
    return example_end(&ex);
}
