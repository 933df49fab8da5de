/* point_sizes.c - non-antialiased point sizes, 256x128.
 *
 * Written for the softgl project.  Rows of points drawn with glPointSize
 * 1, 1.5, 1.75, 2, 2.5, 3, 4, 5.5, 7, 10 and 16.3, at sub-pixel positions
 * (x.0, x.25, x.5, x.75) so the placement rules of odd and even sides
 * show; a smoothly coloured row (the point takes its vertex's colour);
 * one size-12 point clipped by the viewport edge (it is drawn while its
 * centre is inside), and one whose centre is outside (not drawn).
 *
 * Usage: point_sizes OUTPUT.pam */
#include "common.h"

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 128);
    static const float sizes[11] = {1.0f, 1.5f, 1.75f, 2.0f, 2.5f, 3.0f,
                                    4.0f, 5.5f, 7.0f,  10.0f, 16.3f};
    static const float frac[4] = {0.0f, 0.25f, 0.5f, 0.75f};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int i = 0; i < 11; i++) {
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        for (int k = 0; k < 4; k++) {
            glColor3f(0.3f + 0.07f * (float)i, 1.0f - 0.2f * (float)k, 0.5f);
            glVertex2f(12.0f + 22.0f * (float)i + frac[k], 10.0f + 20.0f * (float)k + frac[3 - k]);
        }
        glEnd();
    }
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 20; i++) {
        glColor3f((float)i / 19.0f, 0.2f, 1.0f - (float)i / 19.0f);
        glVertex2f(10.3f + 12.0f * (float)i, 100.6f);
    }
    glEnd();
    glPointSize(12.0f);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex2f(252.6f, 116.4f);
    glVertex2f(258.0f, 60.0f);
    glEnd();

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "point_sizes: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
