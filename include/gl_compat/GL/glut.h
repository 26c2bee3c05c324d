/* GL/glut.h — gl_compat's GLUT header. As freeglut's glut.h, it declares the GLUT 3.7 API
 * (GL/freeglut_std.h); include <GL/freeglut.h> for the freeglut extensions (glutMainLoopEvent,
 * glutLeaveMainLoop, glutMouseWheelFunc, glutCloseFunc, glutBitmapString, ...).
 * CALLBACK and APIENTRY are defined (empty) when not already defined. C and C++. */
#ifndef __GLUT_H__
#define __GLUT_H__
#include <GL/freeglut_std.h>
#endif /* __GLUT_H__ */
