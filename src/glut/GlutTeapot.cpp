// src/glut/GlutTeapot.cpp — glutSolidTeapot / glutWireTeapot (and the teacup and teaspoon).
// Not drawn yet: the calls link and warn once.
#include "GlutState.h"

extern "C" {
FGAPI void FGAPIENTRY glutSolidTeapot(double size) { (void)size; static bool once = (gl_compat::glut::warning("glutSolidTeapot is not implemented yet"), true); (void)once; }
FGAPI void FGAPIENTRY glutWireTeapot(double size) { (void)size; static bool once = (gl_compat::glut::warning("glutWireTeapot is not implemented yet"), true); (void)once; }
FGAPI void FGAPIENTRY glutSolidTeacup(double size) { (void)size; }
FGAPI void FGAPIENTRY glutWireTeacup(double size) { (void)size; }
FGAPI void FGAPIENTRY glutSolidTeaspoon(double size) { (void)size; }
FGAPI void FGAPIENTRY glutWireTeaspoon(double size) { (void)size; }
}
