/* select.c - the errors, queries and results of selection and feedback
 * (GL 1.5 §5.2, §5.3; refpages glRenderMode, glSelectBuffer, glInitNames,
 * glLoadName, glPushName, glFeedbackBuffer, glPassThrough) through the C
 * ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl, and (where installed) against Mesa's libOSMesa. Checks where
 * softgl follows the specification and Mesa 22.3 does not are skipped on
 * Mesa (argv[1] == "mesa"): an erroring glRenderMode enters the mode there,
 * a size-0 buffer counts as "never called", and hit depths are a truncated
 * float product with 2^32 (so z = 1 records 0). */
#include "check.h"
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

static int on_mesa;
static GLuint sel[64];
static GLfloat fb[256];

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static void point(float z)
{
    glBegin(GL_POINTS);
    glVertex3f(0, 0, z);
    glEnd();
}

static void select_errors(void)
{
    CHECK(geti(GL_RENDER_MODE) == GL_RENDER, "initial GL_RENDER_MODE");
    CHECK(geti(GL_MAX_NAME_STACK_DEPTH) >= 64, "GL_MAX_NAME_STACK_DEPTH >= 64");
    CHECK(geti(GL_SELECTION_BUFFER_SIZE) == 0, "initial GL_SELECTION_BUFFER_SIZE");
    CHECK(glRenderMode(GL_SELECT) == 0, "glRenderMode(GL_SELECT) before glSelectBuffer returns 0");
    EXPECT_ERR(GL_INVALID_OPERATION, "glRenderMode(GL_SELECT) before glSelectBuffer");
    if (!on_mesa)
        CHECK(geti(GL_RENDER_MODE) == GL_RENDER, "the erroring glRenderMode changed nothing");
    glRenderMode(GL_RENDER);
    glGetError();
    CHECK(glRenderMode(0x1234) == 0, "glRenderMode(bad) returns 0");
    EXPECT_ERR(GL_INVALID_ENUM, "glRenderMode(bad)");
    glSelectBuffer(-1, sel);
    EXPECT_ERR(GL_INVALID_VALUE, "glSelectBuffer(-1)");
    glBegin(GL_POINTS);
    glSelectBuffer(64, sel);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glSelectBuffer inside begin/end");
    CHECK(geti(GL_SELECTION_BUFFER_SIZE) == 0, "the erroring glSelectBuffer changed nothing");
    glSelectBuffer(64, sel);
    EXPECT_ERR(GL_NO_ERROR, "glSelectBuffer(64)");
    CHECK(geti(GL_SELECTION_BUFFER_SIZE) == 64, "GL_SELECTION_BUFFER_SIZE");
    {
        GLvoid *p = NULL;
        glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
        CHECK(p == (GLvoid *)sel, "GL_SELECTION_BUFFER_POINTER");
    }

    /* Name stack commands outside selection mode are ignored. */
    glPushName(1);
    glLoadName(2);
    glPopName();
    glPopName();
    glInitNames();
    EXPECT_ERR(GL_NO_ERROR, "name stack commands ignored in GL_RENDER");
    CHECK(geti(GL_NAME_STACK_DEPTH) == 0, "no names pushed in GL_RENDER");

    CHECK(glRenderMode(GL_SELECT) == 0, "glRenderMode from GL_RENDER returns 0");
    CHECK(geti(GL_RENDER_MODE) == GL_SELECT, "GL_RENDER_MODE = GL_SELECT");
    glSelectBuffer(64, sel);
    EXPECT_ERR(GL_INVALID_OPERATION, "glSelectBuffer in selection mode");
    glLoadName(5);
    EXPECT_ERR(GL_INVALID_OPERATION, "glLoadName on an empty stack");
    glPopName();
    EXPECT_ERR(GL_STACK_UNDERFLOW, "glPopName on an empty stack");
    int max = geti(GL_MAX_NAME_STACK_DEPTH);
    for (int i = 0; i < max; i++)
        glPushName(i);
    EXPECT_ERR(GL_NO_ERROR, "pushing GL_MAX_NAME_STACK_DEPTH names");
    CHECK(geti(GL_NAME_STACK_DEPTH) == max, "GL_NAME_STACK_DEPTH full");
    glPushName(99);
    EXPECT_ERR(GL_STACK_OVERFLOW, "one more glPushName");
    CHECK(geti(GL_NAME_STACK_DEPTH) == max, "the overflowing push changed nothing");
    glInitNames();
    CHECK(geti(GL_NAME_STACK_DEPTH) == 0, "glInitNames empties the stack");
    glPushName(7);
    static const char *inside[5] = {"glPushName inside begin/end", "glPopName inside begin/end",
                                    "glLoadName inside begin/end", "glInitNames inside begin/end",
                                    "glRenderMode inside begin/end"};
    for (int k = 0; k < 5; k++) {
        int r = 0;
        glBegin(GL_POINTS);
        switch (k) {
        case 0: glPushName(1); break;
        case 1: glPopName(); break;
        case 2: glLoadName(1); break;
        case 3: glInitNames(); break;
        default: r = glRenderMode(GL_RENDER); break;
        }
        glEnd();
        EXPECT_ERR(GL_INVALID_OPERATION, inside[k]);
        CHECK(r == 0 && geti(GL_NAME_STACK_DEPTH) == 1 && geti(GL_RENDER_MODE) == GL_SELECT,
              "the erroring call inside begin/end changed nothing");
    }
    CHECK(glRenderMode(GL_RENDER) == 0, "no hits: glRenderMode returns 0");
    CHECK(geti(GL_NAME_STACK_DEPTH) == 0, "glRenderMode clears the name stack");
}

static void select_records(void)
{
    memset(sel, 0xee, sizeof sel);
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    point(0.5f); /* hit with an empty stack */
    glPushName(3); /* writes [0, 0.75, 0.75] */
    point(-0.5f);
    point(0.0f);
    glPushName(4); /* writes [1, 0.25, 0.5, 3] */
    point(5.0f);   /* clipped: no hit */
    glLoadName(6); /* nothing to write */
    glBegin(GL_TRIANGLES); /* culled: no hit */
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0, 0.5f);
    glVertex2f(0.5f, -0.5f);
    glEnd();
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f); /* a hit at z 0.5 */
    int hits = glRenderMode(GL_RENDER);
    CHECK(hits == 3, "three hit records");
    CHECK(sel[0] == 0 && sel[1] == sel[2] && sel[1] >= 3221225471u && sel[1] <= 3221225472u,
          "record 1: no names, z 0.75");
    CHECK(sel[3] == 1 && sel[4] == 1073741824u && sel[5] >= 2147483647u && sel[5] <= 2147483648u &&
              sel[6] == 3,
          "record 2: [3], z 0.25 .. 0.5");
    CHECK(sel[7] == 2 && sel[8] == sel[9] && sel[10] == 3 && sel[11] == 6, "record 3: [3 6]");
    CHECK(sel[12] == 0xeeeeeeeeu, "nothing written past the records");
    if (!on_mesa) {
        glRenderMode(GL_SELECT);
        point(1.0f);
        point(-1.0f);
        glRenderMode(GL_RENDER);
        CHECK(sel[1] == 0 && sel[2] == 0xffffffffu, "z 0 and 1 scale to 0 and 2^32-1");
    }

    /* Overflow: a 5-value array holds one 3-value record and part of the next. */
    memset(sel, 0xee, sizeof sel);
    glSelectBuffer(5, sel);
    glRenderMode(GL_SELECT);
    glPushName(1);
    point(0);
    glPushName(2);
    point(0);
    glPushName(3);
    CHECK(glRenderMode(GL_SELECT) == -1, "overflow: glRenderMode returns -1");
    CHECK(sel[0] == 1 && sel[3] == 1 && sel[4] == 2 && sel[5] == 0xeeeeeeeeu,
          "as much of the record as fits, nothing past the array");
    CHECK(glRenderMode(GL_RENDER) == 0, "the overflow flag and the array pointer are reset");
}

static void feedback_errors(void)
{
    CHECK(geti(GL_FEEDBACK_BUFFER_SIZE) == 0, "initial GL_FEEDBACK_BUFFER_SIZE");
    CHECK(geti(GL_FEEDBACK_BUFFER_TYPE) == GL_2D, "initial GL_FEEDBACK_BUFFER_TYPE");
    CHECK(glRenderMode(GL_FEEDBACK) == 0, "glRenderMode(GL_FEEDBACK) before glFeedbackBuffer returns 0");
    EXPECT_ERR(GL_INVALID_OPERATION, "glRenderMode(GL_FEEDBACK) before glFeedbackBuffer");
    glRenderMode(GL_RENDER);
    glGetError();
    glFeedbackBuffer(-1, GL_2D, fb);
    EXPECT_ERR(GL_INVALID_VALUE, "glFeedbackBuffer(-1)");
    glFeedbackBuffer(16, GL_RGB, fb);
    EXPECT_ERR(GL_INVALID_ENUM, "glFeedbackBuffer(bad type)");
    glFeedbackBuffer(16, GL_2D, NULL);
    EXPECT_ERR(GL_INVALID_VALUE, "glFeedbackBuffer(16, NULL)");
    glBegin(GL_POINTS);
    glFeedbackBuffer(16, GL_3D, fb);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glFeedbackBuffer inside begin/end");
    CHECK(geti(GL_FEEDBACK_BUFFER_SIZE) == 0, "the erroring calls changed nothing");
    glFeedbackBuffer(256, GL_3D_COLOR, fb);
    EXPECT_ERR(GL_NO_ERROR, "glFeedbackBuffer(256, GL_3D_COLOR)");
    CHECK(geti(GL_FEEDBACK_BUFFER_SIZE) == 256, "GL_FEEDBACK_BUFFER_SIZE");
    CHECK(geti(GL_FEEDBACK_BUFFER_TYPE) == GL_3D_COLOR, "GL_FEEDBACK_BUFFER_TYPE");
    {
        GLvoid *p = NULL;
        glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
        CHECK(p == (GLvoid *)fb, "GL_FEEDBACK_BUFFER_POINTER");
        glGetPointerv(GL_RGB, &p);
        EXPECT_ERR(GL_INVALID_ENUM, "glGetPointerv(bad)");
    }
    glPassThrough(1);
    EXPECT_ERR(GL_NO_ERROR, "glPassThrough outside feedback mode");
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(16, GL_2D, fb);
    EXPECT_ERR(GL_INVALID_OPERATION, "glFeedbackBuffer in feedback mode");
    glBegin(GL_POINTS);
    glPassThrough(2);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPassThrough inside begin/end");
    CHECK(glRenderMode(GL_RENDER) == 0, "nothing fed back");
    if (!on_mesa) {
        glFeedbackBuffer(0, GL_2D, NULL);
        glRenderMode(GL_FEEDBACK);
        EXPECT_ERR(GL_NO_ERROR, "a size-0 glFeedbackBuffer is a call (§5.3)");
        glPassThrough(1);
        CHECK(glRenderMode(GL_RENDER) == -1, "and anything overflows it");
    }
}

static void feedback_values(void)
{
    memset(fb, 0, sizeof fb);
    glFeedbackBuffer(256, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(5);
    glColor4f(1, 0.5f, 0.25f, 1);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(-0.5f, 0);
    glVertex2f(0.5f, 0);
    glEnd();
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0, 0.5f);
    glEnd();
    int n = glRenderMode(GL_RENDER);
    CHECK(n == 2 + 8 + 15 + 23, "value count: pass-through, point, line, triangle");
    CHECK(fb[0] == GL_PASS_THROUGH_TOKEN && fb[1] == 5, "GL_PASS_THROUGH_TOKEN 5");
    CHECK(fb[2] == GL_POINT_TOKEN && fb[3] == 32 && fb[4] == 32 && fb[5] == 0.75f && fb[6] == 1 &&
              fb[7] == 0.5f && fb[8] == 0.25f && fb[9] == 1,
          "GL_POINT_TOKEN, window x y z, RGBA");
    CHECK(fb[10] == GL_LINE_TOKEN && fb[11] == 16 && fb[18] == 48, "GL_LINE_TOKEN and two vertices");
    CHECK(fb[25] == GL_POLYGON_TOKEN && fb[26] == 3, "GL_POLYGON_TOKEN 3");
    glColor4f(1, 1, 1, 1);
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
    glEnable(GL_CULL_FACE);
    select_errors();
    select_records();
    glDisable(GL_CULL_FACE);
    feedback_errors();
    feedback_values();
    EXPECT_ERR(GL_NO_ERROR, "no stray error");
    OSMesaDestroyContext(c);
    free(buf);
    return check_summary();
}
