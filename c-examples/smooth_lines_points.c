/* smooth_lines_points.c - GL_LINE_SMOOTH and GL_POINT_SMOOTH, 320x240.
 *
 * Written for the softgl project.  Antialiased lines (coverage in alpha,
 * GL 1.5 §3.4.2) blended with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA over
 * a dark background and over stripes: a fan in every direction at widths
 * 1 .. 6 (fractional ones too), a stippled smooth strip, smooth-shaded and
 * translucent ones; antialiased points (§3.3.2) of sizes 1 .. 24 at
 * sub-pixel positions, opaque and with alpha 0.5, and attenuated smooth
 * points in perspective; a textured smooth line; the alpha test on
 * smooth points' coverage.
 *
 * Usage: smooth_lines_points OUTPUT.pam */
#include "common.h"
#include <math.h>

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.02f, 0.02f, 0.06f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 6; i++) {
        glColor3f(0.25f, 0.25f + 0.1f * (float)(i % 2), 0.3f);
        glRectf(160.0f + 26.0f * (float)i, 120.0f, 173.0f + 26.0f * (float)i, 240.0f);
    }

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    static const float widths[8] = {1.0f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 4.2f, 6.0f};
    for (int i = 0; i < 24; i++) {
        float a = (float)i * 6.2831853f / 24.0f + 0.11f;
        glLineWidth(widths[i % 8]);
        glColor4f(1.0f, 0.6f + 0.015f * (float)i, 0.2f + 0.03f * (float)i, 1.0f);
        glBegin(GL_LINES);
        glVertex2f(80.3f + 10.0f * cosf(a), 180.2f + 10.0f * sinf(a));
        glVertex2f(80.0f + 72.0f * cosf(a), 180.0f + 55.0f * sinf(a));
        glEnd();
    }
    /* Over the stripes: smooth-shaded and translucent lines. */
    for (int i = 0; i < 6; i++) {
        glLineWidth(1.0f + (float)i);
        glBegin(GL_LINE_STRIP);
        glColor4f(1.0f, 0.2f, 0.2f, 1.0f - 0.12f * (float)i);
        glVertex2f(165.5f, 130.0f + 18.0f * (float)i);
        glColor4f(0.2f, 1.0f, 0.3f, 0.9f);
        glVertex2f(240.2f, 140.7f + 17.0f * (float)i);
        glColor4f(0.3f, 0.4f, 1.0f, 0.4f + 0.1f * (float)i);
        glVertex2f(314.0f, 128.0f + 19.0f * (float)i);
        glEnd();
    }
    /* Stippled smooth strip. */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F3F);
    glLineWidth(2.0f);
    glColor4f(0.9f, 0.9f, 1.0f, 1.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(10.5f, 112.0f);
    glVertex2f(90.25f, 100.5f);
    glVertex2f(150.0f, 114.0f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);

    /* A textured smooth line. */
    static unsigned char tex[8 * 4];
    for (int i = 0; i < 8; i++) {
        tex[i * 4 + 0] = (unsigned char)(i * 36);
        tex[i * 4 + 1] = (unsigned char)(255 - i * 30);
        tex[i * 4 + 2] = 128;
        tex[i * 4 + 3] = 255;
    }
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    glLineWidth(3.0f);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glTexCoord1f(0.0f);
    glVertex2f(12.0f, 92.5f);
    glTexCoord1f(1.0f);
    glVertex2f(152.0f, 80.0f);
    glEnd();
    glDisable(GL_TEXTURE_1D);
    glDisable(GL_LINE_SMOOTH);

    /* Smooth points, opaque then half transparent. */
    glEnable(GL_POINT_SMOOTH);
    static const float sizes[10] = {1.0f, 1.5f, 2.0f, 3.0f, 4.0f, 5.5f, 7.0f, 10.0f, 15.0f, 24.0f};
    for (int i = 0; i < 10; i++) {
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        glColor4f(0.3f + 0.07f * (float)i, 0.9f, 1.0f - 0.06f * (float)i, 1.0f);
        glVertex2f(10.0f + 15.0f * (float)i + 0.1f * (float)i, 60.3f);
        glColor4f(1.0f, 0.5f, 0.2f + 0.08f * (float)i, 0.5f);
        glVertex2f(12.7f + 15.0f * (float)i, 30.55f);
        glEnd();
    }
    /* The alpha test on coverage-modulated alpha. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.7f);
    glPointSize(16.0f);
    glBegin(GL_POINTS);
    glColor4f(0.8f, 0.3f, 1.0f, 0.75f);
    glVertex2f(300.4f, 20.2f);
    glEnd();
    glDisable(GL_ALPHA_TEST);

    /* Attenuated smooth points in perspective. */
    glViewport(160, 0, 160, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    GLfloat att[3] = {0.0f, 0.1f, 0.01f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointSize(30.0f);
    glBegin(GL_POINTS);
    for (int j = 0; j < 5; j++)
        for (int i = 0; i < 4; i++) {
            float z = -2.0f - 3.0f * (float)j;
            glColor4f(0.4f + 0.15f * (float)i, 1.0f - 0.15f * (float)j, 0.5f, 0.85f);
            glVertex3f((-0.6f + 0.4f * (float)i) * -z, (-0.5f + 0.1f * (float)j) * -z, z);
        }
    glEnd();
    glDisable(GL_POINT_SMOOTH);
    glDisable(GL_BLEND);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "smooth_lines_points: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
