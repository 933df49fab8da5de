/* points_attenuation.c - glPointParameter size attenuation, 320x240.
 *
 * Written for the softgl project.  Left: a perspective grid of points
 * receding from z = -2 to z = -30 with GL_POINT_DISTANCE_ATTENUATION
 * (0.2, 0.05, 0.004), so the size falls with the eye depth (Mesa uses
 * |z_eye|), point size 24; a row off the axis at the same depths shows
 * that only the depth counts.  Middle: the same with GL_POINT_SIZE_MIN 4
 * and GL_POINT_SIZE_MAX 9 clamping the attenuated size, and a row with
 * min > max.  Right: a large point size with GL_POINT_FADE_THRESHOLD_SIZE
 * 20 and alpha blending over stripes (without multisampling the fade of
 * §3.12 does not apply: the derived size is used as it is), and
 * unattenuated points clamped by the min/max range.  Bottom: attenuated
 * points with depth test through a tilted quad and fog.
 *
 * Usage: points_attenuation OUTPUT.pam */
#include "common.h"

static void grid(float x0, float size)
{
    glPointSize(size);
    glBegin(GL_POINTS);
    for (int j = 0; j < 8; j++) {
        float z = -2.0f - 4.0f * (float)j;
        for (int i = 0; i < 4; i++) {
            float x = (x0 + 0.35f * (float)i) * -z * 0.5f;
            glColor4f(0.3f + 0.2f * (float)i, 1.0f - 0.1f * (float)j, 0.4f, 0.8f);
            glVertex3f(x, (1.8f - 0.3f * (float)j) * -z * 0.5f + 0.3f, z);
        }
    }
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Stripes under the right-hand column for the blended points. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; i++) {
        glColor3f(i % 2 ? 0.7f : 0.2f, 0.3f, i % 2 ? 0.2f : 0.6f);
        glRectf(215.0f + 12.5f * (float)i, 70.0f, 227.5f + 12.5f * (float)i, 240.0f);
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.33, 1.33, -1, 1, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat att[3] = {0.2f, 0.05f, 0.004f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    grid(-1.9f, 10.0f);

    /* Clamped by the parameter range. */
    glPointParameterf(GL_POINT_SIZE_MIN, 4.0f);
    glPointParameteri(GL_POINT_SIZE_MAX, 9);
    grid(-0.3f, 10.0f);
    /* min > max: undefined by the spec; Mesa's MAX-then-MIN order. */
    glPointParameterf(GL_POINT_SIZE_MIN, 12.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 3.0f);
    glPointSize(10.0f);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(-2.2f, -1.5f, -2.0f);
    glVertex3f(-1.9f, -1.5f, -2.0f);
    glEnd();
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);

    /* Fade threshold with blending: no effect without multisampling. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 20.0f);
    glPointSize(16.0f);
    glBegin(GL_POINTS);
    for (int j = 0; j < 6; j++) {
        float z = -2.0f - 5.0f * (float)j;
        glColor4f(1.0f, 0.9f, 0.3f, 0.6f);
        glVertex3f(1.1f * -z * 0.5f, (1.7f - 0.36f * (float)j) * -z * 0.5f + 0.2f, z);
    }
    glEnd();
    glDisable(GL_BLEND);

    /* Unattenuated sizes clamped by GL_POINT_SIZE_MIN/MAX. */
    GLfloat one[3] = {1.0f, 0.0f, 0.0f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, one);
    glPointParameterf(GL_POINT_SIZE_MIN, 3.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 6.0f);
    for (int i = 0; i < 5; i++) {
        glPointSize(1.0f + 2.5f * (float)i);
        glBegin(GL_POINTS);
        glColor3f(0.2f, 0.8f, 1.0f);
        glVertex3f(0.55f + 0.14f * (float)i, -1.1f, -2.0f);
        glEnd();
    }
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);

    /* Depth test and fog with attenuated points. */
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.45f, 0.45f, 0.52f);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.2f, -3.0f);
    glVertex3f(1.0f, -1.2f, -3.0f);
    glVertex3f(1.0f, -0.4f, -6.0f);
    glVertex3f(-1.0f, -0.4f, -6.0f);
    glEnd();
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.12f);
    GLfloat fogc[4] = {0.08f, 0.08f, 0.12f, 1.0f};
    glFogfv(GL_FOG_COLOR, fogc);
    glPointSize(12.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; i++) {
        float z = -2.5f - 0.45f * (float)i;
        glColor3f(1.0f, 0.3f + 0.07f * (float)i, 0.2f);
        glVertex3f(-0.9f + 0.2f * (float)i, -0.95f + 0.08f * (float)i, z);
    }
    glEnd();
    glDisable(GL_FOG);
    glDisable(GL_DEPTH_TEST);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "points_attenuation: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
