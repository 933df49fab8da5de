/* depth_cubes.c - three interpenetrating coloured cubes in perspective, 320x240.
 *
 * Written for the softgl project.  What it exercises: glFrustum perspective,
 * glTranslate/glRotate/glScale on the modelview stack, glPush/PopMatrix,
 * GL_DEPTH_TEST with GL_LESS, a 24-bit depth buffer cleared with
 * glClearDepth, perspective-correct colour interpolation across large faces,
 * and the intersection lines where the cubes pass through each other.
 * One cube is flat shaded (one colour per face), the others smooth (colour =
 * corner position in the RGB cube).  No culling: the back faces are drawn
 * too and must lose the depth test.
 *
 * Usage: depth_cubes OUTPUT.pam */
#include "common.h"

/* Corners of the unit cube [-1,1]^3 and its six faces (counter-clockwise
 * seen from outside). */
static const GLfloat corner[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},
};
static const int face[6][4] = {
    {4, 5, 6, 7}, /* +z */
    {1, 0, 3, 2}, /* -z */
    {5, 1, 2, 6}, /* +x */
    {0, 4, 7, 3}, /* -x */
    {7, 6, 2, 3}, /* +y */
    {0, 1, 5, 4}, /* -y */
};

/* Smooth cube: each corner gets the colour of its position in the RGB cube. */
static void smooth_cube(void)
{
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        for (int i = 0; i < 4; i++) {
            const GLfloat *p = corner[face[f][i]];
            glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f + 0.5f * p[2]);
            glVertex3fv(p);
        }
    }
    glEnd();
}

/* Flat cube: GL_FLAT takes a quad's colour from its last vertex, so setting
 * the colour once per face, before its first vertex, colours the face. */
static void flat_cube(void)
{
    static const GLubyte col[6][3] = {
        {230, 60, 60}, {60, 230, 60}, {60, 60, 230},
        {230, 230, 60}, {60, 230, 230}, {230, 60, 230},
    };
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        glColor3ubv(col[f]);
        for (int i = 0; i < 4; i++)
            glVertex3fv(corner[face[f][i]]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    /* 4:3 frustum, near plane 2 units in front of the eye. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -9.0f); /* the "camera" */
    glRotatef(18.0f, 1.0f, 0.0f, 0.0f);

    glClearColor(0.05f, 0.05f, 0.12f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* Cube A: at the centre, turned about a skew axis. */
    glPushMatrix();
    glRotatef(37.0f, 0.3f, 1.0f, 0.2f);
    smooth_cube();
    glPopMatrix();

    /* Cube B: flat, shifted right and towards the viewer, passing through A. */
    glPushMatrix();
    glTranslatef(1.1f, 0.4f, 0.7f);
    glRotatef(-52.5f, 1.0f, 0.2f, 0.0f);
    glRotatef(14.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    flat_cube();
    glPopMatrix();

    /* Cube C: stretched into a bar, pierces A from the left, tilted. */
    glPushMatrix();
    glTranslatef(-1.3f, -0.5f, 0.2f);
    glRotatef(28.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(-33.0f, 0.0f, 1.0f, 0.0f);
    glScalef(1.9f, 0.35f, 0.45f);
    smooth_cube();
    glPopMatrix();

    return example_end(&ex);
}
