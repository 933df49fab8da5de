/* tex_shadow.c - two-pass shadow mapping with a depth texture, 256x256.
 *
 * Written for the softgl project.  Pass 1: the scene (a box, a sphere and
 * a tilted slab over a floor) is drawn from a point light's view
 * (glFrustum, a hand-made look-at) into a 128x128 corner of the window,
 * front faces culled so the map holds the back faces (no shadow acne on
 * lit surfaces; the floor, a single front face, is not in the map).
 * glCopyTexSubImage2D copies that depth into a 128x128 GL_DEPTH_COMPONENT
 * texture with GL_TEXTURE_COMPARE_MODE = GL_COMPARE_R_TO_TEXTURE,
 * GL_TEXTURE_COMPARE_FUNC = GL_LEQUAL, GL_DEPTH_TEXTURE_MODE =
 * GL_LUMINANCE, NEAREST.  glCopyTexImage2D(GL_DEPTH_COMPONENT) also makes a
 * second, plain depth texture (compare mode GL_NONE).
 *
 * Pass 2: cleared, drawn from the camera, lit by the same light with
 * GL_MODULATE: EYE_LINEAR texgen on S, T, R and Q with the identity planes
 * given under the camera's view matrix (so they generate world
 * coordinates), and the texture matrix bias * lightProjection * lightView,
 * so (s/q, t/q) address the map and r/q is compared with the stored depth;
 * the shadowed parts of the floor and objects turn black.  Top left inset:
 * the raw depth map as a luminance texture (near = dark).
 *
 * Usage: tex_shadow OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846
#define SM 128

static void lookat(const double e[3], const double c[3], const double up[3], GLfloat m[16])
{
    double f[3] = {c[0] - e[0], c[1] - e[1], c[2] - e[2]}, s[3], u[3];
    double lf = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; i++)
        f[i] /= lf;
    s[0] = f[1] * up[2] - f[2] * up[1], s[1] = f[2] * up[0] - f[0] * up[2], s[2] = f[0] * up[1] - f[1] * up[0];
    double ls = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; i++)
        s[i] /= ls;
    u[0] = s[1] * f[2] - s[2] * f[1], u[1] = s[2] * f[0] - s[0] * f[2], u[2] = s[0] * f[1] - s[1] * f[0];
    for (int i = 0; i < 3; i++) {
        m[4 * i + 0] = (GLfloat)s[i];
        m[4 * i + 1] = (GLfloat)u[i];
        m[4 * i + 2] = (GLfloat)-f[i];
        m[4 * i + 3] = 0.0f;
    }
    m[12] = (GLfloat)-(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
    m[13] = (GLfloat)-(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]);
    m[14] = (GLfloat)(f[0] * e[0] + f[1] * e[1] + f[2] * e[2]);
    m[15] = 1.0f;
}

static void box(float sx, float sy, float sz)
{
    static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        int a = f / 2, b = (a + 1) % 3, c = (a + 2) % 3;
        float sgn = n[f][a];
        glNormal3fv(n[f]);
        for (int k = 0; k < 4; k++) {
            float p[3], u = (k == 1 || k == 2) ? 1.0f : -1.0f, v = (k >= 2) ? 1.0f : -1.0f;
            p[a] = sgn;
            p[b] = sgn > 0 ? u : v;
            p[c] = sgn > 0 ? v : u;
            glVertex3f(p[0] * sx, p[1] * sy, p[2] * sz);
        }
    }
    glEnd();
}

static void sphere(double r, int slices, int stacks)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int k = 0; k < 2; k++) {
                double t = PI * (j + k) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

static void scene(void)
{
    static const GLfloat grey[4] = {0.8f, 0.8f, 0.75f, 1}, red[4] = {0.9f, 0.3f, 0.25f, 1},
                         blue[4] = {0.3f, 0.5f, 0.95f, 1}, green[4] = {0.4f, 0.85f, 0.35f, 1};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glVertex3f(-4.0f, 0.0f, 4.0f);
    glVertex3f(4.0f, 0.0f, 4.0f);
    glVertex3f(4.0f, 0.0f, -4.0f);
    glVertex3f(-4.0f, 0.0f, -4.0f);
    glEnd();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glPushMatrix();
    glTranslatef(-1.1f, 0.62f, 0.3f);
    glRotatef(27.0f, 0.0f, 1.0f, 0.0f);
    box(0.6f, 0.6f, 0.6f);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    glPushMatrix();
    glTranslatef(0.9f, 0.74f, -0.6f);
    sphere(0.7, 32, 20);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glPushMatrix();
    glTranslatef(0.4f, 1.9f, 1.3f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.3f);
    box(0.8f, 0.12f, 0.35f);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    static const double leye[3] = {2.6, 6.0, 3.2}, lat[3] = {0.0, 0.0, 0.0}, up[3] = {0.0, 1.0, 0.0};
    static const double ceye[3] = {-1.5, 4.2, 6.5}, cat[3] = {0.2, 0.4, 0.0};
    GLfloat lview[16], cview[16];
    lookat(leye, lat, up, lview);
    lookat(ceye, cat, up, cview);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glClearColor(0.2f, 0.22f, 0.3f, 1.0f);

    /* Pass 1: depth from the light, back faces only. */
    glViewport(0, 0, SM, SM);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.3, 1.3, -1.3, 1.3, 4.0, 16.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(lview);
    glCullFace(GL_FRONT);
    scene();
    glCullFace(GL_BACK);

    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, SM, SM, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, SM, SM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, SM, SM, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);

    /* Pass 2: from the camera. */
    glViewport(0, 0, 256, 256);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 30.0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f + 0.015f); /* bias: surfaces in the map are shadowed by themselves */
    glScalef(0.5f, 0.5f, 0.5f);
    glFrustum(-1.3, 1.3, -1.3, 1.3, 4.0, 16.0);
    glMultMatrixf(lview);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(cview);

    static const GLfloat lpos[4] = {2.6f, 6.0f, 3.2f, 1.0f}, amb[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    static const GLfloat px[4] = {1, 0, 0, 0}, py[4] = {0, 1, 0, 0}, pz[4] = {0, 0, 1, 0}, pw[4] = {0, 0, 0, 1};
    const GLenum coord[4] = {GL_S, GL_T, GL_R, GL_Q};
    const GLfloat *plane[4] = {px, py, pz, pw};
    for (int i = 0; i < 4; i++) {
        glTexGeni(coord[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coord[i], GL_EYE_PLANE, plane[i]);
    }
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    scene();

    /* Inset: the raw depth map. */
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(4.37f, 188.21f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2f(68.37f, 188.21f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2f(68.37f, 252.21f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2f(4.37f, 252.21f);
    glEnd();

    glDeleteTextures(2, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_shadow: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
