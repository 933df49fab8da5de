/* tex_1d_3d.c - a 1D rainbow ramp and slices of a 3D volume, 320x240.
 *
 * Written for the softgl project.  Top band: a 16-texel GL_RGB rainbow
 * uploaded with glTexImage1D (GL_TEXTURE_1D enabled), on a fan of twelve
 * GL_LINES and a GL_LINE_STRIP zigzag (LINEAR) at the left, and on two
 * quads at the right, GL_NEAREST above (16 visible steps, s from -0.05 to
 * 1.05 with GL_CLAMP_TO_EDGE) and GL_LINEAR below (GL_REPEAT, s from 0.1 to
 * 2.1, so the ramp wraps once with red blending into violet).
 *
 * Bottom: a 16x16x16 GL_RGBA volume by glTexImage3D: red ramp along s,
 * green along t, and a ball of radius ~6.5 texels around the centre in
 * which blue is high and red is low, with a hollow core.  Five quads show
 * slices at r = 0.11, 0.29, 0.47, 0.68, 0.86 (the ball's cross-section
 * grows and shrinks, the core appears in the middle); upper row
 * GL_NEAREST, lower row GL_LINEAR (trilinear: blends across r as well).
 * GL_TEXTURE_3D is enabled together with GL_TEXTURE_1D for the bottom
 * rows: the 3D target takes precedence.
 *
 * Usage: tex_1d_3d OUTPUT.pam */
#include "common.h"

#define V 16

static void hue(int i, int n, GLubyte *p)
{
    int h = i * 1530 / n; /* 0 .. 1530 = 6 * 255 */
    int seg = h / 255, f = h % 255;
    int r = 0, g = 0, b = 0;
    switch (seg) {
    case 0: r = 255; g = f; break;
    case 1: r = 255 - f; g = 255; break;
    case 2: g = 255; b = f; break;
    case 3: g = 255 - f; b = 255; break;
    case 4: r = f; b = 255; break;
    default: r = 255; b = 255 - f; break;
    }
    p[0] = (GLubyte)r;
    p[1] = (GLubyte)g;
    p[2] = (GLubyte)b;
}

static void quad(float x, float y, float w, float h, float s0, float s1, float r)
{
    glBegin(GL_QUADS);
    glTexCoord3f(s0, 0.0f, r);
    glVertex2f(x, y);
    glTexCoord3f(s1, 0.0f, r);
    glVertex2f(x + w, y);
    glTexCoord3f(s1, 1.0f, r);
    glVertex2f(x + w, y + h);
    glTexCoord3f(s0, 1.0f, r);
    glVertex2f(x, y + h);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static GLubyte ramp[16 * 3], vol[V * V * V * 4];
    for (int i = 0; i < 16; i++)
        hue(i, 16, ramp + 3 * i);
    for (int z = 0; z < V; z++)
        for (int y = 0; y < V; y++)
            for (int x = 0; x < V; x++) {
                GLubyte *p = vol + 4 * ((z * V + y) * V + x);
                float dx = (float)x - 7.5f, dy = (float)y - 7.5f, dz = (float)z - 7.5f;
                float d2 = dx * dx + dy * dy + dz * dz;
                int ball = d2 < 42.0f && d2 > 6.0f;
                p[0] = ball ? 40 : (GLubyte)(20 + 14 * x);
                p[1] = (GLubyte)(20 + 14 * y);
                p[2] = ball ? 240 : (GLubyte)(10 * z);
                p[3] = 255;
            }

    GLuint tex[4];
    glGenTextures(4, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k < 2; k++) {
        glBindTexture(GL_TEXTURE_1D, tex[k]);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
        GLint f = k ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, f);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, k ? GL_REPEAT : GL_CLAMP_TO_EDGE);
        glBindTexture(GL_TEXTURE_3D, tex[2 + k]);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, V, V, V, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, f);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.08f, 0.08f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* 1D: lines (LINEAR texture). */
    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glBegin(GL_LINES);
    for (int i = 0; i < 12; i++) {
        float a = (float)i / 11.0f;
        glTexCoord1f(0.02f);
        glVertex2f(8.37f, 150.0f + 80.0f * a + 0.21f);
        glTexCoord1f(0.98f);
        glVertex2f(100.37f + 20.0f * a, 236.0f - 70.0f * a + 0.21f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 8; i++) {
        glTexCoord1f(0.02f + 0.12f * (float)i);
        glVertex2f(130.37f + 2.0f * (float)i, 153.0f + 10.0f * (float)i + ((i & 1) ? 7.0f : 0.0f) + 0.21f);
    }
    glEnd();

    /* 1D: quads. */
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    quad(150.37f, 200.21f, 164.0f, 34.0f, -0.05f, 1.05f, 0.0f);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    quad(150.37f, 158.21f, 164.0f, 34.0f, 0.1f, 2.1f, 0.0f);

    /* 3D: slices, NEAREST above, LINEAR below; 1D stays enabled. */
    static const float rs[5] = {0.11f, 0.29f, 0.47f, 0.68f, 0.86f};
    glEnable(GL_TEXTURE_3D);
    for (int k = 0; k < 2; k++) {
        glBindTexture(GL_TEXTURE_3D, tex[2 + k]);
        for (int i = 0; i < 5; i++)
            quad(64.0f * (float)i + 2.37f, k ? 4.21f : 78.21f, 60.0f, 70.0f, 0.0f, 1.0f, rs[i]);
    }
    glDisable(GL_TEXTURE_3D);
    glDisable(GL_TEXTURE_1D);

    glDeleteTextures(4, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_1d_3d: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
