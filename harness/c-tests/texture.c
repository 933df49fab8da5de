/* texture.c - the errors and queries of the texture calls (GL 1.5 §3.8,
 * §2.11.4, refpages glTexImage*, glTexSubImage*, glTexParameter,
 * glBindTexture, glTexEnv, glTexGen, glGetTexImage, ...), pixel transfer
 * and fog (§3.6.5, §3.10, refpages glPixelTransfer, glFog), through the C
 * ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl, and (where installed) against Mesa's libOSMesa, so every expected
 * value here holds on the reference too. Checks where softgl follows the
 * specification and Mesa does not are skipped on Mesa (argv[1] == "mesa"). */
#include "check.h"
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

static int on_mesa;

static void objects(void)
{
    GLuint t[3] = {0, 0, 0};
    GLint v = -1;
    glGenTextures(-1, t);
    EXPECT_ERR(GL_INVALID_VALUE, "glGenTextures(-1)");
    glGenTextures(3, t);
    CHECK(t[0] && t[1] && t[2] && t[0] != t[1] && t[1] != t[2], "three distinct names");
    CHECK(!glIsTexture(t[0]), "a generated name is no texture before binding");
    glBindTexture(GL_TEXTURE_2D, t[0]);
    CHECK(glIsTexture(t[0]), "bound: a texture");
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    CHECK(v == (GLint)t[0], "GL_TEXTURE_BINDING_2D");
    glBindTexture(GL_TEXTURE_1D, t[0]);
    EXPECT_ERR(GL_INVALID_OPERATION, "binding a 2D texture to 1D");
    glBindTexture(0x1234, t[1]);
    EXPECT_ERR(GL_INVALID_ENUM, "glBindTexture(bad target)");
    glBegin(GL_POINTS);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glBindTexture inside begin/end");
    glDeleteTextures(1, t);
    CHECK(!glIsTexture(t[0]), "deleted");
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    CHECK(v == 0, "deleting the bound texture binds 0");
    glDeleteTextures(-1, t);
    EXPECT_ERR(GL_INVALID_VALUE, "glDeleteTextures(-1)");
    glBindTexture(GL_TEXTURE_3D, t[2]);
    glGetIntegerv(GL_TEXTURE_BINDING_3D, &v);
    CHECK(v == (GLint)t[2], "GL_TEXTURE_BINDING_3D");
    glBindTexture(GL_TEXTURE_3D, 0);
    EXPECT_ERR(GL_NO_ERROR, "objects: no stray error");
}

static void parameters(void)
{
    GLint v = 0;
    GLfloat f[4];
    static const GLfloat border[4] = {0.25f, 2.0f, -1.0f, 0.5f};
    glBindTexture(GL_TEXTURE_2D, 0);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
    CHECK(v == GL_NEAREST_MIPMAP_LINEAR, "initial min filter");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v);
    CHECK(v == GL_REPEAT, "initial wrap");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    EXPECT_ERR(GL_INVALID_ENUM, "min filter GL_REPEAT");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    EXPECT_ERR(GL_INVALID_ENUM, "mag filter with mipmaps");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_NEAREST);
    EXPECT_ERR(GL_INVALID_ENUM, "wrap GL_NEAREST");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "base level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "max level -1");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    EXPECT_ERR(GL_INVALID_ENUM, "bad pname");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LESS);
    EXPECT_ERR(GL_INVALID_ENUM, "compare mode GL_LESS");
    glTexParameteri(0x1234, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    EXPECT_ERR(GL_INVALID_ENUM, "glTexParameteri(bad target)");
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f);
    CHECK(f[0] == 0.25f && f[1] == 1.0f && f[2] == 0.0f && f[3] == 0.5f,
          "border colour clamped to [0,1]");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, &v);
    CHECK(v == GL_MIRRORED_REPEAT, "wrap R mirrored");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 3.0f);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f);
    CHECK(f[0] == 1.0f, "priority clamped");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
    CHECK(v == GL_LUMINANCE, "depth texture mode initial");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &v);
    CHECK(v == 1000, "max level initial");
    EXPECT_ERR(GL_NO_ERROR, "parameters: no stray error");
}

static void images(void)
{
    GLubyte px[4 * 8 * 8], back[4 * 8 * 8 + 64];
    GLint v = 0, i;
    for (i = 0; i < (GLint)sizeof px; i++)
        px[i] = (GLubyte)(i * 7 + 3);
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "level -1");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "border 2");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "width -1");
    glTexImage2D(GL_TEXTURE_2D, 0, 0, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "internal format 0");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 0x1234, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_ENUM, "bad format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, 0x1234, px);
    EXPECT_ERR(GL_INVALID_ENUM, "bad type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px);
    EXPECT_ERR(GL_INVALID_OPERATION, "5_6_5 with GL_RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px);
    EXPECT_ERR(GL_INVALID_OPERATION, "depth data for a colour format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_OPERATION, "colour data for a depth format");
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "non-square cube face");
    glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_ENUM, "glTexImage2D(GL_TEXTURE_3D)");
    glBegin(GL_POINTS);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glTexImage2D inside begin/end");

    glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_OPERATION, "sub-image of an undefined level");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_NO_ERROR, "8x8 RGBA8");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "sub-image beyond the edge");
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_ERR(GL_INVALID_VALUE, "sub-image at x -1 without a border");
    memset(back, 0xEE, sizeof back);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(memcmp(back, px, sizeof px) == 0 && back[sizeof px] == 0xEE,
          "glGetTexImage returns the RGBA bytes, no more");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    CHECK(v == 8, "level 0 width");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    CHECK(v == GL_RGBA8, "internal format as given");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v);
    CHECK(v == 8, "red size 8");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &v);
    CHECK(v == 0, "level 1 is empty");

    /* An odd-width RGB image at alignment 1, read back as RGBA. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[0] == px[0] && back[4] == px[3] && back[3] == 255 && back[12] == px[9],
          "RGB 3x2 at alignment 1");
    /* Luminance reads back as (L, 0, 0, 1) in RGBA. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[0] == px[0] && back[1] == 0 && back[2] == 0 && back[3] == 255,
          "luminance read back as RGBA");

    /* Proxies: too large is recorded as width 0, without an error. */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_NO_ERROR, "a too-large proxy is no error");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    CHECK(v == 0, "too-large proxy width 0");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &v);
    CHECK(v == 32, "proxy height 32");
    EXPECT_ERR(GL_NO_ERROR, "images: no stray error");
}

static void env_and_gen(void)
{
    GLint v, units = 0;
    GLfloat f[4];
    static const GLfloat plane[4] = {1, 2, 3, 4};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
    EXPECT_ERR(GL_INVALID_ENUM, "env mode GL_LINEAR");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "RGB scale 3");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    CHECK(v == GL_COMBINE, "env mode combine");
    glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE1_RGB, &v);
    CHECK(v == GL_PREVIOUS, "initial source 1 previous");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    EXPECT_ERR(GL_INVALID_ENUM, "sphere map on R");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    EXPECT_ERR(GL_INVALID_ENUM, "reflection map on Q");
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, 2);
    glTexGenfv(GL_S, GL_EYE_PLANE, plane);
    glLoadIdentity();
    glGetTexGenfv(GL_S, GL_EYE_PLANE, f);
    /* p·M⁻¹ with M = translate(0,0,2): (1, 2, 3, 4 − 6). */
    CHECK(f[0] == 1 && f[1] == 2 && f[2] == 3 && f[3] == -2, "eye plane times inverse modelview");
    glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &v);
    CHECK(v == GL_EYE_LINEAR, "initial texgen mode");
    glEnable(GL_TEXTURE_GEN_S);
    CHECK(glIsEnabled(GL_TEXTURE_GEN_S), "texgen S enabled");
    glDisable(GL_TEXTURE_GEN_S);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    CHECK(units >= 4, "at least 4 texture units");
    if (!on_mesa) { /* SPEC_ONLY: Mesa 22.3 raises no error for GL_TEXTURE100 */
        glActiveTexture(GL_TEXTURE0 + 100);
        EXPECT_ERR(GL_INVALID_ENUM, "glActiveTexture(GL_TEXTURE100)");
        glActiveTexture(GL_TEXTURE0 + units);
        EXPECT_ERR(GL_INVALID_ENUM, "glActiveTexture beyond the last unit");
    }
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    CHECK(glIsEnabled(GL_TEXTURE_2D), "unit 1 texturing on");
    glActiveTexture(GL_TEXTURE0);
    CHECK(!glIsEnabled(GL_TEXTURE_2D), "unit 0 texturing still off");
    glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    CHECK(v == GL_TEXTURE0, "GL_ACTIVE_TEXTURE");
    if (!on_mesa) { /* SPEC_ONLY: as above */
        glMultiTexCoord2f(GL_TEXTURE0 + units, 0.5f, 0.5f);
        EXPECT_ERR(GL_INVALID_ENUM, "glMultiTexCoord beyond the last unit");
    }
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    EXPECT_ERR(GL_NO_ERROR, "env/gen: no stray error");
}

static void compressed(void)
{
    GLint n = -1;
    GLubyte data[64] = {0};
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    if (!on_mesa) /* Mesa offers S3TC/FXT1/RGTC formats */
        CHECK(n == 0, "no compressed formats");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, data);
    EXPECT_ERR(GL_INVALID_ENUM, "glCompressedTexImage2D of an uncompressed format");
}

static void transfer(void)
{
    static const GLubyte px[4] = {200, 100, 50, 255};
    GLubyte back[4];
    GLfloat f = 0;
    GLint v = 0;
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glGetFloatv(GL_RED_SCALE, &f);
    CHECK(f == 0.5f, "GL_RED_SCALE reads back");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[0] == 100 && back[1] == 164 && back[2] == 50 && back[3] == 255,
          "scale and bias applied on upload");
    if (!(back[0] == 100 && back[1] == 164))
        printf("  got %d %d %d %d\n", back[0], back[1], back[2], back[3]);
    glPixelTransferi(GL_TEXTURE_2D, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glPixelTransferi(bad pname)");
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &v);
    CHECK(v == 1, "default map size 1");
    {
        static const GLfloat three[3] = {0, 0.5f, 1};
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, three);
        EXPECT_ERR(GL_INVALID_VALUE, "an index map needs a power-of-two size");
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, three);
        glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &v);
        CHECK(v == 3, "R_TO_R size 3");
    }
}

static void fog(void)
{
    GLint v = 0;
    GLfloat f[4];
    static const GLfloat col[4] = {0.5f, 2.0f, -1.0f, 0.25f};
    glGetIntegerv(GL_FOG_MODE, &v);
    CHECK(v == GL_EXP, "initial fog mode EXP");
    glGetFloatv(GL_FOG_DENSITY, f);
    CHECK(f[0] == 1.0f, "initial density 1");
    glFogf(GL_FOG_DENSITY, -0.5f);
    EXPECT_ERR(GL_INVALID_VALUE, "negative fog density");
    glFogi(GL_FOG_MODE, GL_LINEAR_MIPMAP_LINEAR);
    EXPECT_ERR(GL_INVALID_ENUM, "bad fog mode");
    glFogi(GL_TEXTURE_2D, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "bad fog pname");
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glGetIntegerv(GL_FOG_COORD_SRC, &v);
    CHECK(v == GL_FOG_COORD, "fog coordinate source");
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogfv(GL_FOG_COLOR, col);
    glGetFloatv(GL_FOG_COLOR, f);
    CHECK(f[0] == 0.5f && f[1] == 1.0f && f[2] == 0.0f && f[3] == 0.25f, "fog colour clamped");
    glBegin(GL_POINTS);
    glFogf(GL_FOG_START, 1.0f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glFog inside begin/end");
    glBegin(GL_POINTS);
    glFogCoordf(3.5f);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "glFogCoord inside begin/end");
    glGetFloatv(GL_CURRENT_FOG_COORD, f);
    CHECK(f[0] == 3.5f, "current fog coordinate");
    glEnable(GL_FOG);
    CHECK(glIsEnabled(GL_FOG), "fog enabled");
    glDisable(GL_FOG);
    /* The alpha test's state. */
    glAlphaFunc(0x1234, 0.5f);
    EXPECT_ERR(GL_INVALID_ENUM, "glAlphaFunc(bad func)");
    glAlphaFunc(GL_GEQUAL, 1.5f);
    glGetFloatv(GL_ALPHA_TEST_REF, f);
    glGetIntegerv(GL_ALPHA_TEST_FUNC, &v);
    CHECK(f[0] == 1.0f && v == GL_GEQUAL, "alpha func and clamped reference");
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glEnable(GL_ALPHA_TEST);
    CHECK(glIsEnabled(GL_ALPHA_TEST), "alpha test enabled");
    glDisable(GL_ALPHA_TEST);
}

static void sharing(OSMesaContext first, unsigned char *buf)
{
    GLuint t = 0;
    unsigned char *buf2 = calloc(16 * 16, 4);
    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, first);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    CHECK(second && OSMesaMakeCurrent(second, buf2, GL_UNSIGNED_BYTE, 16, 16), "second context");
    CHECK(glIsTexture(t), "a texture of the share list is a texture here");
    OSMesaMakeCurrent(first, buf, GL_UNSIGNED_BYTE, 64, 64);
    OSMesaDestroyContext(second);
    free(buf2);
}

int main(int argc, char **argv)
{
    unsigned char *buf = calloc(64 * 64, 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    if (!c || !buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("FAIL creating a context\n");
        return 2;
    }
    objects();
    parameters();
    images();
    env_and_gen();
    compressed();
    transfer();
    fog();
    sharing(c, buf);
    OSMesaDestroyContext(c);
    free(buf);
    return check_summary();
}
