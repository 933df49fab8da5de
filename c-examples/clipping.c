/* clipping.c - triangles crossing every clip plane under perspective, 256x256.
 *
 * Written for the softgl project.  What it exercises: clipping against the
 * left, right, bottom and top planes (the clipped edges then lie on the
 * window border), against the near plane (one vertex even lies behind the
 * eye, w < 0, so the triangle must be clipped before the divide), against
 * the far plane, and against two planes at once (a corner), all with smooth
 * colours that must be interpolated correctly at the new vertices.  The
 * background stays the clear colour (black, alpha 0), so the comparison can
 * check that exactly the same pixels are covered.  No depth test: the
 * triangles are drawn in painter's order.
 *
 * Usage: clipping OUTPUT.pam */
#include "common.h"

/* One triangle with a colour per vertex; positions in eye space. */
static void tri(const GLfloat c0[3], GLfloat x0, GLfloat y0, GLfloat z0,
                const GLfloat c1[3], GLfloat x1, GLfloat y1, GLfloat z1,
                const GLfloat c2[3], GLfloat x2, GLfloat y2, GLfloat z2)
{
    glBegin(GL_TRIANGLES);
    glColor3fv(c0);
    glVertex3f(x0, y0, z0);
    glColor3fv(c1);
    glVertex3f(x1, y1, z1);
    glColor3fv(c2);
    glVertex3f(x2, y2, z2);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat R[3] = {1.0f, 0.15f, 0.1f}, G[3] = {0.1f, 1.0f, 0.2f};
    static const GLfloat B[3] = {0.15f, 0.2f, 1.0f}, Y[3] = {1.0f, 0.9f, 0.1f};
    static const GLfloat C[3] = {0.1f, 0.9f, 0.9f}, M[3] = {0.9f, 0.1f, 0.9f};
    static const GLfloat W[3] = {1.0f, 1.0f, 1.0f};

    Example ex = example_begin(argc, argv, 256, 256);

    /* Symmetric frustum: at depth z (negative, eye space) the visible
     * square is |x|,|y| <= -z/2; near plane at z = -2, far at z = -12. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* At z = -6 the window spans |x|,|y| <= 3. */
    /* Left plane: sticks out of the left border. */
    tri(R, -5.0f, 0.4f, -6.0f, G, -1.8f, 1.3f, -6.0f, B, -2.2f, -0.2f, -6.0f);
    /* Right plane. */
    tri(Y, 1.9f, -0.7f, -6.0f, C, 6.5f, -0.1f, -6.0f, M, 2.3f, 0.6f, -6.0f);
    /* Top plane. */
    tri(G, -0.6f, 1.6f, -6.0f, B, 0.9f, 2.1f, -6.0f, R, 0.2f, 5.0f, -6.0f);
    /* Bottom plane, and tilted in depth. */
    tri(C, -0.2f, -1.4f, -5.0f, M, 1.1f, -8.0f, -7.0f, Y, -1.3f, -2.0f, -6.5f);
    /* Corner: crosses the left and the bottom plane at once. */
    tri(W, -1.5f, -1.6f, -6.0f, R, -5.0f, -2.5f, -6.0f, B, -2.0f, -6.0f, -6.0f);
    /* A quad crossing right and top, drawn as GL_QUADS. */
    glBegin(GL_QUADS);
    glColor3fv(M);
    glVertex3f(1.9f, 1.8f, -6.0f);
    glColor3fv(Y);
    glVertex3f(4.5f, 2.2f, -6.0f);
    glColor3fv(G);
    glVertex3f(4.0f, 4.5f, -6.0f);
    glColor3fv(C);
    glVertex3f(2.2f, 4.0f, -6.0f);
    glEnd();

    /* Near plane: a floor-like triangle that runs from far in front of the
     * viewer to behind the eye (z = +1.5 is behind it: w = -z < 0). */
    tri(R, -0.9f, -0.9f, -9.0f, G, 0.7f, -1.0f, -9.5f, B, 0.1f, -0.5f, 1.5f);
    /* Near plane again, entirely in front of the eye but one vertex between
     * the eye and the near plane (z = -1). */
    tri(Y, -1.2f, 0.2f, -3.0f, C, -0.5f, 0.9f, -1.0f, M, -0.3f, 0.1f, -4.0f);

    /* Far plane: reaches from z = -8 to z = -24 (far = -12); what is left
     * is a quadrilateral whose upper edge is the far plane. */
    tri(C, -2.0f, 1.0f, -8.0f, W, 3.0f, 3.6f, -24.0f, R, 2.4f, -0.4f, -8.0f);
    /* Far and right plane together, meeting in a corner at z = -12. */
    tri(B, 3.5f, -1.5f, -8.0f, G, 10.0f, -2.0f, -16.0f, Y, 2.5f, -3.0f, -10.0f);

    return example_end(&ex);
}
