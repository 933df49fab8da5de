/* offset_logic.c - polygon offset and logic ops, 320x240.
 *
 * Written for the softgl project.  Left half: three tilted, depth-tested
 * planes in perspective, each overdrawn with coplanar decal stripes; the
 * decals use glPolygonOffset(-1, -1), (-2, 0) and (0, -4) with
 * GL_POLYGON_OFFSET_FILL, so they win the depth test (without the offset
 * they would z-fight).  Right half: the sixteen glLogicOp operations
 * (GL_COLOR_LOGIC_OP), each a small quad with a colour gradient drawn over
 * a two-colour background cell.
 *
 * Usage: offset_logic OUTPUT.pam */
#include "common.h"

static void plane(float tilt, float y, int decal)
{
    glPushMatrix();
    glTranslatef(-0.55f, y, -3.0f);
    glRotatef(tilt, 1.0f, 0.3f, 0.0f);
    glBegin(GL_QUADS);
    if (!decal) {
        glColor3f(0.3f, 0.35f, 0.5f);
        glVertex3f(-0.8f, -0.3f, 0.0f);
        glVertex3f(0.8f, -0.3f, 0.0f);
        glVertex3f(0.8f, 0.3f, 0.0f);
        glVertex3f(-0.8f, 0.3f, 0.0f);
    } else {
        for (int i = 0; i < 6; i++) {
            float x0 = -0.75f + 0.26f * (float)i;
            glColor3f(0.95f, 0.6f + 0.05f * (float)i, 0.2f);
            glVertex3f(x0, -0.25f, 0.0f);
            glVertex3f(x0 + 0.12f, -0.25f, 0.0f);
            glVertex3f(x0 + 0.12f, 0.25f, 0.0f);
            glVertex3f(x0, 0.25f, 0.0f);
        }
    }
    glEnd();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const float offs[3][2] = {{-1.0f, -1.0f}, {-2.0f, 0.0f}, {0.0f, -4.0f}};
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 3; i++) {
        float tilt = 20.0f + 25.0f * (float)i, y = 0.75f - 0.75f * (float)i;
        plane(tilt, y, 0);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(offs[i][0], offs[i][1]);
        plane(tilt, y, 1);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glDisable(GL_DEPTH_TEST);

    /* Right half: logic ops in a 4x4 grid. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int op = 0; op < 16; op++) {
        float x = 162.3f + 39.0f * (float)(op % 4), y = 182.2f - 58.0f * (float)(op / 4);
        glBegin(GL_QUADS);
        glColor3f(0.8f, 0.2f, 0.6f);
        glVertex2f(x, y);
        glVertex2f(x + 18, y);
        glVertex2f(x + 18, y + 50);
        glVertex2f(x, y + 50);
        glColor3f(0.2f, 0.7f, 0.3f);
        glVertex2f(x + 18, y);
        glVertex2f(x + 36, y);
        glVertex2f(x + 36, y + 50);
        glVertex2f(x + 18, y + 50);
        glEnd();
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_CLEAR + (GLenum)op);
        glBegin(GL_QUADS);
        glColor3f(1.0f, 0.5f, 0.0f);
        glVertex2f(x + 4, y + 8);
        glColor3f(0.0f, 0.5f, 1.0f);
        glVertex2f(x + 32, y + 8);
        glColor3f(0.5f, 1.0f, 0.5f);
        glVertex2f(x + 32, y + 42);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(x + 4, y + 42);
        glEnd();
        glDisable(GL_COLOR_LOGIC_OP);
    }

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "offset_logic: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
