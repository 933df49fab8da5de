/* tex_copy.c - textures copied from the framebuffer, 256x256.
 *
 * Written for the softgl project.  First a small scene is drawn in the
 * bottom-left 64x64 corner (depth-tested smooth triangles over a flat
 * square) and a 4-pixel checker of quads in a 32x32 square beside it
 * (x 70..102).  Then:
 *
 *   - glCopyTexImage2D(GL_RGB, 0, 0, 64, 64) makes texture A; drawn
 *     magnified (LINEAR) at the top left;
 *   - glCopyTexSubImage2D copies a 29x13 piece of the checker, from the odd
 *     window position (71, 3), into A at the odd offset (17, 9); A drawn
 *     again, turned 20 degrees, at the top right: the copy is visible there
 *     but not in the first drawing;
 *   - glCopyTexImage2D(GL_RGBA) of the 128x128 top-left of the window (the
 *     first drawing and the clear colour around it) makes texture B, drawn
 *     on a receding plane at the bottom right;
 *   - glCopyTexImage1D of the window row y = 21 (through the small scene)
 *     and glCopyTexSubImage1D of 20 pixels of row 5 of the checker to
 *     offset 40, drawn as a vertical strip of horizontal bands.
 *
 * Usage: tex_copy OUTPUT.pam */
#include "common.h"

static void tquad(const float v[4][2], float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2fv(v[0]);
    glTexCoord2f(s1, t0);
    glVertex2fv(v[1]);
    glTexCoord2f(s1, t1);
    glVertex2fv(v[2]);
    glTexCoord2f(s0, t1);
    glVertex2fv(v[3]);
    glEnd();
}

static void linear(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.15f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Source scene. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.85f, 0.2f);
    glRectf(6.3f, 6.3f, 50.7f, 44.1f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.1f, 0.1f);
    glVertex3f(2.2f, 60.1f, 0.5f);
    glColor3f(0.1f, 1.0f, 0.1f);
    glVertex3f(30.4f, 2.7f, 0.5f);
    glColor3f(0.1f, 0.2f, 1.0f);
    glVertex3f(61.8f, 50.3f, -0.5f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(40.1f, 62.0f, 0.2f);
    glColor3f(0.0f, 0.6f, 0.6f);
    glVertex3f(20.3f, 20.6f, 0.2f);
    glColor3f(0.9f, 0.2f, 0.9f);
    glVertex3f(62.5f, 14.9f, 0.2f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            if ((x ^ y) & 1)
                glColor3f(0.95f, 0.95f, 0.95f);
            else
                glColor3f(0.1f, 0.3f, 0.8f);
            float x0 = 70.0f + 4.0f * (float)x, y0 = 4.0f * (float)y;
            glVertex2f(x0, y0);
            glVertex2f(x0 + 4.0f, y0);
            glVertex2f(x0 + 4.0f, y0 + 4.0f);
            glVertex2f(x0, y0 + 4.0f);
        }
    glEnd();

    GLuint tex[3];
    glGenTextures(3, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    /* A: copy, draw. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 64, 64, 0);
    linear(GL_TEXTURE_2D);
    static const float va[4][2] = {{4.37f, 132.21f}, {124.37f, 132.21f}, {124.37f, 252.21f}, {4.37f, 252.21f}};
    tquad(va, 0.0f, 0.0f, 1.0f, 1.0f);

    /* A: sub-copy, draw turned. */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 17, 9, 71, 3, 29, 13);
    static const float vb[4][2] = {{148.1f, 142.3f}, {240.6f, 158.7f}, {224.2f, 251.2f}, {131.7f, 234.8f}};
    tquad(vb, 0.0f, 0.0f, 1.0f, 1.0f);

    /* B: copy of the top-left 128x128 (RGBA), drawn in perspective. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 128, 128, 128, 0);
    linear(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(112.4f, 6.3f);
    glTexCoord4f(1.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(250.6f, 6.3f);
    glTexCoord4f(0.45f, 0.45f, 0.0f, 0.45f); /* (1, 1) with q = 0.45: the far edge is narrower */
    glVertex2f(218.9f, 118.7f);
    glTexCoord4f(0.0f, 0.45f, 0.0f, 0.45f);
    glVertex2f(146.1f, 118.7f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* 1D: a row through the small scene, then part of a checker row. */
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 21, 64, 0);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 40, 73, 5, 20);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    glTexCoord1f(0.0f);
    glVertex2f(80.3f, 40.2f);
    glVertex2f(104.3f, 40.2f);
    glTexCoord1f(1.0f);
    glVertex2f(104.3f, 129.8f);
    glVertex2f(80.3f, 129.8f);
    glEnd();
    glDisable(GL_TEXTURE_1D);

    glDeleteTextures(3, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_copy: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
