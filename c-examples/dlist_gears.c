/* dlist_gears - a lit gear train built from display lists.
 *
 * Written for the softgl project.  Three flat-shaded gears (gear.h), each
 * compiled into its own list with its material; a "train" list that places
 * them with glPushMatrix/glTranslate/glRotate and glCallList (nested lists),
 * called at two angles; glCallLists with glListBase and GL_UNSIGNED_BYTE and
 * GL_2_BYTES offsets; one gear compiled with GL_COMPILE_AND_EXECUTE (drawn
 * at compile time, in the lower-left viewport); a list whose glBegin has a
 * bad mode, whose error appears only when it is called; a list redefined
 * after its first use.  The program checks the list queries and errors and
 * exits 1 if one is wrong.
 */
#include "common.h"
#include "gear.h"

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "dlist_gears: %s\n", what);
        failures++;
    }
}

static void material(const GLfloat *c)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
    static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
    static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
    static const GLfloat pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    GLuint base = glGenLists(4);
    check(base != 0 && glIsList(base) && glIsList(base + 3), "glGenLists");
    GLint v = -1;
    glGetIntegerv(GL_MAX_LIST_NESTING, &v);
    check(v >= 64, "GL_MAX_LIST_NESTING");

    /* Gear 1: GL_COMPILE. */
    glNewList(base, GL_COMPILE);
    glShadeModel(GL_FLAT);
    material(red);
    gear(1.0, 4.0, 1.0, 20, 0.7);
    glEndList();
    glGetIntegerv(GL_LIST_INDEX, &v);
    check(v == 0, "GL_LIST_INDEX after glEndList");

    /* Gear 3 first, in a small lower-left viewport, compiled and executed. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 5.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -14.0f);
    glViewport(0, 0, 96, 72);
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE);
    glGetIntegerv(GL_LIST_MODE, &v);
    check(v == GL_COMPILE_AND_EXECUTE, "GL_LIST_MODE");
    glShadeModel(GL_FLAT);
    material(blue);
    gear(1.3, 2.0, 0.5, 10, 0.7);
    glEndList();
    glViewport(0, 0, 320, 240);

    /* Gear 2, GL_COMPILE. */
    glNewList(base + 1, GL_COMPILE);
    glShadeModel(GL_FLAT);
    material(green);
    gear(0.5, 2.0, 2.0, 10, 0.7);
    glEndList();

    /* The train: nested calls under the caller's matrix. */
    glNewList(base + 3, GL_COMPILE);
    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glCallList(base);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-9.0f, 0.0f, 0.0f, 1.0f);
    glCallList(base + 1);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-25.0f, 0.0f, 0.0f, 1.0f);
    glCallList(base + 2);
    glPopMatrix();
    glEndList();

    /* Two trains, the second through glCallLists. */
    glLoadIdentity();
    glTranslatef(-5.5f, 1.0f, -60.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glCallList(base + 3);
    check(glGetError() == GL_NO_ERROR, "glCallList");

    glLoadIdentity();
    glTranslatef(6.5f, 1.5f, -60.0f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    glListBase(base);
    const GLubyte one[1] = {3};
    glCallLists(1, GL_UNSIGNED_BYTE, one);
    glListBase(0);

    /* The red gear alone, through a GL_2_BYTES offset (base = hi*256+lo). */
    const GLubyte two[2] = {(GLubyte)(base >> 8), (GLubyte)(base & 0xff)};
    glLoadIdentity();
    glTranslatef(6.0f, -6.5f, -45.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    glEnable(GL_NORMALIZE); /* the scale would double the normals */
    glCallLists(1, GL_2_BYTES, two);
    glDisable(GL_NORMALIZE);

    /* Errors: compiled, raised on execution. */
    GLuint bad = glGenLists(1);
    glNewList(bad, GL_COMPILE);
    glBegin(0x7777);
    glEnd();
    glEndList();
    check(glGetError() == GL_NO_ERROR, "bad glBegin compiled without error");
    glCallList(bad);
    check(glGetError() == GL_INVALID_ENUM, "bad glBegin raised on glCallList");
    glNewList(bad, GL_COMPILE);
    glNewList(bad, GL_COMPILE);
    check(glGetError() == GL_INVALID_OPERATION, "nested glNewList");
    glEndList();
    glEndList();
    check(glGetError() == GL_INVALID_OPERATION, "glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    check(glGetError() == GL_INVALID_VALUE, "glNewList(0)");
    glNewList(bad, GL_RENDER);
    check(glGetError() == GL_INVALID_ENUM, "glNewList(bad mode)");

    /* Redefining a list replaces it: the red gear list becomes a small
     * white-ish square, drawn in the upper right. */
    glNewList(base, GL_COMPILE);
    material(white);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glEndList();
    glLoadIdentity();
    glTranslatef(8.5f, 6.0f, -45.0f);
    glCallList(base);

    glDeleteLists(base, 4);
    check(!glIsList(base) && !glIsList(base + 3), "glDeleteLists");
    glCallList(base); /* no list: nothing */
    check(glGetError() == GL_NO_ERROR, "calling a deleted list");

    int rc = example_end(&ex);
    return rc ? rc : (failures ? 1 : 0);
}
