/* attrib_stack.c - glPushAttrib/glPopAttrib and glPushClientAttrib in the
 * middle of a frame (GL 1.5 §6.1.14): a 4 x 4 board of lit, textured tiles.
 * Every tile is drawn by the same draw_tile(); what changes between tiles
 * is state that a push changes and a pop must put back, so a group that is
 * not restored (or restored when it should not be) changes the look of all
 * the tiles after it.
 *
 * Row 0 (bottom): the base look; GL_LIGHTING_BIT (red light, flat shading,
 *   a material) inside; after the pop the base look again; GL_CURRENT_BIT
 *   with a current colour and normal changed inside.
 * Row 1: nested pushes - GL_ENABLE_BIT (lighting off) around
 *   GL_TEXTURE_BIT (another texture, GL_DECAL, texgen) around
 *   GL_COLOR_BUFFER_BIT (blending, a colour mask): one tile per level while
 *   popping outwards.
 * Row 2: GL_ALL_ATTRIB_BITS around fog, polygon mode GL_LINE with wide
 *   stippled lines, a scissor box, depth func GL_ALWAYS, a point size,
 *   a second texture unit; then the base look.
 * Row 3: glDrawPixels of a 3-pixel-wide RGB image whose rows are packed
 *   (GL_UNPACK_ALIGNMENT 1) inside glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT),
 *   then an image with 4-byte row padding after the pop (alignment 4 again);
 *   GL_PIXEL_MODE_BIT around a pixel zoom and GL_RED_SCALE; GL_VIEWPORT_BIT.
 *
 * Written for the softgl project. */
#include "common.h"

#define W 256
#define H 256
#define TILE 64

static GLuint tex_checker, tex_stripes;

static void make_textures(void)
{
    unsigned char checker[8][8][4], stripes[4][4][3];
    int i, j;
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            int on = (i + j) & 1;
            checker[i][j][0] = on ? 255 : 60;
            checker[i][j][1] = on ? 230 : 90;
            checker[i][j][2] = on ? 120 : 200;
            checker[i][j][3] = 255;
        }
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            stripes[i][j][0] = (unsigned char)(j < 2 ? 40 : 250);
            stripes[i][j][1] = (unsigned char)(i * 60 + 40);
            stripes[i][j][2] = 90;
        }
    glGenTextures(1, &tex_checker);
    glBindTexture(GL_TEXTURE_2D, tex_checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
    glGenTextures(1, &tex_stripes);
    glBindTexture(GL_TEXTURE_2D, tex_stripes);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, tex_checker);
}

/* The base state: one white directional light, a grey material, the
 * checker texture modulating, depth test, smooth shading. */
static void base_state(void)
{
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat grey[4] = {0.8f, 0.8f, 0.8f, 1};
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.25f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

/* A tile at board position (col, row): a quad whose normals fan out, so
 * that lighting varies across it, and a smaller triangle in front. */
static void draw_tile(int col, int row)
{
    glViewport(col * TILE, row * TILE, TILE, TILE);
    glColor3f(0.9f, 0.6f, 0.3f); /* seen when lighting is off */
    glBegin(GL_QUADS);
    glNormal3f(-0.5f, -0.5f, 1); glTexCoord2f(0, 0); glVertex3f(-0.85f, -0.85f, 0);
    glNormal3f(0.5f, -0.5f, 1);  glTexCoord2f(2, 0); glVertex3f(0.85f, -0.85f, 0);
    glNormal3f(0.5f, 0.5f, 1);   glTexCoord2f(2, 2); glVertex3f(0.85f, 0.85f, 0);
    glNormal3f(-0.5f, 0.5f, 1);  glTexCoord2f(0, 2); glVertex3f(-0.85f, 0.85f, 0);
    glEnd();
    glColor3f(0.2f, 0.8f, 0.4f);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0.5f, 0.5f); glVertex3f(-0.5f, -0.4f, 0.5f);
    glTexCoord2f(1.5f, 0.5f); glVertex3f(0.6f, -0.2f, 0.5f);
    glTexCoord2f(1.0f, 1.5f); glVertex3f(0.0f, 0.6f, 0.5f);
    glEnd();
}

static void row0(void)
{
    static const GLfloat red[4] = {1, 0.2f, 0.1f, 1};
    static const GLfloat blue_mat[4] = {0.3f, 0.4f, 1, 1};
    draw_tile(0, 0);
    glPushAttrib(GL_LIGHTING_BIT);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue_mat);
    glShadeModel(GL_FLAT);
    glDisable(GL_LIGHT0);
    glEnable(GL_LIGHT1); /* GL_LIGHT1: white, from +z */
    draw_tile(1, 0);
    glPopAttrib();
    draw_tile(2, 0);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(1, 0, 1);
    glDisable(GL_LIGHTING); /* not in GL_CURRENT_BIT: stays off */
    glBegin(GL_TRIANGLES);
    glEnd();
    glPopAttrib();
    draw_tile(3, 0); /* unlit: the colours draw_tile sets */
    glEnable(GL_LIGHTING);
}

static void row1(void)
{
    static const GLfloat splane[4] = {2, 0, 0, 0.5f};
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LIGHTING);
    glPushAttrib(GL_TEXTURE_BIT);
    glBindTexture(GL_TEXTURE_2D, tex_stripes);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, splane);
    glEnable(GL_TEXTURE_GEN_S);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    draw_tile(0, 1); /* stripes, additive, no green */
    glPopAttrib();
    draw_tile(1, 1); /* stripes, opaque */
    glPopAttrib();
    draw_tile(2, 1); /* checker modulating the unlit colour */
    glPopAttrib();
    draw_tile(3, 1); /* the base look */
}

static void row2(void)
{
    static const GLfloat fogc[4] = {0.6f, 0.7f, 0.9f, 1};
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -1);
    glFogf(GL_FOG_END, 1.5f);
    glFogfv(GL_FOG_COLOR, fogc);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(3);
    glLineStipple(2, 0x33ff);
    glEnable(GL_LINE_STIPPLE);
    glDepthFunc(GL_ALWAYS);
    glPointSize(5);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex_stripes);
    glActiveTexture(GL_TEXTURE0);
    draw_tile(0, 2);
    glEnable(GL_SCISSOR_TEST);
    glScissor(TILE + 10, 2 * TILE + 6, 40, 50);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.3f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_tile(1, 2);
    glPopAttrib();
    draw_tile(2, 2);
    glBegin(GL_POINTS); /* point size 1 again */
    glVertex3f(0, -0.95f, 0.9f);
    glEnd();
    glPushAttrib(GL_POLYGON_BIT | GL_LINE_BIT);
    glPolygonMode(GL_FRONT, GL_LINE);
    glLineWidth(2);
    glPopAttrib();
    draw_tile(3, 2);
}

static void row3(void)
{
    /* 3 x 4 RGB pixels: packed rows of 9 bytes, and padded rows of 12. */
    unsigned char packed[4 * 9], padded[4 * 12];
    int x, y;
    for (y = 0; y < 4; y++)
        for (x = 0; x < 3; x++) {
            unsigned char *p = packed + y * 9 + x * 3;
            unsigned char *q = padded + y * 12 + x * 3;
            p[0] = q[1] = (unsigned char)(80 + 50 * x);
            p[1] = q[2] = (unsigned char)(60 * y);
            p[2] = q[0] = 200;
        }
    draw_tile(0, 3);
    glPushAttrib(GL_ENABLE_BIT | GL_VIEWPORT_BIT | GL_TRANSFORM_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelZoom(6, 5);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glRasterPos2i(TILE + 8, 3 * TILE + 8);
    glDrawPixels(3, 4, GL_RGB, GL_UNSIGNED_BYTE, packed);
    glPopAttrib(); /* zoom 1, red scale 1 */
    glPopClientAttrib(); /* alignment 4 */
    glPixelZoom(8, 8);
    glRasterPos2i(2 * TILE + 8, 3 * TILE + 8);
    glDrawPixels(3, 4, GL_RGB, GL_UNSIGNED_BYTE, padded);
    glPixelZoom(1, 1);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopAttrib();
    draw_tile(3, 3); /* the base look, in its own viewport */
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    GLint depth = -1;
    glClearColor(0.05f, 0.05f, 0.08f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    make_textures();
    base_state();
    row0();
    row1();
    row2();
    row3();
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    if (depth != 0 || glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "attribute stack depth %d or an error at the end\n", depth);
        return 1;
    }
    return example_end(&ex);
}
