/* textured: 4x overdraw of lit, trilinear-textured planes.
 *
 * Four large quads per frame, each tilted a few degrees and big enough to
 * cover the whole window, at eye depths 2.2, 3.0, 3.8 and 4.6, drawn back
 * to front with the depth test on (GL_LESS): every layer passes, so each
 * frame shades and writes about 4 x the window's pixels. glFrustum
 * perspective (the frustum follows the aspect ratio).
 *
 * One 256x256 GL_RGB texture with its full mip chain (levels 1..8 box
 * filtered in setup, uploaded with glTexImage2D per level),
 * GL_LINEAR_MIPMAP_LINEAR / GL_LINEAR, GL_REPEAT, one repeat per world
 * unit (about 1.5 texels per pixel at 640x480 on the nearest layer, so
 * the farther layers minify and the larger window magnifies).
 * GL_MODULATE with lighting on: one directional light, a per-layer
 * material diffuse colour, a normal per layer, smooth shading. Each frame
 * shifts every layer's texture coordinates slightly (by the frame index).
 * Exercises perspective-correct texture coordinates, per-pixel LOD and
 * trilinear filtering, the texture environment, and depth-tested fill.
 */
#include "bench.h"

#define TS 256
#define LAYERS 4

static void setup(int w, int h)
{
    /* Level 0: a detailed colourful pattern (XOR bands, rings of squares). */
    GLubyte *lev[2];
    lev[0] = bench_alloc(TS * TS * 3);
    lev[1] = bench_alloc(TS * TS * 3);
    for (int y = 0; y < TS; y++)
        for (int x = 0; x < TS; x++) {
            GLubyte *p = lev[0] + 3 * (y * TS + x);
            int on = ((x >> 4) ^ (y >> 4)) & 1;
            p[0] = (GLubyte)(on ? 200 + ((x ^ y) & 31) : 40 + (x & 63));
            p[1] = (GLubyte)(on ? 180 - ((x + y) & 63) : 90 + ((y >> 1) & 63));
            p[2] = (GLubyte)(on ? 60 + (y & 31) : 170 + ((x * y) & 63));
        }

    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    int size = TS, cur = 0;
    for (int level = 0;; level++) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, lev[cur]);
        if (size == 1)
            break;
        int half = size / 2;
        const GLubyte *s = lev[cur];
        GLubyte *d = lev[cur ^ 1];
        for (int y = 0; y < half; y++)
            for (int x = 0; x < half; x++)
                for (int c = 0; c < 3; c++) {
                    int a = 3 * (2 * y * size + 2 * x) + c, b = a + 3 * size;
                    d[3 * (y * half + x) + c] = (GLubyte)((s[a] + s[a + 3] + s[b] + s[b + 3] + 2) / 4);
                }
        size = half;
        cur ^= 1;
    }
    free(lev[0]);
    free(lev[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    double aspect = (double)w / (double)h;
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir); /* eye space: identity modelview */
}

static void frame(int i, int w, int h)
{
    (void)w;
    (void)h;
    static const GLfloat dif[LAYERS][4] = {
        {0.95f, 0.8f, 0.7f, 1.0f}, {0.7f, 0.9f, 0.75f, 1.0f}, {0.75f, 0.8f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.85f, 1.0f}};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const float half = 14.0f; /* covers the frustum at every layer's depth, any aspect up to 3:1 */
    for (int k = 0; k < LAYERS; k++) {
        float z = -4.6f + 0.8f * (float)k; /* back to front */
        float ds = 0.013f * (float)i * (float)(k + 1), dt = 0.007f * (float)i;
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, dif[k]);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, z);
        glRotatef((k & 1) ? 4.0f : -4.0f, 0.0f, 1.0f, 0.0f);
        glRotatef((k & 2) ? 3.0f : -3.0f, 1.0f, 0.0f, 0.0f);
        glBegin(GL_QUADS);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glTexCoord2f(-half + ds, -half + dt);
        glVertex3f(-half, -half, 0.0f);
        glTexCoord2f(half + ds, -half + dt);
        glVertex3f(half, -half, 0.0f);
        glTexCoord2f(half + ds, half + dt);
        glVertex3f(half, half, 0.0f);
        glTexCoord2f(-half + ds, half + dt);
        glVertex3f(-half, half, 0.0f);
        glEnd();
    }
}

int main(int argc, char **argv) { return bench_main(argc, argv); }
