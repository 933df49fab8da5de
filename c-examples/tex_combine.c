/* tex_combine.c - GL_COMBINE texture environments, 320x240.
 *
 * Written for the softgl project.  Eight panels (4 x 2, 80 x 120 each), all
 * unlit quads with a smooth primary colour (alpha ramping 0 -> 1 left to
 * right) and two 32x32 LINEAR textures: A, an orange/teal checker with a
 * brightness ramp, and B, purple/white diagonal stripes.  Top row:
 *
 *   1. INTERPOLATE on unit 1: B on unit 1 against A from unit 0
 *      (GL_PREVIOUS), weight = primary alpha (OPERAND2 GL_SRC_ALPHA)
 *   2. ADD_SIGNED: A + primary - 0.5
 *   3. SUBTRACT: A - primary
 *   4. MODULATE A x primary with GL_RGB_SCALE 2 (upper quad) and 4 (lower),
 *      GL_ALPHA_SCALE 2
 *
 * Bottom row:
 *
 *   5. operands: MODULATE(1 - A.rgb (ONE_MINUS_SRC_COLOR), primary alpha
 *      (SRC_ALPHA)); alpha = 1 - primary alpha
 *   6. crossbar: unit 0 (A bound) takes GL_TEXTURE1 - B - as source 0 and
 *      multiplies it by GL_TEXTURE0 (A); unit 1 (B bound) passes PREVIOUS
 *   7. GL_CONSTANT: INTERPOLATE(A, constant blue, primary colour per channel)
 *   8. DOT3_RGB bump lighting: a normal map of 4 x 4 domes (n * 0.5 + 0.5)
 *      dotted with a light vector sent as the primary colour, which varies
 *      per corner as if the light sat above the upper left
 *
 * Usage: tex_combine OUTPUT.pam */
#include "common.h"
#include <math.h>

#define N 32

static void rgb(GLenum mode, GLenum s0, GLenum o0, GLenum s1, GLenum o1, GLenum s2, GLenum o2)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)mode);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, (GLint)s0);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, (GLint)o0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, (GLint)s1);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, (GLint)o1);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, (GLint)s2);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, (GLint)o2);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
}

static void alpha(GLenum mode, GLenum s0, GLenum o0, GLenum s1, GLenum o1)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)mode);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, (GLint)s0);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, (GLint)o0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, (GLint)s1);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, (GLint)o1);
}

/* Quad (x, y, w, h); per-corner primary colours; unit 0 and unit 1
 * coordinates differ in scale. */
static void quad(float x, float y, float w, float h, const GLfloat col[4][4])
{
    static const float cs[4] = {0, 1, 1, 0}, ct[4] = {0, 0, 1, 1};
    glBegin(GL_QUADS);
    for (int c = 0; c < 4; c++) {
        glColor4fv(col[c]);
        glMultiTexCoord2f(GL_TEXTURE0, cs[c] * 1.1f + 0.03f, ct[c] * 0.96f + 0.02f);
        glMultiTexCoord2f(GL_TEXTURE1, cs[c] * 0.8f + 0.11f, ct[c] * 1.3f + 0.02f);
        glVertex2f(x + w * cs[c], y + h * ct[c]);
    }
    glEnd();
}

static void unit(int u, GLuint tex)
{
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    if (tex) {
        glBindTexture(GL_TEXTURE_2D, tex);
        glEnable(GL_TEXTURE_2D);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static GLubyte a[N * N * 4], b[N * N * 4], nm[N * N * 3];
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            GLubyte *p = a + 4 * (y * N + x), *q = b + 4 * (y * N + x), *n = nm + 3 * (y * N + x);
            int on = ((x >> 2) ^ (y >> 2)) & 1;
            float k = 0.55f + 0.45f * (float)y / (N - 1);
            p[0] = (GLubyte)(k * (on ? 240 : 30));
            p[1] = (GLubyte)(k * (on ? 140 : 150));
            p[2] = (GLubyte)(k * (on ? 40 : 170));
            p[3] = (GLubyte)(8 * x);
            int st = ((x + y) >> 2) & 1;
            q[0] = st ? 240 : 150;
            q[1] = st ? 240 : 40;
            q[2] = st ? 240 : 200;
            q[3] = 255;
            double dx = ((x & 7) + 0.5 - 4.0) / 3.6, dy = ((y & 7) + 0.5 - 4.0) / 3.6, d2 = dx * dx + dy * dy;
            double v[3] = {0.0, 0.0, 1.0};
            if (d2 < 1.0) {
                v[0] = dx;
                v[1] = dy;
                v[2] = sqrt(1.0 - d2);
            }
            for (int c = 0; c < 3; c++)
                n[c] = (GLubyte)floor(127.5 * v[c] + 128.0);
        }
    GLuint tex[3];
    glGenTextures(3, tex);
    const GLubyte *data[3] = {a, b, nm};
    for (int i = 0; i < 3; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, i == 2 ? GL_RGB : GL_RGBA, N, N, 0, i == 2 ? GL_RGB : GL_RGBA,
                     GL_UNSIGNED_BYTE, data[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    static const GLfloat warm[4][4] = {
        {0.9f, 0.3f, 0.2f, 0.0f}, {0.2f, 0.8f, 0.3f, 1.0f}, {0.3f, 0.3f, 0.9f, 1.0f}, {0.8f, 0.8f, 0.2f, 0.0f}};
    static const GLfloat dim[4][4] = {
        {0.5f, 0.2f, 0.2f, 0.0f}, {0.2f, 0.45f, 0.2f, 1.0f}, {0.2f, 0.2f, 0.5f, 1.0f}, {0.45f, 0.45f, 0.2f, 0.0f}};
    /* Light vectors (l * 0.5 + 0.5) for a light above the upper left. */
    static const GLfloat light[4][4] = {
        {0.35f, 0.62f, 0.9f, 1.0f}, {0.2f, 0.6f, 0.8f, 1.0f}, {0.25f, 0.78f, 0.82f, 1.0f}, {0.45f, 0.75f, 0.95f, 1.0f}};
    const float W = 68.0f, H = 106.0f;
#define PX(i) (80.0f * (float)(i) + 6.37f)
#define PY(r) ((r) == 0 ? 127.21f : 7.21f)

    /* 1. INTERPOLATE(B, A, primary alpha) on unit 1. */
    unit(0, tex[0]);
    rgb(GL_REPLACE, GL_TEXTURE, GL_SRC_COLOR, GL_PREVIOUS, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_ALPHA);
    alpha(GL_REPLACE, GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    unit(1, tex[1]);
    rgb(GL_INTERPOLATE, GL_TEXTURE, GL_SRC_COLOR, GL_PREVIOUS, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_ALPHA);
    alpha(GL_REPLACE, GL_PREVIOUS, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    quad(PX(0), PY(0), W, H, warm);
    unit(1, 0);

    /* 2. ADD_SIGNED, 3. SUBTRACT. */
    unit(0, tex[0]);
    rgb(GL_ADD_SIGNED, GL_TEXTURE, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
    alpha(GL_ADD_SIGNED, GL_TEXTURE, GL_SRC_ALPHA, GL_PRIMARY_COLOR, GL_SRC_ALPHA);
    quad(PX(1), PY(0), W, H, warm);
    rgb(GL_SUBTRACT, GL_TEXTURE, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
    alpha(GL_SUBTRACT, GL_TEXTURE, GL_SRC_ALPHA, GL_PRIMARY_COLOR, GL_SRC_ALPHA);
    quad(PX(2), PY(0), W, H, dim);

    /* 4. MODULATE with RGB_SCALE 2 and 4. */
    rgb(GL_MODULATE, GL_TEXTURE, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
    alpha(GL_MODULATE, GL_TEXTURE, GL_SRC_ALPHA, GL_PRIMARY_COLOR, GL_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
    quad(PX(3), PY(0) + H * 0.5f + 1.0f, W, H * 0.5f - 1.0f, dim);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    quad(PX(3), PY(0), W, H * 0.5f - 1.0f, dim);

    /* 5. operands ONE_MINUS_SRC_COLOR and SRC_ALPHA. */
    rgb(GL_MODULATE, GL_TEXTURE, GL_ONE_MINUS_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_CONSTANT,
        GL_SRC_COLOR);
    alpha(GL_REPLACE, GL_PRIMARY_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    quad(PX(0), PY(1), W, H, warm);

    /* 6. crossbar: unit 0 reads unit 1's texture. */
    rgb(GL_MODULATE, GL_TEXTURE1, GL_SRC_COLOR, GL_TEXTURE0, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
    alpha(GL_REPLACE, GL_TEXTURE1, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    unit(1, tex[1]);
    rgb(GL_REPLACE, GL_PREVIOUS, GL_SRC_COLOR, GL_TEXTURE, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
    alpha(GL_REPLACE, GL_PREVIOUS, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    quad(PX(1), PY(1), W, H, warm);
    unit(1, 0);

    /* 7. GL_CONSTANT source. */
    unit(0, tex[0]);
    static const GLfloat blue[4] = {0.15f, 0.3f, 0.95f, 0.4f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, blue);
    rgb(GL_INTERPOLATE, GL_TEXTURE, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR);
    alpha(GL_REPLACE, GL_CONSTANT, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    quad(PX(2), PY(1), W, H, warm);

    /* 8. DOT3_RGB: normal map . light vector (primary colour). */
    unit(0, tex[2]);
    rgb(GL_DOT3_RGB, GL_TEXTURE, GL_SRC_COLOR, GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR);
    alpha(GL_REPLACE, GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA);
    quad(PX(3), PY(1), W, H, light);

    glDeleteTextures(3, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_combine: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
