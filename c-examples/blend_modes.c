/* blend_modes.c - blend factors and equations, 320x240.
 *
 * Written for the softgl project.  A striped, smoothly shaded background,
 * then a grid of cells, each three overlapping translucent discs (red,
 * green, blue; vertex alpha ramping from 1 at the centre to 0.2 at the
 * rim) drawn with one blend set-up:
 *
 *   row 1: SRC_ALPHA/ONE_MINUS_SRC_ALPHA, ONE/ONE (additive),
 *          DST_COLOR/ZERO (modulate), ONE_MINUS_DST_COLOR/ONE (screen)
 *   row 2: GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT (ONE, ONE),
 *          GL_MIN, GL_MAX
 *   row 3: CONSTANT_COLOR/ONE_MINUS_CONSTANT_COLOR with glBlendColor,
 *          CONSTANT_ALPHA/ONE_MINUS_CONSTANT_ALPHA,
 *          glBlendFuncSeparate (RGB additive, alpha replace),
 *          SRC_ALPHA_SATURATE/ONE
 *
 * Usage: blend_modes OUTPUT.pam */
#include "common.h"
#include <math.h>

static void disc(float cx, float cy, float r, float red, float green, float blue)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(red, green, blue, 1.0f);
    glVertex2f(cx, cy);
    for (int i = 0; i <= 32; i++) {
        double a = 2.0 * 3.14159265358979323846 * i / 32;
        glColor4f(red * 0.8f, green * 0.8f, blue * 0.8f, 0.2f);
        glVertex2f(cx + r * (float)cos(a), cy + r * (float)sin(a));
    }
    glEnd();
}

static void cell(int col, int row)
{
    float x = 40.0f + 80.0f * (float)col + 0.37f, y = 200.0f - 80.0f * (float)row + 0.21f;
    disc(x - 10.0f, y + 6.0f, 22.0f, 1.0f, 0.2f, 0.1f);
    disc(x + 10.0f, y + 6.0f, 22.0f, 0.1f, 0.9f, 0.2f);
    disc(x, y - 11.0f, 22.0f, 0.2f, 0.3f, 1.0f);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.15f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Background: vertical stripes with a vertical gradient and alpha. */
    glBegin(GL_QUADS);
    for (int i = 0; i < 16; i++) {
        float v = (i & 1) ? 0.75f : 0.35f;
        glColor4f(v, v * 0.9f, 0.5f, 0.3f);
        glVertex2f(20.0f * (float)i, 0.0f);
        glVertex2f(20.0f * (float)i + 20.0f, 0.0f);
        glColor4f(v * 0.5f, v, v * 0.7f, 0.9f);
        glVertex2f(20.0f * (float)i + 20.0f, 240.0f);
        glVertex2f(20.0f * (float)i, 240.0f);
    }
    glEnd();
    glEnable(GL_BLEND);
    static const GLenum fac[4][2] = {{GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
                                     {GL_ONE, GL_ONE},
                                     {GL_DST_COLOR, GL_ZERO},
                                     {GL_ONE_MINUS_DST_COLOR, GL_ONE}};
    for (int c = 0; c < 4; c++) {
        glBlendFunc(fac[c][0], fac[c][1]);
        cell(c, 0);
    }
    static const GLenum eqs[4] = {GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    glBlendFunc(GL_ONE, GL_ONE);
    for (int c = 0; c < 4; c++) {
        glBlendEquation(eqs[c]);
        cell(c, 1);
    }
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0.8f, 0.4f, 0.2f, 0.35f);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR);
    cell(0, 2);
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
    cell(1, 2);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ZERO);
    cell(2, 2);
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    cell(3, 2);
    glDisable(GL_BLEND);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "blend_modes: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
