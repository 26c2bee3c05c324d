/* GL/freeglut.h — GLUT 3.7 plus the freeglut extensions (freeglut_std.h, freeglut_ext.h). */
#ifndef __FREEGLUT_H__
#define __FREEGLUT_H__
#include <GL/freeglut_std.h>
#include <GL/freeglut_ext.h>
#endif /* __FREEGLUT_H__ */
