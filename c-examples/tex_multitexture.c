/* tex_multitexture.c - lightmapping on two units and a four-unit stack, 320x240.
 *
 * Written for the softgl project.  Textures: a 32x32 brick pattern (base),
 * a 16x16 RGB lightmap (a warm and a blue light pool over a dim ambient),
 * a 16x16 "glow" (black with two coloured dots) and a 16x16 RGBA ring
 * whose alpha is 1 on the ring only; all LINEAR.
 *
 * Top row: the base alone on unit 0, the lightmap alone on unit 1 (unit 0
 * disabled), and both (unit 0 GL_MODULATE, unit 1 GL_MODULATE), with
 * glMultiTexCoord2f giving each unit its own coordinates (the bricks repeat
 * 3 x 4 times, the lightmap spans the quad once).  Bottom left: a floor
 * and a back wall in perspective, both lightmapped on two units.  Bottom
 * right: as many units as GL_MAX_TEXTURE_UNITS allows, up to 4 (softgl has
 * 4): bricks MODULATE, lightmap MODULATE, glow GL_ADD, ring GL_DECAL (the
 * ring's alpha decides where it covers the result).
 *
 * Usage: tex_multitexture OUTPUT.pam */
#include "common.h"

static GLuint tex[4];

static void use(int unit, int t, GLint mode)
{
    glActiveTexture(GL_TEXTURE0 + (GLenum)unit);
    if (t < 0) {
        glDisable(GL_TEXTURE_2D);
        return;
    }
    glBindTexture(GL_TEXTURE_2D, tex[t]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    glEnable(GL_TEXTURE_2D);
}

/* Vertex with base coordinates (bs, bt) on unit 0 and (ls, lt) on 1..3. */
static void vtx(float bs, float bt, float ls, float lt, float x, float y, float z)
{
    glMultiTexCoord2f(GL_TEXTURE0, bs, bt);
    glMultiTexCoord2f(GL_TEXTURE1, ls, lt);
    glMultiTexCoord2f(GL_TEXTURE2, ls, lt);
    glMultiTexCoord2f(GL_TEXTURE3, ls * 1.2f - 0.1f, lt * 1.2f - 0.1f);
    glVertex3f(x, y, z);
}

static void flat_quad(float x, float y, float w, float h)
{
    glBegin(GL_QUADS);
    vtx(0.02f, 0.03f, 0.0f, 0.0f, x, y, 0.0f);
    vtx(3.02f, 0.03f, 1.0f, 0.0f, x + w, y, 0.0f);
    vtx(3.02f, 4.03f, 1.0f, 1.0f, x + w, y + h, 0.0f);
    vtx(0.02f, 4.03f, 0.0f, 1.0f, x, y + h, 0.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    GLint units = 0;
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    if (units < 2) {
        fprintf(stderr, "tex_multitexture: GL_MAX_TEXTURE_UNITS = %d\n", units);
        return 1;
    }
    if (units > 4)
        units = 4;

    static GLubyte brick[32 * 32 * 3], lmap[16 * 16 * 3], glow[16 * 16 * 3], ring[16 * 16 * 4];
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            GLubyte *p = brick + 3 * (y * 32 + x);
            int row = y / 8, xs = (x + (row & 1) * 8) % 32;
            int mortar = (y % 8) == 0 || (xs % 16) == 0;
            int shade = ((row * 7 + xs / 16 * 3) % 5) * 12;
            p[0] = (GLubyte)(mortar ? 200 : 170 + shade);
            p[1] = (GLubyte)(mortar ? 195 : 70 + shade / 2);
            p[2] = (GLubyte)(mortar ? 185 : 50);
        }
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            float d1 = (float)((x - 4) * (x - 4) + (y - 5) * (y - 5));
            float d2 = (float)((x - 11) * (x - 11) + (y - 10) * (y - 10));
            float a = 1.0f / (1.0f + d1 * 0.08f), b = 1.0f / (1.0f + d2 * 0.1f);
            float c[3] = {0.15f + 1.0f * a + 0.2f * b, 0.15f + 0.75f * a + 0.45f * b, 0.18f + 0.3f * a + 1.0f * b};
            for (int k = 0; k < 3; k++)
                lmap[3 * (y * 16 + x) + k] = (GLubyte)(c[k] > 1.0f ? 255 : c[k] * 255.0f);
            GLubyte *g = glow + 3 * (y * 16 + x);
            int g1 = (x - 12) * (x - 12) + (y - 3) * (y - 3) < 5, g2 = (x - 3) * (x - 3) + (y - 12) * (y - 12) < 5;
            g[0] = g1 ? 40 : 0;
            g[1] = g1 ? 220 : (g2 ? 60 : 0);
            g[2] = g2 ? 250 : (g1 ? 60 : 0);
            GLubyte *r = ring + 4 * (y * 16 + x);
            int d = (2 * x - 15) * (2 * x - 15) + (2 * y - 15) * (2 * y - 15);
            r[0] = 240;
            r[1] = (GLubyte)(40 + 12 * x);
            r[2] = 220;
            r[3] = (d > 100 && d < 180) ? 255 : 0;
        }
    glGenTextures(4, tex);
    const GLubyte *data[4] = {brick, lmap, glow, ring};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < 4; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        int n = i ? 16 : 32;
        GLenum f = i == 3 ? GL_RGBA : GL_RGB;
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)f, n, n, 0, f, GL_UNSIGNED_BYTE, data[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, i ? GL_CLAMP_TO_EDGE : GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, i ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    }

    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Top row: base, lightmap, both. */
    use(0, 0, GL_MODULATE);
    flat_quad(8.37f, 128.21f, 96.0f, 104.0f);
    use(0, -1, 0);
    use(1, 1, GL_MODULATE);
    flat_quad(112.37f, 128.21f, 96.0f, 104.0f);
    use(0, 0, GL_MODULATE);
    flat_quad(216.37f, 128.21f, 96.0f, 104.0f);

    /* Bottom right: up to four units. */
    if (units > 2)
        use(2, 2, GL_ADD);
    if (units > 3)
        use(3, 3, GL_DECAL);
    flat_quad(212.37f, 8.21f, 100.0f, 108.0f);
    use(3, -1, 0);
    use(2, -1, 0);

    /* Bottom left: lightmapped floor and wall in perspective. */
    glViewport(4, 4, 196, 116);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.68, 0.68, -0.4, 0.4, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(12.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-6.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(-0.2f, -1.2f, -2.4f);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    vtx(0.03f, 0.01f, 0.0f, 0.0f, -3.0f, 0.0f, 0.0f); /* floor */
    vtx(3.03f, 0.01f, 1.0f, 0.0f, 3.0f, 0.0f, 0.0f);
    vtx(3.03f, 4.01f, 1.0f, 1.0f, 3.0f, 0.0f, -6.0f);
    vtx(0.03f, 4.01f, 0.0f, 1.0f, -3.0f, 0.0f, -6.0f);
    vtx(0.03f, 0.01f, 1.0f, 0.0f, -3.0f, 0.0f, -6.0f); /* wall, lightmap mirrored */
    vtx(3.03f, 0.01f, 0.0f, 0.0f, 3.0f, 0.0f, -6.0f);
    vtx(3.03f, 2.01f, 0.0f, 1.0f, 3.0f, 3.0f, -6.0f);
    vtx(0.03f, 2.01f, 1.0f, 1.0f, -3.0f, 3.0f, -6.0f);
    glEnd();
    use(1, -1, 0);
    use(0, -1, 0);

    glDeleteTextures(4, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_multitexture: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
